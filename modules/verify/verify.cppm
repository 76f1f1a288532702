// SPDX-License-Identifier: MIT
// rime.verify: the verification cases of the fluid and thermal models (2-D), each a function that
// takes its parameters and returns what it measured against what theory or experiment expects.
module;
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <vector>
export module rime.verify;
export import rime.stepper;
import rime.particles;
import rime.kernel;
import rime.fluid;
import rime.geometry;
import rime.thermal;
import rime.scene;
import rime.cases;

export namespace rime {

struct Verification {
  std::string name;
  std::string quantity;     // what was measured, with its unit
  double measured = 0.0;
  double expected = 0.0;
  double error = 0.0;       // as the tolerance is stated (relative, or absolute where noted)
  double tolerance = 0.0;
  std::string note;         // resolution, run length, anything else needed to reproduce it
  bool judged = true;       // false: a comparison that is reported, not a pass/fail criterion
  // a finite error within the tolerance, judged or not
  bool within_tolerance() const { return std::isfinite(error) && error <= tolerance; }
  // no judged row missed its tolerance (`rime verify`'s exit status): true for every reported row, so a
  // test asserts within_tolerance() of the judged rows (tests/common/verification_check.hpp)
  bool passed() const { return !judged || within_tolerance(); }
  std::string describe() const {
    return name + ": " + quantity + " measured " + std::to_string(measured) + ", expected " + std::to_string(expected) +
           ", error " + std::to_string(error) + " (tolerance " + std::to_string(tolerance) + "); " + note;
  }
};

// The level a ringing record (t ascending, evenly sampled) settles to: the constant of the least-squares
// damped sinusoid P + e^(-lambda t) (a cos w t + b sin w t), w and lambda searched on a grid. A plain
// mean over a record of a few periods is off by up to the amplitude / (pi x periods).
double settled_level(const std::vector<double>& t, const std::vector<double>& y);

// 1. A water column at rest stays at rest; its bottom pressure is rho g H.
struct HydrostaticParams {
  double height = 0.02; int cells = 20; double crossings = 20.0;
  DensityDiffusionForm density_diffusion = DensityDiffusionForm::molteni_colagrossi;
};
std::vector<Verification> verify_hydrostatic(const HydrostaticParams& = {});

// 2. 2-D Laplace law: a circular drop settles to an inside pressure sigma / R.
struct LaplaceParams {
  double radius = 1e-3; int cells = 20; double capillary_times = 4.0; SurfaceForce surface_force = SurfaceForce::shepard;
  DensityDiffusionForm density_diffusion = DensityDiffusionForm::molteni_colagrossi;
  ModelProfile model = ModelProfile::studies;  // applied after surface_force (rime.model apply_profile)
};
Verification verify_laplace(const LaplaceParams& = {});

// 2b. What the default surface force's Laplace agreement cancels (reported, not judged): the band's
// curvature under both closures against 1/R and its sum V |n| against 1/2, on the drop at rest.
// A fifth row gives the surface's roughness (surface_roughness). Registered as "surface-band" (0.25
// capillary times) and "surface-band-settled" (3).
struct SurfaceBandParams { double radius = 1e-3; int cells = 20; double capillary_times = 0.25; };
std::vector<Verification> verify_surface_band(const SurfaceBandParams& = {});

// The roughness of a 2-D drop's outline, in units of dx: the rms scatter of the outermost particle's
// distance from `centre` over angular bins about two spacings wide along the outline (empty bins skipped).
double surface_roughness(const std::vector<Vec<2>>& x, const Vec<2>& centre, double dx);

// 3. Mode-2 oscillation of a 2-D drop, r = R (1 + eps cos 2 theta): period 2 pi / omega, omega^2 = 6 sigma/(rho R^3).
struct OscillationParams {
  double radius = 1e-3; int cells = 20; double eps = 0.05; double periods = 1.25;
  SurfaceForce surface_force = SurfaceForce::shepard;
  ModelProfile model = ModelProfile::studies;  // applied after surface_force
};
Verification verify_oscillation(const OscillationParams& = {});
// 3b. The same mode left to ring for `periods` (3 by the registry): an unforced drop cannot gain amplitude.
// Measured: the largest |Ixx - Iyy| over the last period over the first swing's; it must not pass 1 by more
// than the reading's 5 % (2-D viscous theory, 4 nu / R^2 with water's and the artificial viscosity, has it fall to about 0.8).
Verification verify_oscillation_damping(const OscillationParams& = {});
// 3c. The same drop's mechanical energy, kinetic + sigma x outline (rime.observe), over `periods`: an
// unforced drop never gains energy. Measured: the largest rise of the energy over its running minimum, as
// a fraction of the energy at the start (issue tolerance 0.5 %; the mode's own kinetic energy is 0.2 % of it).
Verification verify_free_drop_energy(const OscillationParams& = {});
// 3d. The same swing against the decay water's viscosity alone gives it over `periods` (8 by the registry),
// exp(-4 nu t / R^2) from the first swing's peak: an unforced drop whose swing keeps more gains energy from
// its numerics as fast as the viscosity takes it (docs/limitations.md). Within 0.05 of the first swing.
Verification verify_oscillation_decay(const OscillationParams& = {});

// 4. A drop on the wall without gravity settles to the requested static contact angle.
struct ContactAngleParams {
  double radius = 1e-3; int cells = 20; double theta_deg = 90.0; double t_end = 12e-3;
  WettingModel wetting = WettingModel::contact_angle_normal;
  SurfaceForce surface_force = SurfaceForce::shepard;
  // the paper's switch is judged; the symmetric form of the paper's studies (hu_case) is reported
  WallViscosity wall_viscosity = WallViscosity::approaching_only;
  ModelProfile model = ModelProfile::studies;  // applied after the options above
  double viscosity_factor = 20.0;  // times water's: the static angle does not depend on it, and the cap settles in the run
};
Verification verify_contact_angle(const ContactAngleParams& = {});
// 4c. The same cap's mechanical energy, kinetic + surface (sigma (A_lg - cos theta A_sl), rime.observe): it
// relaxes from the 90-degree start and never rises. Measured: the largest rise over its running minimum after
// the first tenth of the run, as a fraction of the surface energy at the start, within 0.5 %. The registry runs it
// with water's viscosity.
Verification verify_sessile_energy(const ContactAngleParams& = {});

// 4b. The wetting model on a lamella: the horizontal surface force on the half of a flat film at rest
// against the spreading coefficient sigma (cos theta - 1), and a thin periodic film with velocity noise
// that must stay at rest. The film's shape is given in spacings (dx = 1e-4 m).
struct ContactLineForceParams {
  double theta_deg = 90.0; int layers = 16; int columns = 40;
  SurfaceForce surface_force = SurfaceForce::shepard;
};
Verification verify_contact_line_force(const ContactLineForceParams& = {});
struct FilmAtRestParams { int layers = 2; double theta_deg = 60.0; double t_end = 5e-3; };
Verification verify_film_at_rest(const FilmAtRestParams& = {});

// 5. Linear momentum of a free drop with surface tension and a random velocity field.
struct MomentumParams {
  double radius = 1e-3; int cells = 15; double t_end = 2e-3;
  bool kernel_correction = true; bool surface_tension = false;
};
Verification verify_momentum(const MomentumParams& = {});

// 6. Dam break (a x 2a column) up to T = t sqrt(2g/a) = 3: the surge front against Martin & Moyce (1952)
// and Koshizuka & Oka (1996), and the residual column's height at the back wall against Martin & Moyce's
// table, each within 10 %; one run, three results in that order. peer_matched: the configuration of the
// DualSPHysics benchmark (DamBreak::peer_matched), reported, not judged: its front runs 16 % ahead of
// Martin & Moyce at T = 1.2 (a/dx = 20), with either integrator.
struct DamBreakParams { double a = 0.1; int cells = 20; double T_end = 3.0; std::string data_dir = "data"; bool peer_matched = false; };
std::vector<Verification> verify_dambreak(const DamBreakParams& = {});

// 7. In a 2 m/s impact no liquid particle gets below the wall's top layer.
struct PenetrationParams { double radius = 1.3e-3; int cells = 10; double speed = 2.0; double t_end = 1.5e-3; };
Verification verify_no_penetration(const PenetrationParams& = {});

// 7b. The first instants of an impact (Wagner 1932): the wetted half-width c of a drop hitting the wall at U
// grows as c^2 = 4 R U t' in 2-D (3 R U t' in 3-D, Riboux & Gordillo 2014), t' from the moment the drop's
// surface reaches the wall's. Fitted over tau' = U t'/R in [tau_from, tau_to], where c is many spacings
// and the theory's small-time expansion still holds. c is the observer's `spreading`, which takes in the
// ejecta sheet ahead of Wagner's turnover point: not converged (README, Limitations).
struct EarlySpreadingParams {
  double radius = 1.3e-3; int cells = 20; double speed = 1.0; double tau_from = 0.1, tau_to = 0.3; int dimension = 2;
  // the paper's switch is judged; the symmetric form of the paper's studies (hu_case) is reported
  WallViscosity wall_viscosity = WallViscosity::approaching_only;
  ModelProfile model = ModelProfile::studies;  // the drop's profile (rime.cases apply_profile)
};
Verification verify_early_spreading(const EarlySpreadingParams& = {});

// 8. Second-order time integration: the oscillating drop at dt, dt/2, dt/4 against dt/8, by the
// paper's predictor-corrector or by the Verlet leapfrog (with its first-order joins every `verlet_joins` steps; 0: none).
struct ConvergenceParams {
  double radius = 1e-3; int cells = 10; double t_end = 2e-4;
  Integrator integrator = Integrator::predictor_corrector; long verlet_joins = 0;
  long steps = 20;  // of the coarsest run
};
Verification verify_time_order(const ConvergenceParams& = {});

// Thermal 1. Semi-infinite water against a semi-infinite metal: interface temperature (e1 T1 + e2 T2)/(e1 + e2).
struct ContactTemperatureParams { std::string metal = "aluminium"; bool harmonic = true; int cells = 40; double t_end = 2e-3; };
Verification verify_contact_temperature(const ContactTemperatureParams& = {});

// Thermal 2. 1-D transient conduction in a slab (semi-infinite ice face held cold): the erf profile.
struct SlabParams { int cells = 40; double t_end = 0.5; };
Verification verify_slab(const SlabParams& = {});

// Thermal 3/4. Stefan problem: one-phase (liquid at T_m) or two-phase (liquid at T_i > T_m).
struct StefanParams {
  double T_wall = -20.0; double T_initial = 0.0; int cells = 40; double t_end = 2.0;
  HeatScheme scheme = HeatScheme::explicit_midpoint;
  MushyConductivity mushy = MushyConductivity::kirchhoff;  // the others: reported, not judged
};
Verification verify_stefan(const StefanParams& = {});

// Thermal 4b. The two-phase Stefan front of the paper's studies: ice of eq. 31-33's conductivity (v_0 on an
// aluminium wall held at T_wall, 7.65 W/(m K) at 2 m/s), liquid at T_initial, the front's end position
// `front_layers` spacings from the wall, against Neumann's. The enthalpy method's front lags by a part
// of a spacing that grows with the front's Peclet number v dx / alpha_l (the liquid's thermal layer
// ahead of the front, alpha_l / v, is thinner than a spacing), so this error is first order in dx.
struct StefanFrontParams {
  double front_layers = 28.0; double v0 = 2.0; double T_wall = -25.0; double T_initial = 20.0;
  HeatScheme scheme = HeatScheme::implicit;
  MushyConductivity mushy = MushyConductivity::kirchhoff;  // the others: reported, not judged
};
Verification verify_stefan_front(const StefanFrontParams& = {});

// Thermal 5. Energy: conserved to round-off in an insulated box with phase change; with an
// isothermal wall the energy change equals the heat that crossed it.
std::vector<Verification> verify_energy(int cells = 16, HeatScheme scheme = HeatScheme::explicit_midpoint);

// The fast heat stage against the explicit one: the icing time of a droplet on a conducting wall with
// the heat stage stepped by backward Euler and by the explicit midpoint rule, from the same flow stage.
struct HeatSchemeParams { int cells = 6; double speed = 2.0; WallModel wall = WallModel::conducting; };
Verification verify_heat_schemes(const HeatSchemeParams& = {});

// Thermal 6. A freezing particle stays inside the mushy range while its liquid fraction goes 1 -> 0.
Verification verify_latent_plateau(int cells = 20);

// Reference tables computed by the library's reference functions, as the CSV text checked in under data/.
std::vector<std::string> reference_table_names();
std::string reference_table(const std::string& name);

// Every case by name, at the CI resolution, for `rime verify`.
std::vector<std::string> verification_names();
// The cases run_verification knows besides the default set: slower ones and the other surface-force closures.
std::vector<std::string> other_verification_names();
// The cases that take a model profile (run_verification), each also with a closure's suffix.
std::vector<std::string> profile_verification_names();
bool verification_takes_profile(const std::string& name);
// The cases of profile_verification_names take `profile`'s numerics where it is not studies, their names
// its suffix; another case with such a profile is an InputError.
std::vector<Verification> run_verification(const std::string& name, double resolution_scale = 1.0,
                                           const std::string& data_dir = "data", ModelProfile profile = ModelProfile::studies);

}  // namespace rime

namespace rime {
// A number as the notes print it (shortest of %g): shared by the verification units, not exported.
inline std::string fmt_num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}
// The largest rise of a record e(t) over its running minimum from t = from on; NaN where e is not finite
// (a run that blew up).
inline double largest_rise(const std::vector<double>& t, const std::vector<double>& e, double from) {
  double lowest = std::numeric_limits<double>::infinity(), rise = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (!std::isfinite(e[k])) return std::numeric_limits<double>::quiet_NaN();
    if (t[k] < from) continue;
    lowest = std::min(lowest, e[k]);
    rise = std::max(rise, e[k] - lowest);
  }
  return rise;
}
// An energy case's row: the largest rise of kinetic + surface energy over its running minimum, as a
// fraction of the start, within 0.5 %; a run that blew up is not judged (NaN), its rise until then noted.
inline Verification energy_rise_row(const std::string& name, double rise, const std::string& failure, const std::string& note) {
  const double judged = failure.empty() ? rise : std::numeric_limits<double>::quiet_NaN();
  return {name, "largest rise of kinetic + surface energy over its running minimum / |its start|", judged, 0.0, judged, 0.005,
          note + failure + (failure.empty() ? "" : " (the rise before it: " + fmt_num(rise) + ")")};
}
// A case's name gets this for a non-default surface force, so all closures can sit in one table.
inline std::string form_suffix(SurfaceForce f) {
  return f == SurfaceForce::consistent ? "-consistent" : f == SurfaceForce::consistent_normal ? "-consistent-normal" : "";
}
// ... and this for a model profile other than studies: -paper, -settling.
inline std::string form_suffix(ModelProfile p) {
  return p == ModelProfile::studies ? "" : std::string("-") + profile_names[static_cast<int>(p)];
}
// ... and this for Antuono's delta-SPH.
inline std::string form_suffix(DensityDiffusionForm f) { return f == DensityDiffusionForm::antuono ? "-antuono" : ""; }
}  // namespace rime
