// SPDX-License-Identifier: MIT
// rime.model: the model options a case names and a scheme is built from (rime.integrate:scheme); plain
// data, so the case and the observers need nothing of the solver.
module;
#include <cmath>
export module rime.model;
export import rime.thermal;

export namespace rime {

enum class KernelType { gaussian, wendland_c2 };
enum class InterfaceConductance { harmonic, arithmetic };
// paper: wall colour from eq. 18/24; contact_angle_normal: wall counts as liquid, normals at the wall
// turned to the contact angle (ContactAngleNormal).
enum class WettingModel { paper, contact_angle_normal };
// How eq. 22-23's force is closed in a single-phase drop (rime.fluid:surface): shepard, the doubled
// colour-gradient force with Morris' renormalised curvature; consistent, the force along the pressure
// term's own free-surface gradient with a first-moment corrected curvature; consistent_normal, that
// curvature and weight along the colour normal.
enum class SurfaceForce { shepard, consistent, consistent_normal };
// delta-SPH's form (rime.fluid DensityDiffusion): the paper's eq. 17 (Molteni & Colagrossi, with
// Fourtakas et al.'s hydrostatic part taken out), or Antuono et al.'s (2010) with the renormalised
// density gradients subtracted, which vanishes for a linear density field whatever the support.
enum class DensityDiffusionForm { molteni_colagrossi, antuono };
// predictor_corrector: the paper's eq. 35-36, two force evaluations a step. verlet: Monaghan's (1989)
// leapfrog as DualSPHysics steps it, one evaluation a step, q^{n+1} = q^{n-1} + 2 dt rate^n with a
// first-order step q^{n+1} = q^n + dt rate^n every verlet_euler_every steps to keep the two chains
// together; for matching that peer, not the paper's scheme.
enum class Integrator { predictor_corrector, verlet };
// eq. 9 between liquid and fixed particles: approaching_only, the paper's switch as between liquid
// particles; symmetric, both ways at half strength, which does not lift the liquid sliding on a wall
// (rime.fluid ArtificialViscosity; README, Model decisions).
enum class WallViscosity { approaching_only, symmetric };
// The speed that scales a particle's shift (rime.fluid ParticleShifting): particle, its own |v_i|
// (Skillen et al. 2013); support, the fastest liquid speed in its kernel support, which keeps shifting
// the slow liquid by a no-slip wall, where particles shifted at their own speed drew together in pairs.
enum class ShiftingSpeed { particle, support };

// Coefficients of the stable time step (eq. 37 completed as in the paper notes):
// dt = min(cfl h/(c + |v|max), force sqrt(h/|f|max), viscous rho h^2/mu,
//          surface sqrt(rho h^3/(2 pi sigma)), heat rho c_p h^2/lambda)
struct TimeStepCoefficients {
  double cfl = 0.25, force = 0.25, viscous = 0.125, surface = 0.25, heat = 0.1;
};

struct ModelOptions {
  KernelType kernel = KernelType::gaussian;
  double h_over_dx = 1.3;
  bool kernel_correction = true;
  double artificial_viscosity = 0.1;  // alpha of eq. 9, the artificial viscosity (paper: 0 < alpha < 1)
  WallViscosity wall_viscosity = WallViscosity::approaching_only;  // eq. 9 against fixed particles
  double delta = 0.1;                // delta-SPH, eq. 16
  DensityDiffusionForm density_diffusion = DensityDiffusionForm::molteni_colagrossi;
  double beta_xsph = 0.05;           // velocity correction, eq. 34
  double artificial_stress = 0.0;    // epsilon of Monaghan's artificial stress (0: off, the paper's model)
  double particle_shifting = 0.0;    // A of ParticleShifting (0: off, the paper's model; Skillen et al.: 1-6)
  ShiftingSpeed shifting_speed = ShiftingSpeed::particle;
  double min_correction_eigenvalue = 0.2;
  double normal_threshold = 0.05;    // eq. 21's epsilon in |n| > epsilon/h (paper: 0.01; see ColourGradient)
  double band_ramp = 0.0;            // BandWeight's ramp past normal_threshold (0: eq. 21's switch)
  InterfaceConductance interface = InterfaceConductance::harmonic;
  MushyConductivity mushy_conductivity = MushyConductivity::kirchhoff;  // decided by the Stefan tests
  WettingModel wetting = WettingModel::contact_angle_normal;
  SurfaceForce surface_force = SurfaceForce::shepard;  // decided by the contact-angle test (README)
  // ContactAngleNormal's blend: no turn where the normal's lateral part |t| is below turn_start, the
  // full turn from turn_start + turn_ramp on (0, 0: the full turn everywhere)
  double turn_start = 0.02, turn_ramp = 0.06;
  // A liquid particle is next to a wall (its normal turned to the contact angle, its surface force kept
  // out of the wall) where the wall's Shepard sum sum_w V_w W_iw on it passes this. On a flat lattice the
  // sum is 0.28, 0.043, 0.002 at 0.5, 1.5, 2.5 spacings up: 0.05 takes the bottom row.
  double near_wall_cover = 0.05;
  // eq. 25-28's repulsion against ice particles as well as walls (the paper); false: walls only, ice
  // bounding the liquid by its wall pressure (rime.fluid WallRepulsion)
  bool ice_repulsion = true;
  IceConductivityCorrection ice{};
  bool heat = true;                  // energy equation on
  bool work_terms = true;            // pressure work and viscous heating of eq. 6
  TimeStepCoefficients dt_coefficients{};
  Integrator integrator = Integrator::predictor_corrector;
  long verlet_euler_every = 40;      // DualSPHysics' VerletSteps; 0: only the first step
  double dt_fixed = 0.0;             // > 0: use this step instead of the stable bound
  // Flow steps between reorderings of the particles by neighbour-search cell (0: never): as the
  // liquid moves, set-up order scatters neighbours in memory. Particles::id follows each particle.
  long reorder_every = 200;
  // Candidate lists reach the kernel support plus this skin (in h) and are rebuilt once a particle
  // has moved half of it. At 0.1 a splashing impact at R/dx = 40 rebuilt them 2 steps in 3 (a 4 U jet
  // crosses 0.05 h in one step); 0.2 / 0.25 / 0.3 cut the builds in the first 3000 steps from 1978 to
  // 1025 / 804 / 695 and the flow step by about 6 %.
  double neighbour_skin = 0.25;
  // true: the pairs (slot, W, grad W) are refreshed once a force evaluation and every sweep reads them;
  // false: each sweep evaluates the kernel from the candidate lists (CandidatePairs), 10 B less a
  // candidate. The cache pays where several sweeps visit the liquid's pairs (the paper's scheme: four,
  // twice a step); where one does (the DualSPHysics-matched dam break, 44k particles) both take the
  // same time and the run without it needs 40 % less memory.
  bool pair_cache = true;
};

// A named set of the numerics (`[numerics] model`, `--model`, `rime verify --model`), applied before any key or
// option that overrides one of its choices (docs/model.md, "Model profiles"):
//   studies:  the numerics the paper's studies in docs/studies.md ran: the doubled colour force (shepard), no
//             particle shifting, the heat stage from 4 R/U; on a bare ModelOptions (the verification cases) it
//             changes nothing, so each case keeps the terms it names;
//   paper:    the paper's model as printed, with its documented failures: eq. 21's epsilon = 0.01, eq.
//             18/24's wall colour, eq. 9 with its approaching-only switch at walls and alpha = 0.1 at
//             every resolution, no particle shifting or artificial stress;
//   settling: the default of every case (DropletImpact): the colour-normal surface force with particle
//             shifting A = 0.5 at its support's speed, the heat stage once the drop is at rest; chosen by the
//             free drop's energy, its mode-2 swing, the impact's rest and its liquid particles kept apart
//             (docs/model.md; docs/limitations.md has what it does not hold).
enum class ModelProfile { studies, paper, settling };
constexpr const char* profile_names[] = {"studies", "paper", "settling"};

// The settling profile's choices, read by both apply_profile and by DropletImpact's defaults (rime.cases).
// Its band has eq. 21's switch: with band_ramp = 0.1 a free drop gains 19 % of its energy in 47 ms and throws a particle.
struct SettlingChoices {
  SurfaceForce surface_force = SurfaceForce::consistent_normal;
  double particle_shifting = 0.5;
  ShiftingSpeed shifting_speed = ShiftingSpeed::support;
};

// The choices of profile p on o; studies keeps o's (a verification case's own terms).
inline void apply_profile(ModelOptions& o, ModelProfile p) {
  if (p == ModelProfile::paper) {
    o.surface_force = SurfaceForce::shepard;
    o.band_ramp = 0.0;
    o.particle_shifting = 0.0;
    o.artificial_stress = 0.0;
    o.artificial_viscosity = 0.1;
    o.wall_viscosity = WallViscosity::approaching_only;
    o.density_diffusion = DensityDiffusionForm::molteni_colagrossi;
    o.normal_threshold = 0.01;
    o.wetting = WettingModel::paper;
  } else if (p == ModelProfile::settling) {
    constexpr SettlingChoices s{};
    o.surface_force = s.surface_force;
    o.band_ramp = 0.0;
    o.particle_shifting = s.particle_shifting;
    o.shifting_speed = s.shifting_speed;
  }
}

}  // namespace rime
