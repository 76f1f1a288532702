// SPDX-License-Identifier: MIT
// Bad input and unstable runs stop with an error that names the problem and where.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <cmath>
#include <string>
import rime;

using namespace rime;
using Catch::Matchers::ContainsSubstring;

TEST_CASE("bad droplet parameters name the key, value and range", "[input]") {
  DropletImpact d;
  d.radius = -1e-3;
  CHECK_THROWS_WITH(droplet_on_wall<2>(d), ContainsSubstring("droplet radius") && ContainsSubstring("(0, 0.01] m"));
  d = DropletImpact{};
  d.cells = 2;
  CHECK_THROWS_WITH(droplet_on_wall<2>(d), ContainsSubstring("R/dx") && ContainsSubstring("[4, 400]"));
  d = DropletImpact{};
  d.contact_angle_deg = 190.0;
  CHECK_THROWS_WITH(make_setup(droplet_on_wall<2>(d)), ContainsSubstring("contact_angle") && ContainsSubstring("(0, 180)"));
  CHECK_THROWS_WITH(weber_case(-1.0), ContainsSubstring("Weber number"));
  d = DropletImpact{};
  d.sweep_speed = -2.0;
  CHECK_THROWS_WITH(droplet_on_wall<2>(d), ContainsSubstring("sweep speed") && ContainsSubstring("[0, 50) m/s"));
  d = DropletImpact{};
  d.artificial_viscosity = 0.0;
  CHECK_THROWS_WITH(droplet_on_wall<2>(d), ContainsSubstring("artificial viscosity alpha") && ContainsSubstring("(0, 1]"));
  d = DropletImpact{};
  d.particle_shifting_cells = -20;
  CHECK_THROWS_WITH(droplet_on_wall<2>(d), ContainsSubstring("R/dx of the particle shifting") && ContainsSubstring("[4, 400] or 0"));
}

TEST_CASE("a sound speed far too low is detected and named", "[input][instability]") {
  DropletImpact d = hu_case(2.0, 6);
  d.heat = false;
  Case<2> c = droplet_on_wall<2>(d);
  c.sound_speed = 0.5;  // a quarter of the impact speed: the density leaves any sane band
  RunOptions o;
  o.t_end = 2e-3;
  auto run = [&] { for (const auto& s : simulate(c, o)) (void)s; };
  CHECK_THROWS_WITH(run(), ContainsSubstring("density") && ContainsSubstring("at step") && ContainsSubstring("particle"));
}

TEST_CASE("a time step forced far too large is detected and named", "[input][instability]") {
  DropletImpact d = hu_case(2.0, 6);
  d.heat = false;
  Case<2> c = droplet_on_wall<2>(d);
  c.model.dt_fixed = 2e-4;  // about 100 times the acoustic bound
  RunOptions o;
  o.t_end = 5e-2;
  auto run = [&] { for (const auto& s : simulate(c, o)) (void)s; };
  CHECK_THROWS_AS(run(), InstabilityError);
}

TEST_CASE("a non-positive end time is refused", "[input]") {
  Case<2> c = droplet_on_wall<2>(hu_case(2.0, 6));
  RunOptions o;
  o.t_end = -1.0;
  auto run = [&] { for (const auto& s : simulate(c, o)) (void)s; };
  CHECK_THROWS_WITH(run(), ContainsSubstring("t_end"));
}

TEST_CASE("an unstable run yields its last good state before it throws", "[input][instability]") {
  DropletImpact d = hu_case(2.0, 6);
  d.heat = false;
  Case<2> c = droplet_on_wall<2>(d);
  c.sound_speed = 0.5;
  RunOptions o;
  o.t_end = 2e-3;
  std::string failure;
  double worst = 0.0;
  long step = -1;
  try {
    for (const auto& s : simulate(c, o)) {
      if (s.failure.empty()) { step = s.step; continue; }
      failure = s.failure;
      for (std::size_t i = 0; i < s.rho.size(); ++i)
        if (s.kind[i] == Kind::fluid) worst = std::max(worst, std::abs(s.rho[i] / 1000.0 - 1.0));
      CHECK(s.step == step);  // the state at the start of the failing step
    }
    FAIL("no InstabilityError");
  } catch (const InstabilityError& e) {
    CHECK(std::string(e.what()) == failure);
  }
  CHECK_THAT(failure, ContainsSubstring("density"));
  CHECK(worst <= o.density_band);
}

namespace {
// The detector on a state broken by hand: each cause is named with the field, particle and kind.
std::string health_error(void (*spoil)(Particles<2>&), double dt_first = 0.0) {
  Solver<2> s(make_setup(droplet_on_wall<2>(hu_case(2.0, 6))));
  spoil(s.particles());
  try {
    check_health(s, dt_first, RunOptions{}, Vec<2>(-1.0, -1.0), Vec<2>(1.0, 1.0));
  } catch (const InstabilityError& e) {
    return e.what();
  }
  return "healthy";
}
}  // namespace

TEST_CASE("the instability detector names non-finite fields, escapes and a collapsed time step", "[input][instability]") {
  CHECK_THAT(health_error([](Particles<2>& P) { P.v[3] = Vec<2>(std::nan(""), 0.0); }),
             ContainsSubstring("non-finite velocity v") && ContainsSubstring("particle 3 (fluid)"));
  CHECK_THAT(health_error([](Particles<2>& P) { P.e.back() = INFINITY; }), ContainsSubstring("non-finite enthalpy e") &&
                                                                                ContainsSubstring("(wall)"));
  CHECK_THAT(health_error([](Particles<2>& P) { P.x[0] = Vec<2>(5.0, 0.0); }), ContainsSubstring("left the domain") &&
                                                                                  ContainsSubstring("particle 0"));
  CHECK_THAT(health_error([](Particles<2>&) {}, 1.0), ContainsSubstring("time step collapsed"));
  CHECK(health_error([](Particles<2>&) {}) == "healthy");
}
