// SPDX-License-Identifier: MIT
// rime.integrate: model options, time-step bounds and the solver (the paper's predictor-corrector, or Verlet for peer comparisons).
export module rime.integrate;
export import :options;
export import :solver;
export import :heat_steps;
export import :flow_steps;
