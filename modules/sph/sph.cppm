// SPDX-License-Identifier: MIT
// rime.sph: what every pair term reads, whatever its physics: the model constants, one neighbour pair
// with its cached kernel values, and the loops over particles and over a particle's pairs. The fluid,
// surface and thermal terms sit side by side above it.
module;
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>
export module rime.sph;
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

// 1/(|x_ij|^2 + 0.01 h^2), shared by the viscous and conduction terms: written once, the compiler
// computes it once a pair.
template <int D> double softened_inverse_r2(const Pair<D>& q, double h) { return 1.0 / (q.xij.squaredNorm() + 0.01 * h * h); }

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
[[gnu::always_inline]] inline void for_each_pair(const PairList<D>& pl, const std::vector<Vec<D>>& x, const std::vector<Mat<D>>& L,
                                                 std::size_t i, F&& f, Skip&& skip) {
  const std::uint32_t b = pl.start[i], e = b + pl.count[i];
  const std::uint32_t* candidates = pl.candidates.data() + b;
  const std::uint16_t* slot = pl.slot.data();
  const Vec<D> xi = x[i];
  const Mat<D> Li = L[i];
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
[[gnu::always_inline]] inline void for_each_pair(const CandidatePairs<D, K>& pl, const std::vector<Vec<D>>& x, const std::vector<Mat<D>>& L,
                                                 std::size_t i, F&& f, Skip&& skip) {
  const std::uint32_t* candidates = pl.candidates.data();
  const Vec<D> xi = x[i];
  const Mat<D> Li = L[i];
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
[[gnu::always_inline]] inline void for_each_pair(const Pairs& pl, const std::vector<Vec<D>>& x, const std::vector<Mat<D>>& L, std::size_t i,
                                                 F&& f) {
  for_each_pair(pl, x, L, i, std::forward<F>(f), [](std::size_t) { return false; });
}

}  // namespace rime
