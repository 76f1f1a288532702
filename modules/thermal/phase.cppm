// SPDX-License-Identifier: MIT
// rime.thermal:phase: the phase criterion and the conductivity of frozen particles (eq. 29-33).
module;
#include <algorithm>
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

// The conductivity of a particle in the mushy range, 0 < phi < 1. `mixture`: one value on every side,
// lambda_s + phi (lambda_l - lambda_s), as if ice and water were mixed through it. `front_side`: the
// freezing front runs through the particle with its ice on the cold side, so toward colder neighbours
// it conducts as ice once a quarter of it has frozen and toward warmer ones as water while a quarter
// is liquid, each side going linearly to the pure phase's value over that first quarter (continuous
// in phi: with a step at phi = 0 and 1 the implicit iteration cycled on a two-phase front, and over
// half the particle the one-phase front lagged by 0.2 spacings). The mixture puts water's
// resistance in the ice's path: the one-phase Stefan front then lags by 0.46 spacings, and a lamella a
// few spacings thick freezes 8-21 % slower (test `the freezing front conducts through its own ice`).
enum class MushyConductivity { front_side, mixture };

// eq. 29-30: temperature and liquid fraction from the enthalpy of every particle whose temperature
// is not held; conductivity from the liquid fraction, `lambda` toward colder neighbours and
// `lambda_warm` toward warmer ones. Returns nothing: fields are updated in place.
template <int D>
void update_thermodynamic_state(Particles<D>& P, const std::vector<Material>& materials, std::vector<double>& lambda,
                                std::vector<double>& lambda_warm, double lambda_ice, MushyConductivity mushy) {
#pragma omp parallel for schedule(static) if (P.size() >= light_loop_threads_from)
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Material& mat = materials[P.material[i]];
    if (!P.T_held[i]) P.T[i] = mat.curve.temperature(P.e[i]);
    P.phi[i] = mat.curve.L > 0.0 ? mat.curve.liquid_fraction(P.e[i]) : 0.0;
    const double solid = mat.curve.L > 0.0 ? lambda_ice : mat.lambda_s;
    const double phi = P.phi[i];
    if (mushy == MushyConductivity::mixture) {
      lambda[i] = lambda_warm[i] = solid + phi * (mat.lambda_l - solid);
    } else {  // the cold side all ice once a quarter has frozen, the warm side water while a quarter is liquid
      lambda[i] = mat.lambda_l + (solid - mat.lambda_l) * std::min(1.0, 4.0 * (1.0 - phi));
      lambda_warm[i] = solid + (mat.lambda_l - solid) * std::min(1.0, 4.0 * phi);
    }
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
