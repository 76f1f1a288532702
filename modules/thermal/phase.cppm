// SPDX-License-Identifier: MIT
// rime.thermal:phase: the phase criterion and the conductivity of frozen particles (eq. 29-33).
module;
#include <algorithm>
#include <cmath>
#include <vector>
export module rime.thermal:phase;
import :fields;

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

// The conductivity of a particle in the mushy range, 0 < phi < 1 (the paper does not say).
// `kirchhoff` (the default): two particles of one material conduct through Kirchhoff's potential
// Phi(T) = int lambda(T) dT, their flux 2 G_ij (Phi_j - Phi_i), as the enthalpy method's textbook form
// (Alexiades & Solomon 1993) has it: a pair across the freezing front conducts by the temperature each
// phase spans, (lambda_l (T_i - T_m) + lambda_s (T_m - T_j)) / (T_i - T_j), and a freezing particle as
// ice toward colder neighbours and as water toward warmer ones; pairs of two materials take the sides of
// `front_side`. `front_side`: the front runs through the particle with its ice on the cold side: toward
// colder neighbours it conducts as ice once a quarter of it has frozen and toward warmer ones as water
// while a quarter is liquid, each side going linearly to the pure phase's value over that first quarter
// (continuous in phi: with a step at phi = 0 and 1 the implicit iteration cycled on a two-phase front);
// every pair takes the harmonic mean of the sides its ends turn to each other, as if the front lay
// halfway, so the liquid just ahead of a fast front cools too slowly and the front lags by about 0.6 h
// (`rime verify stefan-front`). `mixture`: one value on every side, lambda_s + phi (lambda_l - lambda_s),
// which puts water's resistance in the ice's path: the one-phase Stefan front lags by 0.46 spacings
// (test `the freezing front conducts through its own ice`).
enum class MushyConductivity { kirchhoff, front_side, mixture };

// Kirchhoff's potential of a material whose conductivity goes linearly in T from `solid` at T_s to
// lambda_l at T_l (the liquid fraction of eq. 30 is linear in T there), W/m, zero at T_s.
inline double kirchhoff_potential(const EnthalpyCurve& curve, double solid, double lambda_l, double T) {
  if (T <= curve.T_s) return solid * (T - curve.T_s);
  const double width = curve.T_l - curve.T_s, d = std::min(T, curve.T_l) - curve.T_s;
  const double mushy = solid * d + (lambda_l - solid) * d * d / (2.0 * width);
  return T < curve.T_l ? mushy : mushy + lambda_l * (T - curve.T_l);
}

// eq. 29-30: temperature and liquid fraction from the enthalpy of every particle whose temperature
// is not held; from the liquid fraction the conductivities (Conductivity) for `mushy`. Returns nothing:
// fields are updated in place.
template <int D>
void update_thermodynamic_state(Particles<D>& P, const std::vector<Material>& materials, Conductivity& lambda, double lambda_ice,
                                MushyConductivity mushy) {
  lambda.kirchhoff = mushy == MushyConductivity::kirchhoff;
#pragma omp parallel for schedule(static) if (P.size() >= light_loop_threads_from)
  for (std::size_t i = 0; i < P.size(); ++i) {
    const Material& mat = materials[P.material[i]];
    if (!P.T_held[i]) P.T[i] = mat.curve.temperature(P.e[i]);
    P.phi[i] = mat.curve.L > 0.0 ? mat.curve.liquid_fraction(P.e[i]) : 0.0;
    const double solid = mat.curve.L > 0.0 ? lambda_ice : mat.lambda_s;
    const double phi = P.phi[i];
    if (mushy == MushyConductivity::mixture) {
      lambda.cold[i] = lambda.warm[i] = solid + phi * (mat.lambda_l - solid);
    } else {  // the cold side all ice once a quarter has frozen, the warm side water while a quarter is liquid
      lambda.cold[i] = mat.lambda_l + (solid - mat.lambda_l) * std::min(1.0, 4.0 * (1.0 - phi));
      lambda.warm[i] = solid + (mat.lambda_l - solid) * std::min(1.0, 4.0 * phi);
    }
    lambda.potential[i] = mat.curve.L > 0.0 ? kirchhoff_potential(mat.curve, solid, mat.lambda_l, P.T[i]) : solid * P.T[i];
    lambda.state[i] = Conductivity::pack(lambda.kirchhoff && !P.T_held[i], P.material[i], phi);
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
