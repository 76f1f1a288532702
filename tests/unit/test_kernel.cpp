// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <algorithm>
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

TEST_CASE("the pair cache's kernel values from r^2 agree with W(r) and W'(r)/r", "[kernel]") {
  const Gaussian<2> g{1.3e-4};
  const WendlandC2<3> w{1.3e-4};
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const double r = 2.99 * 1.3e-4 * (k + 0.5) / 3000.0;  // inside both supports' ranges below
    const KernelValues gv = g.values(r * r);
    worst = std::max(worst, std::abs(gv.W / g.W(r) - 1.0));
    worst = std::max(worst, std::abs(gv.dW / g.gradW_factor(r, g.W(r)) - 1.0));
    if (r < w.support()) {
      const KernelValues wv = w.values(r * r);
      // near the edge (1 - q/2)^4 cancels: compare against the kernel's own scale
      CHECK_THAT(wv.W, WithinAbs(w.W(r), 1e-13 * w.W(0.0)));
      CHECK_THAT(wv.dW, WithinAbs(w.gradW_factor(r, 0.0), 1e-13 * std::abs(w.gradW_factor(0.0, 0.0))));
    }
  }
  CHECK(worst < 1e-14);  // the table exp: a few 1e-16 (single precision, 6e-8, is what the cache keeps)
}

TEST_CASE("the tabulated exp(-s) is accurate to a few units in the last place over the kernel's range", "[kernel]") {
  const NegativeExp& e = NegativeExp::table();
  double worst = 0.0;
  for (int k = 0; k <= 100000; ++k) {
    const double s = 16.0 * k / 100000.0 * (1.0 - 1e-12);
    worst = std::max(worst, std::abs(e(s) / std::exp(-s) - 1.0));
  }
  CHECK(worst < 2e-15);
  CHECK(e(0.0) == 1.0);
}
