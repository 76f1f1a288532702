// SPDX-License-Identifier: MIT
// The level a ringing signal settles to: least squares of y = P + e^(-lambda (t - t_0)) (a cos w t + b sin w t).
module;
#include <Eigen/Core>
#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <vector>
module rime.verify;

namespace rime {

// For each (w, lambda) on a grid the fit is linear in (P, a, b); the pair with the least residual wins.
// w spans one period over the whole record to one period in eight samples (log-spaced), lambda from 0
// to e-folding three times over the record.
double settled_level(const std::vector<double>& t, const std::vector<double>& y) {
  const std::size_t n = std::min(t.size(), y.size());
  if (n < 8) return n ? y[n - 1] : std::numeric_limits<double>::quiet_NaN();
  const double t0 = t[0], span = t[n - 1] - t0, step = span / static_cast<double>(n - 1);
  const double w_low = 2.0 * pi / span, w_high = 2.0 * pi / (8.0 * step);
  constexpr int frequencies = 240, decays = 16;
  double best = std::numeric_limits<double>::infinity(), level = std::numeric_limits<double>::quiet_NaN();
  for (int f = 0; f < frequencies; ++f) {
    const double w = w_low * std::pow(w_high / w_low, f / (frequencies - 1.0));
    for (int d = 0; d < decays; ++d) {
      const double lambda = 3.0 / span * d / (decays - 1.0);
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
      Eigen::Vector3d r = Eigen::Vector3d::Zero();
      double yy = 0.0;
      for (std::size_t k = 0; k < n; ++k) {
        const double e = std::exp(-lambda * (t[k] - t0));
        const Eigen::Vector3d basis(1.0, e * std::cos(w * t[k]), e * std::sin(w * t[k]));
        A += basis * basis.transpose();
        r += basis * y[k];
        yy += y[k] * y[k];
      }
      const auto ldlt = A.ldlt();
      if (ldlt.info() != Eigen::Success) continue;
      const Eigen::Vector3d c = ldlt.solve(r);
      const double residual = yy - c.dot(r);  // |y - A c|^2 at the least-squares c
      if (residual < best) { best = residual; level = c[0]; }
    }
  }
  return level;
}

}  // namespace rime
