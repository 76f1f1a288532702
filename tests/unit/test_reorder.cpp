// SPDX-License-Identifier: MIT
// Reordering particles by neighbour-search cell: neighbours end up close in memory, and the flow is
// the same flow with the particles renumbered (Particles::id follows each one).
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>
import rime;

using namespace rime;

namespace {
// mean |i - j| over the candidate pairs: how far apart in memory neighbours sit
double index_spread(const NeighbourSearch<2>& search, std::size_t n) {
  double sum = 0.0, pairs = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    search.for_each_candidate(i, [&](std::uint32_t j) {
      sum += std::abs(static_cast<double>(i) - static_cast<double>(j));
      pairs += 1.0;
    });
  return sum / pairs;
}
}  // namespace

TEST_CASE("the cell order is a permutation that puts neighbours close in memory", "[neighbours][reorder]") {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec<2>> x(4000);
  for (auto& p : x) p = Vec<2>(u(rng), u(rng));
  NeighbourSearch<2> search(0.04, 0.0);
  search.build(x);
  const double scattered = index_spread(search, x.size());
  const auto order = search.cell_order(x);
  std::vector<std::uint32_t> sorted = order;
  std::sort(sorted.begin(), sorted.end());
  std::vector<std::uint32_t> iota(x.size());
  std::iota(iota.begin(), iota.end(), 0u);
  REQUIRE(sorted == iota);
  permute(x, order);
  search.build(x);
  const double ordered = index_spread(search, x.size());
  // random order: ~N/3 = 1333 apart; in cell order (rows of 25 cells, 160 particles a row) the
  // neighbours sit in the rows above and below, so on average less than a row apart
  CHECK(scattered > 1000.0);
  CHECK(ordered < 160.0);
}

TEST_CASE("a reordered run is the same flow with the particles renumbered", "[reorder]") {
  auto run = [](long every) {
    Case<2> c = droplet_on_wall<2>(hu_case(2.0, 6));
    c.model.reorder_every = every;
    Solver<2> s(make_setup(c));
    for (int k = 0; k < 120; ++k) s.step();
    return s.particles();
  };
  const Particles<2> plain = run(0), reordered = run(10);
  REQUIRE(plain.size() == reordered.size());
  std::size_t moved = 0;
  double worst = 0.0;
  for (std::size_t k = 0; k < reordered.size(); ++k) {
    const std::uint32_t i = reordered.id[k];
    REQUIRE(plain.id[i] == i);  // without reordering a particle keeps its set-up index
    moved += i != k;
    REQUIRE(plain.kind[i] == reordered.kind[k]);
    worst = std::max(worst, (plain.x[i] - reordered.x[k]).norm());
  }
  CHECK(moved > reordered.size() / 2);
  // only the summation order differs: round-off, far below a spacing (2.2e-4 m)
  CHECK(worst < 1e-12);
}
