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
export import :impact;
export import :parameters;
export import rime.scene;
export import rime.particles;
import rime.kernel;
import rime.stepper;

export namespace rime {

// The wall's layers: wall_layers where given, else those nearest wall_thickness, never fewer than a kernel
// support's (support_layers).
inline int wall_layers_of(const DropletImpact& d, int support_layers, double dx) {
  if (d.wall_layers > 0) return d.wall_layers;
  if (d.wall_thickness > 0.0) return std::max(support_layers, static_cast<int>(std::lround(d.wall_thickness / dx)));
  return support_layers;
}

// A droplet of radius R_d one spacing above a wall slab whose top face is z = 0, moving down at `speed`.
template <int D> Case<D> droplet_on_wall(const DropletImpact& d) {
  for (const auto& p : parameter_ranges)
    if (p.of) check_parameter(p.name, p.of(d));
  require(artificial_viscosity_alpha(d) <= 1.0, "artificial viscosity alpha at this resolution", artificial_viscosity_alpha(d),
          "<= 1 (fewer cells, or a smaller alpha at artificial_viscosity_resolution)");
  // the two temperatures' ranges are water's; a liquid of another melting point moves them
  require(d.droplet_temperature >= d.melting_point + 0.5, "droplet.temperature", d.droplet_temperature,
          ">= droplet.melting_point + 0.5 C, above the liquid's mushy range");
  require(d.wall_temperature < d.melting_point, "wall.temperature", d.wall_temperature, "< droplet.melting_point");
  require(particle_shifting_A(d) <= 6.0, "particle shifting A at this resolution", particle_shifting_A(d),
          "<= 6 (fewer cells, or a smaller A at particle_shifting_resolution)");
  Case<D> c;
  c.name = "droplet";
  c.dx = d.radius / d.cells;
  c.sigma = d.sigma;
  c.contact_angle_deg = d.contact_angle_deg;
  c.model.heat = d.heat;
  c.materials = {liquid_of(d), wall_material_of(d)};
  c.sound_speed = d.sound_speed;  // 0: twice the default rule, set below once the bodies are in
  const int layers = wall_layers_of(d, wall_layers(Gaussian<D>{c.model.h_over_dx * c.dx}.support(), c.dx), c.dx);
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
  c.model.ice_repulsion = d.ice_repulsion;
  c.model.artificial_stress = d.artificial_stress;
  c.model.particle_shifting = particle_shifting_A(d);
  c.model.shifting_speed = d.shifting_speed;
  c.model.artificial_viscosity = artificial_viscosity_alpha(d);
  c.model.surface_force = d.surface_force;
  c.model.band_ramp = d.band_ramp;
  c.model.density_diffusion = d.density_diffusion;
  c.model.wall_viscosity = d.wall_viscosity;
  if (d.model == ModelProfile::paper) {
    c.model.normal_threshold = 0.01;
    c.model.wetting = WettingModel::paper;
  }
  return c;
}

// How the paper's impact studies are run: to 99.9 % frozen, the heat stage from 4 R_d/U (about the
// time of maximum spreading of a 3-D drop) or once the kinetic energy has fallen to 1 % of its peak.
// With the settling profile, whose drop comes to rest, the heat stage starts once the kinetic energy
// has stayed below 1 % of its peak for 2 R/U (a recoiling drop passes below it between its swings);
// 60 R/U is only a limit, which the run summary reports where it was reached.
// RunOptions::spreading_hold (start at maximum spreading) is off: a 2-D lamella's contact layer lifts
// and lands again (R/dx = 8, 2 m/s: 4.56 at 4 R/U, 4.28 at 5, 5.81 at 9), and at R/dx = 20 the 1.4 m/s
// lamella creeps on to 11 R/U.
inline RunOptions impact_run(const DropletImpact& d, double t_end = 30.0) {
  RunOptions o;
  o.t_end = t_end;
  o.stop_frozen_fraction = 0.999;
  o.flow_until = 4.0 * droplet_time(d);
  o.settle_fraction = 0.01;
  o.remove_escaped = true;  // a splash that leaves the domain is booked, not the end of the run
  if (d.model == ModelProfile::settling) {
    o.flow_until = 60.0 * droplet_time(d);
    o.settle_hold = 2.0 * droplet_time(d);
    o.settle_shape = true;  // at 1 m/s the kinetic energy is below 1 % from 6.4 to 19.9 R/U as the drop recoils
  }
  return o;
}

// Hu et al. (2016) as in the paper: R = 1.3 mm water at 20 C on aluminium at -25 C, v = 1 .. 2 m/s.
inline DropletImpact hu_case(double speed, int cells = 20) {
  DropletImpact d;
  d.radius = 1.3e-3; d.speed = speed; d.cells = cells;
  d.sweep_speed = 2.0;  // c = 40 m/s at every speed of the study
  set_wall_material(d, "aluminium"); d.wall_temperature = -25.0;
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
// wall 2e-2 m x 3.125e-4 m with the paper's particle size 6.25e-5 m read as the spacing (R/dx = 16, 5 layers);
// on another lattice the wall keeps its thickness (R/dx = 20: 6 layers, 3.0e-4 m), not its 5 layers.
inline DropletImpact chen_case() {
  DropletImpact d;
  d.radius = 1e-3; d.speed = 2.1; d.contact_angle_deg = 60.0; d.cells = 16;
  set_wall_material(d, "aluminium"); d.wall_temperature = -20.0;
  d.wall_width = 20.0; d.wall_thickness = 3.125e-4;
  d.ice.enabled = true;
  d.wall_viscosity = WallViscosity::symmetric;  // as hu_case: the bottom layer lies on the wall
  d.artificial_viscosity_cells = 16;  // as hu_case, at the paper's spacing: finer lattices resolve its liquid
  d.artificial_viscosity_held_coarser = false;
  return d;
}

// The wall-temperature study: Hu droplet on copper at -15, -25 or -35 C.
inline DropletImpact copper_case(double wall_temperature, double speed = 2.0, int cells = 20) {
  DropletImpact d = hu_case(speed, cells);
  set_wall_material(d, "copper");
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
