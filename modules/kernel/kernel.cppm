// SPDX-License-Identifier: MIT
// rime.kernel: smoothing kernels and the kernel gradient correction.
module;
#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <variant>
export module rime.kernel;
export import rime.math;

export namespace rime {

// W and the gradient factor of a pair at once (what the pair cache stores).
struct KernelValues { double W, dW; };

// exp(-s), 0 <= s < 16, without a libm call (the pair refresh evaluates one a candidate pair, twice a
// step): exp(-s) = exp(-k/64) exp(-f) with k = floor(64 s) from a table and f = s - k/64 < 1/64 by its
// Taylor series to f^6 (remainder < f^7/7! < 5e-17). Relative error a few 1e-16; the pair cache
// stores W in single precision anyway.
class NegativeExp {
public:
  static constexpr int per_unit = 64, units = 16;
  inline static const NegativeExp& table() {
    static const NegativeExp t;
    return t;
  }
  inline double operator()(double s) const {  // inline: not implicit in a module interface
    const int k = std::min(static_cast<int>(s * per_unit), per_unit * units);
    const double f = s - k * (1.0 / per_unit);  // exact: k/64 is a short binary fraction
    // Horner with the coefficients 1/n! folded at compile time (dividing by 3, 5, 6 would not be)
    const double p = 1.0 + f * (-1.0 + f * (1.0 / 2 + f * (-1.0 / 6 + f * (1.0 / 24 + f * (-1.0 / 120 + f * (1.0 / 720))))));
    return value_[k] * p;
  }

private:
  NegativeExp() {
    for (int k = 0; k <= per_unit * units; ++k) value_[k] = std::exp(-static_cast<double>(k) / per_unit);
  }
  std::array<double, per_unit * units + 1> value_;
};

template <class K, int D>
concept SmoothingKernel = requires(const K k, double r, Vec<D> xij) {
  { k.support() } -> std::convertible_to<double>;
  { k.W(r) } -> std::convertible_to<double>;
  { k.gradW(xij, r) } -> std::convertible_to<Vec<D>>;
  { k.gradW_factor(r, r) } -> std::convertible_to<double>;
  { k.values(r) } -> std::same_as<KernelValues>;  // from r^2, inside the support
  { k.W_per_dW() } -> std::convertible_to<double>;  // W / (W'/r) where that is a constant, else 0
};

// eq. 3: W(R, h) = alpha_d exp(-R^2), R = r/h, alpha_d = 1/(pi h^2) in 2-D and 1/(pi^1.5 h^3) in 3-D.
// Truncated at r = 3h; alpha_d is renormalised by the mass inside 3h, 1 - e^-9 in 2-D and
// erf(3) - 6 e^-9/sqrt(pi) in 3-D, so the truncated kernel integrates to 1 exactly.
template <int D> struct Gaussian {
  double h;
  double alpha_d;
  static constexpr double cutoff = 3.0;
  double inv_h2;
  const NegativeExp* exp_neg;
  explicit Gaussian(double h_) : h(h_), alpha_d(alpha()), inv_h2(1.0 / (h_ * h_)), exp_neg(&NegativeExp::table()) {}
  static double inside_fraction() {
    if constexpr (D == 2) return 1.0 - std::exp(-9.0);
    else return std::erf(3.0) - 6.0 * std::exp(-9.0) / std::sqrt(pi);
  }
  double alpha() const {
    const double a = D == 2 ? 1.0 / (pi * h * h) : 1.0 / (std::pow(pi, 1.5) * h * h * h);
    return a / inside_fraction();
  }
  double support() const { return cutoff * h; }
  double W(double r) const { return r < cutoff * h ? alpha_d * std::exp(-(r * r) / (h * h)) : 0.0; }
  // grad_i W_ij = dW/dr x_ij / r = -2 x_ij W / h^2 (x_ij = x_i - x_j); the factor from W(r) known
  double gradW_factor(double, double w) const { return -2.0 * w / (h * h); }
  Vec<D> gradW(const Vec<D>& xij, double r) const { return xij * gradW_factor(r, W(r)); }
  double W_per_dW() const { return -0.5 * h * h; }
  KernelValues values(double r2) const {  // no square root and no division: the pair refresh's hot loop
    const double w = alpha_d * (*exp_neg)(r2 * inv_h2);
    return {w, -2.0 * w * inv_h2};
  }
};

// Wendland C2: W = alpha (1 - q/2)^4 (2q + 1), q = r/h < 2; alpha = 7/(4 pi h^2) in 2-D, 21/(16 pi h^3) in 3-D.
template <int D> struct WendlandC2 {
  double h;
  double alpha_d;
  double inv_h;
  explicit WendlandC2(double h_) : h(h_), alpha_d(alpha()), inv_h(1.0 / h_) {}
  double alpha() const { return D == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h); }
  double support() const { return 2.0 * h; }
  double W(double r) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return alpha_d * s * s * s * s * (2.0 * q + 1.0);
  }
  // dW/dq = -5 q (1 - q/2)^3 alpha, so grad_i W = -5 alpha (1 - q/2)^3 x_ij / h^2
  double gradW_factor(double r, double) const {
    const double q = r / h;
    if (q >= 2.0) return 0.0;
    const double s = 1.0 - 0.5 * q;
    return -5.0 * alpha_d * s * s * s / (h * h);
  }
  Vec<D> gradW(const Vec<D>& xij, double r) const { return xij * gradW_factor(r, 0.0); }
  double W_per_dW() const { return 0.0; }
  KernelValues values(double r2) const {
    const double q = std::sqrt(r2) * inv_h, s = 1.0 - 0.5 * q, s3 = s * s * s;
    return {alpha_d * s3 * s * (2.0 * q + 1.0), -5.0 * alpha_d * s3 * inv_h * inv_h};
  }
};

template <int D> using AnyKernel = std::variant<Gaussian<D>, WendlandC2<D>>;

static_assert(SmoothingKernel<Gaussian<2>, 2> && SmoothingKernel<Gaussian<3>, 3>);
static_assert(SmoothingKernel<WendlandC2<2>, 2> && SmoothingKernel<WendlandC2<3>, 3>);

// eq. 10-11: grad^C W_ij = L_i grad W_ij, L_i = B_i^-1, B_i = sum_j V_j grad_i W_ij (x) (x_j - x_i).
// B_i is symmetric and close to the identity in a full support. Fallback rule: where its smallest
// eigenvalue is below `min_eigenvalue` (a free surface or few neighbours make B near-singular),
// L_i = I, i.e. the plain gradient is used. The colour sweep (rime.integrate) also keeps L_i = I for a
// liquid particle with no liquid particle in reach, whose B the wall alone makes.
template <int D> struct KernelCorrection {
  double min_eigenvalue = 0.2;
  // Returns the correction matrix and whether the fallback was used.
  Mat<D> inverse(const Mat<D>& B, bool& fell_back) const {
    const Mat<D> S = 0.5 * (B + B.transpose());
    Eigen::SelfAdjointEigenSolver<Mat<D>> eig;
    eig.computeDirect(S, Eigen::EigenvaluesOnly);
    fell_back = !(eig.eigenvalues().minCoeff() > min_eigenvalue);
    return fell_back ? Mat<D>::Identity() : Mat<D>(B.inverse());
  }
};

}  // namespace rime
