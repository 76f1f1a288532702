// SPDX-License-Identifier: MIT
// Bad input and unstable runs stop with an error that names the problem and where.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <string>
import rime;

using namespace rime;
using Catch::Matchers::ContainsSubstring;

TEST_CASE("bad droplet parameters name the key, value and range", "[input]") {
  DropletImpact d;
  d.radius = -1e-3;
  CHECK_THROWS_WITH(droplet_on_wall<2>(d), ContainsSubstring("droplet radius") && ContainsSubstring("> 0 m"));
  d = DropletImpact{};
  d.cells = 2;
  CHECK_THROWS_WITH(droplet_on_wall<2>(d), ContainsSubstring("R/dx") && ContainsSubstring("[4, 400]"));
  d = DropletImpact{};
  d.contact_angle_deg = 190.0;
  CHECK_THROWS_WITH(make_setup(droplet_on_wall<2>(d)), ContainsSubstring("contact_angle") && ContainsSubstring("(0, 180)"));
  CHECK_THROWS_WITH(weber_case(-1.0), ContainsSubstring("Weber number"));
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
