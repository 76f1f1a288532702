// SPDX-License-Identifier: MIT
// rime.thermal:phase: the phase criterion and the conductivity of frozen particles (eq. 29-33).
module;
#include <cmath>
#include <vector>
export module rime.thermal:phase;
import rime.fluid;

export namespace rime {

// eq. 31-33: lambda = 2 / (alpha ((1 - X)/lambda_s + X/lambda_i)), alpha = alpha_0 (v_0/2)^-0.99,
// lambda_s the wall's and lambda_i the ice's conductivity. An empirical fit; off unless enabled.
struct IceConductivityCorrection {
  bool enabled = false;
  double alpha0 = 1.15;     // paper: 1.05 .. 1.25
  double X = 0.5;           // influence factor: not given in the paper, our default
  double lambda_ice(double lambda_wall, double lambda_i, double v0) const {
    if (!enabled) return lambda_i;
    const double alpha = alpha0 * std::pow(std::max(v0, 1e-6) / 2.0, -0.99);
    return 2.0 / (alpha * ((1.0 - X) / lambda_wall + X / lambda_i));
  }
};

// eq. 29-30: temperature and liquid fraction from the enthalpy of every particle whose temperature
// is not held; conductivity from the liquid fraction. Returns nothing: fields are updated in place.
template <int D>
void update_thermodynamic_state(Particles<D>& P, const std::vector<Material>& materials,
                                std::vector<double>& lambda, double lambda_ice) {
#pragma omp parallel for schedule(static) if (P.size() >= light_loop_threads_from)
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Material& mat = materials[P.material[i]];
    if (!P.T_held[i]) P.T[i] = mat.curve.temperature(P.e[i]);
    P.phi[i] = mat.curve.L > 0.0 ? mat.curve.liquid_fraction(P.e[i]) : 0.0;
    const double solid = mat.curve.L > 0.0 ? lambda_ice : mat.lambda_s;
    lambda[i] = solid + P.phi[i] * (mat.lambda_l - solid);
  }
}

// A liquid particle whose liquid fraction reached 0 becomes ice: fixed in place, still conducting.
template <int D> std::size_t freeze_solidified(Particles<D>& P) {
  std::size_t frozen = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::fluid && P.phi[i] <= 0.0) {
      P.kind[i] = Kind::ice;
      P.v[i].setZero();
      ++frozen;
    }
  return frozen;
}

}  // namespace rime
