// SPDX-License-Identifier: MIT
// rime.integrate:options: the model options (rime.model), the time-step bounds and the step timers.
module;
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>
export module rime.integrate:options;
export import rime.model;

export namespace rime {

// Per-particle rates of the integrated variables, from the last rates sweep.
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


// Wall time spent in each part of the steps so far, s: the performance summary at the end of a run.
struct StepTimes {
  // normal_sweep: the normals and, with surface tension, the curvature sweep
  double neighbours = 0.0, wall_sweep = 0.0, colour_sweep = 0.0, normal_sweep = 0.0, rates_sweep = 0.0, update = 0.0,
         heat_solve = 0.0;
  double total() const { return neighbours + wall_sweep + colour_sweep + normal_sweep + rates_sweep + update + heat_solve; }
};

// Adds the wall time of its scope to a StepTimes entry.
class Stopwatch {
public:
  explicit Stopwatch(double& into) : into_(into), start_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { into_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

private:
  double& into_;
  std::chrono::steady_clock::time_point start_;
};

struct TimeStepBounds {
  double acoustic = std::numeric_limits<double>::infinity(), force = acoustic, viscous = acoustic,
         surface = acoustic, heat = acoustic;
  double min() const { return std::min({acoustic, force, viscous, surface, heat}); }
};

}  // namespace rime
