// SPDX-License-Identifier: MIT
// rime.thermal:reference: analytical solutions the thermal model is checked against.
module;
#include <cmath>
#include <functional>
export module rime.thermal:reference;
import :fields;

export namespace rime {

// Root of a function that changes sign on [lo, hi], by bisection to |hi - lo| < tol.
inline double bisect(const std::function<double(double)>& f, double lo, double hi, double tol = 1e-13) {
  double flo = f(lo);
  if (flo * f(hi) > 0.0) throw Error("bisect: the function does not change sign on the bracket");
  while (hi - lo > tol) {
    const double mid = 0.5 * (lo + hi), fm = f(mid);
    if ((fm < 0.0) == (flo < 0.0)) { lo = mid; flo = fm; } else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// One-phase Stefan problem (liquid at T_m, wall at T_w < T_m): lambda e^(lambda^2) erf(lambda) = St/sqrt(pi),
// St = c_ice (T_m - T_w)/L. The front is at s(t) = 2 lambda sqrt(alpha_ice t).
inline double stefan_one_phase_lambda(double stefan_number) {
  require(stefan_number > 0.0, "Stefan number", stefan_number, "> 0");
  return bisect([&](double l) { return l * std::exp(l * l) * std::erf(l) - stefan_number / std::sqrt(pi); },
                1e-9, 5.0);
}

// Two-phase (Neumann) solution, liquid initially at T_i > T_m (Carslaw & Jaeger 1959, sec. 11.2):
// exp(-l^2)/erf(l) - (k_l/k_s) nu (T_i - T_m)/(T_m - T_w) exp(-nu^2 l^2)/erfc(nu l) = l sqrt(pi) L/(c_s (T_m - T_w)),
// nu = sqrt(alpha_s/alpha_l); the front is at s(t) = 2 l sqrt(alpha_s t).
struct NeumannProblem {
  double k_s, c_s, rho_s, k_l, c_l, rho_l, L, T_m, T_w, T_i;
  double alpha_s() const { return k_s / (rho_s * c_s); }
  double alpha_l() const { return k_l / (rho_l * c_l); }
  double lambda() const {
    const double nu = std::sqrt(alpha_s() / alpha_l());
    const double St = c_s * (T_m - T_w) / L;
    const double ratio = (k_l / k_s) * nu * (T_i - T_m) / (T_m - T_w);
    return bisect([&](double l) {
      return std::exp(-l * l) / std::erf(l) - ratio * std::exp(-nu * nu * l * l) / std::erfc(nu * l) -
             l * std::sqrt(pi) / St;
    }, 1e-9, 5.0);
  }
  double front(double t) const { return 2.0 * lambda() * std::sqrt(alpha_s() * t); }
};

// Two semi-infinite bodies brought into contact: the interface takes (e1 T1 + e2 T2)/(e1 + e2),
// e = sqrt(lambda rho c) the thermal effusivity.
inline double contact_temperature(double lambda1, double rho1, double c1, double T1,
                                  double lambda2, double rho2, double c2, double T2) {
  const double e1 = std::sqrt(lambda1 * rho1 * c1), e2 = std::sqrt(lambda2 * rho2 * c2);
  return (e1 * T1 + e2 * T2) / (e1 + e2);
}

// Semi-infinite body at T0 whose face is held at T_s from t = 0: T = T_s + (T0 - T_s) erf(x / (2 sqrt(alpha t))).
inline double erf_profile(double x, double t, double alpha, double T0, double T_s) {
  return T_s + (T0 - T_s) * std::erf(x / (2.0 * std::sqrt(alpha * t)));
}

}  // namespace rime
