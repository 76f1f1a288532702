// SPDX-License-Identifier: MIT
// rime.integrate:heat_steps: the heat stage's steps (explicit midpoint and backward Euler) and undoing
// a step, with the particles at rest.
module;
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <vector>
export module rime.integrate:heat_steps;
import :options;
import :solver;
import rime.fluid;
import rime.thermal;

namespace rime {

template <int D> void Solver<D>::undo_step() {
  if (n_ == 0 || kind0_.size() != P_.size()) return;
  if (last_step_flow_) { P_.x = x0_; P_.v = v0_; P_.rho = rho0_; }
  v_previous_.clear();  // the leapfrog's older chain is gone: the next Verlet step is a first-order one
  rho_previous_.clear();
  P_.e = e0_;
  P_.kind = kind0_;
  t_ -= dt_;
  --n_;
  thermo_update();
  pairs_fresh_ = false;
  evaluate(last_step_flow_);
}

template <int D> void Solver<D>::step_heat_only(double t_stop) {
  choose_dt(S_.options.dt_fixed > 0.0 ? S_.options.dt_fixed : bounds_.heat, t_stop);
  e0_ = P_.e; kind0_ = P_.kind;
  last_step_flow_ = false;
  advance(0.5 * dt_, false);
  thermo_update();
  evaluate(false);
  advance(dt_, false);
  heat_to_held_ += dt_ * heat_rate_to_held_;
  thermo_update();
  freeze_solidified(P_);
  finish_time_step(t_stop);
  evaluate(false);
}

template <int D> void Solver<D>::step_heat_implicit(const ImplicitHeatOptions& o, double t_stop) {
  if (!S_.options.heat) return step_heat_only(t_stop);
  if (dt_heat_ <= 0.0) dt_heat_ = bounds_.heat;
  e0_ = P_.e; kind0_ = P_.kind;
  last_step_flow_ = false;
  const std::vector<double> T0 = P_.T, phi0 = P_.phi;
  const bool harmonic = S_.options.interface == InterfaceConductance::harmonic;
  for (int attempt = 0;; ++attempt) {
    const double dt = std::min({dt_heat_, o.max_dt, t_stop - t_});
    const auto started = std::chrono::steady_clock::now();
    const auto mushy = S_.options.mushy_conductivity;
    solve_ = harmonic ? backward_euler_enthalpy<D, HarmonicInterface>(P_, pairs_, S_.materials, lambda_ice_, S_.constants.h, dt, e0_,
                                                                      lambda_, mushy, o, heat_pattern_)
                      : backward_euler_enthalpy<D, ArithmeticInterface>(P_, pairs_, S_.materials, lambda_ice_, S_.constants.h, dt, e0_,
                                                                        lambda_, mushy, o, heat_pattern_);
    times_.heat_solve += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    double dphi = 0.0, dT = 0.0;
    for (std::size_t i = 0; i < P_.size(); ++i) {
      dphi = std::max(dphi, std::abs(P_.phi[i] - phi0[i]));
      dT = std::max(dT, std::abs(P_.T[i] - T0[i]));
    }
    if (!solve_.converged || !(dphi <= 2.0 * o.max_dphi && dT <= 2.0 * o.max_dT)) {
      P_.e = e0_;
      thermo_update();
      dt_heat_ = 0.5 * dt;
      if (attempt == 40)
        throw InstabilityError("implicit heat stage: no step down to " + std::to_string(dt) + " s converges (step " +
                               std::to_string(n_) + ", t = " + std::to_string(t_) + " s)");
      continue;
    }
    // The conservative update: the implicit temperatures drive the antisymmetric pair fluxes, so
    // total energy is conserved to round-off whatever the Newton residual.
    evaluate(false);
    for_each_particle_light(P_.size(), [&](std::size_t i) { if (!P_.T_held[i]) P_.e[i] = e0_[i] + dt * rates_.de[i]; });
    heat_to_held_ += dt * heat_rate_to_held_;
    thermo_update();
    freeze_solidified(P_);
    dt_ = dt;
    finish_time_step(t_stop);
    // no evaluate here: the next step's rates come from its own solve, so rates_ keep the fluxes
    // this step used
    const double grow = std::min(o.max_dphi / std::max(dphi, 1e-300), o.max_dT / std::max(dT, 1e-300));
    dt_heat_ = dt * std::clamp(0.9 * grow, 0.5, 2.0);
    return;
  }
}

}  // namespace rime
