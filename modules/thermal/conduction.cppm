// SPDX-License-Identifier: MIT
// rime.thermal:conduction: SPH heat conduction and the work terms of the energy equation (eq. 6/14).
module;
#include <cmath>
#include <cstdint>
#include <vector>
export module rime.thermal:conduction;
import :fields;

export namespace rime {

// Interface conductance of a pair: the paper's lambda_i + lambda_j, or the series-resistance
// (harmonic) 4 lambda_i lambda_j / (lambda_i + lambda_j) of Cleary & Monaghan 1999. Both give 2 lambda
// for equal conductivities.
// `held` is the conductance to a particle whose temperature is held (an isothermal wall): for the
// harmonic form the wall is a perfect conductor (lambda_w -> infinity: 4 lambda_i), so the Dirichlet
// face lies halfway between the particle layers; the paper's form keeps the wall's own conductivity.
// (`inline`: in a module interface an in-class definition is not, and the rates sweep calls these per pair.)
struct ArithmeticInterface {
  inline static double conductance(double a, double b) { return a + b; }
  inline static double held(double a, double wall) { return a + wall; }
};
struct HarmonicInterface {
  inline static double conductance(double a, double b) { return a + b > 0.0 ? 4.0 * a * b / (a + b) : 0.0; }
  inline static double held(double a, double) { return 4.0 * a; }
};

// eq. 6/14, conduction, read with the paper's grad_j W (so with grad_i W its leading minus goes):
// de_i/dt = (V_i / m_i) sum_j V_j K_ij (T_i - T_j) x_ij . grad_i W_ij / (|x_ij|^2 + 0.01 h^2),
// with m_i the thermal mass. The plain gradient keeps the pair sum antisymmetric, so the heat that
// leaves i enters j and total energy is conserved to round-off.
template <int D, class Interface> struct HeatConduction {
  // G_ij = -V_i V_j K_ij x_ij . grad_i W_ij / (|x_ij|^2 + 0.01 h^2) >= 0, symmetric in i and j:
  // m_i de_i/dt = sum_j G_ij (T_j - T_i). The implicit heat stage assembles its matrix from the
  // geometric part (fixed while the particles rest) times the conductance (which follows phi).
  static double geometry(double Vi, double Vj, double h, const Pair<D>& q) {
    return -Vi * Vj * q.xij.dot(q.gradW) * softened_inverse_r2(q, h);
  }
  // Each side's conductivity is the one it turns to the other: toward colder or toward warmer (the
  // two differ only in the mushy range; see MushyConductivity). At equal temperatures the flux is zero
  // whichever is taken, so it stays continuous in T; the index breaks the tie so that the pair reads
  // the same from both ends (the implicit matrix stays symmetric, the heat exchanged antisymmetric).
  // Under Kirchhoff two particles of one material whose temperatures evolve conduct by the secant of
  // the potential, 2 (Phi_j - Phi_i) / (T_j - T_i): 2 lambda within one phase, as the harmonic form has it.
  __attribute__((always_inline)) static double conductance(const Particles<D>& P, const Conductivity& l, const Pair<D>& q) {
    const double Ti = P.T[q.i], Tj = P.T[q.j];
    const std::uint8_t si = l.state[q.i], sj = l.state[q.j];  // one byte each: most pairs are decided here
    if (si == sj && si != 0 && (si & 3) != Conductivity::mushy) return 2.0 * l.cold[q.i];  // one material, one phase
    if (si != 0 && sj != 0 && (si >> 2) == (sj >> 2)) {  // one material, evolving, across phases
      const double dT = Tj - Ti;
      // below 1 nK the secant loses its digits; the flux is nil there either way
      if (std::abs(dT) > 1e-9) return 2.0 * (l.potential[q.j] - l.potential[q.i]) / dT;
      return 0.5 * (l.cold[q.i] + l.warm[q.i] + l.cold[q.j] + l.warm[q.j]);
    }
    // Without branches: which end is warmer is data-dependent and unpredictable in a moving liquid, so
    // the sides are chosen by address (Hu 2 m/s, R/dx = 20, front_side: rates sweep 4.38 s, with
    // branches 4.75 s, and 6.9 s when this and operator() were not inlined; 3.95 s with one conductivity
    // a particle). Kirchhoff's test by the state byte: 5.36 s, by material, held flags and phi 5.85 s.
    const bool i_warmer = (Tj < Ti) | ((Tj == Ti) & (q.j < q.i));
    const double* side_i = i_warmer ? l.cold.data() : l.warm.data();
    const double* side_j = i_warmer ? l.warm.data() : l.cold.data();
    const double li = side_i[q.i], lj = side_j[q.j];
    return P.T_held[q.j] ? Interface::held(li, lj) : P.T_held[q.i] ? Interface::held(lj, li) : Interface::conductance(li, lj);
  }
  // G_ij (T_j - T_i) into s.heat, which the sweep divides by m_i once; V from 1/rho and the softened
  // 1/r^2 the viscous terms share, so a pair costs one division here (the harmonic mean).
  __attribute__((always_inline)) void operator()(const HeatContext<D>& c, const Pair<D>& q, HeatSum& s) const {
    const auto& P = c.P;
    const double G = geometry(c.V(q.i), c.V(q.j), c.k.h, q);
    s.heat += G * conductance(P, c.lambda, q) * (P.T[q.j] - P.T[q.i]);
  }
};

// eq. 6/14, pressure work and viscous heating between liquid particles (grad_j W reading, as above):
// de_i/dt += 1/2 sum_j m_j (p_i/rho_i^2 + p_j/rho_j^2) v_ij . grad_i W_ij
//          - 1/2 sum_j m_j (mu_i + mu_j)/(rho_i rho_j) x_ij . grad_i W_ij / (|x_ij|^2 + 0.01 h^2) |v_ij|^2
template <int D> struct WorkTerms {
  void operator()(const HeatContext<D>& c, const Pair<D>& q, HeatSum& s) const {
    const auto& P = c.P;
    if (P.kind[q.j] != Kind::fluid) return;
    const Vec<D> vij = P.v[q.i] - P.v[q.j];
    const double pr = P.p[q.i] / (P.rho[q.i] * P.rho[q.i]) + P.p[q.j] / (P.rho[q.j] * P.rho[q.j]);
    const double F = q.xij.dot(q.gradW) * softened_inverse_r2(q, c.k.h);
    s.de += 0.5 * P.m[q.j] * (pr * vij.dot(q.gradW) - 2.0 * c.k.mu / (P.rho[q.i] * P.rho[q.j]) * F * vij.squaredNorm());
  }
};

}  // namespace rime
