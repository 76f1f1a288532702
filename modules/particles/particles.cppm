// SPDX-License-Identifier: MIT
// rime.particles: the particle set as named structure-of-arrays fields.
module;
#include <cstddef>
#include <cstdint>
#include <vector>
export module rime.particles;
export import rime.math;
export import rime.materials;

export namespace rime {

enum class Kind : std::uint8_t { fluid, wall, ice };

inline bool is_solid(Kind k) { return k != Kind::fluid; }  // fixed in place: wall or frozen fluid

// v[k] <- v[order[k]]
template <class T> void permute(std::vector<T>& v, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v.swap(out);
}

template <int D> struct Particles {
  // integrated state
  std::vector<Vec<D>> x;     // position, m
  std::vector<Vec<D>> v;     // velocity, m/s
  std::vector<double> rho;   // density, kg/m^3 (walls: from the extrapolated pressure)
  std::vector<double> e;     // specific enthalpy, J/kg (EnthalpyCurve)
  // derived each step
  std::vector<double> p;     // pressure, Pa (eq. 7)
  std::vector<double> T;     // temperature, C
  std::vector<double> phi;   // liquid fraction, 1 liquid .. 0 frozen
  // constant per particle
  std::vector<double> m;         // mass for the flow equations, kg (walls: rho_0 V)
  std::vector<double> m_th;      // thermal mass, kg (walls: rho_wall V)
  std::vector<Kind> kind;
  std::vector<std::uint8_t> material;     // index into the case's material table
  std::vector<std::uint8_t> T_held;       // 1: temperature held fixed (isothermal wall, far wall layer)
  std::vector<std::uint32_t> id;          // the particle's index at set-up: follows it through reordering

  std::size_t size() const { return x.size(); }

  void add(Kind k, const Vec<D>& xi, const Vec<D>& vi, double mi, double m_thi, double rhoi, double ei,
           std::uint8_t mat, bool held) {
    x.push_back(xi); v.push_back(vi); rho.push_back(rhoi); e.push_back(ei);
    p.push_back(0.0); T.push_back(0.0); phi.push_back(1.0);
    m.push_back(mi); m_th.push_back(m_thi); kind.push_back(k); material.push_back(mat);
    T_held.push_back(held ? 1 : 0);
    id.push_back(static_cast<std::uint32_t>(id.size()));
  }
  // Particle k takes the place of particle order[k] (reordering by cell keeps neighbours close in memory).
  void permute(const std::vector<std::uint32_t>& order) {
    rime::permute(x, order); rime::permute(v, order); rime::permute(rho, order); rime::permute(e, order);
    rime::permute(p, order); rime::permute(T, order); rime::permute(phi, order); rime::permute(m, order);
    rime::permute(m_th, order); rime::permute(kind, order); rime::permute(material, order);
    rime::permute(T_held, order); rime::permute(id, order);
  }

  // Volume V_i = m_i / rho_i, used as V_j in every SPH sum.
  double V(std::size_t i) const { return m[i] / rho[i]; }
};

}  // namespace rime
