// SPDX-License-Identifier: MIT
// rime.integrate:verlet: Integrator::verlet, one force evaluation a step (Monaghan 1989, as DualSPHysics
// steps it), for comparing with that peer; the paper's scheme is the predictor-corrector of :solver.
module;
#include <cmath>
#include <cstddef>
#include <vector>
export module rime.integrate:verlet;
import :options;
import :solver;
import rime.fluid;
import rime.thermal;

namespace rime {

// x^{n+1} = x^n + dt (v^n + xsph^n) + dt^2/2 a^n, v^{n+1} = v^{n-1} + 2 dt a^n, rho^{n+1} = rho^{n-1} + 2 dt drho^n;
// on the first step, after an undo and every verlet_euler_every steps, v and rho step from q^n with dt
// instead, which joins the leapfrog's two chains. The enthalpy takes the forward Euler step
// e^{n+1} = e^n + dt de^n, so its pairwise fluxes still cancel and the heat booked to held particles is exact.
template <int D> void Solver<D>::step_verlet() {
  if (S_.options.reorder_every > 0 && n_ >= next_reorder_) reorder_by_cell();
  dt_ = S_.options.dt_fixed > 0.0 ? S_.options.dt_fixed : bounds_.min();
  const std::size_t N = P_.size();
  const long every = S_.options.verlet_euler_every;
  const bool euler = v_previous_.size() != N || (every > 0 && n_ % every == 0);
  x0_ = P_.x; v0_ = P_.v; rho0_ = P_.rho; e0_ = P_.e; kind0_ = P_.kind;
  v_previous_.resize(N); rho_previous_.resize(N);
  last_step_flow_ = true;
  {
    const Stopwatch watch(times_.update);
    const double dt = dt_, dt_chain = euler ? dt_ : 2.0 * dt_;
    const bool heat = S_.options.heat;
    for_each_particle(N, [&](std::size_t i) {
      if (P_.kind[i] == Kind::fluid) {
        P_.x[i] = x0_[i] + rates_.dx[i] * dt + rates_.dv[i] * (0.5 * dt * dt);
        wrap_periodic(P_.x[i]);
        P_.v[i] = (euler ? v0_[i] : v_previous_[i]) + rates_.dv[i] * dt_chain;
        P_.rho[i] = (euler ? rho0_[i] : rho_previous_[i]) + rates_.drho[i] * dt_chain;
      }
      v_previous_[i] = v0_[i];
      rho_previous_[i] = rho0_[i];
      if (heat && !P_.T_held[i]) P_.e[i] = e0_[i] + dt * rates_.de[i];
    });
  }
  heat_to_held_ += dt_ * heat_rate_to_held_;
  thermo_update();
  freeze_solidified(P_);
  t_ += dt_;
  ++n_;
  evaluate(true);
}

}  // namespace rime
