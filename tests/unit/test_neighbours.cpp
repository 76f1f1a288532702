// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <set>
#include <utility>
#include <vector>
import rime;

using namespace rime;

namespace {
template <int D> std::vector<Vec<D>> cloud(std::size_t n, double size, double spacing, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, size);
  std::vector<Vec<D>> x(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a) x[i][a] = u(rng);
    if (i % 5 == 0)  // a fifth sit exactly on cell boundaries
      for (int a = 0; a < D; ++a) x[i][a] = std::floor(x[i][a] / spacing) * spacing;
  }
  return x;
}

template <int D> void check_against_brute_force(std::size_t n, double size, double radius) {
  const auto x = cloud<D>(n, size, radius, 42u + D);
  NeighbourSearch<D> search(radius, 0.0);
  search.build(x);
  const Gaussian<D> kernel{radius / 3.0};  // support = radius
  PairList<D> pl;
  search.refresh(x, kernel, pl);
  std::size_t total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::set<std::uint32_t> fast;
    for (auto k = pl.start[i]; k < pl.start[i] + pl.count[i]; ++k) fast.insert(pl.j(i, k));
    std::set<std::uint32_t> brute;
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && (x[i] - x[j]).norm() < radius) brute.insert(static_cast<std::uint32_t>(j));
    REQUIRE(fast == brute);
    total += brute.size();
  }
  CHECK(total == pl.pairs());
  CHECK(total > n);  // the clouds are dense enough to test something
}
}  // namespace

TEST_CASE("neighbour search equals an N^2 brute force on random clouds in 2-D", "[neighbours]") {
  check_against_brute_force<2>(1500, 1.0, 0.05);
}

TEST_CASE("neighbour search equals an N^2 brute force on random clouds in 3-D", "[neighbours]") {
  check_against_brute_force<3>(1500, 1.0, 0.12);
}

// About 1000 (2-D) and 800 (3-D) particles in the cells around each: past the bits the build keeps
// (256 and 512 scanned particles), the rest of the scan computes its distances again.
TEST_CASE("neighbour search equals a brute force where the cells hold more than the build's bits", "[neighbours]") {
  check_against_brute_force<2>(3000, 1.0, 0.2);
  check_against_brute_force<3>(2000, 1.0, 0.25);
}

TEST_CASE("the candidate lists are rebuilt only after a displacement of half the skin", "[neighbours]") {
  auto x = cloud<2>(200, 1.0, 0.1, 7u);
  NeighbourSearch<2> search(0.1, 0.02);
  search.update(x);
  CHECK(search.builds() == 1);
  for (auto& p : x) p[0] += 0.009;
  search.update(x);
  CHECK(search.builds() == 1);
  x[3][1] += 0.002;  // now 0.0092 > 0.01? no: this one moved sqrt(0.009^2 + 0.002^2) = 0.0092
  search.update(x);
  CHECK(search.builds() == 1);
  x[3][1] += 0.01;
  search.update(x);
  CHECK(search.builds() == 2);
}

TEST_CASE("pair lists among fixed particles, kept between refreshes, equal a full refresh", "[neighbours]") {
  auto x = cloud<2>(1500, 1.0, 0.05, 11u);
  std::vector<std::uint8_t> fixed(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) fixed[i] = x[i][1] < 0.5;  // the lower half never moves
  NeighbourSearch<2> search(0.05, 0.01);
  search.set_fixed(fixed);
  search.build(x);
  std::size_t still = 0;  // still(i): i and every candidate fixed, which the solver's sweeps rely on
  for (std::size_t i = 0; i < x.size(); ++i) {
    bool all_fixed = fixed[i] != 0;
    search.for_each_candidate(i, [&](std::uint32_t j) { all_fixed = all_fixed && fixed[j]; });
    REQUIRE(search.still(i) == all_fixed);
    still += all_fixed;
  }
  CHECK(still > x.size() / 4);
  CHECK(still < x.size() / 2);  // the fixed half's top rows see moving ones
  const Gaussian<2> kernel{0.05 / 3.0};
  PairList<2> kept;
  search.refresh(x, kernel, kept);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!fixed[i]) x[i] += Vec<2>(0.004 * std::cos(double(i)), 0.004 * std::sin(double(i)));  // < skin / 2: no build
  search.update(x);
  REQUIRE(search.builds() == 1);
  search.refresh(x, kernel, kept);
  PairList<2> full;  // a new list: every particle's pairs written
  search.refresh(x, kernel, full);
  REQUIRE(kept.count == full.count);
  std::size_t compared = 0, moved_pairs = 0;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (auto k = full.start[i]; k < full.start[i] + full.count[i]; ++k, ++compared) {
      REQUIRE(kept.j(i, k) == full.j(i, k));
      REQUIRE(kept.dW[k] == full.dW[k]);
      moved_pairs += !fixed[i] || !fixed[full.j(i, k)];
    }
  CHECK(compared > 10 * x.size());
  CHECK(moved_pairs > compared / 4);  // the moving half changed pairs the kept lists must not hide
  const Gaussian<2> narrower{0.04 / 3.0};  // another kernel on the same lists: nothing may be kept
  search.refresh(x, narrower, kept);
  PairList<2> fresh;
  search.refresh(x, narrower, fresh);
  REQUIRE(kept.count == fresh.count);
  bool same = true;  // the used slots only: the tail of each candidate range is left as it was
  for (std::size_t i = 0; i < x.size(); ++i)
    for (auto k = fresh.start[i]; k < fresh.start[i] + fresh.count[i]; ++k) same = same && kept.j(i, k) == fresh.j(i, k) && kept.dW[k] == fresh.dW[k];
  CHECK(same);
}
