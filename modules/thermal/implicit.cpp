// SPDX-License-Identifier: MIT
// The implicit heat stage's Newton-CG solve, instantiated for D = 2, 3 and both interface forms, so
// Eigen's sparse solvers stay out of the module interfaces.
module;
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <span>
#include <vector>
module rime.thermal;


namespace rime {

namespace {
// de/dT of the enthalpy curve at e (the branch e lies on; at a kink, the branch above it)
double slope(const EnthalpyCurve& c, double e) {
  if (e < 0.0) return c.c_s;
  if (e < c.e_liquidus()) return c.c_mushy();
  return c.c_l;
}

template <int D, class Interface> void build_pattern(const Particles<D>& P, const PairList<D>& pl, double h, ImplicitPattern& m) {
  const std::size_t n = P.size();
  m.outer.resize(n + 1);
  m.outer[0] = 0;
  for (std::size_t i = 0; i < n; ++i) m.outer[i + 1] = m.outer[i] + 1 + static_cast<int>(pl.count[i]);
  m.inner.resize(static_cast<std::size_t>(m.outer[n]));
  m.geometry.resize(pl.slot.size());
#pragma omp parallel for schedule(static, 64)
  for (std::size_t i = 0; i < n; ++i) {
    int k = m.outer[i];
    m.inner[k++] = static_cast<int>(i);
    for (auto p = pl.start[i]; p < pl.start[i] + pl.count[i]; ++p) {
      m.inner[k++] = static_cast<int>(pl.j(i, p));
      const Vec<D> xij = pl.xij(P.x, i, p);
      const Pair<D> q{i, pl.j(i, p), xij.norm(), pl.kernel(p), xij, pl.gradW(xij, p), pl.gradW(xij, p)};
      m.geometry[p] = HeatConduction<D, Interface>::geometry(P.V(i), P.V(q.j), h, q);
    }
  }
}
}  // namespace

template <int D, class Interface>
ImplicitSolve backward_euler_enthalpy(Particles<D>& P, const PairList<D>& pl, const std::vector<Material>& materials,
                                      double lambda_ice, double h, double dt, std::span<const double> e_old,
                                      Conductivity& lambda, MushyConductivity mushy,
                                      const ImplicitHeatOptions& o, ImplicitPattern& pattern) {
  using SpMat = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
  const std::size_t n = P.size();
  if (pattern.outer.size() != n + 1 || pattern.geometry.size() != pl.slot.size()) build_pattern<D, Interface>(P, pl, h, pattern);
  SpMat A(static_cast<int>(n), static_cast<int>(n));
  A.resizeNonZeros(static_cast<Eigen::Index>(pattern.inner.size()));
  std::copy(pattern.outer.begin(), pattern.outer.end(), A.outerIndexPtr());
  std::copy(pattern.inner.begin(), pattern.inner.end(), A.innerIndexPtr());
  const int* outer = A.outerIndexPtr();
  double* value = A.valuePtr();
  const std::vector<double>& geometry = pattern.geometry;
  Eigen::VectorXd T(n), b(n), C(n);
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
  cg.setTolerance(1e-10);
  ImplicitSolve report;
  for (report.iterations = 1; report.iterations <= o.max_iterations; ++report.iterations) {
    update_thermodynamic_state(P, materials, lambda, lambda_ice, mushy);
#pragma omp parallel for schedule(static, 64)
    for (std::size_t i = 0; i < n; ++i) {
      const int row = outer[i];
      T[i] = P.T[i];
      if (P.T_held[i]) {
        value[row] = 1.0;
        for (int k = row + 1; k < outer[i + 1]; ++k) value[k] = 0.0;
        b[i] = P.T[i];
        C[i] = 0.0;
        continue;
      }
      C[i] = slope(materials[P.material[i]].curve, P.e[i]);
      double diagonal = P.m_th[i] * C[i], rhs = P.m_th[i] * (C[i] * P.T[i] - (P.e[i] - e_old[i]));
      int k = row + 1;
      for (auto p = pl.start[i]; p < pl.start[i] + pl.count[i]; ++p, ++k) {
        const std::size_t j = pl.j(i, p);
        const Pair<D> q{i, j, 0.0, 0.0, Vec<D>::Zero(), Vec<D>::Zero(), Vec<D>::Zero()};  // conductance reads i, j only
        const double G = dt * (geometry[p] * HeatConduction<D, Interface>::conductance(P, lambda, q));
        diagonal += G;
        if (P.T_held[j]) { value[k] = 0.0; rhs += G * P.T[j]; } else value[k] = -G;
      }
      value[row] = diagonal;
      b[i] = rhs;
    }
    cg.compute(A);
    const Eigen::VectorXd T_new = cg.solveWithGuess(b, T);
    report.cg_iterations += cg.iterations();
    double moved = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      if (P.T_held[i]) continue;
      P.e[i] += C[i] * (T_new[i] - T[i]);
      moved = std::max(moved, std::abs(T_new[i] - T[i]));
    }
    if (!std::isfinite(moved)) break;
    if (moved <= o.tolerance) { report.converged = true; break; }
  }
  update_thermodynamic_state(P, materials, lambda, lambda_ice, mushy);
  return report;
}

#define RIME_INSTANTIATE(D, I)                                                                                     \
  template ImplicitSolve backward_euler_enthalpy<D, I>(Particles<D>&, const PairList<D>&, const std::vector<Material>&, \
                                                       double, double, double, std::span<const double>,            \
                                                       Conductivity&, MushyConductivity, const ImplicitHeatOptions&, ImplicitPattern&);
RIME_INSTANTIATE(2, HarmonicInterface)
RIME_INSTANTIATE(2, ArithmeticInterface)
RIME_INSTANTIATE(3, HarmonicInterface)
RIME_INSTANTIATE(3, ArithmeticInterface)
#undef RIME_INSTANTIATE

}  // namespace rime
