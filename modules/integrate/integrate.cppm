// SPDX-License-Identifier: MIT
// rime.integrate: model options, time-step bounds and the solver (the paper's predictor-corrector, or Verlet for peer comparisons).
export module rime.integrate;
export import :options;
export import :scheme;
export import :solver;
export import :sweeps;
export import :heat_steps;
export import :flow_steps;
export import :setup;

// Compiled once, in solver_2d.cpp and solver_3d.cpp: an importer does not instantiate the sweeps again (the rates
// sweep has the 8 term lists of AnyRatesSweep times 3 pair sources).
extern template class rime::Solver<2>;
extern template class rime::Solver<3>;
