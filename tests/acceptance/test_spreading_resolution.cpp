// SPDX-License-Identifier: MIT
// The Hu impact's spreading from R/dx = 20 to 40 (issue 3's goal: below 5 %), with the artificial
// viscosity held at its R/dx = 20 value (the studies' default), without and with
// particle shifting held there too. Hidden:
// 6.2 + 6 min on 2 cores (./build/default/tests/rime_acceptance "[spreading-resolution]").
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <array>
#include <cmath>
import rime;

using namespace rime;

namespace {
// The largest wetted half-width R/R_d through 4 R/U of flow (the heat stage's start in the studies).
// shifting: A at R/dx = 20, held there as alpha is (0: off).
double beta_max(double speed, int cells, double shifting = 0.0) {
  DropletImpact d = hu_case(speed, cells);  // alpha held at its R/dx = 20 value on finer lattices
  apply_profile(d, ModelProfile::studies);
  d.heat = false;
  d.particle_shifting = shifting;
  d.particle_shifting_cells = 20;
  RunOptions o = impact_run(d);
  o.heat_stage = false;
  o.t_end = o.flow_until;
  double largest = 0.0;
  for (const auto& s : simulate(droplet_on_wall<2>(d), o)) largest = std::max(largest, s.obs.spreading);
  return largest;
}

// Both resolutions at every speed: within 5 % of each other, and rising with speed at each.
void check_resolution_study(double shifting) {
  const std::array<double, 4> speeds{1.0, 1.4, 1.7, 2.0};
  std::array<double, 4> coarse{}, fine{};
  for (std::size_t k = 0; k < speeds.size(); ++k) {
    coarse[k] = beta_max(speeds[k], 20, shifting);
    fine[k] = beta_max(speeds[k], 40, shifting);
    INFO(speeds[k] << " m/s: beta_max " << coarse[k] << " at R/dx = 20, " << fine[k] << " at 40");
    CHECK(std::abs(fine[k] / coarse[k] - 1.0) < 0.05);
  }
  for (std::size_t k = 1; k < speeds.size(); ++k) {
    INFO(speeds[k - 1] << " -> " << speeds[k] << " m/s");
    CHECK(coarse[k] > coarse[k - 1]);
    CHECK(fine[k] > fine[k - 1]);
  }
}
}  // namespace

// At one alpha the artificial viscosity alpha h c / 8, the wall's friction, halves with the spacing, and
// with the paper's switch the lamella lifts off the wall where the wall pairs recede (Model decisions):
// 20 -> 40 moved beta_max by +6.8 / -0.5 / +2.7 / +18.7 %. With alpha held (0.1 at R/dx = 20, 0.2 at 40)
// and the symmetric wall form, measured 3.693 / 3.966 / 4.078 / 4.407 against 3.599 / 3.845 / 4.043 /
// 4.198 at 1 / 1.4 / 1.7 / 2 m/s: -2.5 / -3.1 / -0.9 / -4.7 %, rising with speed at both.
TEST_CASE("Hu spreading changes by less than 5 % from R/dx = 20 to 40 at one artificial viscosity (the studies' default)",
          "[.][acceptance][spreading-resolution]") {
  check_resolution_study(0.0);
}

// At R/dx = 80 the held model breaks up after 3 R/U and particle shifting keeps it in one piece, but at
// one A its diffusivity A h |v| goes with h: A = 1 moved 20 -> 40 by up to 12.6 %. Held (A = 0.25 at
// R/dx = 20, 0.5 at 40, 1 at 80), measured 3.741 / 4.069 / 4.317 / 4.462 against 3.692 / 3.959 / 4.124 /
// 4.301: -1.3 / -2.7 / -4.5 / -3.6 %, rising with speed at both.
TEST_CASE("Hu spreading changes by less than 5 % from R/dx = 20 to 40 with the particle shifting held too",
          "[.][acceptance][spreading-resolution]") {
  check_resolution_study(0.25);
}
