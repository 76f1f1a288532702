// SPDX-License-Identifier: MIT
// rime.fluid:state: what a sweep reads (Context, Pair) and the per-particle auxiliary fields.
module;
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>
export module rime.fluid:state;
export import rime.particles;
export import rime.neighbours;
import rime.kernel;

export namespace rime {

// Model constants shared by the fluid terms (SI).
template <int D> struct FluidConstants {
  double h;       // smoothing length, m
  double dx;      // initial particle spacing, m
  double c0;      // artificial sound speed, m/s (eq. 7)
  double rho0;    // reference density, kg/m^3
  double mu;      // dynamic viscosity of the liquid, Pa s
  double sigma;   // surface tension, N/m
  Vec<D> g;       // gravity, m/s^2
};

// Thermal conductivity of each particle, W/(m K), on its two sides: toward colder and toward warmer
// neighbours (they differ only while it freezes or melts, MushyConductivity: its ice then lies on the
// cold side, its liquid on the warm side); and Kirchhoff's potential Phi(T) = int lambda dT, W/m, through
// which two particles of one material conduct where `kirchhoff` is set. `state` packs what a pair needs
// to choose its form into one byte a particle: 0 where the potential is not used (a held particle, or
// `kirchhoff` off), else 0x80 | material << 2 | phase (0 solid, 1 liquid, 2 mushy).
struct Conductivity {
  std::vector<double> cold, warm, potential;
  std::vector<std::uint8_t> state;
  bool kirchhoff = false;
  static constexpr std::uint8_t mushy = 2;
  static std::uint8_t pack(bool potential_used, std::uint8_t material, double phi) {
    if (!potential_used) return 0;
    return static_cast<std::uint8_t>(0x80 | material << 2 | (phi <= 0.0 ? 0 : phi >= 1.0 ? 1 : mushy));
  }
  std::size_t size() const { return cold.size(); }
  void resize(std::size_t N) { cold.resize(N, 0.0); warm.resize(N, 0.0); potential.resize(N, 0.0); state.resize(N, 0); }
  void permute(const std::vector<std::uint32_t>& order) {
    rime::permute(cold, order); rime::permute(warm, order); rime::permute(potential, order); rime::permute(state, order);
  }
};

// Fields computed by the sweeps of one force evaluation.
template <int D> struct AuxFields {
  std::vector<Mat<D>> L;        // kernel correction matrix (eq. 11)
  std::vector<double> c;        // colour (1 liquid and ice, 0/1 on the wall by the wetting rule)
  std::vector<double> cbar;     // smoothed colour (eq. 19)
  std::vector<Vec<D>> n;        // colour gradient (eq. 20)
  std::vector<Vec<D>> nhat;     // unit normal, zero where |n| <= 0.01/h (eq. 21)
  Conductivity lambda;
  std::vector<Vec<D>> wall_normal;  // unit normal of a nearby wall (pointing out of it), zero far from walls
  std::vector<Vec<D>> surface;  // surface-tension acceleration (eq. 23), m/s^2; zero off the surface band
  // Antuono's delta-SPH only (empty otherwise), recomputed by each evaluation, so neither resized nor
  // permuted with the rest: L_i sum_j V_j (rho_j - rho_i) grad_i W_ij, and the diffusion D_i it gives
  std::vector<Vec<D>> grad_rho;
  std::vector<double> density_diffusion;
  void resize(std::size_t N) {
    L.resize(N, Mat<D>::Identity()); c.resize(N, 1.0); cbar.resize(N, 0.0); wall_normal.resize(N, Vec<D>::Zero());
    surface.resize(N, Vec<D>::Zero());
    n.resize(N, Vec<D>::Zero()); nhat.resize(N, Vec<D>::Zero()); lambda.resize(N);
  }
  void permute(const std::vector<std::uint32_t>& order) {
    rime::permute(L, order); rime::permute(c, order); rime::permute(cbar, order); rime::permute(n, order);
    rime::permute(nhat, order); lambda.permute(order); rime::permute(wall_normal, order);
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

// One neighbour pair (i gathers from j), with the cached kernel values.
// (r and W come first: after xij, the vectoriser merged xij[1] and r into one load that straddled two
// stores and stalled the colour sweep on store forwarding.)
template <int D> struct Pair {
  std::size_t i, j;
  double r, W;
  Vec<D> xij;      // x_i - x_j
  Vec<D> gradW;    // grad_i W_ij
  Vec<D> gradWc;   // L_i grad_i W_ij (eq. 10); equal to gradW without correction
};

// Per-particle rates of the integrated variables.
template <int D> struct Rates {
  std::vector<double> drho, de;
  std::vector<Vec<D>> dv;
  std::vector<Vec<D>> dx;  // advection velocity (v with the correction of eq. 34)
  void resize(std::size_t N) {
    drho.assign(N, 0.0); de.assign(N, 0.0); dv.assign(N, Vec<D>::Zero()); dx.assign(N, Vec<D>::Zero());
  }
  void permute(const std::vector<std::uint32_t>& order) {
    rime::permute(drho, order); rime::permute(de, order); rime::permute(dv, order); rime::permute(dx, order);
  }
};

// Runs f(i) for every particle, in parallel; f writes only to index i (gather), so results do not
// depend on the thread count. Chunks of 256 handed to whichever thread is free, since one core can be
// slower than the other (docs/performance.md); smaller chunks make the threads write the cache lines at
// chunk boundaries in turn, and libomp formats a string for every chunk it hands out.
template <class F> void for_each_particle(std::size_t n, F&& f) {
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) f(i);
}

// for_each_particle for a loop of a few nanoseconds a particle: one thread below light_loop_threads_from,
// else one contiguous block a thread. Such loops stream memory, and with chunks of 64 the two threads
// wrote the cache lines that straddle each chunk boundary in turn: the Verlet update of the 44k
// peer-matched dam break took 0.37 ms on two threads against 0.24 on one, 0.20 in blocks.
template <class F> void for_each_particle_light(std::size_t n, F&& f) {
#pragma omp parallel for schedule(static) if (n >= light_loop_threads_from)
  for (std::size_t i = 0; i < n; ++i) f(i);
}

// Calls term(pair) for every neighbour j of i, in the pair list's fixed order.
// x: the positions the pair list was refreshed with; pairs with skip(j) true are passed over.
// Inlined so that the pair terms keep their sums in registers instead of memory.
template <int D, class F, class Skip>
[[gnu::always_inline]] inline void for_each_pair(const PairList<D>& pl, const std::vector<Vec<D>>& x, const AuxFields<D>& aux, std::size_t i, F&& f, Skip&& skip) {
  const std::uint32_t b = pl.start[i], e = b + pl.count[i];
  const std::uint32_t* candidates = pl.candidates.data() + b;
  const std::uint16_t* slot = pl.slot.data();
  const Vec<D> xi = x[i];
  const Mat<D> Li = aux.L[i];
  with_periodic<D>(pl.period, [&](auto periodic) __attribute__((always_inline)) {
    for (std::uint32_t k = b; k < e; ++k) {
      const std::size_t j = candidates[slot[k]];
      if (skip(j)) continue;
      const Vec<D> xij = nearest_image<D, periodic>(xi - x[j], pl.period);
      const Vec<D> gradW = pl.gradW(xij, k);
      f(Pair<D>{i, j, xij.norm(), pl.kernel(k), xij, gradW, Li * gradW});
    }
  });
}

// The pairs read straight from the candidate lists as a sweep reaches them (ModelOptions::pair_cache
// false): the kernel is evaluated, in double precision, by every sweep that visits a pair, and nothing
// is stored. As fast as a refreshed PairList, with 10 B less a candidate, where one sweep a force
// evaluation visits nearly every pair (DualSPHysics' dam break: Verlet, no kernel correction, no surface
// tension); slower where four do.
// Both directions of a pair compute the same |x_ij|^2, so the same W and dW: sums stay antisymmetric.
template <int D, class K> struct CandidatePairs {
  std::span<const std::uint32_t> start, candidates;  // views of a NeighbourSearch, valid until its next build
  K kernel;
  double support2;
  Vec<D> period;
  CandidatePairs(const NeighbourSearch<D>& search, const K& k)
      : start(search.starts()), candidates(search.candidates()), kernel(k), support2(k.support() * k.support()), period(search.period()) {}
};

template <int D, class K, class F, class Skip>
[[gnu::always_inline]] inline void for_each_pair(const CandidatePairs<D, K>& pl, const std::vector<Vec<D>>& x, const AuxFields<D>& aux, std::size_t i, F&& f,
                                                 Skip&& skip) {
  const std::uint32_t* candidates = pl.candidates.data();
  const Vec<D> xi = x[i];
  const Mat<D> Li = aux.L[i];
  with_periodic<D>(pl.period, [&](auto periodic) __attribute__((always_inline)) {
    for (std::uint32_t c = pl.start[i], e = pl.start[i + 1]; c < e; ++c) {
      const std::size_t j = candidates[c];
      const Vec<D> xij = nearest_image<D, periodic>(xi - x[j], pl.period);
      const double r2 = xij.squaredNorm();
      if (!(r2 < pl.support2) || skip(j)) continue;  // also for NaN
      const KernelValues w = pl.kernel.values(r2);
      const Vec<D> gradW = xij * w.dW;
      f(Pair<D>{i, j, std::sqrt(r2), w.W, xij, gradW, Li * gradW});
    }
  });
}

template <class Pairs, int D, class F>
[[gnu::always_inline]] inline void for_each_pair(const Pairs& pl, const std::vector<Vec<D>>& x, const AuxFields<D>& aux, std::size_t i, F&& f) {
  for_each_pair(pl, x, aux, i, std::forward<F>(f), [](std::size_t) { return false; });
}

}  // namespace rime
