// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <cmath>
import rime;

using namespace rime;

namespace {
// A 2-D block of liquid at rest, one solver evaluation: the production path computes L_i.
Solver<2>& block_solver(bool correction) {
  static Case<2> c;
  c.dx = 1e-3;
  c.sigma = 0.0; c.gravity = 0.0; c.sound_speed = 10.0;
  c.model.kernel_correction = correction;
  c.bodies = {Body<2>{Box<2>{Vec<2>(0, 0), Vec<2>(0.03, 0.02)}}};
  static Solver<2> with(make_setup(c));
  c.model.kernel_correction = false;
  static Solver<2> without(make_setup(c));
  return correction ? with : without;
}

// grad f_i = sum_j V_j (f_j - f_i) L_i grad_i W_ij for f = a . x + b
Vec<2> linear_gradient(const Solver<2>& s, std::size_t i, const Vec<2>& a) {
  const auto& P = s.particles();
  const auto& pl = s.pairs();
  Vec<2> g = Vec<2>::Zero();
  for (auto k = pl.start[i]; k < pl.start[i] + pl.count[i]; ++k) {
    const auto j = pl.j(i, k);
    g += P.V(j) * a.dot(P.x[j] - P.x[i]) * (s.aux().L[i] * pl.gradW(pl.xij(P.x, i, k), k));
  }
  return g;
}

std::size_t particle_at(const Solver<2>& s, const Vec<2>& x) {
  const auto& P = s.particles();
  std::size_t best = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if ((P.x[i] - x).norm() < (P.x[best] - x).norm()) best = i;
  return best;
}
}  // namespace

TEST_CASE("with kernel correction a linear field's gradient is exact in the interior and near a free surface",
          "[kernel][correction]") {
  const Vec<2> a(3.0, -2.0);
  const auto& s = block_solver(true);
  const double dx = 1e-3;
  const std::size_t interior = particle_at(s, Vec<2>(0.015, 0.010));
  const std::size_t near_surface = particle_at(s, Vec<2>(0.015, 0.02 - 1.5 * dx));  // second layer below the top
  CHECK((linear_gradient(s, interior, a) - a).norm() < 1e-10);
  CHECK((s.aux().L[near_surface] - Mat<2>::Identity()).norm() > 1e-3);  // the fallback did not trigger
  CHECK((linear_gradient(s, near_surface, a) - a).norm() < 1e-10);
}

TEST_CASE("without kernel correction the gradient near a free surface is off", "[kernel][correction]") {
  const Vec<2> a(3.0, -2.0);
  const auto& s = block_solver(false);
  const std::size_t near_surface = particle_at(s, Vec<2>(0.015, 0.02 - 1.5e-3));
  CHECK((linear_gradient(s, near_surface, a) - a).norm() > 0.05 * a.norm());
}

TEST_CASE("the correction falls back to the identity where the support is nearly empty", "[kernel][correction]") {
  const KernelCorrection<2> k{0.2};
  bool fell_back = false;
  Mat<2> B = Mat<2>::Identity();
  B(1, 1) = 0.05;
  CHECK((k.inverse(B, fell_back) - Mat<2>::Identity()).norm() == 0.0);
  CHECK(fell_back);
  B(1, 1) = 0.9;
  CHECK((k.inverse(B, fell_back) * B - Mat<2>::Identity()).norm() < 1e-14);
  CHECK_FALSE(fell_back);
}
