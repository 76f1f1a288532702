// SPDX-License-Identifier: MIT
// rime.cases: the droplet-on-a-cold-wall case and the paper's studies (Zhang et al. 2022).
module;
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>
export module rime.cases;
export import rime.scene;
export import rime.particles;
import rime.kernel;
import rime.stepper;

export namespace rime {

enum class WallModel { isothermal, conducting };

struct DropletImpact {
  double radius = 1.3e-3;           // R_d, m
  double speed = 2.0;               // impact speed, m/s
  double droplet_temperature = 20.0;  // C
  Material wall_material = aluminium();
  double wall_temperature = -25.0;  // C
  WallModel wall_model = WallModel::isothermal;
  double contact_angle_deg = 60.0;  // the paper's Chen case
  // the liquid rows next to the wall whose normals take the contact angle (ModelOptions::near_wall_cover):
  // 1, the default; 2 holds a 120-degree cap at rest but lets a thin lamella's tip run (README)
  int contact_angle_rows = 1;
  // the wall particles at the liquid's edge carry the contact-angle normal too (ModelOptions; false: the
  // liquid's bottom row alone)
  bool wall_contact_normals = false;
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
  int wall_layers = 0;              // 0: enough for a full kernel support
  double gap = 1.0;                 // initial gap between droplet and wall, in dx (0: touching)
  double artificial_stress = 0.0;   // epsilon of Monaghan's artificial stress (ModelOptions), 0: the paper's model
  double particle_shifting = 0.0;   // A of ParticleShifting (ModelOptions), 0: the paper's model
  // > 0: particle_shifting is A at R/dx = this, and A goes with R/dx from there, so that the shifting's
  // diffusivity A h |v| is the same at every resolution, as artificial_viscosity_cells holds alpha's
  int particle_shifting_cells = 0;
  // alpha of eq. 9 (ModelOptions::artificial_viscosity). Its viscosity alpha h c / 8 halves with each halving of
  // the spacing, so a resolution study at fixed alpha is one of a liquid growing less viscous (README).
  double artificial_viscosity = 0.1;
  // > 0: artificial_viscosity is alpha at R/dx = this, and alpha goes with R/dx from there, so that
  // alpha h c / 8 is the same at every resolution (0: alpha is artificial_viscosity at every R/dx)
  int artificial_viscosity_cells = 0;
  // false: the hold acts on finer lattices only, and a coarser one keeps artificial_viscosity (the
  // paper's studies: held at R/dx = 8, alpha 0.04, Hu's 1 m/s drop splashed to 6.06 R_d, past 2 m/s's 5.04)
  bool artificial_viscosity_held_coarser = true;
  SurfaceForce surface_force = SurfaceForce::shepard;  // closure of eq. 22-23 (ModelOptions)
  DensityDiffusionForm density_diffusion = DensityDiffusionForm::molteni_colagrossi;  // eq. 17 or Antuono's
  WallViscosity wall_viscosity = WallViscosity::approaching_only;  // eq. 9 against the wall (ModelOptions)
  bool heat = true;
  // eq. 31-33; the paper's studies turn it on (hu_case): its eq. 33, alpha ~ v^-0.99, is where the
  // paper's icing time gets its fall with impact speed. Off here, so a bare DropletImpact has ice of
  // the physical conductivity.
  IceConductivityCorrection ice{};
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
// eq. 9's term as a kinematic viscosity, alpha h c / 8 (m^2/s): what a resolution study holds or halves
template <int D> double artificial_viscosity_of(const Case<D>& c) {
  return c.model.artificial_viscosity * c.model.h_over_dx * c.dx * c.sound_speed / 8.0;
}

constexpr double default_wall_width(int D) { return D == 3 ? 9.0 : 20.0; }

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
    {"droplet.reynolds", "Reynolds number rho v D / mu", 0.0, 1e6, Ends::open, "", nullptr, "", real_number, "droplet.viscosity"},
    {"wall.temperature", "wall temperature", -150.0, 0.0, Ends::closed_open, "C", [](detail::In d) { return d.wall_temperature; }},
    {"wall.width", "wall width", 2.0, 100.0, Ends::closed, "droplet radii", [](detail::In d) { return d.wall_width; }, "0: the default",
     or_zero},
    {"wall.layers", "wall layers", 1.0, 100.0, Ends::closed, "", [](detail::In d) { return double(d.wall_layers); },
     "0: enough for a full kernel support", whole_number | or_zero},
    {"surface.sigma", "surface tension", 0.0, 1.0, Ends::closed, "N/m", [](detail::In d) { return d.sigma; }, "0: none"},
    {"surface.weber", "Weber number rho v^2 D / sigma", 0.0, 1e5, Ends::open, "", nullptr, "", real_number, "surface.sigma"},
    {"surface.contact_angle", "contact angle", 0.0, 180.0, Ends::open, "degrees", [](detail::In d) { return d.contact_angle_deg; }},
    {"surface.contact_angle_rows", "contact-angle rows", 1.0, 2.0, Ends::closed, "",
     [](detail::In d) { return double(d.contact_angle_rows); }, "", whole_number},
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

// A droplet of radius R_d one spacing above a wall slab whose top face is z = 0, moving down at `speed`.
template <int D> Case<D> droplet_on_wall(const DropletImpact& d) {
  for (const auto& p : parameter_ranges)
    if (p.of) check_parameter(p.name, p.of(d));
  require(artificial_viscosity_alpha(d) <= 1.0, "artificial viscosity alpha at this resolution", artificial_viscosity_alpha(d),
          "<= 1 (fewer cells, or a smaller alpha at artificial_viscosity_resolution)");
  require(particle_shifting_A(d) <= 6.0, "particle shifting A at this resolution", particle_shifting_A(d),
          "<= 6 (fewer cells, or a smaller A at particle_shifting_resolution)");
  Case<D> c;
  c.name = "droplet";
  c.dx = d.radius / d.cells;
  c.sigma = d.sigma;
  c.contact_angle_deg = d.contact_angle_deg;
  c.model.heat = d.heat;
  c.materials = {water(), d.wall_material};
  c.materials[0].mu = d.viscosity;
  c.sound_speed = d.sound_speed;  // 0: twice the default rule, set below once the bodies are in
  const int layers = d.wall_layers > 0 ? d.wall_layers : wall_layers(Gaussian<D>{c.model.h_over_dx * c.dx}.support(), c.dx);
  Body<D> drop{Ball<D>{up<D>() * (d.radius + d.gap * c.dx), d.radius}, Kind::fluid, 0, up<D>() * -d.speed, d.droplet_temperature};
  const double wall_width = (d.wall_width > 0.0 ? d.wall_width : default_wall_width(D)) * d.radius;
  Body<D> wall{wall_slab<D>(wall_width, 0.0, layers, c.dx), Kind::wall, 1, Vec<D>::Zero(), d.wall_temperature,
               d.wall_model == WallModel::isothermal ? Thermal::held : Thermal::far_layer_held};
  c.bodies = {drop, wall};
  c.reference = {Vec<D>::Zero(), d.radius, 0.0, d.speed};
  // The contact jet at impact moves at up to 4 U, so the default 10 U would put it at Mach 0.4; 20 U
  // keeps it near 0.2. Measured, 2 m/s: at 10 U liquid particles crossed the wall's top layer at
  // R/dx = 16 and 20 (3 dx deep); at 20 U none at R/dx = 20 and 30.
  if (d.sound_speed <= 0.0) c.sound_speed = 2.0 * std::max(default_sound_speed(c), 10.0 * d.sweep_speed);
  c.model.ice = d.ice;
  c.model.artificial_stress = d.artificial_stress;
  c.model.particle_shifting = particle_shifting_A(d);
  c.model.artificial_viscosity = artificial_viscosity_alpha(d);
  c.model.surface_force = d.surface_force;
  c.model.density_diffusion = d.density_diffusion;
  c.model.wall_viscosity = d.wall_viscosity;
  c.model.near_wall_cover = wall_cover_of_rows(d.contact_angle_rows);
  c.model.wall_contact_normals = d.wall_contact_normals;
  return c;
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
          {"wall.material", d.wall_material.name},
          {"wall.temperature", text_of(d.wall_temperature)},
          {"wall.model", named(d.wall_model == WallModel::conducting, "conducting", "isothermal")},
          {"wall.width", text_of(d.wall_width)},
          {"wall.layers", text_of(static_cast<double>(d.wall_layers))},
          {"surface.sigma", text_of(d.sigma)},
          {"surface.contact_angle", text_of(d.contact_angle_deg)},
          {"surface.contact_angle_rows", text_of(static_cast<double>(d.contact_angle_rows))},
          {"surface.wall_contact_normals", text_of(d.wall_contact_normals)},
          {"ice.correction", text_of(d.ice.enabled)},
          {"ice.alpha0", text_of(d.ice.alpha0)},
          {"ice.influence", text_of(d.ice.X)},
          {"numerics.resolution", text_of(static_cast<double>(d.cells))},
          {"numerics.sound_speed", text_of(d.sound_speed)},
          {"numerics.gap", text_of(d.gap)},
          {"numerics.artificial_viscosity", text_of(d.artificial_viscosity)},
          {"numerics.artificial_viscosity_resolution", text_of(static_cast<double>(d.artificial_viscosity_cells))},
          {"numerics.artificial_viscosity_held_coarser", text_of(d.artificial_viscosity_held_coarser)},
          {"numerics.artificial_stress", text_of(d.artificial_stress)},
          {"numerics.particle_shifting", text_of(d.particle_shifting)},
          {"numerics.particle_shifting_resolution", text_of(static_cast<double>(d.particle_shifting_cells))},
          {"numerics.surface_force", forms[static_cast<int>(d.surface_force)]},
          {"numerics.density_diffusion", named(d.density_diffusion == DensityDiffusionForm::antuono, "antuono", "molteni_colagrossi")},
          {"numerics.wall_viscosity", named(d.wall_viscosity == WallViscosity::symmetric, "symmetric", "approaching_only")},
          {"run.heat", text_of(d.heat)},
          {"run.sweep_speed", text_of(d.sweep_speed)}};
}

// The droplet time R_d / U, s (U floored at 0.1 m/s, so a drop set down at rest still has one).
inline double droplet_time(const DropletImpact& d) { return d.radius / std::max(d.speed, 0.1); }

// The surface tension that gives d the Weber number We = rho v^2 D / sigma (water's rho, d's speed and D), N/m.
inline double sigma_for_weber(const DropletImpact& d, double weber) {
  check_parameter("surface.weber", weber);
  return water().rho * d.speed * d.speed * 2.0 * d.radius / weber;
}
// The viscosity that gives d the Reynolds number Re = rho v D / mu (water's rho, d's speed and D), Pa s.
inline double viscosity_for_reynolds(const DropletImpact& d, double reynolds) {
  check_parameter("droplet.reynolds", reynolds);
  return water().rho * d.speed * 2.0 * d.radius / reynolds;
}

// How the paper's impact studies are run: to 99.9 % frozen, the heat stage from 4 R_d/U (about the
// time of maximum spreading of a 3-D drop) or once the kinetic energy has fallen to 1 % of its peak.
// RunOptions::spreading_hold (start at maximum spreading) is off: a 2-D lamella's contact layer lifts
// and lands again (R/dx = 8, 2 m/s: 4.56 at 4 R/U, 4.28 at 5, 5.81 at 9), and at R/dx = 20 the 1.4 m/s
// lamella creeps on to 11 R/U.
inline RunOptions impact_run(const DropletImpact& d, double t_end = 30.0) {
  RunOptions o;
  o.t_end = t_end;
  o.stop_frozen_fraction = 0.999;
  o.flow_until = 4.0 * droplet_time(d);
  o.settle_fraction = 0.01;
  return o;
}

// Hu et al. (2016) as in the paper: R = 1.3 mm water at 20 C on aluminium at -25 C, v = 1 .. 2 m/s.
inline DropletImpact hu_case(double speed, int cells = 20) {
  DropletImpact d;
  d.radius = 1.3e-3; d.speed = speed; d.cells = cells;
  d.sweep_speed = 2.0;  // c = 40 m/s at every speed of the study
  d.wall_material = aluminium(); d.wall_temperature = -25.0;
  d.ice.enabled = true;
  // eq. 9 both ways at half strength: the paper's switch lifts the sliding lamella off the wall (Model decisions)
  d.wall_viscosity = WallViscosity::symmetric;
  // eq. 9's viscosity alpha h c / 8 of the paper's alpha at R/dx = 20 on every finer lattice, so that a
  // finer run resolves the same liquid: 20 -> 40 then moves beta_max by -2.5 to -4.7 %, not +4.4 to +10.4 %
  // (README, the paper's studies). Coarser lattices keep alpha = 0.1.
  d.artificial_viscosity_cells = 20;
  d.artificial_viscosity_held_coarser = false;
  return d;
}

// Chen et al. (2018) as in the paper: R = 1 mm at 20 C, 2.1 m/s, theta = 60 deg, aluminium at -20 C;
// wall 2e-2 m x 3.125e-4 m with the paper's particle size 6.25e-5 m read as the spacing (R/dx = 16, 5 layers).
inline DropletImpact chen_case() {
  DropletImpact d;
  d.radius = 1e-3; d.speed = 2.1; d.contact_angle_deg = 60.0; d.cells = 16;
  d.wall_material = aluminium(); d.wall_temperature = -20.0;
  d.wall_width = 20.0; d.wall_layers = 5;
  d.ice.enabled = true;
  d.wall_viscosity = WallViscosity::symmetric;  // as hu_case: the bottom layer lies on the wall
  d.artificial_viscosity_cells = 16;  // as hu_case, at the paper's spacing: finer lattices resolve its liquid
  d.artificial_viscosity_held_coarser = false;
  return d;
}

// The wall-temperature study: Hu droplet on copper at -15, -25 or -35 C.
inline DropletImpact copper_case(double wall_temperature, double speed = 2.0, int cells = 20) {
  DropletImpact d = hu_case(speed, cells);
  d.wall_material = copper();
  d.wall_temperature = wall_temperature;
  return d;
}

// The Weber study: surface tension set from We = rho v^2 D / sigma, solid-liquid difference up to 100 C.
inline DropletImpact weber_case(double weber, double speed = 2.0, int cells = 20) {
  DropletImpact d = hu_case(speed, cells);
  d.sigma = sigma_for_weber(d, weber);
  return d;
}

// A dam break: a column a wide and 2a high at the left of a tank `tank` a wide with walls `walls` a
// high, all in units of a, a rounded to whole spacings.
struct DamBreak {
  double a = 0.1;            // column width, m
  double dx = 0.005;         // m
  double tank = 5.0, walls = 2.5;
  // DualSPHysics' 2-D dam-break example, for the benchmark against it: Wendland C2 with h = sqrt(2) dx,
  // alpha = 0.02, no kernel correction, no laminar viscosity, 2 wall layers, its sound speed
  // 20 sqrt(g 2a) (coefsound = 20 on speedsystem = sqrt(g hswl)), its Verlet with CFL 0.2.
  bool peer_matched = false;
};

inline Case<2> dam_break_case(const DamBreak& d) {
  require(d.a > 0.0 && d.dx > 0.0 && d.a >= 4.0 * d.dx, "dam-break column width", d.a, ">= 4 dx > 0 m");
  require(d.tank > 1.0 && d.walls >= 2.0, "dam-break tank width and wall height", d.tank, "> 1 and walls >= 2 column widths");
  Case<2> c;
  c.name = "dambreak";
  c.dx = d.dx;
  c.sigma = 0.0;
  c.model.heat = false;
  if (d.peer_matched) {
    c.model.kernel = KernelType::wendland_c2;
    c.model.h_over_dx = std::sqrt(2.0);
    c.model.artificial_viscosity = 0.02;
    c.model.kernel_correction = false;
    c.model.integrator = Integrator::verlet;
    c.model.pair_cache = false;  // one sweep over the liquid a step, as DualSPHysics computes its pairs
    c.model.beta_xsph = 0.0;     // DualSPHysics moves particles with their own velocity
    c.model.dt_coefficients.cfl = c.model.dt_coefficients.force = 0.2;
    c.materials[0].mu = 0.0;
  }
  const double a = std::round(d.a / d.dx) * d.dx, W = std::round(d.tank * d.a / d.dx) * d.dx,
               H = std::round(d.walls * d.a / d.dx) * d.dx;
  if (d.peer_matched) c.sound_speed = 20.0 * std::sqrt(c.gravity * 2.0 * a);
  const int L = d.peer_matched ? 2 : wall_layers(Gaussian<2>{c.model.h_over_dx * d.dx}.support(), d.dx);
  const double t = L * d.dx;
  c.bodies.push_back({Box<2>{Vec<2>(0.0, 0.0), Vec<2>(a, 2.0 * a)}, Kind::fluid});
  c.bodies.back().hydrostatic = true;
  c.bodies.push_back({Box<2>{Vec<2>(-t, -t), Vec<2>(W + t, 0.0)}, Kind::wall});
  c.bodies.push_back({Box<2>{Vec<2>(-t, 0.0), Vec<2>(0.0, H)}, Kind::wall});
  c.bodies.push_back({Box<2>{Vec<2>(W, 0.0), Vec<2>(W + t, H)}, Kind::wall});
  return c;
}

// Maximum spreading factor D_max/D_0 of a 3-D drop from published correlations (We = rho U^2 D/sigma,
// Re = rho U D/mu), for comparison with data/beta_max_correlations_3d.csv.
struct SpreadingCorrelations {
  double We, Re;
  // Pasandideh-Fard et al. 1996, advancing contact angle theta_a (degrees)
  double pasandideh_fard(double theta_deg) const {
    return std::sqrt((We + 12.0) / (3.0 * (1.0 - std::cos(theta_deg * pi / 180.0)) + 4.0 * We / std::sqrt(Re)));
  }
  double clanet() const { return 0.9 * std::pow(We, 0.25); }  // Clanet et al. 2004
  double roisman() const { return 0.87 * std::pow(Re, 0.2) - 0.40 * std::pow(Re, 0.4) / std::sqrt(We); }  // Roisman 2009
  double laan() const {  // Laan et al. 2014, P = We Re^(-2/5), A = 1.24
    const double P = We * std::pow(Re, -0.4);
    return std::pow(Re, 0.2) * std::sqrt(P) / (1.24 + std::sqrt(P));
  }
  double scheller_bousfield() const {  // Scheller & Bousfield 1995, Oh = sqrt(We)/Re
    return 0.61 * std::pow(Re * Re * std::sqrt(We) / Re, 0.166);
  }
};

}  // namespace rime
