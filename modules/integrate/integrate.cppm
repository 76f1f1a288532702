// SPDX-License-Identifier: MIT
// rime.integrate: model options, time-step bounds and the predictor-corrector solver.
export module rime.integrate;
export import :options;
export import :solver;
export import :heat_steps;
