// SPDX-License-Identifier: MIT
// rime.materials: material properties and the enthalpy curve e(T) of eq. 29-30.
module;
#include <algorithm>
#include <string>
export module rime.materials;
export import rime.math;

export namespace rime {

// eq. 29-30: specific enthalpy e (J/kg, zero for solid at T_s) with a solid branch c_s, an apparent heat
// capacity (c_s + c_l)/2 + L/(T_l - T_s) over the mushy range [T_s, T_l], and a liquid branch c_l.
// T(e) and e(T) are exact inverses; a material without phase change has L = 0 and c_s = c_l.
// (Member functions in a module interface are not implicitly inline: `inline` lets the sweeps inline them.)
struct EnthalpyCurve {
  double c_s, c_l, L, T_s, T_l;  // J/(kg K), J/(kg K), J/kg, C, C

  inline double c_mushy() const { return 0.5 * (c_s + c_l) + L / (T_l - T_s); }
  inline double e_solidus() const { return 0.0; }
  inline double e_liquidus() const { return c_mushy() * (T_l - T_s); }
  inline double enthalpy(double T) const {
    if (T <= T_s) return c_s * (T - T_s);
    if (T < T_l) return c_mushy() * (T - T_s);
    return e_liquidus() + c_l * (T - T_l);
  }
  inline double temperature(double e) const {
    if (e <= 0.0) return T_s + e / c_s;
    if (e < e_liquidus()) return T_s + e / c_mushy();
    return T_l + (e - e_liquidus()) / c_l;
  }
  // Liquid fraction: 0 below T_s, 1 above T_l, linear in T (and in e) across the mushy range.
  inline double liquid_fraction(double e) const { return std::clamp(e / e_liquidus(), 0.0, 1.0); }
};

struct Material {
  std::string name;
  double rho;       // kg/m^3 (for water also the reference density rho_0 of eq. 7)
  double mu;        // Pa s (0 for a solid)
  double lambda_s;  // W/(m K), solid phase (ice for water)
  double lambda_l;  // W/(m K), liquid phase
  EnthalpyCurve curve;
  inline double conductivity(double liquid_fraction) const {
    return lambda_s + liquid_fraction * (lambda_l - lambda_s);
  }
};

// Defaults from ../shared/paper-notes.md (water near 20 C, ice near 0 C, metals near 25 C).
// The mushy range of water is [T_m - 0.5, T_m + 0.5] with T_m = 0 C.
inline Material water(double mushy_half_width = 0.5) {
  return {"water", 1000.0, 1.0e-3, 2.22, 0.6, {2100.0, 4186.0, 3.34e5, -mushy_half_width, mushy_half_width}};
}
inline Material solid(std::string name, double rho, double c, double lambda) {
  return {std::move(name), rho, 0.0, lambda, lambda, {c, c, 0.0, -1.0, 1.0}};
}
inline Material aluminium() { return solid("aluminium", 2700.0, 897.0, 237.0); }
inline Material copper() { return solid("copper", 8960.0, 385.0, 401.0); }

}  // namespace rime
