// SPDX-License-Identifier: MIT
// rime.cases:parameters: the one table of the droplet parameters' allowed values, which the case file,
// the command line and droplet_on_wall check against.
module;
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
export module rime.cases:parameters;
import :impact;

export namespace rime {

// The ends of a parameter's allowed range [lo, hi]: closed, open, or open at one end.
enum class Ends { closed, open, open_closed, closed_open };

// One droplet parameter's allowed values, by its case-file name: the one table that the case file, the
// command line and droplet_on_wall check against. `of` reads it from a DropletImpact; a dimensionless
// input (surface.weber) has none and names the parameter it `sets` instead. With or_zero, 0 is allowed
// too, and `note` says what it means.
enum ParameterFlags { real_number = 0, whole_number = 1, or_zero = 2 };
struct ParameterRange {
  std::string_view name, label;
  double lo, hi;
  Ends ends;
  std::string_view unit;
  double (*of)(const DropletImpact&);
  std::string_view note = "";
  int flags = real_number;
  std::string_view sets = "";
  constexpr bool lo_open() const { return ends == Ends::open || ends == Ends::open_closed; }
  constexpr bool hi_open() const { return ends == Ends::open || ends == Ends::closed_open; }
  bool allows(double v) const {
    const bool in = std::isfinite(v) && (lo_open() ? v > lo : v >= lo) && (hi_open() ? v < hi : v <= hi);
    return in || ((flags & or_zero) && v == 0.0);
  }
};

namespace detail {
using In = const DropletImpact&;
}
inline constexpr ParameterRange parameter_ranges[] = {
    {"droplet.radius", "droplet radius", 0.0, 0.01, Ends::open_closed, "m", [](detail::In d) { return d.radius; }},
    {"droplet.speed", "impact speed", 0.0, 50.0, Ends::closed_open, "m/s", [](detail::In d) { return d.speed; }},
    {"droplet.temperature", "droplet temperature", 0.5, 100.0, Ends::closed_open, "C",
     [](detail::In d) { return d.droplet_temperature; }},
    {"droplet.viscosity", "viscosity", 0.0, 10.0, Ends::open_closed, "Pa s", [](detail::In d) { return d.viscosity; }},
    {"droplet.density", "liquid density", 100.0, 25000.0, Ends::closed, "kg/m^3", [](detail::In d) { return d.density; }},
    {"droplet.conductivity", "liquid conductivity", 0.0, 1000.0, Ends::open_closed, "W/(m K)", [](detail::In d) { return d.conductivity; }},
    {"droplet.heat_capacity", "liquid heat capacity", 100.0, 20000.0, Ends::closed, "J/(kg K)",
     [](detail::In d) { return d.heat_capacity; }},
    {"droplet.latent_heat", "latent heat of fusion", 0.0, 5e6, Ends::open_closed, "J/kg", [](detail::In d) { return d.latent_heat; }},
    // the static bounds of the two temperatures hold for water; droplet_on_wall holds them to this one
    {"droplet.melting_point", "melting point", -100.0, 99.0, Ends::closed, "C", [](detail::In d) { return d.melting_point; }},
    {"droplet.reynolds", "Reynolds number rho v D / mu", 0.0, 1e6, Ends::open, "", nullptr, "", real_number, "droplet.viscosity"},
    {"wall.temperature", "wall temperature", -150.0, 0.0, Ends::closed_open, "C", [](detail::In d) { return d.wall_temperature; }},
    {"wall.density", "wall density", 100.0, 25000.0, Ends::closed, "kg/m^3", [](detail::In d) { return d.wall_density; }},
    {"wall.heat_capacity", "wall heat capacity", 50.0, 10000.0, Ends::closed, "J/(kg K)",
     [](detail::In d) { return d.wall_heat_capacity; }},
    {"wall.conductivity", "wall conductivity", 0.0, 5000.0, Ends::open_closed, "W/(m K)", [](detail::In d) { return d.wall_conductivity; }},
    {"wall.width", "wall width", 2.0, 100.0, Ends::closed, "droplet radii", [](detail::In d) { return d.wall_width; }, "0: the default",
     or_zero},
    {"wall.layers", "wall layers", 1.0, 100.0, Ends::closed, "", [](detail::In d) { return double(d.wall_layers); },
     "0: from wall.thickness, else enough for a full kernel support", whole_number | or_zero},
    {"wall.thickness", "wall thickness", 0.0, 0.1, Ends::open_closed, "m", [](detail::In d) { return d.wall_thickness; },
     "0: from wall.layers", or_zero},
    {"surface.sigma", "surface tension", 0.0, 1.0, Ends::closed, "N/m", [](detail::In d) { return d.sigma; }, "0: none"},
    {"surface.weber", "Weber number rho v^2 D / sigma", 0.0, 1e5, Ends::open, "", nullptr, "", real_number, "surface.sigma"},
    {"surface.contact_angle", "contact angle", 0.0, 180.0, Ends::open, "degrees", [](detail::In d) { return d.contact_angle_deg; }},
    {"ice.alpha0", "ice correction alpha_0", 0.0, 10.0, Ends::open_closed, "", [](detail::In d) { return d.ice.alpha0; }},
    {"ice.influence", "ice correction influence factor X", 0.0, 1.0, Ends::closed, "", [](detail::In d) { return d.ice.X; }},
    {"numerics.resolution", "droplet radius in spacings, R/dx", 4.0, 400.0, Ends::closed, "",
     [](detail::In d) { return double(d.cells); }, "", whole_number},
    {"numerics.sound_speed", "sound speed", 0.0, 1e4, Ends::closed, "m/s", [](detail::In d) { return d.sound_speed; },
     "0: the default rule"},
    {"numerics.gap", "gap", 0.0, 100.0, Ends::closed, "dx", [](detail::In d) { return d.gap; }},
    {"numerics.artificial_viscosity", "artificial viscosity alpha", 0.0, 1.0, Ends::open_closed, "",
     [](detail::In d) { return d.artificial_viscosity; }, "0 blows up at impact"},
    {"numerics.artificial_viscosity_resolution", "R/dx of the artificial viscosity", 0.0, 400.0, Ends::closed, "",
     [](detail::In d) { return double(d.artificial_viscosity_cells); }, "0: alpha at every resolution", whole_number},
    // 1.0 was unstable at R/dx = 20 (2 m/s); 0.5 prevents the impact's clusters
    {"numerics.artificial_stress", "artificial stress epsilon", 0.0, 0.8, Ends::closed, "",
     [](detail::In d) { return d.artificial_stress; }},
    {"numerics.particle_shifting", "particle shifting A", 0.0, 6.0, Ends::closed, "", [](detail::In d) { return d.particle_shifting; }},
    {"numerics.particle_shifting_resolution", "R/dx of the particle shifting", 4.0, 400.0, Ends::closed, "",
     [](detail::In d) { return double(d.particle_shifting_cells); }, "0: A at every resolution", whole_number | or_zero},
    {"numerics.band_ramp", "surface band ramp", 0.0, 0.5, Ends::closed, "", [](detail::In d) { return d.band_ramp; },
     "0: eq. 21's switch"},
    {"run.sweep_speed", "sweep speed", 0.0, 50.0, Ends::closed_open, "m/s", [](detail::In d) { return d.sweep_speed; }, "0: no sweep"},
};

// The table's entry for `name`, nullptr if it has none.
constexpr const ParameterRange* parameter_range(std::string_view name) {
  for (const auto& p : parameter_ranges)
    if (p.name == name) return &p;
  return nullptr;
}
// The parameter an input sets: itself, or for a dimensionless input the one it sets (surface.weber: surface.sigma).
constexpr std::string_view parameter_set_by(std::string_view input) {
  const ParameterRange* p = parameter_range(input);
  return p && !p->sets.empty() ? p->sets : input;
}

namespace detail {
inline std::string number_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}
inline const ParameterRange& range_of(std::string_view name) {
  const ParameterRange* p = parameter_range(name);
  if (!p) throw std::logic_error("no range for the parameter " + std::string(name));
  return *p;
}
}  // namespace detail

// "[0, 50) m/s", "[1, 100] or 0 (0: enough for a full kernel support)": the allowed values in words.
inline std::string range_text(std::string_view name) {
  const ParameterRange& p = detail::range_of(name);
  std::string s = (p.lo_open() ? "(" : "[") + detail::number_text(p.lo) + ", " + detail::number_text(p.hi) + (p.hi_open() ? ")" : "]");
  if (!p.unit.empty()) s += " " + std::string(p.unit);
  if (p.flags & or_zero) s += " or 0";
  if (!p.note.empty()) s += " (" + std::string(p.note) + ")";
  return s;
}

// What is wrong with `value` for the parameter `name`, naming both and the allowed range; empty if nothing.
inline std::string parameter_problem(std::string_view name, double value) {
  const ParameterRange& p = detail::range_of(name);
  const std::string named = std::string(name) + " = " + std::to_string(value);
  if (!p.allows(value))
    return named + " is out of range for the " + std::string(p.label) + " (allowed: " + range_text(name) + ")";
  if ((p.flags & whole_number) && value != std::floor(value))
    return named + " must be a whole number (the " + std::string(p.label) + ")";
  return {};
}
// Throws InputError where `value` is not allowed for the parameter `name`.
inline void check_parameter(std::string_view name, double value) {
  if (const std::string problem = parameter_problem(name, value); !problem.empty()) throw InputError(problem);
}

// The droplet time R_d / U, s (U floored at 0.1 m/s, so a drop set down at rest still has one).
inline double droplet_time(const DropletImpact& d) { return d.radius / std::max(d.speed, 0.1); }

// The surface tension that gives d the Weber number We = rho v^2 D / sigma (d's liquid, speed and D), N/m.
inline double sigma_for_weber(const DropletImpact& d, double weber) {
  check_parameter("surface.weber", weber);
  return d.density * d.speed * d.speed * 2.0 * d.radius / weber;
}
// The viscosity that gives d the Reynolds number Re = rho v D / mu (d's liquid, speed and D), Pa s.
inline double viscosity_for_reynolds(const DropletImpact& d, double reynolds) {
  check_parameter("droplet.reynolds", reynolds);
  return d.density * d.speed * 2.0 * d.radius / reynolds;
}

// The dimensionless numbers of an impact, SI, with D = 2 R_d, U the impact speed, rho, mu, c_l, L the
// liquid's and c_s its solid's heat capacity, T_m its melting point and T_w the wall's initial temperature:
//   We = rho U^2 D / sigma   (inertia / surface tension)
//   Re = rho U D / mu        (inertia / viscosity)
//   Oh = mu / sqrt(rho sigma D) = sqrt(We) / Re   (viscosity / inertia and surface tension together)
//   Ste = c_s (T_m - T_w) / L   (the sensible heat the wall can draw from the ice / the latent heat)
// A drop at rest has We = Re = 0; without surface tension We and Oh are infinite.
struct ImpactNumbers {
  double weber, reynolds, ohnesorge, stefan;
};
inline ImpactNumbers impact_numbers(const DropletImpact& d) {
  const double D = 2.0 * d.radius, ice_heat_capacity = liquid_of(d).curve.c_s;
  return {d.density * d.speed * d.speed * D / d.sigma, d.density * d.speed * D / d.viscosity,
          d.viscosity / std::sqrt(d.density * d.sigma * D), ice_heat_capacity * (d.melting_point - d.wall_temperature) / d.latent_heat};
}

}  // namespace rime
