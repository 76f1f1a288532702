// SPDX-License-Identifier: MIT
// rime.neighbours: cell-linked list, Verlet-style candidate lists with a skin, and the per-pair cache
// (W, grad W) refreshed once per force evaluation.
module;
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <vector>
export module rime.neighbours;
export import rime.math;
import rime.kernel;

export namespace rime {

// x_i - x_j wrapped to the nearest image on the axes with period[a] > 0.
template <int D> Vec<D> minimum_image(Vec<D> d, const Vec<D>& period) {
  for (int a = 0; a < D; ++a)
    if (period[a] > 0.0) d[a] -= period[a] * std::round(d[a] / period[a]);
  return d;
}

// body(std::true_type) where an axis is periodic, body(std::false_type) otherwise: a pair loop then
// tests the periods once, not twice a pair (the peer-matched rates sweep took 5 % less, the
// paper-config colour sweep 30 %).
template <int D, class F> [[gnu::always_inline]] inline void with_periodic(const Vec<D>& period, F&& body) {
  if ((period.array() > 0.0).any()) body(std::true_type{});
  else body(std::false_type{});
}
template <int D, bool periodic> [[gnu::always_inline]] inline Vec<D> nearest_image(const Vec<D>& d, const Vec<D>& period) {
  if constexpr (periodic) return minimum_image<D>(d, period);
  else return d;
}

// Per-pair cache in CSR layout over the candidate lists of the NeighbourSearch that refreshed it: the
// pairs of particle i sit at [start[i], start[i] + count[i]), at the front of i's candidate range (so
// the slots beyond count[i] are unused), and pair k of i is candidate start[i] + slot[k]: a 2-byte
// offset instead of a 4-byte index. start and candidates are views of that search, valid until its
// next build (the solver refreshes right after every build).
// Pair lists are full (j sees i and i sees j) so every sweep is a gather: deterministic, no atomics.
// 10 bytes a candidate (6 for the Gaussian) besides the candidate itself: x_ij is recomputed from the
// positions (a subtraction; the sweeps read x_j's neighbourhood anyway) and the kernel values are
// stored in single precision. Both directions of a pair round the same double to the same float, so
// the antisymmetric sums still conserve momentum and energy to round-off; the relative rounding, 6e-8,
// is far below the kernel's own discretisation error. A kernel whose W is a constant times W'/r (the
// Gaussian: W = -h^2/2 W'/r) stores W'/r only.
template <int D> struct PairList {
  std::span<const std::uint32_t> start, candidates;
  std::vector<std::uint32_t> count;
  std::vector<std::uint16_t> slot;
  std::vector<float> W;       // empty where W_per_dW != 0
  std::vector<float> dW;      // grad_i W_ij = x_ij dW (uncorrected)
  double W_per_dW = 0.0;
  Vec<D> period = Vec<D>::Zero();
  std::size_t filled_at_build = 0;  // NeighbourSearch::builds() when every list was last written (0: never)
  double support = 0.0;             // the kernel's, with W_per_dW naming the kernel the lists hold
  // the neighbour j of pair k of particle i
  std::uint32_t j(std::size_t i, std::size_t k) const { return candidates[start[i] + slot[k]]; }
  double kernel(std::size_t k) const { return W_per_dW != 0.0 ? W_per_dW * static_cast<double>(dW[k]) : static_cast<double>(W[k]); }
  // x_i - x_j for slot k of particle i, from the positions the list was refreshed with
  Vec<D> xij(const std::vector<Vec<D>>& x, std::size_t i, std::size_t k) const { return minimum_image<D>(x[i] - x[j(i, k)], period); }
  Vec<D> gradW(const Vec<D>& xij, std::size_t k) const { return xij * static_cast<double>(dW[k]); }
  std::size_t pairs() const {
    std::size_t n = 0;
    for (auto c : count) n += c;
    return n;
  }
};

template <int D> class NeighbourSearch {
public:
  // radius: kernel support; skin: extra distance so the candidate lists outlive small displacements.
  // period[a] > 0 makes axis a periodic with that length, starting at origin[a].
  NeighbourSearch(double radius, double skin, Vec<D> period = Vec<D>::Zero(), Vec<D> origin = Vec<D>::Zero())
      : radius_(radius), skin_(skin), period_(period), origin_(origin) {
    require(radius > 0.0, "neighbour radius", radius, "> 0 m");
    require(skin >= 0.0, "neighbour skin", skin, ">= 0 m");
    for (int a = 0; a < D; ++a)
      if (period[a] > 0.0) require(period[a] >= 3.0 * (radius + skin), "periodic length", period[a], ">= 3 (support + skin)");
  }

  // x_i - x_j, wrapped to the nearest image on periodic axes.
  Vec<D> separation(const Vec<D>& xi, const Vec<D>& xj) const { return minimum_image<D>(xi - xj, period_); }
  const Vec<D>& period() const { return period_; }
  const Vec<D>& origin() const { return origin_; }

  double radius() const { return radius_; }
  const std::vector<Vec<D>>& reference() const { return x0_; }  // positions of the last build
  std::size_t builds() const { return builds_; }

  // Rebuilds the candidate lists when a particle has moved more than skin/2 since the last build.
  void update(const std::vector<Vec<D>>& x) {
    if (x.size() != x0_.size() || moved_too_far(x)) build(x);
  }

  void build(const std::vector<Vec<D>>& x);

  // Writes the slot, W and grad W of every candidate pair within the kernel support in one pass: the pairs
  // of i fill the front of its candidate range (start[i] is the candidates' start), so no counting
  // pass is needed; the tail of each range, the skin's 15-30 % more, is left unused.
  template <class K> void refresh(const std::vector<Vec<D>>& x, const K& kernel, PairList<D>& out) const {
    const std::size_t n = x.size();
    const double support2 = kernel.support() * kernel.support();
    const K kern = kernel;  // a local copy: its constants stay in registers
    // lists among fixed particles only are the same as at the last refresh of this build with this kernel
    const bool keep_still = out.filled_at_build == builds_ && out.candidates.data() == cand_.data() && out.slot.size() == cand_.size() &&
                            still_.size() == n && out.support == kernel.support() && out.W_per_dW == kern.W_per_dW();
    out.support = kernel.support();
    out.period = period_;
    out.start = start_;
    out.candidates = cand_;
    out.count.resize(n);
    out.W_per_dW = kern.W_per_dW();
    const bool store_W = out.W_per_dW == 0.0;
    out.slot.resize(cand_.size());
    out.W.resize(store_W ? cand_.size() : 0);
    out.dW.resize(cand_.size());
    with_periodic<D>(period_, [&](auto periodic) {
#pragma omp parallel for schedule(dynamic, 256)
      for (std::size_t i = 0; i < n; ++i) {
        if (keep_still && still_[i]) continue;
        std::uint32_t k = start_[i];
        for (std::uint32_t c = start_[i]; c < start_[i + 1]; ++c) {
          const std::uint32_t jj = cand_[c];
          const double r2 = nearest_image<D, periodic>(x[i] - x[jj], period_).squaredNorm();
          if (!(r2 < support2)) continue;  // also for NaN
          const KernelValues w = kern.values(r2);
          out.slot[k] = static_cast<std::uint16_t>(c - start_[i]); out.dW[k] = static_cast<float>(w.dW);
          if (store_W) out.W[k] = static_cast<float>(w.W);
          ++k;
        }
        out.count[i] = k - start_[i];
      }
    });
    out.filled_at_build = builds_;
  }

  // Marks the particles that never move (fixed walls; 1 = fixed), by index; from the next build on, a
  // fixed particle whose candidates are all fixed keeps its pair list through that build's refreshes.
  // Most of a wall is such: 3158 of 3200 wall particles in the Hu case at R/dx = 40.
  void set_fixed(std::vector<std::uint8_t> fixed) { fixed_ = std::move(fixed); }

  // i and all its candidates fixed (set_fixed) at the last build: its pairs are all among fixed particles
  bool still(std::size_t i) const { return i < still_.size() && still_[i]; }

  // The candidate lists in CSR layout: those of i are candidates()[starts()[i] .. starts()[i + 1]).
  std::span<const std::uint32_t> starts() const { return start_; }
  std::span<const std::uint32_t> candidates() const { return cand_; }

  // Candidate neighbours of i (within radius + skin at the last build).
  template <class F> void for_each_candidate(std::size_t i, F&& f) const {
    for (std::uint32_t c = start_[i]; c < start_[i + 1]; ++c) f(cand_[c]);
  }

  // The particles in cell order (cells row by row; inside a cell, row by row over quarter-cell
  // sub-cells, so that the order does not depend on the order they came in; ties by index):
  // reordering the particles by it puts the neighbours of each near it in memory.
  std::vector<std::uint32_t> cell_order(const std::vector<Vec<D>>& x) const {
    const Grid g = make_grid(x);
    constexpr long sub = 4;
    std::vector<std::uint64_t> key(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      std::array<long, D> c;
      long within = 0;
      for (int a = 0; a < D; ++a) c[a] = g.coord(x[i], a, period_);
      for (int a = D - 1; a >= 0; --a) {
        const double f = (x[i][a] - g.lo[a]) / g.width[a] - std::floor((x[i][a] - g.lo[a]) / g.width[a]);
        within = within * sub + std::min(sub - 1, static_cast<long>(f * sub));
      }
      key[i] = static_cast<std::uint64_t>(g.linear(c)) * static_cast<std::uint64_t>(std::pow(sub, D)) + static_cast<std::uint64_t>(within);
    }
    std::vector<std::uint32_t> order = g.order;  // by cell already: the sort only orders each cell
    std::sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] != key[b] ? key[a] < key[b] : a < b; });
    return order;
  }

private:
  struct Grid {
    Vec<D> lo;
    std::array<long, D> dims;
    std::array<double, D> width;
    std::vector<std::uint32_t> cell_start, order;  // particles by cell: order[cell_start[c] .. cell_start[c + 1])
    long coord(const Vec<D>& xi, int a, const Vec<D>& period) const {
      const long c = static_cast<long>(std::floor((xi[a] - lo[a]) / width[a]));
      return period[a] > 0.0 ? ((c % dims[a]) + dims[a]) % dims[a] : c;
    }
    long linear(const std::array<long, D>& c) const {
      long id = 0;
      for (int a = D - 1; a >= 0; --a) id = id * dims[a] + c[a];
      return id;
    }
    // f(jj, s) for every particle jj in the 3^D cells around xi, s counting them from 0
    template <class F> void for_each_near(const Vec<D>& xi, const Vec<D>& period, F&& f) const {
      std::array<long, D> c0;
      for (int a = 0; a < D; ++a) c0[a] = coord(xi, a, period);
      std::array<long, D> d;
      d.fill(-1);
      std::uint32_t s = 0;
      while (true) {
        std::array<long, D> c;
        bool inside = true;
        for (int a = 0; a < D; ++a) {
          c[a] = c0[a] + d[a];
          if (period[a] > 0.0) c[a] = (c[a] + dims[a]) % dims[a];
          inside = inside && c[a] >= 0 && c[a] < dims[a];
        }
        if (inside) {
          const long id = linear(c);
          for (std::uint32_t k = cell_start[id]; k < cell_start[id + 1]; ++k) f(order[k], s++);
        }
        int a = 0;
        while (a < D && ++d[a] == 2) d[a++] = -1;
        if (a == D) break;
      }
    }
  };
  Grid make_grid(const std::vector<Vec<D>>& x) const;
  // start_: each particle's count of candidates within reach, then their running sum
  void count_candidates(const Grid& grid, const std::vector<Vec<D>>& x, std::vector<std::uint64_t>& within);
  void mark_still();
  bool moved_too_far(const std::vector<Vec<D>>& x) const {
    double worst = 0.0;
#pragma omp parallel for reduction(max : worst) schedule(static) if (x.size() >= light_loop_threads_from)
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, separation(x[i], x0_[i]).squaredNorm());
    return !(std::sqrt(worst) <= 0.5 * skin_);  // also true for NaN positions
  }

  double radius_, skin_;
  Vec<D> period_, origin_;
  std::vector<Vec<D>> x0_;
  std::vector<std::uint32_t> start_, cand_;
  std::vector<std::uint8_t> fixed_, still_;  // still_[i]: i and all its candidates fixed
  std::size_t builds_ = 0;
};

template <int D> typename NeighbourSearch<D>::Grid NeighbourSearch<D>::make_grid(const std::vector<Vec<D>>& x) const {
  const std::size_t n = x.size();
  const double cell = radius_ + skin_;
  Grid g;
  g.lo = Vec<D>::Constant(std::numeric_limits<double>::max());
  Vec<D> hi = -g.lo;
  for (const auto& xi : x) {
    if (!xi.allFinite()) throw InstabilityError("neighbour search: a particle position is not finite");
    g.lo = g.lo.cwiseMin(xi); hi = hi.cwiseMax(xi);
  }
  for (int a = 0; a < D; ++a) {
    if (period_[a] > 0.0) {  // the period splits into whole cells
      g.lo[a] = origin_[a];
      g.dims[a] = static_cast<long>(period_[a] / cell);
      g.width[a] = period_[a] / static_cast<double>(g.dims[a]);
    } else {
      g.dims[a] = n ? static_cast<long>((hi[a] - g.lo[a]) / cell) + 1 : 1;
      g.width[a] = cell;
    }
  }
  double cells_f = 1.0;
  for (int a = 0; a < D; ++a) cells_f *= static_cast<double>(g.dims[a]);
  if (cells_f > 64.0 * static_cast<double>(n) + 4096.0)
    throw InstabilityError("neighbour search: particles are spread over " + std::to_string(cells_f) +
                           " cells for " + std::to_string(n) + " particles (a particle has left the domain)");
  const long cells = static_cast<long>(cells_f);
  // counting sort of particles by cell: O(N + cells)
  g.cell_start.assign(static_cast<std::size_t>(cells) + 1, 0);
  g.order.resize(n);
  std::vector<std::uint32_t> cell_of(n);
  for (std::size_t i = 0; i < n; ++i) {
    std::array<long, D> c;
    for (int a = 0; a < D; ++a) c[a] = g.coord(x[i], a, period_);
    cell_of[i] = static_cast<std::uint32_t>(g.linear(c));
    ++g.cell_start[cell_of[i] + 1];
  }
  for (long c = 0; c < cells; ++c) g.cell_start[c + 1] += g.cell_start[c];
  std::vector<std::uint32_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) g.order[fill[cell_of[i]]++] = static_cast<std::uint32_t>(i);
  return g;
}

// The counting pass keeps one bit a scanned particle (within reach or not) so that the filling pass
// reads it instead of computing the distance again: 2-D scans about 160 particles, 3-D about 2000,
// whose first 512 keep their bit.
template <int D> constexpr std::uint32_t kept_words = D == 2 ? 4 : 8;

template <int D>
void NeighbourSearch<D>::count_candidates(const Grid& grid, const std::vector<Vec<D>>& x, std::vector<std::uint64_t>& within) {
  const std::size_t n = x.size();
  const double reach2 = (radius_ + skin_) * (radius_ + skin_);
  constexpr std::uint32_t words = kept_words<D>, kept_bits = 64 * words;
  within.assign(n * words, 0);
  start_.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t count = 0;
    std::uint64_t* bits = within.data() + i * words;
    grid.for_each_near(x[i], period_, [&](std::uint32_t jj, std::uint32_t s) {
      const bool in = jj != i && separation(x[i], x[jj]).squaredNorm() < reach2;
      count += in;
      if (s < kept_bits) bits[s / 64] |= std::uint64_t{in} << (s % 64);
    });
    start_[i + 1] = count;
  }
  constexpr std::uint32_t most_candidates = std::numeric_limits<std::uint16_t>::max() + 1;  // PairList::slot
  for (std::size_t i = 0; i < n; ++i) {
    if (start_[i + 1] > most_candidates)
      throw InstabilityError("neighbour search: particle " + std::to_string(i) + " has " + std::to_string(start_[i + 1]) +
                             " candidate neighbours, more than " + std::to_string(most_candidates) +
                             " (h/dx too large, or particles piled up)");
    start_[i + 1] += start_[i];
  }
}

template <int D> void NeighbourSearch<D>::mark_still() {
  const std::size_t n = start_.size() - 1;
  still_.assign(fixed_.size() == n ? n : 0, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < still_.size(); ++i)
    still_[i] = fixed_[i] && std::all_of(cand_.begin() + start_[i], cand_.begin() + start_[i + 1],
                                         [&](std::uint32_t jj) { return fixed_[jj] != 0; });
}

template <int D> void NeighbourSearch<D>::build(const std::vector<Vec<D>>& x) {
  const std::size_t n = x.size();
  const double reach2 = (radius_ + skin_) * (radius_ + skin_);
  const Grid grid = make_grid(x);
  std::vector<std::uint64_t> within;
  count_candidates(grid, x, within);
  constexpr std::uint32_t words = kept_words<D>, kept_bits = 64 * words;
  cand_.resize(start_[n]);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t k = start_[i];
    const std::uint64_t* bits = within.data() + i * words;
    grid.for_each_near(x[i], period_, [&](std::uint32_t jj, std::uint32_t s) {
      const bool in = s < kept_bits ? (bits[s / 64] >> (s % 64)) & 1 : jj != i && separation(x[i], x[jj]).squaredNorm() < reach2;
      if (in) cand_[k++] = jj;
    });
  }
  mark_still();
  x0_ = x;
  ++builds_;
}

}  // namespace rime
