// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <cmath>
#include <vector>
import rime;

using namespace rime;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Sum of V_j W(x - x_j) over a lattice of spacing dx around x (x off the lattice points).
template <int D, class K> double lattice_sum(const K& k, double dx, const Vec<D>& x) {
  const int n = static_cast<int>(std::ceil(k.support() / dx)) + 2;
  double s = 0.0;
  Vec<D> p;
  std::vector<int> idx(D, -n);
  while (true) {
    for (int a = 0; a < D; ++a) p[a] = idx[a] * dx;
    s += std::pow(dx, D) * k.W((x - p).norm());
    int a = 0;
    while (a < D && ++idx[a] > n) idx[a++] = -n;
    if (a == D) break;
  }
  return s;
}
}  // namespace

TEST_CASE("the truncated Gaussian kernel integrates to one on a lattice", "[kernel]") {
  const double dx = 1e-4, h = 1.3 * dx;
  CHECK_THAT(lattice_sum<2>(Gaussian<2>{h}, dx, Vec<2>(0.3 * dx, 0.1 * dx)), WithinAbs(1.0, 1e-3));
  CHECK_THAT(lattice_sum<3>(Gaussian<3>{h}, dx, Vec<3>(0.3 * dx, 0.1 * dx, 0.2 * dx)), WithinAbs(1.0, 1e-3));
  // Wendland C2 at the peer-matched h = sqrt(2) dx (at h = 1.3 dx the lattice sum is 1.0015)
  const double hw = std::sqrt(2.0) * dx;
  CHECK_THAT(lattice_sum<2>(WendlandC2<2>{hw}, dx, Vec<2>(0.3 * dx, 0.1 * dx)), WithinAbs(1.0, 1e-3));
  CHECK_THAT(lattice_sum<3>(WendlandC2<3>{hw}, dx, Vec<3>(0.3 * dx, 0.1 * dx, 0.2 * dx)), WithinAbs(1.0, 1e-3));
}

TEST_CASE("without renormalisation the 3h truncation would lose less than 1e-3 of the mass", "[kernel]") {
  CHECK(1.0 - Gaussian<2>::inside_fraction() < 1e-3);
  CHECK(1.0 - Gaussian<3>::inside_fraction() < 1e-3);
  CHECK_THAT(1.0 - Gaussian<2>::inside_fraction(), WithinRel(std::exp(-9.0), 1e-12));
}

TEST_CASE("the kernel gradient is antisymmetric and matches a finite difference", "[kernel]") {
  const Gaussian<2> g{1.0};
  const WendlandC2<2> w{1.0};
  const Vec<2> xij(0.7, -0.4);
  const double r = xij.norm();
  CHECK((g.gradW(xij, r) + g.gradW(-xij, r)).norm() < 1e-15);
  CHECK((w.gradW(xij, r) + w.gradW(-xij, r)).norm() < 1e-15);
  const double eps = 1e-6;
  for (int a = 0; a < 2; ++a) {
    Vec<2> d = Vec<2>::Zero();
    d[a] = eps;
    const double fd_g = (g.W((xij + d).norm()) - g.W((xij - d).norm())) / (2 * eps);
    const double fd_w = (w.W((xij + d).norm()) - w.W((xij - d).norm())) / (2 * eps);
    CHECK_THAT(g.gradW(xij, r)[a], WithinAbs(fd_g, 1e-8));
    CHECK_THAT(w.gradW(xij, r)[a], WithinAbs(fd_w, 1e-8));
  }
  CHECK(g.W(3.0) == 0.0);
  CHECK(w.W(2.0) == 0.0);
}
