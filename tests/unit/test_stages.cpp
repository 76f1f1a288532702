// SPDX-License-Identifier: MIT
// When the heat stage starts: at flow_until, or once the spreading stalls (spreading_hold).
#include <catch2/catch_test_macros.hpp>
#include <cmath>
#include <limits>
import rime;

using namespace rime;

namespace {
double heat_start(const RunOptions& o) {
  DropletImpact d = hu_case(2.0, 6);
  for (const auto& s : simulate(droplet_on_wall<2>(d), o))
    if (s.stage == Stage::heat) return s.t - s.dt;
  return std::numeric_limits<double>::infinity();
}
}  // namespace

TEST_CASE("the heat stage starts at flow_until, or earlier once the spreading stops growing", "[stages]") {
  RunOptions o = impact_run(hu_case(2.0, 6), 2e-2);
  const double R_over_U = 1.3e-3 / 2.0;
  const double start = heat_start(o);  // the first step end at or after flow_until
  CHECK(start >= o.flow_until);
  CHECK(start < 1.001 * o.flow_until);
  o.flow_until = 1.0;
  o.spreading_hold = 0.1 * R_over_U;  // shorter than the time a spacing takes to spread near contact
  const double early = heat_start(o);
  INFO("heat stage from " << early << " s");
  CHECK(early < 4.0 * R_over_U);
  CHECK(early > o.spreading_hold);
}

// The implicit heat stage takes steps of up to 10 ms; a run still ends at the time it was asked for.
TEST_CASE("a run whose heat stage reaches t_end ends at t_end", "[stages]") {
  const DropletImpact d = hu_case(2.0, 6);
  RunOptions o = impact_run(d, 3e-3);
  o.flow_until = 2e-4;
  double t = 0.0;
  Stage stage = Stage::flow;
  for (const auto& s : simulate(droplet_on_wall<2>(d), o)) { t = s.t; stage = s.stage; }
  CHECK(stage == Stage::heat);
  CHECK(std::abs(t - o.t_end) <= 1e-12 * o.t_end);
}
