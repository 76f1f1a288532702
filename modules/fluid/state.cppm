// SPDX-License-Identifier: MIT
// rime.fluid:state: what a fluid term reads (Context) and the auxiliary fields the flow sweeps compute.
module;
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>
export module rime.fluid:state;
export import rime.sph;

export namespace rime {

// Fields computed by the sweeps of one force evaluation.
template <int D> struct AuxFields {
  std::vector<Mat<D>> L;        // kernel correction matrix (eq. 11)
  std::vector<double> c;        // colour (1 liquid and ice, 0/1 on the wall by the wetting rule)
  std::vector<double> cbar;     // smoothed colour (eq. 19)
  std::vector<Vec<D>> n;        // colour gradient (eq. 20)
  std::vector<Vec<D>> nhat;     // unit normal, zero where |n| <= 0.01/h (eq. 21)
  std::vector<Vec<D>> wall_normal;  // unit normal of a nearby wall (pointing out of it), zero far from walls
  std::vector<Vec<D>> surface;  // surface-tension acceleration (eq. 23), m/s^2; zero off the surface band
  // Antuono's delta-SPH only (empty otherwise), recomputed by each evaluation, so neither resized nor
  // permuted with the rest: L_i sum_j V_j (rho_j - rho_i) grad_i W_ij, and the diffusion D_i it gives
  std::vector<Vec<D>> grad_rho;
  std::vector<double> density_diffusion;
  void resize(std::size_t N) {
    L.resize(N, Mat<D>::Identity()); c.resize(N, 1.0); cbar.resize(N, 0.0); wall_normal.resize(N, Vec<D>::Zero());
    surface.resize(N, Vec<D>::Zero());
    n.resize(N, Vec<D>::Zero()); nhat.resize(N, Vec<D>::Zero());
  }
  void permute(const std::vector<std::uint32_t>& order) {
    rime::permute(L, order); rime::permute(c, order); rime::permute(cbar, order); rime::permute(n, order);
    rime::permute(nhat, order); rime::permute(wall_normal, order);
    rime::permute(surface, order);
  }
};

// What every pair term sees: the particles, the auxiliary fields and the model constants.
template <int D> struct Context {
  const Particles<D>& P;
  const AuxFields<D>& aux;
  const FluidConstants<D>& k;
  double W0;  // W(0), the self-contribution to kernel sums
  const std::vector<double>& inv_rho;  // 1/rho_i of this evaluation: the pair terms multiply, not divide
  double V(std::size_t j) const { return P.m[j] * inv_rho[j]; }  // V_j = m_j / rho_j
};

}  // namespace rime
