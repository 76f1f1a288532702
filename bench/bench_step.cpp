// SPDX-License-Identifier: MIT
// One full flow step (two force evaluations) of a 2-D dam break in two configurations: the paper's
// (Gaussian, h = 1.3 dx, kernel correction) and one matched to DualSPHysics' 2-D dam-break example
// (Wendland C2, h = sqrt(2) dx, alpha = 0.02, delta = 0.1, no correction, no surface tension, no laminar
// viscosity, no heat) and its speed of sound, 20 sqrt(g H) with H the 2 m column (coefsound = 20 and
// speedsystem = sqrt(g hswl) in its case file: 88.6 m/s; rime's own rule would give 62.6 m/s and a
// 1.4x longer step). rime keeps its own scheme: a linear equation of state, predictor-corrector with
// two force evaluations a step at CFL 0.25, Adami wall pressure with the repulsive force (the peer: Tait,
// Verlet with one evaluation at CFL 0.2, dynamic boundary particles).
// Column 1 m x 2 m in a 4 m tank; N is set through the spacing. Counter: particle-steps per second.
#include <benchmark/benchmark.h>
#include <cmath>
#include <fstream>
#include <unistd.h>
#include <algorithm>
#include <cstdint>
#include <memory>
#include <numeric>
#include <random>
#include <vector>
import rime;

using namespace rime;

namespace {
Case<2> dam_break(long target_particles, bool peer) {
  Case<2> c;
  c.name = "dambreak";
  c.dx = std::sqrt(2.0 / static_cast<double>(target_particles));  // the 1 m x 2 m column holds ~N particles
  c.sigma = 0.0;
  c.model.heat = false;
  if (peer) {
    c.model.kernel = KernelType::wendland_c2;
    c.model.h_over_dx = std::sqrt(2.0);
    c.model.alpha_pi = 0.02;
    c.model.kernel_correction = false;
    c.materials[0].mu = 0.0;  // the peer's example has artificial viscosity only (ViscoTreatment 1)
    c.sound_speed = 20.0 * std::sqrt(9.81 * 2.0);
  }
  const double dx = c.dx;
  const int L = peer ? 2 : wall_layers(Gaussian<2>{c.model.h_over_dx * dx}.support(), dx);
  const double t = L * dx, W = std::round(4.0 / dx) * dx, H = std::round(2.0 / dx) * dx, a = std::round(1.0 / dx) * dx;
  c.bodies.push_back({Box<2>{Vec<2>(0, 0), Vec<2>(a, H)}, Kind::fluid});
  c.bodies.back().hydrostatic = true;
  c.bodies.push_back({Box<2>{Vec<2>(-t, -t), Vec<2>(W + t, 0)}, Kind::wall});
  c.bodies.push_back({Box<2>{Vec<2>(-t, 0), Vec<2>(0, H)}, Kind::wall});
  c.bodies.push_back({Box<2>{Vec<2>(W, 0), Vec<2>(W + t, H)}, Kind::wall});
  return c;
}

// Resident memory of this process now, bytes (Linux /proc/self/statm).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  double pages = 0.0, resident = 0.0;
  statm >> pages >> resident;
  return resident * static_cast<double>(sysconf(_SC_PAGESIZE));
}

void BM_FlowStep(benchmark::State& state) {
  const bool peer = state.range(1) != 0;
  const double before = resident_bytes();
  auto solver = std::make_unique<Solver<2>>(make_setup(dam_break(state.range(0), peer)));
  solver->step();  // every buffer allocated
  const double memory = resident_bytes() - before;
  for (auto _ : state) solver->step();
  const double n = static_cast<double>(solver->particles().size());
  state.counters["particles"] = n;
  state.counters["bytes_per_particle"] = memory / n;
  state.counters["particle_steps_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["dt"] = solver->dt();
  state.SetLabel(peer ? "peer-matched (Wendland C2)" : "paper (Gaussian + correction)");
}

// The peer-matched dam break at 42k particles from rest to t = 0.111 s, once: wall time to a physical
// time, the figure that compares schemes with different time steps (the peer: 0.60 s per simulated ms
// from its 76 steps/s at a dt of about 22 us).
void BM_PeerToTime(benchmark::State& state) {
  for (auto _ : state) {
    Solver<2> solver(make_setup(dam_break(42000, true)));
    while (solver.time() < 0.111) solver.step();
    state.counters["steps"] = static_cast<double>(solver.steps());
    state.counters["particles"] = static_cast<double>(solver.particles().size());
  }
}

// The paper's configuration with the particles stored in random order, as a long run's set-up order
// ends up once the liquid has moved: range(1) = 1 reorders them by cell (the default), 0 never does.
void BM_FlowStepScattered(benchmark::State& state) {
  SolverSetup<2> setup = make_setup(dam_break(state.range(0), false));
  std::vector<std::uint32_t> order(setup.particles.size());
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  setup.particles.permute(order);
  setup.options.reorder_every = state.range(1) != 0 ? ModelOptions{}.reorder_every : 0;
  auto solver = std::make_unique<Solver<2>>(std::move(setup));
  solver->step();  // the first step reorders
  for (auto _ : state) solver->step();
  const double n = static_cast<double>(solver->particles().size());
  state.counters["particle_steps_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(state.range(1) != 0 ? "scattered, reordered by cell" : "scattered, never reordered");
}
}  // namespace

BENCHMARK(BM_PeerToTime)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

BENCHMARK(BM_FlowStepScattered)->Args({100000, 0})->Args({100000, 1})->Args({1000000, 0})->Args({1000000, 1})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// peer-matched at the peer's three sizes; the paper's configuration from 1e4 to 1e6 for the scaling
BENCHMARK(BM_FlowStep)->Args({11000, 1})->Args({42000, 1})->Args({166000, 1})
    ->Args({10000, 0})->Args({42000, 0})->Args({100000, 0})->Args({1000000, 0})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
