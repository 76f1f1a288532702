// SPDX-License-Identifier: MIT
// A lone liquid particle on the wall: a droplet of one particle that an impact threw, or that a lamella
// left behind. Its support holds only wall particles.
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <exception>
#include <string>
import rime;

using namespace rime;

namespace {
struct Lone {
  double lowest = 1e300, rho_min = 1e300, rho_max = 0.0;  // its height over the wall's top, in spacings; kg/m^3
  double speed_first = 0.0, speed_last = 0.0;              // the largest |v| over the first and the last third, m/s
  std::string failure;
};

// Hu's case at R/dx = 20 (c = 40 m/s) with the settling profile and alpha given, its drop replaced by one
// liquid particle height / dx spacings above the wall's top, moving down at `speed`.
Lone lone_particle(double height, double speed, double alpha, double t_end) {
  DropletImpact d = hu_case(2.0, 20);
  d.wall_width = 2.0;
  apply_profile(d, ModelProfile::settling);
  d.artificial_viscosity = alpha;
  Case<2> c = droplet_on_wall<2>(d);
  const double dx = c.dx, y = height * dx;
  c.bodies.front() = Body<2>{Box<2>{Vec<2>(-0.5 * dx, y - 0.5 * dx), Vec<2>(0.5 * dx, y + 0.5 * dx)}};
  c.bodies.front().velocity = Vec<2>(0.0, -speed);
  RunOptions o;
  o.t_end = t_end;
  o.heat_stage = false;
  Lone r;
  try {
    for (const auto& s : simulate(c, o)) {
      const auto& P = s.solver->particles();
      for (std::size_t i = 0; i < P.size(); ++i) {
        if (P.kind[i] != Kind::fluid) continue;
        r.lowest = std::min(r.lowest, P.x[i][1] / dx);
        r.rho_min = std::min(r.rho_min, P.rho[i]);
        r.rho_max = std::max(r.rho_max, P.rho[i]);
        if (s.t < t_end / 3.0) r.speed_first = std::max(r.speed_first, P.v[i].norm());
        if (s.t > 2.0 * t_end / 3.0) r.speed_last = std::max(r.speed_last, P.v[i].norm());
      }
    }
  } catch (const std::exception& e) {
    r.failure = e.what();
  }
  return r;
}
}  // namespace

// At rest on the wall (its centre half a spacing up, as the liquid's bottom row) with a tenth of the
// paper's alpha, left for 15 ms. Kernel-corrected against the wall alone, its speed rang up from 6e-5 to
// 4e-3 m/s (and in a 2 m/s impact at alpha = 0.01 to 10 m/s, ending the run at 27.7 ms); with its plain
// gradient it falls from 1.5e-5 to 3.6e-6 m/s.
TEST_CASE("a lone liquid particle at rest on the wall stays at rest with a tenth of the paper's alpha", "[fluid][wall][verification]") {
  const Lone r = lone_particle(0.5, 0.0, 0.01, 15e-3);
  INFO(r.failure);
  REQUIRE(r.failure.empty());
  CHECK(r.speed_last < r.speed_first);
  CHECK(r.speed_last < 1e-4);
  CHECK(r.rho_min > 999.0);
  CHECK(r.rho_max < 1001.0);
}

// Falling at 2 m/s from 2.5 spacings up: the wall's pressure turns it back 1.55 spacings above the wall's top
// (measured), and it leaves no faster than it came.
TEST_CASE("a lone liquid particle landing on the wall at 2 m/s turns back above it", "[fluid][wall][verification]") {
  const Lone r = lone_particle(2.5, 2.0, 0.1, 1e-3);
  INFO(r.failure);
  REQUIRE(r.failure.empty());
  CHECK(r.lowest > 0.5);
  CHECK(r.speed_last <= 2.0);
  CHECK(r.rho_max < 1100.0);
}
