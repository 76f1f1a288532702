// SPDX-License-Identifier: MIT
// rime.integrate:setup: a Case (rime.scene) sampled on its lattice, checked, as a solver's set-up.
module;
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <variant>
#include <vector>
export module rime.integrate:setup;
import :solver;
import rime.scene;
import rime.fluid;

export namespace rime {

template <int D> SolverSetup<D> make_setup(const Case<D>& c) {
  validate(c);
  const Material& liquid = c.materials[0];
  SolverSetup<D> s;
  s.materials = c.materials;
  s.options = c.model;
  s.contact_angle_deg = c.contact_angle_deg;
  s.impact_speed = c.reference.impact_speed;
  s.period = c.period;
  s.origin = c.origin;
  const double h = c.model.h_over_dx * c.dx;
  s.constants = {h, c.dx, sound_speed_of(c), liquid.rho, liquid.mu,
                 c.sigma, up<D>() * -c.gravity};
  const double V0 = std::pow(c.dx, D);
  for (const auto& b : c.bodies) {
    const Material& mat = c.materials[b.material];
    const auto points = std::visit([&](const auto& shape) { return sample(shape, c.dx); }, b.shape);
    if (points.empty()) throw InputError("a body of case '" + c.name + "' holds no particle at dx = " + std::to_string(c.dx));
    // a droplet's particles share rho * (its exact area or volume), so its mass is exact
    const double V = b.kind == Kind::fluid && std::holds_alternative<Ball<D>>(b.shape)
                         ? measure(std::get<Ball<D>>(b.shape)) / static_cast<double>(points.size()) : V0;
    double bottom = std::numeric_limits<double>::max();
    for (const auto& x : points) bottom = std::min(bottom, x[D - 1]);
    const double e = mat.curve.enthalpy(b.temperature);
    double top = -std::numeric_limits<double>::max();
    for (const auto& x : points) top = std::max(top, x[D - 1] + 0.5 * c.dx);
    const double c0 = s.constants.c0;
    for (const auto& x : points) {
      const double rho = b.hydrostatic ? liquid.rho * (1.0 + c.gravity * (top - x[D - 1]) / (c0 * c0)) : liquid.rho;
      const bool held = b.thermal == Thermal::held || (b.thermal == Thermal::far_layer_held && x[D - 1] < bottom + 0.5 * c.dx);
      const double m = liquid.rho * V;
      const Vec<D> v = b.kind != Kind::fluid ? Vec<D>::Zero() : b.velocity_field ? b.velocity_field(x) : b.velocity;
      s.particles.add(b.kind, x, v, m,
                      b.kind == Kind::fluid ? m : mat.rho * V, rho, e, b.material, held);
      s.particles.T.back() = b.temperature;
    }
    if (b.kind == Kind::wall) s.wall_conductivity = mat.lambda_s;
  }
  return s;
}

}  // namespace rime
