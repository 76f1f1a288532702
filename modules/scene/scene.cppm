// SPDX-License-Identifier: MIT
// rime.scene: a Case is a plain value (bodies, materials, model options, resolution), checked by
// validate; rime.integrate's make_setup samples it on the lattice for a solver.
module;
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <variant>
#include <vector>
export module rime.scene;
export import rime.geometry;
export import rime.particles;
export import rime.model;

export namespace rime {

enum class Thermal : std::uint8_t {
  free,            // enthalpy evolves
  held,            // temperature held at its initial value (isothermal wall)
  far_layer_held,  // evolves, except the bottom layer of the body (conducting wall)
};

template <int D> struct Body {
  std::variant<Ball<D>, Box<D>> shape;
  Kind kind = Kind::fluid;
  std::uint8_t material = 0;          // index into Case::materials
  Vec<D> velocity = Vec<D>::Zero();   // m/s
  double temperature = 20.0;          // C
  Thermal thermal = Thermal::free;
  bool hydrostatic = false;           // start liquid at rho_0 (1 + g (top - z)/c^2) instead of rho_0
  std::function<Vec<D>(const Vec<D>&)> velocity_field{};  // if set, the initial velocity at x
};

// Where the observers look: the droplet's symmetry axis, radius and the wall's top face.
template <int D> struct Reference {
  Vec<D> axis = Vec<D>::Zero();
  double droplet_radius = 0.0;  // m
  double wall_top = 0.0;        // m
  double impact_speed = 0.0;    // m/s
};

template <int D> struct Case {
  std::string name = "case";
  double dx = 0.0;                           // lattice spacing, m
  std::vector<Material> materials{water()};  // entry 0 is the liquid
  std::vector<Body<D>> bodies;
  double sigma = 0.072;                      // N/m
  double contact_angle_deg = 90.0;
  double gravity = standard_gravity;         // m/s^2, along -up
  double sound_speed = 0.0;                  // m/s; 0: the default rule (default_sound_speed)
  ModelOptions model{};
  Reference<D> reference{};
  Vec<D> period = Vec<D>::Zero();            // > 0: periodic axis of that length, m
  Vec<D> origin = Vec<D>::Zero();            // where the periodic interval starts, m
};

// Phase speed sqrt(sigma k / rho) of the shortest capillary wave the particles carry (wavelength 2 dx,
// k = pi/dx). It exceeds the drop-scale speed sqrt(sigma/(rho R)) by sqrt(pi R/dx), so on fine lattices
// it outruns 10 sqrt(sigma/(rho R)) (at R/dx = 40: 3.0 against 2.7 m/s).
inline double shortest_capillary_wave_speed(double sigma, double rho, double dx) { return std::sqrt(pi * sigma / (rho * dx)); }

// Default sound speed: 10 x the largest of the body speeds, the capillary speed sqrt(sigma/(rho L))
// and the free-fall speed sqrt(2 g H), so density varies by about (U/c)^2 = 1 % (eq. 7); and at least
// twice the shortest capillary wave's speed. Below that a drop at rest gains kinetic energy and sheds
// particles (2-D Laplace drop, R/dx = 40, c = 2.7 m/s: a particle leaves at 8 ms; at 6.0 m/s the
// largest speed over four capillary times is 0.05 m/s).
template <int D> double default_sound_speed(const Case<D>& c) {
  const double rho = c.materials.at(0).rho;
  double u = 0.0, lo = std::numeric_limits<double>::max(), hi = -lo, size = lo;
  for (const auto& b : c.bodies) {
    if (b.kind != Kind::fluid) continue;
    u = std::max(u, b.velocity.norm());
    std::visit([&](const auto& s) {
      using S = std::decay_t<decltype(s)>;
      if constexpr (std::is_same_v<S, Ball<D>>) {
        lo = std::min(lo, s.centre[D - 1] - s.radius); hi = std::max(hi, s.centre[D - 1] + s.radius);
        size = std::min(size, s.radius);
      } else {
        lo = std::min(lo, s.lo[D - 1]); hi = std::max(hi, s.hi[D - 1]);
        size = std::min(size, 0.5 * (s.hi - s.lo).minCoeff());
      }
    }, b.shape);
  }
  if (c.sigma > 0.0 && size < std::numeric_limits<double>::max()) u = std::max(u, std::sqrt(c.sigma / (rho * size)));
  if (c.gravity > 0.0 && hi > lo) u = std::max(u, std::sqrt(2.0 * c.gravity * (hi - lo)));
  if (!(u > 0.0)) throw InputError("sound speed: the case has no motion, surface tension or gravity to set it; give sound_speed");
  return std::max(10.0 * u, 2.0 * shortest_capillary_wave_speed(c.sigma, rho, c.dx));
}

// The sound speed a run takes: the case's, or the default rule's where the case leaves it 0.
template <int D> double sound_speed_of(const Case<D>& c) { return c.sound_speed > 0.0 ? c.sound_speed : default_sound_speed(c); }

template <int D> void validate(const Case<D>& c) {
  require(c.dx > 0.0 && std::isfinite(c.dx), "dx", c.dx, "> 0 m");
  require(c.sigma >= 0.0 && std::isfinite(c.sigma), "sigma", c.sigma, ">= 0 N/m");
  require(c.contact_angle_deg > 0.0 && c.contact_angle_deg < 180.0, "contact_angle", c.contact_angle_deg, "(0, 180) degrees");
  require(c.gravity >= 0.0 && std::isfinite(c.gravity), "gravity", c.gravity, ">= 0 m/s^2");
  require(c.sound_speed >= 0.0 && std::isfinite(c.sound_speed), "sound_speed", c.sound_speed, ">= 0 m/s (0: default rule)");
  require(c.model.h_over_dx >= 1.0 && c.model.h_over_dx <= 2.0, "h_over_dx", c.model.h_over_dx, "[1, 2]");
  require(c.model.artificial_viscosity >= 0.0 && c.model.artificial_viscosity <= 1.0, "artificial_viscosity", c.model.artificial_viscosity,
          "[0, 1]");
  require(c.model.delta >= 0.0 && c.model.delta <= 1.0, "delta", c.model.delta, "[0, 1]");
  require(c.model.beta_xsph >= 0.0 && c.model.beta_xsph <= 0.5, "beta_xsph", c.model.beta_xsph, "[0, 0.5]");
  require(c.model.particle_shifting >= 0.0 && c.model.particle_shifting <= 6.0, "particle_shifting", c.model.particle_shifting, "[0, 6]");
  require(c.model.particle_shifting == 0.0 || c.model.artificial_stress == 0.0, "artificial_stress", c.model.artificial_stress,
          "0 where particle_shifting is on (one remedy for the clustering at a time)");
  require(c.model.dt_fixed >= 0.0, "dt_fixed", c.model.dt_fixed, ">= 0 s");
  if (c.materials.empty() || c.materials.size() > 255) throw InputError("materials: need 1 to 255 materials");
  if (c.bodies.empty()) throw InputError("bodies: the case has no bodies");
  for (const auto& b : c.bodies) {
    if (b.material >= c.materials.size())
      throw InputError("body material index " + std::to_string(b.material) + " has no material");
    require(std::isfinite(b.temperature) && b.temperature > -273.15, "body temperature", b.temperature, "> -273.15 C");
  }
}

}  // namespace rime
