// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <vector>
import rime;

using namespace rime;

namespace {
// How far the lamella rides above the wall: the lowest liquid particle's height (in spacings) of each
// column one spacing wide between 2.5 and 5 R_d from the axis, averaged over the columns that hold
// liquid and over the snapshots from 2 to 4 R/U of a 1 m/s impact without surface tension (R/dx = 10).
double lamella_gap(WallViscosity wall_viscosity) {
  DropletImpact d = hu_case(1.0, 10);
  apply_profile(d, ModelProfile::studies);  // as measured below: no shifting, which moves the lamella too
  d.heat = false;
  d.sigma = 0.0;
  d.wall_viscosity = wall_viscosity;
  const Case<2> c = droplet_on_wall<2>(d);
  const double R = d.radius, dx = c.dx;
  RunOptions o;
  o.heat_stage = false;
  o.t_end = 4.0 * droplet_time(d);
  o.every = 0.25 * droplet_time(d);
  const int columns = static_cast<int>(2.5 * R / dx) + 1;
  double sum = 0.0;
  int samples = 0;
  for (const auto& s : simulate(c, o)) {
    if (s.t < 2.0 * droplet_time(d) - 1e-12) continue;
    std::vector<double> lowest(2 * static_cast<std::size_t>(columns), INFINITY);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const double out = std::abs(s.x[i][0]) - 2.5 * R;
      if (s.kind[i] != Kind::fluid || out < 0.0 || out >= 2.5 * R) continue;
      const auto column = 2 * static_cast<std::size_t>(out / dx) + (s.x[i][0] > 0.0 ? 1 : 0);
      lowest[column] = std::min(lowest[column], s.x[i][1] / dx);
    }
    for (double z : lowest)
      if (std::isfinite(z)) { sum += z; ++samples; }
  }
  return samples ? sum / samples : INFINITY;
}
}  // namespace

// The paper's switch in eq. 9 lifts what slides along the wall (unit test in test_pair_terms); in an
// impact that holds the lamella off the wall. At R/dx = 20 the gap at 4 R/U is 2.06 spacings with the
// switch and 0.98 with the symmetric form (README, Model decisions); at this R/dx 1.18 and 0.86.
TEST_CASE("the symmetric wall viscosity keeps the lamella on the wall", "[acceptance][paper]") {
  const double switched = lamella_gap(WallViscosity::approaching_only), symmetric = lamella_gap(WallViscosity::symmetric);
  INFO("lowest liquid particle 2.5-5 R_d out, spacings above the wall: " << switched << " with the paper's switch, "
                                                                        << symmetric << " with the symmetric form");
  REQUIRE(std::isfinite(switched));
  REQUIRE(std::isfinite(symmetric));
  CHECK(symmetric < 0.8 * switched);
  CHECK(symmetric < 1.0);
}
