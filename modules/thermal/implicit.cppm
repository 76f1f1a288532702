// SPDX-License-Identifier: MIT
// rime.thermal:implicit: backward Euler for heat conduction and freezing with the particles at rest,
// so the heat stage steps past the explicit conduction limit h^2 / alpha.
module;
#include <span>
#include <vector>
export module rime.thermal:implicit;
import :fields;
import :conduction;
import :phase;

export namespace rime {

// Step control of the implicit heat stage: the step is chosen for accuracy, not stability.
struct ImplicitHeatOptions {
  double max_dphi = 0.2;      // largest change of a particle's liquid fraction in one step
  double max_dT = 4.0;        // K, largest change of a particle's temperature in one step
  double max_dt = 1e-2;       // s
  double tolerance = 1e-6;    // K: Newton stops when no iterate moves a temperature (e / local slope) by more
  int max_iterations = 60;
};

struct ImplicitSolve {
  int iterations = 0;         // Newton iterations
  long cg_iterations = 0;     // conjugate-gradient iterations, all Newton iterations together
  bool converged = false;
};

// What the solve keeps between heat steps: the matrix pattern (row i holds its diagonal, then its pairs
// in the pair list's order) and the pairs' geometric factors. Both follow from the positions alone,
// which the heat stage holds, so the owner clears it only when the pair list is refreshed.
struct ImplicitPattern {
  std::vector<int> outer, inner;
  std::vector<double> geometry;  // HeatConduction::geometry, by pair-list slot
  void clear() { outer.clear(); inner.clear(); geometry.clear(); }
};

// Backward Euler for eq. 6/14's conduction, particles at rest:
//   m_i (e_i - e_i^n) = dt sum_j G_ij (T_j(e) - T_i(e)),  G_ij = geometry x conductance (HeatConduction),
// solved for e with the enthalpy-linearised Newton iteration of Voller & Swaminathan (1991):
// with C_i = de/dT at the iterate, solve the SPD system
//   (m_i C_i + dt sum_j G_ij) T_i - dt sum_j G_ij T_j = m_i C_i T_i^k - m_i (e_i^k - e_i^n)
// by conjugate gradients (Eigen, row-major, Lower|Upper so the product runs in parallel), then
// e_i^{k+1} = e_i^k + C_i (T_i - T_i^k). Held particles keep their temperature. Conductivities follow
// the liquid fraction of each iterate. On return P.e, P.T, P.phi and both conductivities hold the last iterate.
template <int D, class Interface>
ImplicitSolve backward_euler_enthalpy(Particles<D>& P, const PairList<D>& pairs, const std::vector<Material>& materials,
                                      double lambda_ice, double h, double dt, std::span<const double> e_old,
                                      Conductivity& lambda, MushyConductivity mushy,
                                      const ImplicitHeatOptions& options, ImplicitPattern& pattern);

}  // namespace rime
