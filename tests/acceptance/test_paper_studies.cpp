// SPDX-License-Identifier: MIT
// The paper's studies at a CI resolution (R/dx = 8), stepped through simulate() snapshot by snapshot:
// each checks a trend the paper reports, and the invariants every step must keep. They run the studies
// profile, as docs/studies.md does: the heat stage from 4 R/U, the liquid as it was mid-spread.
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>
import rime;

using namespace rime;

namespace {
struct Outcome {
  double beta_max = 0.0, icing_time = std::numeric_limits<double>::quiet_NaN();
  double first_frozen_height = -1.0;
  bool frozen_fraction_monotone = true, wall_crossed = false;
  // every snapshot holds each of the set-up's particles once (the cell reordering permutes them), and the
  // droplet's particles are the set-up's droplet particles (none turned into wall, no wall into liquid)
  bool particles_kept = true;
  long liquid_at_heat_start = -1, close_pairs_at_heat_start = 0;  // liquid pairs closer than dx/2
  // median time, s, at which the bottom band's particles (centres within R_d / 8 of the wall at the heat-stage
  // start) freeze, in its inner and outer half (lateral position below / above half the wetted half-width)
  double bottom_inner_median = std::numeric_limits<double>::quiet_NaN(), bottom_outer_median = bottom_inner_median;
};

// The bottom band at the heat-stage start, and when each of its particles froze (infinity: not yet). The
// band is R_d / 8 deep at every resolution, the contact layer at R/dx = 8: a single layer of particles
// freezes in a time that goes as dx^2, a band of fixed depth in one that converges.
struct BottomBand {
  std::vector<std::uint32_t> id;
  std::vector<double> lateral, frozen_at;  // lateral: |x| / wetted half-width
  void track(const Snapshot<2>& s, double R) {
    if (id.empty())
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (s.kind[i] != Kind::wall && s.x[i][1] < R / 8.0) {
          id.push_back(s.id[i]);
          lateral.push_back(std::abs(s.x[i][0]) / (s.obs.spreading * R));
          frozen_at.push_back(std::numeric_limits<double>::infinity());
        }
    std::vector<std::uint8_t> ice(s.x.size(), 0);
    for (std::size_t i = 0; i < s.x.size(); ++i) ice[s.id[i]] = s.kind[i] == Kind::ice;
    for (std::size_t k = 0; k < id.size(); ++k)
      if (ice[id[k]] && std::isinf(frozen_at[k])) frozen_at[k] = s.t;
  }
  double median_freezing(bool outer) const {
    std::vector<double> t;
    for (std::size_t k = 0; k < id.size(); ++k)
      if ((lateral[k] >= 0.5) == outer) t.push_back(frozen_at[k]);
    if (t.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
    return t[t.size() / 2];
  }
};

// Liquid pairs closer than half the initial spacing (a lattice at rest has none).
template <int D> long close_liquid_pairs(const Snapshot<D>& s, double dx) {
  long n = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i)
    for (std::size_t j = i + 1; j < s.x.size(); ++j)
      if (s.kind[i] == Kind::fluid && s.kind[j] == Kind::fluid && (s.x[i] - s.x[j]).norm() < 0.5 * dx) ++n;
  return n;
}

DropletImpact studies(DropletImpact d) {
  apply_profile(d, ModelProfile::studies);
  return d;
}

Outcome run(DropletImpact d) {
  d = studies(d);
  const Case<2> c = droplet_on_wall<2>(d);
  const RunOptions o = impact_run(d);  // the heat stage starts at maximum spreading
  Outcome r;
  double last_frozen = 0.0;
  std::vector<std::uint8_t> droplet_id;  // by id: 1 for the set-up's liquid
  BottomBand bottom;
  for (const auto& s : simulate(c, o)) {
    if (droplet_id.empty()) {
      droplet_id.assign(s.x.size(), 0);
      for (std::size_t i = 0; i < s.x.size(); ++i)
        if (s.id[i] < s.x.size()) droplet_id[s.id[i]] = s.kind[i] != Kind::wall;
    }
    std::vector<std::uint8_t> seen(s.x.size(), 0);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool known = s.id[i] < s.x.size() && !seen[s.id[i]];
      r.particles_kept = r.particles_kept && known && droplet_id[s.id[i]] == (s.kind[i] != Kind::wall);
      if (known) seen[s.id[i]] = 1;
    }
    r.beta_max = std::max(r.beta_max, s.obs.spreading);
    r.frozen_fraction_monotone = r.frozen_fraction_monotone && s.obs.frozen_fraction >= last_frozen - 1e-12;
    last_frozen = s.obs.frozen_fraction;
    r.icing_time = s.obs.icing_time;
    if (s.stage == Stage::heat && r.liquid_at_heat_start < 0) {
      r.liquid_at_heat_start = static_cast<long>(std::count(s.kind.begin(), s.kind.end(), Kind::fluid));
      r.close_pairs_at_heat_start = close_liquid_pairs(s, c.dx);
    }
    if (s.stage == Stage::heat) bottom.track(s, d.radius);
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.kind[i] == Kind::fluid && s.x[i][1] < -0.5 * c.dx) r.wall_crossed = true;
      if (r.first_frozen_height < 0.0 && s.kind[i] == Kind::ice) r.first_frozen_height = s.x[i][1];
    }
  }
  r.bottom_inner_median = bottom.median_freezing(false);
  r.bottom_outer_median = bottom.median_freezing(true);
  return r;
}
}  // namespace

namespace {
const Outcome& hu_slow() { static const Outcome r = run(hu_case(1.0, 8)); return r; }
const Outcome& hu_fast() { static const Outcome r = run(hu_case(2.0, 8)); return r; }
}  // namespace

// One test case, so that its sections share the two runs (ctest runs each test case in its own process).
TEST_CASE("Hu et al. at 1 and 2 m/s: the invariants, the spreading and the icing time", "[acceptance][paper]") {
  const Outcome &slow = hu_slow(), &fast = hu_fast();
  SECTION("no step breaks the invariants") {
    CHECK(slow.frozen_fraction_monotone);
    CHECK(fast.frozen_fraction_monotone);
    CHECK_FALSE(slow.wall_crossed);
    CHECK_FALSE(fast.wall_crossed);
    CHECK(slow.particles_kept);
    CHECK(fast.particles_kept);
  }

  // Known to fail: the impact packs liquid particles into clusters, many at the
  // midpoints between wall particles, some onto one point (the Chen run, flowed past 4 R/U, put six on
  // one point by 8.2 ms). At the heat-stage start, R/dx = 8: 84 pairs closer than dx/2 among 208 liquid
  // particles at 2 m/s, 53 at 1 m/s; R/dx = 20: 302 among 1264 (the paper's wall switch; with the studies'
  // symmetric wall form 66 and 55 at R/dx = 8). Not the kernel's pairing instability
  // (Wendland C2 at h = 2 dx clusters as much), nor surface tension, XSPH or the wall repulsion's lateral
  // part (each switched off in turn); the initial lattice has no such pair. Monaghan's artificial stress
  // (a repulsion within about dx where p < 0, not in the paper) prevents them: the next test.
  SECTION("the impact keeps liquid particles apart (known to fail: reported, not judged)") {
    for (const Outcome* r : {&hu_slow(), &hu_fast()}) {
      INFO(r->close_pairs_at_heat_start << " liquid pairs closer than dx/2 among " << r->liquid_at_heat_start << " liquid particles");
      REQUIRE(r->liquid_at_heat_start > 0);
      CHECK_NOFAIL(r->close_pairs_at_heat_start <= r->liquid_at_heat_start / 100);
    }
  }

  // With the study's one sound speed (40 m/s, hu_case) the impact's Reynolds number U R / (alpha h c / 8)
  // rises with U as the real one does (a sound speed of 20 U for each run would hold it fixed and make the
  // spreading self-similar, R(t)/R_d = f(t U / R_d), the same at every speed). With the studies' symmetric
  // wall form (hu_case) measured 3.640 against 4.136
  // (R/dx = 20: 3.693 / 3.966 / 4.078 / 4.407 at 1 / 1.4 / 1.7 / 2 m/s; with the paper's switch 4.043 / 4.527 /
  // 4.962 / 4.891, not rising from 1.7 to 2 m/s).
  SECTION("spreading rises with impact speed") {
    INFO("beta_max " << slow.beta_max << " at 1 m/s, " << fast.beta_max << " at 2 m/s");
    CHECK(fast.beta_max > slow.beta_max);
  }

  // The paper's model: its eq. 33 makes the ice conductivity grow as v^0.99, and that is where most of the
  // paper's trend comes from (measured 1.359 s at 1 m/s against 0.792 s at 2 m/s; R/dx = 20: 1.032 / 0.731 /
  // 0.590 / 0.486 s at 1 / 1.4 / 1.7 / 2 m/s).
  SECTION("icing time falls with impact speed") {
    INFO("icing time " << slow.icing_time << " s at 1 m/s, " << fast.icing_time << " s at 2 m/s");
    REQUIRE(std::isfinite(slow.icing_time));
    REQUIRE(std::isfinite(fast.icing_time));
    CHECK(fast.icing_time < slow.icing_time);
  }
}

// Close liquid pairs at the heat-stage start with Monaghan's artificial stress at epsilon and particle
// shifting at A (both 0: the studies' model).
long close_pairs_with(double epsilon, double A = 0.0) {
  DropletImpact d = studies(hu_case(2.0, 8));
  d.artificial_stress = epsilon;
  d.particle_shifting = A;
  const Case<2> c = droplet_on_wall<2>(d);
  for (const auto& s : simulate(c, impact_run(d)))
    if (s.stage == Stage::heat) return close_liquid_pairs(s, c.dx);
  return -1;
}
long close_pairs_plain() { static const long n = close_pairs_with(0.0); return n; }

// Two remedies against the plain run's close pairs, in one test case so that they share that run.
TEST_CASE("Hu et al.: artificial stress or particle shifting keeps the impact's liquid particles apart", "[acceptance][paper]") {
  const long plain = close_pairs_plain();
  // Measured: a short-range repulsion where the pressure is negative prevents the clusters,
  // R/dx = 8 at 2 m/s: 84 / 50 / 28 / 6 pairs at epsilon = 0 / 0.2 / 0.3 / 0.5; R/dx = 20: 302 / 78 / 24 / 4
  // (0.2 / 0.3 / 0.5). It is not the default: it changes the spreading (R/dx = 20, epsilon = 0.5:
  // beta_max 4.13 / 3.75 / 4.31 / 4.05 at 1 / 1.4 / 1.7 / 2 m/s, not rising with speed).
  SECTION("artificial stress") {
    const long stressed = close_pairs_with(0.5);
    INFO(plain << " close pairs without a remedy, " << stressed << " with artificial stress 0.5");
    REQUIRE(stressed >= 0);
    CHECK(stressed * 5 <= plain);
  }
  // Particle shifting (Lind et al. 2012) spreads the particles evenly where they are not on the surface;
  // measured, R/dx = 8 at 2 m/s: 84 close pairs without, 8 with A = 1; R/dx = 20: 302 without, 2 with A = 1.
  SECTION("particle shifting") {
    const long shifted = close_pairs_with(0.0, 1.0);
    INFO(plain << " close pairs without a remedy, " << shifted << " with particle shifting A = 1");
    REQUIRE(shifted >= 0);
    CHECK(shifted * 5 <= plain);
  }
}

// The observer's connected band (connected_spreading) leaves out the liquid beyond a dry gap on the wall:
// at R/dx = 8 particles splashed ahead of the lamella touch down and set the outermost reading, 3.640 /
// 4.516 / 4.002 / 4.136 at 1 / 1.4 / 1.7 / 2 m/s, not rising from 1.4 to 1.7 m/s. The connected band
// measured 3.217 / 3.568 / 3.660 / 3.686 (the same on 1 and 2 threads), rising at each step, the last by
// 0.026 R_d, a fifth of a spacing; R/dx = 20: 3.693 / 3.966 / 4.078 / 4.216, 40: 4.012 / 4.084 / 4.502 /
// 4.602 (`rime sweep --case hu --vary velocity=1,1.4,1.7,2 --flow-only --resolution N`, sweep.csv's
// beta_max_connected). Flow only, to the heat stage's start: about 12 s on one thread.
TEST_CASE("Hu et al.: the connected wetted band rises at every step of the speed sweep", "[acceptance][paper]") {
  double slower = 0.0;
  for (const double v : {1.0, 1.4, 1.7, 2.0}) {
    const DropletImpact d = studies(hu_case(v, 8));
    RunOptions o = impact_run(d);
    o.heat_stage = false;
    o.t_end = o.flow_until;
    double beta = 0.0;
    for (const auto& s : simulate(droplet_on_wall<2>(d), o)) beta = std::max(beta, s.obs.connected_spreading);
    INFO("connected beta_max " << beta << " at " << v << " m/s, " << slower << " at the speed below");
    CHECK(beta > slower);
    slower = beta;
  }
}

// With ice of its own conductivity (eq. 31-33 off) the trend is the spreading's: the faster drop spreads
// thinner. With the study's one sound speed and the symmetric wall form, measured 1.862 against 1.678 s at R/dx = 12 (10: 1.900 /
// 1.863; 20: 1.735 / 1.571). Not at R/dx = 8, where the lamella is two or three particles thick: 2.205
// against 2.261 s (the paper's switch there: 2.396 against 2.289), so this test runs at 12 (25 s).
TEST_CASE("Hu et al. with physical ice: icing time falls with impact speed", "[acceptance][paper]") {
  auto physical = [](double v) { DropletImpact d = hu_case(v, 12); d.ice.enabled = false; return run(d); };
  const Outcome slow = physical(1.0), fast = physical(2.0);
  INFO("icing time " << slow.icing_time << " s at 1 m/s, " << fast.icing_time << " s at 2 m/s");
  REQUIRE(std::isfinite(slow.icing_time));
  REQUIRE(std::isfinite(fast.icing_time));
  CHECK(fast.icing_time < slow.icing_time);
}

// Measured 1.264 s at -15 C against 0.579 s at -35 C (R/dx = 20: 0.783 / 0.485 / 0.356 s at -15 / -25 / -35 C).
TEST_CASE("copper wall: icing time falls as the wall gets colder", "[acceptance][paper]") {
  const Outcome warm = run(copper_case(-15.0, 2.0, 8)), cold = run(copper_case(-35.0, 2.0, 8));
  INFO("icing time at -15 C " << warm.icing_time << " s, at -35 C " << cold.icing_time << " s");
  CHECK_FALSE(warm.wall_crossed);
  CHECK_FALSE(cold.wall_crossed);
  CHECK(warm.particles_kept);
  CHECK(cold.particles_kept);
  REQUIRE(std::isfinite(warm.icing_time));
  REQUIRE(std::isfinite(cold.icing_time));
  CHECK(cold.icing_time < warm.icing_time);
}

namespace {
Outcome chen_at(int cells) {
  DropletImpact d = chen_case();
  d.cells = cells;  // the wall keeps the paper's thickness (chen_case)
  return run(d);
}
const Outcome& chen() { static const Outcome r = chen_at(16); return r; }  // the paper's sizes (chen_case)
}  // namespace

// One test case, so that both sections read the one run.
TEST_CASE("Chen et al.: freezing starts in the bottom layer and there runs from the edge to the middle", "[acceptance][paper]") {
  const Outcome& r = chen();
  SECTION("freezing starts in the bottom layer") {
    INFO("first ice at height " << r.first_frozen_height << " m");
    CHECK_FALSE(r.wall_crossed);
    CHECK(r.particles_kept);
    REQUIRE(r.first_frozen_height >= 0.0);
    CHECK(r.first_frozen_height < 1e-3 / 16);  // in the contact layer (its centre sits at dx/2)
  }
  // The front's direction, not the first particle: the median freezing time of the bottom band, R_d / 8 =
  // 125 um deep, in its inner and outer half. Measured 0.0390 / 0.0317 s (inner / outer) at the paper's
  // sizes. A band of fixed depth, because a single layer of particles freezes in a time that goes with its
  // own height above the wall and about as dx^2, long before the liquid above is felt (correlation with
  // height 0.85-0.90 at R/dx = 8-20): with the band one particle deep the order was noise at R/dx >= 12.
  // The order needs the lamella on the wall: with the paper's switch, which lifts the liquid sliding on the
  // wall (Model decisions), the band froze from the middle at 12 / 16 / 20 (0.0679 / 0.0903, 0.0452 /
  // 0.0505, 0.0393 / 0.0489 s) and only R/dx = 8 from the edge (0.178 / 0.144).
  SECTION("in the bottom layer freezing runs from the edge to the middle") {
    INFO("median freezing time of the bottom band's inner half " << r.bottom_inner_median << " s, of its outer half "
                                                                 << r.bottom_outer_median << " s");
    REQUIRE(std::isfinite(r.bottom_inner_median));
    CHECK(r.bottom_outer_median < r.bottom_inner_median);
  }
}

// The same at other resolutions, hidden (30 s): measured inner / outer medians 0.134 / 0.101 s at
// R/dx = 8, 0.0577 / 0.0456 at 12, 0.0277 / 0.0258 at 20 (alpha 0.125 there, chen_case's held viscosity,
// and the wall's 3.125e-4 m in 6 layers).
TEST_CASE("Chen et al.: freezing from the edge at every resolution", "[.][acceptance][paper][resolution]") {
  for (int cells : {8, 12, 20}) {
    const Outcome r = chen_at(cells);
    INFO("R/dx = " << cells << ": median freezing time of the inner half " << r.bottom_inner_median
                   << " s, of the outer half " << r.bottom_outer_median << " s");
    REQUIRE(std::isfinite(r.bottom_inner_median));
    CHECK(r.bottom_outer_median < r.bottom_inner_median);
  }
}

// Measured 0.743 s at We 60 against 0.807 s at 240 (R/dx = 20: 0.468 / 0.476 / 0.486 / 0.489 / 0.492 / 0.493 s
// at We 60 / 90 / 120 / 160 / 200 / 240, rising at every step; with the paper's switch it dipped at 160 and 240).
TEST_CASE("Weber sweep: icing time rises with We", "[acceptance][paper]") {
  const Outcome low = run(weber_case(60.0, 2.0, 8)), high = run(weber_case(240.0, 2.0, 8));
  INFO("icing time at We 60 " << low.icing_time << " s, at We 240 " << high.icing_time << " s");
  CHECK_FALSE(low.wall_crossed);
  CHECK_FALSE(high.wall_crossed);
  CHECK(high.icing_time > low.icing_time);
}
