// SPDX-License-Identifier: MIT
// Gather-style sweeps: the fields do not depend on the number of threads, bit for bit.
#include <catch2/catch_test_macros.hpp>
#include <omp.h>
#include <vector>
import rime;

using namespace rime;

namespace {
struct State { std::vector<Vec<2>> x, v; std::vector<double> rho, T; };
State run_with(int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  DropletImpact d = hu_case(2.0, 6);
  const Case<2> c = droplet_on_wall<2>(d);
  RunOptions o;
  o.t_end = 3e-4;
  State s;
  for (const auto& snap : simulate(c, o)) {
    s.x.assign(snap.x.begin(), snap.x.end());
    s.v.assign(snap.v.begin(), snap.v.end());
    s.rho.assign(snap.rho.begin(), snap.rho.end());
    s.T.assign(snap.T.begin(), snap.T.end());
  }
  omp_set_num_threads(before);
  return s;
}
}  // namespace

TEST_CASE("one and two threads give bitwise identical fields", "[determinism]") {
  const State a = run_with(1), b = run_with(2);
  REQUIRE(a.x.size() == b.x.size());
  bool same = true;
  for (std::size_t i = 0; i < a.x.size(); ++i)
    same = same && a.x[i] == b.x[i] && a.v[i] == b.v[i] && a.rho[i] == b.rho[i] && a.T[i] == b.T[i];
  CHECK(same);
}

namespace {
std::vector<double> freeze_with(int threads) {
  const int before = omp_get_max_threads();
  omp_set_num_threads(threads);
  DropletImpact d = hu_case(2.0, 6);
  d.wall_model = WallModel::conducting;
  RunOptions o;
  o.t_end = 0.05;
  o.flow_until = 2e-4;  // then the implicit heat stage: Newton and conjugate gradients
  std::vector<double> e;
  for (const auto& snap : simulate(droplet_on_wall<2>(d), o)) e.assign(snap.T.begin(), snap.T.end());
  omp_set_num_threads(before);
  return e;
}
}  // namespace

TEST_CASE("the implicit heat stage gives bitwise identical temperatures on one and two threads", "[determinism]") {
  const auto a = freeze_with(1), b = freeze_with(2);
  REQUIRE(a.size() == b.size());
  CHECK(a == b);
}
