// SPDX-License-Identifier: MIT
// rime.cases:impact: a droplet-on-a-cold-wall case as its parameters, each under its case-file name.
module;
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
export module rime.cases:impact;
export import rime.scene;
export import rime.particles;

export namespace rime {

enum class WallModel { isothermal, conducting };

struct DropletImpact {
  double radius = 1.3e-3;           // R_d, m
  double speed = 2.0;               // impact speed, m/s
  double droplet_temperature = 20.0;  // C
  // The liquid, [droplet] density ... melting_point (water() by default; its mushy range is melting_point
  // +- 0.5 C). The frozen liquid keeps water's ice conductivity and heat capacity.
  double density = water().rho;                // kg/m^3, also rho_0 of eq. 7
  double conductivity = water().lambda_l;      // W/(m K), of the liquid
  double heat_capacity = water().curve.c_l;    // J/(kg K), of the liquid
  double latent_heat = water().curve.L;        // J/kg
  double melting_point = 0.0;                  // C
  // The wall: a material of wall_materials by name, whose properties the three fields after it take
  // (set_wall_material); a case file's [wall] density, heat_capacity or conductivity replace them.
  std::string wall_material = "aluminium";
  double wall_density = wall_material_named("aluminium")->density;              // kg/m^3
  double wall_heat_capacity = wall_material_named("aluminium")->heat_capacity;  // J/(kg K)
  double wall_conductivity = wall_material_named("aluminium")->conductivity;    // W/(m K)
  double wall_temperature = -25.0;  // C
  WallModel wall_model = WallModel::isothermal;
  double contact_angle_deg = 60.0;  // the paper's Chen case
  double sigma = 0.072;             // N/m
  double viscosity = 1.0e-3;        // mu of the liquid, Pa s
  double sound_speed = 0.0;         // m/s; 0: the default rule (default_sound_speed)
  // m/s; the fastest impact of the speed sweep this run belongs to (0: none). The sound-speed rule takes
  // it for `speed` where larger, so every run of a sweep has one c and with it one artificial viscosity,
  // alpha h c / 8, as every impact of an experiment has water's viscosity (README, Model decisions).
  double sweep_speed = 0.0;
  int cells = 20;                   // R_d / dx
  // in R_d; 0: default_wall_width(D), 20 in 2-D (its lamellae spread past 6 R_d at 2 m/s), 9 in 3-D
  // (the correlations' largest D_max/D_0 at 2 m/s is 4.05, and a wider slab costs particles as width^2)
  double wall_width = 0.0;
  int wall_layers = 0;              // 0: from wall_thickness, else enough for a full kernel support
  // m; with wall_layers 0, the layers nearest this thickness at the case's spacing, and never fewer than a
  // full kernel support: a paper's wall keeps its thickness on every lattice. 0: the kernel support's layers
  double wall_thickness = 0.0;
  double gap = 1.0;                 // initial gap between droplet and wall, in dx (0: touching)
  double artificial_stress = 0.0;   // epsilon of Monaghan's artificial stress (ModelOptions), 0: the paper's model
  // A of ParticleShifting (ModelOptions); the default profile's 0.5 (settling), 0: the paper's model
  double particle_shifting = SettlingChoices{}.particle_shifting;
  // > 0: particle_shifting is A at R/dx = this, and A goes with R/dx from there, so that the shifting's
  // diffusivity A h |v| is the same at every resolution, as artificial_viscosity_cells holds alpha's
  int particle_shifting_cells = 0;
  ShiftingSpeed shifting_speed = SettlingChoices{}.shifting_speed;  // the speed that scales the shift (ModelOptions)
  // alpha of eq. 9 (ModelOptions::artificial_viscosity). Its viscosity alpha h c / 8 halves with each halving of
  // the spacing, so a resolution study at fixed alpha is one of a liquid growing less viscous (README).
  double artificial_viscosity = 0.1;
  // > 0: artificial_viscosity is alpha at R/dx = this, and alpha goes with R/dx from there, so that
  // alpha h c / 8 is the same at every resolution (0: alpha is artificial_viscosity at every R/dx)
  int artificial_viscosity_cells = 0;
  // false: the hold acts on finer lattices only, and a coarser one keeps artificial_viscosity (the
  // paper's studies: held at R/dx = 8, alpha 0.04, Hu's 1 m/s drop splashed to 6.06 R_d, past 2 m/s's 5.04)
  bool artificial_viscosity_held_coarser = true;
  SurfaceForce surface_force = SettlingChoices{}.surface_force;  // closure of eq. 22-23 (ModelOptions)
  // the surface band's weight rises over this past eq. 21's cut (ModelOptions, BandWeight); 0: the cut
  // is a switch
  double band_ramp = 0.0;
  DensityDiffusionForm density_diffusion = DensityDiffusionForm::molteni_colagrossi;  // eq. 17 or Antuono's
  // the profile applied (apply_profile), settling by default, whose choices the members above start with;
  // paper also sets eq. 18/21
  ModelProfile model = ModelProfile::settling;
  WallViscosity wall_viscosity = WallViscosity::approaching_only;  // eq. 9 against the wall (ModelOptions)
  bool heat = true;
  // eq. 31-33; the paper's studies turn it on (hu_case): its eq. 33, alpha ~ v^-0.99, is where the
  // paper's icing time gets its fall with impact speed. Off here, so a bare DropletImpact has ice of
  // the physical conductivity.
  IceConductivityCorrection ice{};
  // eq. 25-28's repulsion against ice as well as walls (ModelOptions::ice_repulsion); false: walls only
  bool ice_repulsion = true;
};

// A coefficient given at R/dx = held_cells, run at R/dx = cells: scaled by cells / held_cells where
// held_cells > 0, so that the coefficient times h is the same at every resolution; with coarser =
// false only where cells > held_cells.
constexpr double held_at(double coefficient, int cells, int held_cells, bool coarser = true) {
  return held_cells > 0 && (coarser || cells > held_cells) ? coefficient * cells / held_cells : coefficient;
}
// eq. 9's alpha and the particle shifting's A as d runs.
constexpr double artificial_viscosity_alpha(const DropletImpact& d) {
  return held_at(d.artificial_viscosity, d.cells, d.artificial_viscosity_cells, d.artificial_viscosity_held_coarser);
}
constexpr double particle_shifting_A(const DropletImpact& d) { return held_at(d.particle_shifting, d.cells, d.particle_shifting_cells); }
// eq. 9's term as a kinematic viscosity, alpha h c / 8 (m^2/s), c as run: what a resolution study holds or halves
template <int D> double artificial_viscosity_of(const Case<D>& c) {
  return c.model.artificial_viscosity * c.model.h_over_dx * c.dx * sound_speed_of(c) / 8.0;
}

constexpr double default_wall_width(int D) { return D == 3 ? 9.0 : 20.0; }

// The choices of profile p (rime.model) on d; the rest of d is kept. The paper's eq. 18/21 choices are
// made where the case is built (droplet_on_wall).
inline void apply_profile(DropletImpact& d, ModelProfile p) {
  d.model = p;
  if (p == ModelProfile::paper) {
    d.surface_force = SurfaceForce::shepard;
    d.band_ramp = 0.0;
    d.particle_shifting = 0.0;
    d.particle_shifting_cells = 0;
    d.artificial_stress = 0.0;
    d.artificial_viscosity = 0.1;
    d.artificial_viscosity_cells = 0;
    d.wall_viscosity = WallViscosity::approaching_only;
    d.density_diffusion = DensityDiffusionForm::molteni_colagrossi;
  } else if (p == ModelProfile::settling) {
    constexpr SettlingChoices s{};
    d.surface_force = s.surface_force;
    d.band_ramp = 0.0;
    d.particle_shifting = s.particle_shifting;
    d.shifting_speed = s.shifting_speed;
  } else {  // studies
    d.surface_force = SurfaceForce::shepard;
    d.band_ramp = 0.0;
    d.particle_shifting = 0.0;
    d.particle_shifting_cells = 0;
    d.shifting_speed = ShiftingSpeed::particle;
  }
}
// The profile of that name; nullopt for another.
inline std::optional<ModelProfile> profile_named(std::string_view name) {
  for (int k = 0; k < 3; ++k)
    if (name == profile_names[k]) return static_cast<ModelProfile>(k);
  return std::nullopt;
}

// The wall of wall_materials named `name`: its name and its three properties.
inline void set_wall_material(DropletImpact& d, std::string_view name) {
  const WallMaterial* m = wall_material_named(name);
  if (!m) throw InputError("wall.material = \"" + std::string(name) + "\" is not one of " + wall_material_names());
  d.wall_material = m->name;
  d.wall_density = m->density;
  d.wall_heat_capacity = m->heat_capacity;
  d.wall_conductivity = m->conductivity;
}
// The materials a case is made of: the wall as its fields say, and the liquid, water() with d's values.
inline Material wall_material_of(const DropletImpact& d) {
  return solid(d.wall_material, d.wall_density, d.wall_heat_capacity, d.wall_conductivity);
}
inline Material liquid_of(const DropletImpact& d) {
  Material m = water();
  m.rho = d.density;
  m.mu = d.viscosity;
  m.lambda_l = d.conductivity;
  m.curve.c_l = d.heat_capacity;
  m.curve.L = d.latent_heat;
  m.curve.T_s += d.melting_point;  // the mushy range moves with the melting point
  m.curve.T_l += d.melting_point;
  return m;
}

// One parameter of a droplet case under its case-file name ([section] key), its value as text.
struct CaseParameter {
  std::string name, value;
};

namespace detail {
inline std::string text_of(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}
inline std::string text_of(bool v) { return v ? "true" : "false"; }
}  // namespace detail

// Every parameter of d, in case-file order: what the run summary and run.h5 list as the resolved case.
// Two are not case-file keys: run.heat (false: --flow-only) and run.sweep_speed (a velocity sweep's
// fastest speed, which sets the sound speed of all its runs).
inline std::vector<CaseParameter> case_parameters(const DropletImpact& d) {
  using detail::text_of;
  const auto named = [](auto value, const char* a, const char* b) { return std::string(value ? a : b); };
  const char* forms[] = {"shepard", "consistent", "consistent_normal"};
  return {{"droplet.radius", text_of(d.radius)},
          {"droplet.speed", text_of(d.speed)},
          {"droplet.temperature", text_of(d.droplet_temperature)},
          {"droplet.viscosity", text_of(d.viscosity)},
          {"droplet.density", text_of(d.density)},
          {"droplet.conductivity", text_of(d.conductivity)},
          {"droplet.heat_capacity", text_of(d.heat_capacity)},
          {"droplet.latent_heat", text_of(d.latent_heat)},
          {"droplet.melting_point", text_of(d.melting_point)},
          {"wall.material", d.wall_material},
          {"wall.density", text_of(d.wall_density)},
          {"wall.heat_capacity", text_of(d.wall_heat_capacity)},
          {"wall.conductivity", text_of(d.wall_conductivity)},
          {"wall.temperature", text_of(d.wall_temperature)},
          {"wall.model", named(d.wall_model == WallModel::conducting, "conducting", "isothermal")},
          {"wall.width", text_of(d.wall_width)},
          {"wall.layers", text_of(static_cast<double>(d.wall_layers))},
          {"wall.thickness", text_of(d.wall_thickness)},
          {"surface.sigma", text_of(d.sigma)},
          {"surface.contact_angle", text_of(d.contact_angle_deg)},
          {"ice.correction", text_of(d.ice.enabled)},
          {"ice.alpha0", text_of(d.ice.alpha0)},
          {"ice.influence", text_of(d.ice.X)},
          {"ice.repulsion", text_of(d.ice_repulsion)},
          {"numerics.resolution", text_of(static_cast<double>(d.cells))},
          {"numerics.sound_speed", text_of(d.sound_speed)},
          {"numerics.gap", text_of(d.gap)},
          {"numerics.artificial_viscosity", text_of(d.artificial_viscosity)},
          {"numerics.artificial_viscosity_resolution", text_of(static_cast<double>(d.artificial_viscosity_cells))},
          {"numerics.artificial_viscosity_held_coarser", text_of(d.artificial_viscosity_held_coarser)},
          {"numerics.artificial_stress", text_of(d.artificial_stress)},
          {"numerics.particle_shifting", text_of(d.particle_shifting)},
          {"numerics.particle_shifting_resolution", text_of(static_cast<double>(d.particle_shifting_cells))},
          {"numerics.shifting_speed", named(d.shifting_speed == ShiftingSpeed::support, "support", "particle")},
          {"numerics.model", profile_names[static_cast<int>(d.model)]},
          {"numerics.surface_force", forms[static_cast<int>(d.surface_force)]},
          {"numerics.band_ramp", text_of(d.band_ramp)},
          {"numerics.density_diffusion", named(d.density_diffusion == DensityDiffusionForm::antuono, "antuono", "molteni_colagrossi")},
          {"numerics.wall_viscosity", named(d.wall_viscosity == WallViscosity::symmetric, "symmetric", "approaching_only")},
          {"run.heat", text_of(d.heat)},
          {"run.sweep_speed", text_of(d.sweep_speed)}};
}

}  // namespace rime
