// SPDX-License-Identifier: MIT
// rime.fluid:terms: the pair terms of the continuity and momentum equations.
// Each term adds the contribution of neighbour j to particle i's RateSum; kinds are data, not options.
module;
#include <algorithm>
#include <cmath>
export module rime.fluid:terms;
import :state;

export namespace rime {

// A liquid particle's rates, summed over its pairs (the energy's are rime.thermal's HeatSum).
template <int D> struct RateSum {
  double drho = 0.0;
  Vec<D> dv = Vec<D>::Zero();
  Vec<D> dx = Vec<D>::Zero();  // correction of the advection velocity (eq. 34)
  Vec<D> gradC = Vec<D>::Zero();  // particle concentration gradient (ParticleShifting)
  double support_speed2 = 0.0;  // the fastest liquid neighbour's |v|^2 (ParticleShifting)
};

// 1/((rho_i + rho_j)/2), shared by several terms (as rime.sph's softened_inverse_r2): written once, the
// compiler computes it once a pair.
template <int D> double inverse_mean_density(const Context<D>& c, const Pair<D>& q) {
  return 1.0 / (0.5 * (c.P.rho[q.i] + c.P.rho[q.j]));
}

// eq. 7: p = c^2 (rho - rho_0)
inline double equation_of_state(double rho, double rho0, double c0) { return c0 * c0 * (rho - rho0); }

// eq. 12: d rho_i/dt = rho_i sum_j V_j (v_i - v_j) . grad^C_i W_ij (walls and ice have v_j = 0)
template <int D> struct Continuity {
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const auto& P = c.P;
    s.drho += P.rho[q.i] * c.V(q.j) * (P.v[q.i] - P.v[q.j]).dot(q.gradWc);
  }
};

// eq. 15-17 (delta-SPH, Molteni & Colagrossi): D_i = delta h c sum_j V_j psi_ij . grad^C_i W_ij,
// psi_ij = 2 (rho_i - rho_j) x_ij / |x_ij|^2, between liquid particles; for two particles on the same
// point (a clustered lamella produced them, see the unit test) psi_ij . grad W = 0, not 0/0. With
// gravity the hydrostatic density difference rho_0 g.x_ij / c^2 is taken out of (rho_i - rho_j)
// (Fourtakas et al. 2019), so a column at rest is not diffused towards uniform density; its gradient
// rho_0 g / c^2 is a constant of the term.
template <int D> struct DensityDiffusion {
  double delta = 0.1;
  Vec<D> hydrostatic_gradient = Vec<D>::Zero();
  DensityDiffusion(double delta_, const FluidConstants<D>& k) : delta(delta_), hydrostatic_gradient(k.rho0 * k.g / (k.c0 * k.c0)) {}
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    if (c.P.kind[q.j] != Kind::fluid) return;
    const double hydro = hydrostatic_gradient.dot(q.xij);
    const double r2 = q.xij.squaredNorm();
    const double psi = r2 > 0.0 ? 2.0 * ((c.P.rho[q.i] - c.P.rho[q.j]) - hydro) / r2 : 0.0;
    s.drho += delta * c.k.h * c.k.c0 * c.V(q.j) * psi * q.xij.dot(q.gradWc);
  }
};

// Antuono et al. (2010), an option in place of eq. 17: psi_ij = 2 (rho_i - rho_j) x_ij / |x_ij|^2 -
// (<grad rho>_i + <grad rho>_j), the renormalised gradients of aux.grad_rho, against the plain grad_i W_ij
// as published. For a linear density field the two parts cancel pair by pair, so neither a hydrostatic
// column nor a drop's pressure rise across its surface band is diffused by a support that the surface
// cuts (unit test). Liquid pairs, like eq. 17.
template <int D> struct RenormalisedDensityDiffusion {
  double delta = 0.1;
  void operator()(const Context<D>& c, const Pair<D>& q, double& D_i) const {
    const double r2 = q.xij.squaredNorm();
    if (c.P.kind[q.j] != Kind::fluid || r2 == 0.0) return;
    const Vec<D> psi = q.xij * (2.0 * (c.P.rho[q.i] - c.P.rho[q.j]) / r2) - (c.aux.grad_rho[q.i] + c.aux.grad_rho[q.j]);
    D_i += delta * c.k.h * c.k.c0 * c.V(q.j) * psi.dot(q.gradW);
  }
};

// eq. 13, pressure: -sum_j m_j (p_i + p_j)/(rho_i rho_j) grad_i W_ij. The plain (antisymmetric)
// gradient is used so linear momentum is conserved exactly (see the closed-box test).
template <int D> struct PressureGradient {
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const auto& P = c.P;
    s.dv -= q.gradW * (P.m[q.j] * (P.p[q.i] + P.p[q.j]) * (c.inv_rho[q.i] * c.inv_rho[q.j]));
  }
};

// Against the tensile instability (not in the paper): Monaghan's (2000) artificial stress, where the
// pressure is negative, -sum_j m_j (R_i + R_j) f_ij^4 grad_i W_ij with R = epsilon |p| / rho^2 for p < 0
// (0 otherwise) and f_ij = W_ij / W(dx); liquid pairs only. The fourth power puts nearly all of it on
// pairs closer than about dx.
template <int D> struct ArtificialStress {
  double epsilon;
  double inverse_W_dx;  // 1 / W(dx)
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const auto& P = c.P;
    if (P.kind[q.j] != Kind::fluid) return;
    const double Ri = P.p[q.i] < 0.0 ? -epsilon * P.p[q.i] * c.inv_rho[q.i] * c.inv_rho[q.i] : 0.0;
    const double Rj = P.p[q.j] < 0.0 ? -epsilon * P.p[q.j] * c.inv_rho[q.j] * c.inv_rho[q.j] : 0.0;
    const double f = q.W * inverse_W_dx, f2 = f * f;
    s.dv -= q.gradW * (P.m[q.j] * (Ri + Rj) * f2 * f2);
  }
};

// Against the clustering (not in the paper): particle shifting, Lind et al. 2012 (J. Comput. Phys. 231,
// 1499-1523) with the diffusion coefficient of Skillen et al. 2013 (CMAME 265, 163-173): besides its
// velocity a liquid particle moves by dr_s = -A h |v_i| dt grad C_i, down the gradient of the particle
// concentration grad C_i = sum_j V_j (1 + 0.2 (W_ij/W(dx))^4) grad_i W_ij over every neighbour (walls
// and ice complete the support). Near the free surface (nhat_i != 0) only its part along the surface,
// (I - nhat nhat) dr_s, so the surface is not pushed out; on it (smoothed colour below
// surface_colour, as Sun et al. 2017 leave their surface particles) none, since along the surface
// the gradient drives the tip of a lamella outward. |v| is the particle's own speed, or with support the
// fastest liquid speed in its support (itself included): by a no-slip wall the liquid is slow, and there
// particles shifted at their own speed drew together onto single points. A liquid at rest is not shifted.
template <int D> struct ParticleShifting {
  double A;
  double inverse_W_dx;  // 1 / W(dx)
  bool support = false;  // |v| from the support, not the particle alone
  double surface_colour = 0.75;
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const double f = q.W * inverse_W_dx, f2 = f * f;
    s.gradC += q.gradW * (c.V(q.j) * (1.0 + 0.2 * f2 * f2));
    // |v|^2 a pair, one square root a particle
    if (support && c.P.kind[q.j] == Kind::fluid) s.support_speed2 = std::max(s.support_speed2, c.P.v[q.j].squaredNorm());
  }
  // dr_s / dt, added to the advection velocity
  Vec<D> velocity(const Context<D>& c, std::size_t i, const RateSum<D>& s) const {
    if (c.aux.cbar[i] < surface_colour) return Vec<D>::Zero();
    const double speed = std::sqrt(support ? std::max(s.support_speed2, c.P.v[i].squaredNorm()) : c.P.v[i].squaredNorm());
    Vec<D> u = s.gradC * (-A * c.k.h * speed);
    const Vec<D>& n = c.aux.nhat[i];
    return n.isZero() ? u : Vec<D>(u - n * n.dot(u));
  }
};

// eq. 8-9 (Monaghan): Pi_ij = -alpha c_ij phi_ij / rho_ij where v_ij . x_ij < 0,
// phi_ij = h v_ij . x_ij / (|x_ij|^2 + (0.1 h)^2), c_ij = c0, rho_ij = (rho_i + rho_j)/2; beta_Pi = 0.
// Against a fixed (wall or ice) particle that switch lifts: a particle sliding along a wall approaches
// the wall particles ahead of it and recedes from those behind; the first push it back and up along
// x_ij, the second, switched off, do not pull it down. symmetric_at_walls acts on both at half
// strength there: no lift, the same friction on a flat wall (test "the artificial viscosity of a wall
// does not lift a particle sliding along it"), half the damping of a head-on approach.
template <int D> struct ArtificialViscosity {
  double alpha;
  bool symmetric_at_walls = false;
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const auto& P = c.P;
    // min(., 0) instead of a branch: in a moving liquid half the pairs approach, in no order a
    // predictor can follow; a receding pair adds (-)0, which leaves the sum as it was bit for bit.
    // symmetric_at_walls is the same for every pair: the kind is read only when it is set
    const double vx = (P.v[q.i] - P.v[q.j]).dot(q.xij);
    const double weighted = symmetric_at_walls && is_solid(P.kind[q.j]) ? 0.5 * vx : std::min(vx, 0.0);
    const double h = c.k.h;
    const double phi = h * weighted * softened_inverse_r2(q, h);
    const double Pi = -alpha * c.k.c0 * phi * inverse_mean_density(c, q);
    s.dv -= q.gradW * (P.m[q.j] * Pi);
  }
};

// eq. 13, laminar viscosity (Morris 1997): sum_j m_j (mu_i + mu_j)/(rho_i rho_j)
// x_ij . grad_i W_ij / (|x_ij|^2 + 0.01 h^2) v_ij; the wall is no-slip (v_j = 0, mu_j = mu).
template <int D> struct LaminarViscosity {
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    const auto& P = c.P;
    const double F = q.xij.dot(q.gradW) * softened_inverse_r2(q, c.k.h);
    s.dv += (P.v[q.i] - P.v[q.j]) * (P.m[q.j] * 2.0 * c.k.mu * (c.inv_rho[q.i] * c.inv_rho[q.j]) * F);
  }
};

// eq. 27: f(eta) = 2/3 (0 < eta <= 2/3), 2 eta - 1.5 eta^2 (2/3 < eta <= 1), 0.5 (2 - eta)^2 (1 < eta < 2)
inline double repulsion_shape(double eta) {
  if (eta <= 0.0 || eta >= 2.0) return 0.0;
  if (eta <= 2.0 / 3.0) return 2.0 / 3.0;
  if (eta <= 1.0) return 2.0 * eta - 1.5 * eta * eta;
  return 0.5 * (2.0 - eta) * (2.0 - eta);
}

// eq. 25-28 (Zhang & Liu 2018): a liquid particle is pushed off wall and ice particles by
// 0.01 c^2 chi f(eta) x_ij / |x_ij|^2, chi = 1 - |x_ij|/dd for |x_ij| < dd, eta = |x_ij|/(0.83 h).
// Ice forms where liquid is, so a liquid particle can be any distance from new ice; under 1e-4 dd the
// push throws it into the wall at hundreds of m/s in one step (docs/limitations.md, "Shifted at its own speed").
// against_ice = false: walls only, and ice bounds the liquid by the pressure it carries (WallPressure).
template <int D> struct WallRepulsion {
  bool against_ice = true;
  void operator()(const Context<D>& c, const Pair<D>& q, RateSum<D>& s) const {
    // from |x_ij|^2: the square root is taken for the few pairs inside dd only
    const double r2 = q.xij.squaredNorm();
    const Kind kj = c.P.kind[q.j];
    if (kj == Kind::fluid || (kj == Kind::ice && !against_ice) || r2 >= c.k.dx * c.k.dx) return;
    const double r = std::sqrt(r2), chi = 1.0 - r / c.k.dx;
    const double f = repulsion_shape(r / (0.83 * c.k.h));
    s.dv += q.xij * (0.01 * c.k.c0 * c.k.c0 * chi * f / r2);
  }
};

}  // namespace rime
