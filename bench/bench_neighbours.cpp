// SPDX-License-Identifier: MIT
// Neighbour build and the kernel-correction pass at 1e4 .. 1e6 particles (2-D lattice, Gaussian, h = 1.3 dx).
// Run with KMP_BLOCKTIME=0 on 2 cores; the counters report ns per particle.
#include <benchmark/benchmark.h>
#include <cmath>
#include <vector>
import rime;

using namespace rime;

namespace {
std::vector<Vec<2>> lattice(long n) {
  const long side = static_cast<long>(std::sqrt(static_cast<double>(n)));
  const double dx = 1e-4;
  return sample(Box<2>{Vec<2>(0, 0), Vec<2>(side * dx, side * dx)}, dx);
}

void BM_NeighbourBuild(benchmark::State& state) {
  const auto x = lattice(state.range(0));
  const double h = 1.3e-4;
  NeighbourSearch<2> search(Gaussian<2>{h}.support(), 0.1 * h);
  for (auto _ : state) {
    search.build(x);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(x.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["particles"] = static_cast<double>(x.size());
}

void BM_PairRefresh(benchmark::State& state) {
  const auto x = lattice(state.range(0));
  const Gaussian<2> kernel{1.3e-4};
  NeighbourSearch<2> search(kernel.support(), 0.13e-4);
  search.build(x);
  PairList<2> pl;
  for (auto _ : state) {
    search.refresh(x, kernel, pl);
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(x.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["pairs_per_particle"] = static_cast<double>(pl.pairs()) / static_cast<double>(x.size());
}

// eq. 11 for every particle: B_i = sum_j V_j grad W_ij (x) (x_j - x_i), L_i = B_i^-1 with the fallback.
void BM_KernelCorrection(benchmark::State& state) {
  const auto x = lattice(state.range(0));
  const Gaussian<2> kernel{1.3e-4};
  NeighbourSearch<2> search(kernel.support(), 0.13e-4);
  search.build(x);
  PairList<2> pl;
  search.refresh(x, kernel, pl);
  const double V = 1e-8;
  const KernelCorrection<2> correction{};
  std::vector<Mat<2>> L(x.size());
  for (auto _ : state) {
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < x.size(); ++i) {
      Mat<2> B = Mat<2>::Zero();
      for (auto k = pl.start[i]; k < pl.start[i] + pl.count[i]; ++k) {
        const Vec<2> xij = pl.xij(x, i, k);
        B -= pl.gradW(xij, k) * xij.transpose() * V;
      }
      bool fell_back = false;
      L[i] = correction.inverse(B, fell_back);
    }
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(x.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
}  // namespace

BENCHMARK(BM_NeighbourBuild)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PairRefresh)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_KernelCorrection)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
