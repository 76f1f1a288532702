// SPDX-License-Identifier: MIT
// When the heat stage starts: at flow_until, once the liquid is at rest (settle_fraction for settle_hold),
// or once the spreading stalls (spreading_hold).
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>
import rime;

using namespace rime;

namespace {
// Hu's drop with the studies profile, whose impact_run starts the heat stage at flow_until (4 R/U)
DropletImpact studies_drop() {
  DropletImpact d = hu_case(2.0, 6);
  apply_profile(d, ModelProfile::studies);
  return d;
}

double heat_start(const RunOptions& o) {
  const DropletImpact d = studies_drop();
  for (const auto& s : simulate(droplet_on_wall<2>(d), o))
    if (s.stage == Stage::heat) return s.t - s.dt;
  return std::numeric_limits<double>::infinity();
}
}  // namespace

TEST_CASE("the heat stage starts at flow_until, or earlier once the spreading stops growing", "[stages]") {
  RunOptions o = impact_run(studies_drop(), 2e-2);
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

// A recoiling drop's kinetic energy passes below settle_fraction between its swings: the heat stage
// waits until it has stayed there for settle_hold.
TEST_CASE("the heat stage starts once the kinetic energy has stayed below settle_fraction for settle_hold", "[stages]") {
  const double R_over_U = 1.3e-3 / 2.0;
  RunOptions o = impact_run(studies_drop(), 2e-2);
  o.flow_until = 1.0;
  o.settle_fraction = 0.5;  // passed within the first R/U, as the drop's fall turns into the lamella
  const double at_once = heat_start(o);
  o.settle_hold = 0.5 * R_over_U;
  const double held = heat_start(o);
  INFO("heat stage from " << at_once / R_over_U << " R/U without the hold, " << held / R_over_U << " R/U with it");
  CHECK(at_once < 2.0 * R_over_U);
  // the hold counts from the last step above the fraction, one step before at_once
  CHECK(held >= at_once + o.settle_hold - 0.01 * R_over_U);
  CHECK(held < at_once + o.settle_hold + 0.25 * R_over_U);
}

// With settle_shape, rest also asks the wetted half-width and the connected band to have held within a
// spacing for settle_hold: over the hold before the heat stage neither moves by more than two spacings.
TEST_CASE("with settle_shape the heat stage waits for the drop's shape to hold still", "[stages]") {
  DropletImpact d = hu_case(2.0, 4);
  apply_profile(d, ModelProfile::settling);
  const RunOptions o = impact_run(d, 2e-2);
  REQUIRE(o.settle_shape);
  const Case<2> c = droplet_on_wall<2>(d);
  struct Row { double t, band, width; };
  std::vector<Row> rows;
  double from = 0.0;
  for (const auto& s : simulate(c, o)) {
    if (s.stage == Stage::heat) { from = s.t - s.dt; break; }
    rows.push_back({s.t, s.obs.connected_spreading * d.radius, s.obs.spreading * d.radius});
  }
  REQUIRE(from > 0.0);
  double lo_b = 1e9, hi_b = -1e9, lo_w = 1e9, hi_w = -1e9;
  for (const auto& r : rows) {
    if (r.t < from - o.settle_hold) continue;
    lo_b = std::min(lo_b, r.band); hi_b = std::max(hi_b, r.band);
    lo_w = std::min(lo_w, r.width); hi_w = std::max(hi_w, r.width);
  }
  INFO("heat stage from " << from / droplet_time(d) << " R/U");
  CHECK(hi_b - lo_b <= 2.0 * c.dx);
  CHECK(hi_w - lo_w <= 2.0 * c.dx);
  CHECK(from < o.flow_until);
}

// A snapshot that comes only by every_steps (the app's checkpoint steps) is not scheduled, so output read
// from the scheduled ones is the same with or without them.
TEST_CASE("snapshots by every_steps are told apart from those of the output interval", "[stages]") {
  const DropletImpact d = hu_case(2.0, 4);
  RunOptions o = impact_run(d, 1e-4);
  o.every = 2e-5;
  std::vector<double> plain, mixed;
  for (const auto& s : simulate(droplet_on_wall<2>(d), o)) plain.push_back(s.t);
  o.every_steps = 7;
  int extra = 0;
  for (const auto& s : simulate(droplet_on_wall<2>(d), o)) {
    if (s.scheduled) mixed.push_back(s.t);
    else { CHECK(s.step % 7 == 0); ++extra; }
  }
  CHECK(extra > 0);
  CHECK(plain.size() == 6);  // t = 0, the five multiples of every, the last on t_end
  CHECK(mixed == plain);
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
  CHECK(t == o.t_end);
}

// The flow and explicit heat stages take their stable step until the one that would pass t_end, which
// ends on it; the one before takes half the rest when the last would be a sliver. A run of fixed steps
// that t_end divides ends in exactly that many.
TEST_CASE("the flow and explicit heat stages end on t_end without a sliver step", "[stages]") {
  const DropletImpact d = hu_case(2.0, 6);
  enum class Run { midpoint, verlet, heat, fixed };
  for (const Run run : {Run::midpoint, Run::verlet, Run::heat, Run::fixed}) {
    Case<2> c = droplet_on_wall<2>(d);
    if (run == Run::verlet) c.model.integrator = Integrator::verlet;
    if (run == Run::fixed) c.model.dt_fixed = 1e-6;
    RunOptions o = impact_run(d, run == Run::heat ? 3.1e-4 : run == Run::fixed ? 7.7e-5 : 1.03e-4);
    o.heat_stage = run == Run::heat;
    o.heat_scheme = HeatScheme::explicit_midpoint;
    o.flow_until = 1e-4;
    std::vector<double> dt;
    double t = 0.0;
    Stage stage = Stage::flow;
    for (const auto& s : simulate(c, o)) {
      if (s.step > 0) dt.push_back(s.dt);
      t = s.t; stage = s.stage;
    }
    INFO("run " << int(run) << ": " << dt.size() << " steps");
    CHECK(stage == (run == Run::heat ? Stage::heat : Stage::flow));
    CHECK(t == o.t_end);
    if (run == Run::heat) continue;  // the heat stage is a step or two here: its steps are as long as the run
    if (run == Run::fixed) { CHECK(dt.size() == 77); continue; }
    REQUIRE(dt.size() > 4);
    const double stable = *std::min_element(dt.begin(), dt.end() - 2);
    INFO("the last two " << dt.end()[-2] << " and " << dt.back() << " s, the stable step " << stable << " s");
    CHECK(std::min(dt.end()[-2], dt.back()) >= 0.4 * stable);
  }
}
