// SPDX-License-Identifier: MIT
// The sweeps read their pairs from the refreshed cache (single-precision W and grad W) or straight
// from the candidate lists (ModelOptions::pair_cache = false, the kernel in double precision): the
// same pairs, the same rates to the cache's rounding.
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <omp.h>
#include <utility>
#include <vector>
import rime;

using namespace rime;

namespace {
template <int D> Case<D> with_cache(Case<D> c, bool cache) {
  c.model.pair_cache = cache;
  return c;
}

// max_i |a_i - b_i| / max_i |a_i| over the fluid particles' velocity and density rates
struct RateGap { double dv, drho; };
template <int D> RateGap rate_gap(const Solver<D>& a, const Solver<D>& b) {
  double dv = 0.0, dv_max = 0.0, drho = 0.0, drho_max = 0.0;
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    if (a.particles().kind[i] != Kind::fluid) continue;
    dv = std::max(dv, (a.rates().dv[i] - b.rates().dv[i]).norm());
    dv_max = std::max(dv_max, a.rates().dv[i].norm());
    drho = std::max(drho, std::abs(a.rates().drho[i] - b.rates().drho[i]));
    drho_max = std::max(drho_max, std::abs(a.rates().drho[i]));
  }
  return {dv / dv_max, drho / drho_max};
}

template <int D> void check_same_rates(const Case<D>& c, int steps) {
  Solver<D> direct(make_setup(with_cache(c, false)));
  for (int k = 0; k < steps; ++k) direct.step();
  // a cached solver set up at the direct one's state: only the pair source differs
  SolverSetup<D> setup = make_setup(with_cache(c, true));
  setup.particles = direct.particles();
  const Solver<D> cached(std::move(setup));
  direct.evaluate(true);
  const RateGap gap = rate_gap(cached, direct);
  INFO("relative gap in dv " << gap.dv << ", in drho " << gap.drho);
  CHECK(gap.dv < 1e-6);  // float W and grad W: measured 6e-8 (Wendland) and 3e-8 (Gaussian)
  CHECK(gap.drho < 1e-6);  // measured 5e-8 and 9e-8
  CHECK(gap.dv > 0.0);  // two computations, not one read twice
}
}  // namespace

TEST_CASE("sweeps straight from the candidates give the cached sweeps' rates (Wendland, Verlet, no correction)", "[unit][neighbours]") {
  check_same_rates(dam_break_case({.a = 0.1, .dx = 0.01, .peer_matched = true}), 40);
}

TEST_CASE("sweeps straight from the candidates give the cached sweeps' rates (the paper's four sweeps)", "[unit][neighbours]") {
  DropletImpact d = hu_case(2.0, 6);
  d.heat = false;
  check_same_rates(droplet_on_wall<2>(d), 40);
}

TEST_CASE("sweeps straight from the candidates give the cached sweeps' rates in 3-D", "[unit][neighbours]") {
  DropletImpact d = hu_case(2.0, 4);
  d.heat = false;
  d.wall_width = 3.0;
  check_same_rates(droplet_on_wall<3>(d), 20);
}

TEST_CASE("without the cache, pairs() still gives the pairs of the current positions", "[unit][neighbours]") {
  Solver<2> s(make_setup(dam_break_case({.a = 0.1, .dx = 0.01, .peer_matched = true})));
  for (int k = 0; k < 60; ++k) s.step();
  const auto& P = s.particles();
  const auto& pl = s.pairs();
  REQUIRE(pl.count.size() == P.size());
  const double support = pl.support;
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    std::size_t brute = 0;
    for (std::size_t j = 0; j < P.size(); ++j) brute += j != i && (P.x[i] - P.x[j]).squaredNorm() < support * support;
    wrong += brute != pl.count[i];
  }
  CHECK(wrong == 0);
}

TEST_CASE("without the cache, one and two threads give bitwise identical fields", "[unit][determinism]") {
  const auto run = [](int threads) {
    const int before = omp_get_max_threads();
    omp_set_num_threads(threads);
    Solver<2> s(make_setup(dam_break_case({.a = 0.1, .dx = 0.01, .peer_matched = true})));
    for (int k = 0; k < 100; ++k) s.step();
    omp_set_num_threads(before);
    return std::make_pair(s.particles().x, s.particles().rho);
  };
  const bool same = run(1) == run(2);
  CHECK(same);
}

TEST_CASE("with beta = 0 the particles move with their own velocity", "[unit][integrate]") {
  // liquid particles whose advection velocity differs from their velocity after 20 steps
  const auto corrected = [](double beta) {
    Case<2> c = dam_break_case({.a = 0.1, .dx = 0.01});
    c.model.beta_xsph = beta;
    Solver<2> s(make_setup(c));
    for (int k = 0; k < 20; ++k) s.step();
    std::size_t n = 0;
    for (std::size_t i = 0; i < s.particles().size(); ++i) n += s.particles().kind[i] == Kind::fluid && s.rates().dx[i] != s.particles().v[i];
    return n;
  };
  CHECK(corrected(0.0) == 0);
  CHECK(corrected(0.05) > 0);
}

// 3-D: the same solver, templated on the dimension, steps a droplet impact at R/dx = 4 to t = R/U: the liquid keeps
// its particles through the cell reordering, stays finite and above the wall's top layer, and spreads.
TEST_CASE("a 3-D droplet impact runs: particles kept, finite, spreading", "[unit][integrate]") {
  DropletImpact d = hu_case(2.0, 4);
  d.heat = false;
  d.wall_width = 2.5;
  const Case<3> c = droplet_on_wall<3>(d);
  Solver<3> s(make_setup(c));
  const auto& P = s.particles();
  const auto extent = [&] {
    double r = 0.0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if (P.kind[i] == Kind::fluid) r = std::max(r, std::hypot(P.x[i][0], P.x[i][1]));
    return r;
  };
  std::vector<std::uint8_t> liquid_at_setup(P.size(), 0);  // by id
  for (std::size_t i = 0; i < P.size(); ++i) liquid_at_setup[P.id[i]] = P.kind[i] == Kind::fluid;
  const double r0 = extent();
  while (s.time() < d.radius / d.speed) s.step();
  // each set-up id once, and the liquid's ids still liquid (heat is off: nothing freezes)
  std::vector<std::uint8_t> seen(P.size(), 0);
  std::size_t misplaced = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const bool known = P.id[i] < P.size() && !seen[P.id[i]];
    misplaced += !known || liquid_at_setup[P.id[i]] != (P.kind[i] == Kind::fluid);
    if (known) seen[P.id[i]] = 1;
  }
  std::size_t bad = 0;
  double lowest = 1.0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (P.kind[i] != Kind::fluid) continue;
    bad += !(P.x[i].allFinite() && P.v[i].allFinite() && std::isfinite(P.rho[i]));
    lowest = std::min(lowest, P.x[i][2]);
  }
  INFO("steps " << s.steps() << ", extent " << r0 << " -> " << extent() << " m, lowest liquid " << lowest / c.dx << " dx");
  CHECK(bad == 0);
  CHECK(lowest > -0.5 * c.dx);  // above the wall's top layer, as the 2-D no-penetration case
  CHECK(misplaced == 0);
  CHECK(s.steps() > 200);  // past the first reordering (every 200 flow steps), which the id check is about
  CHECK(extent() > 1.3 * r0);
}
