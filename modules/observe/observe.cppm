// SPDX-License-Identifier: MIT
// rime.observe: what users watch — spreading, height, frozen fraction, bottom-layer temperature, energies.
module;
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>
export module rime.observe;
export import rime.particles;
export import rime.scene;

export namespace rime {

struct Observables {
  double spreading = 0.0;         // wetted half-width of the contact line / R_d
  double extent = 0.0;            // largest lateral half-extent of the droplet / R_d
  double height = 0.0;            // droplet top above the wall, m
  double frozen_fraction = 0.0;   // frozen mass / droplet mass
  double icing_time = std::numeric_limits<double>::quiet_NaN();  // s, once the droplet froze
  double bottom_temperature = std::numeric_limits<double>::quiet_NaN();  // mean T of the contact layer, C
  double kinetic_energy = 0.0;    // J (J/m in 2-D)
  double internal_energy = 0.0;   // sum m_th e over particles whose temperature evolves, J
  double heat_to_wall = 0.0;      // heat taken in by temperature-held particles, J
  double potential_energy = 0.0;  // -sum m g . x over droplet particles, J
  double surface_energy = 0.0;    // sigma (A_lg - cos(theta) A_sl), J (surface_energy below)
  // kinetic + potential + internal + surface + heat into held particles: constant but for the
  // dissipation that the model does not turn into heat (artificial viscosity, delta-SPH, XSPH)
  double total_energy() const { return kinetic_energy + potential_energy + internal_energy + surface_energy + heat_to_wall; }
  double detached_fraction = 0.0; // droplet mass splashed off, not connected to the wall (heat stage)
};

inline bool in_droplet(Kind k) { return k != Kind::wall; }

// How far the wall reaches from the axis along each lateral axis, m (its particles' half spacing
// included); infinite where there are no wall particles.
template <int D> Vec<D> wall_reach(const Particles<D>& P, const Vec<D>& axis, double dx) {
  Vec<D> reach = Vec<D>::Constant(-std::numeric_limits<double>::infinity());
  bool any = false;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::wall) { reach = reach.cwiseMax((P.x[i] - axis).cwiseAbs()); any = true; }
  return any ? Vec<D>(reach.array() + 0.5 * dx) : Vec<D>::Constant(std::numeric_limits<double>::infinity());
}

// A droplet particle is in the contact layer when its centre is within one spacing of the wall top
// (the first lattice layer sits at dx/2) and it is over the wall: one that runs off the wall's edge
// and falls past it does not wet it (at 1 m/s, R/dx = 12, flowed to 12.5 R/U, it read 12 R_d on a
// wall 10 R_d wide). Widths count the particle's own half spacing.
// `reach`: wall_reach of P (the stepper takes it once: walls do not move).
// `detached` (optional): droplet particles that splashed off; they are left out of the frozen fraction.
template <int D>
Observables observe(const Particles<D>& P, const Reference<D>& ref, double dx, const Vec<D>& reach,
                    const std::vector<std::uint8_t>* detached = nullptr) {
  Observables o;
  const double R = ref.droplet_radius > 0.0 ? ref.droplet_radius : 1.0;
  double top = -std::numeric_limits<double>::max(), mass = 0.0, frozen = 0.0, Tsum = 0.0;
  double wetted = 0.0, extent = 0.0;
  std::size_t layer = 0;
  const auto over_wall = [&](const Vec<D>& x) {
    const Vec<D> d = (x - ref.axis).cwiseAbs();
    for (int k = 0; k < D - 1; ++k)
      if (d[k] > reach[k]) return false;
    return true;
  };
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (!P.T_held[i]) o.internal_energy += P.m_th[i] * P.e[i];
    if (!in_droplet(P.kind[i])) continue;
    const double lateral = lateral_distance<D>(P.x[i], ref.axis) + 0.5 * dx;
    const double z = P.x[i][D - 1] - ref.wall_top;
    extent = std::max(extent, lateral);
    top = std::max(top, z + 0.5 * dx);
    if (z < dx && over_wall(P.x[i])) { wetted = std::max(wetted, lateral); Tsum += P.T[i]; ++layer; }
    if (detached && (*detached)[i]) { o.detached_fraction += P.m[i]; continue; }
    mass += P.m[i];
    frozen += P.m[i] * (1.0 - P.phi[i]);
    if (P.kind[i] == Kind::fluid) o.kinetic_energy += 0.5 * P.m[i] * P.v[i].squaredNorm();
  }
  o.spreading = wetted / R;
  o.extent = extent / R;
  o.height = top;
  o.frozen_fraction = mass > 0.0 ? frozen / mass : 0.0;
  o.detached_fraction = mass + o.detached_fraction > 0.0 ? o.detached_fraction / (mass + o.detached_fraction) : 0.0;
  if (layer) o.bottom_temperature = Tsum / static_cast<double>(layer);
  return o;
}

// The same, with the wall's reach taken from P.
template <int D>
Observables observe(const Particles<D>& P, const Reference<D>& ref, double dx, const std::vector<std::uint8_t>* detached = nullptr) {
  return observe(P, ref, dx, wall_reach(P, ref.axis, dx), detached);
}

// -sum m g . x over the droplet's particles, J (J/m in 2-D).
template <int D> double potential_energy(const Particles<D>& P, const Vec<D>& g) {
  double E = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (in_droplet(P.kind[i])) E -= P.m[i] * g.dot(P.x[i]);
  return E;
}

// Surface energy of a droplet on a wall (J, J/m in 2-D): sigma A_lg for the liquid-gas interface, and
// -sigma cos(theta) A_sl for the wetted wall (Young: there the solid-gas energy becomes solid-liquid).
// A_lg from the smoothed colour cbar (eq. 19): across a flat surface sum_i V_i (1 - cbar_i) per unit
// area is the kernel's mean reach past it, integral_0^inf P(Z > d) dd = h / (2 sqrt(pi)) for the
// Gaussian (its 1-D marginal is N(0, h^2/2)); walls count as liquid in cbar, so the wetted part is not
// in A_lg. A_sl: 2 r (2-D) or pi r^2 (3-D) for the wetted radius r = spreading R_d.
template <int D>
double surface_energy(const Particles<D>& P, const std::vector<double>& cbar, double h, double sigma, double theta_deg,
                      double wetted_radius) {
  double reach = 0.0;
  for (std::size_t i = 0; i < P.size(); ++i)
    if (P.kind[i] == Kind::fluid) reach += P.V(i) * std::max(0.0, 1.0 - cbar[i]);
  const double A_lg = reach * 2.0 * std::sqrt(pi) / h;
  const double A_sl = D == 2 ? 2.0 * wetted_radius : pi * wetted_radius * wetted_radius;
  return sigma * (A_lg - std::cos(theta_deg * pi / 180.0) * A_sl);
}

}  // namespace rime
