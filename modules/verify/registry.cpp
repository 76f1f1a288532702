// SPDX-License-Identifier: MIT
// The verification cases by name, with resolutions that run in seconds (scale > 1 refines them).
module;
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>
module rime.verify;

namespace rime {

std::vector<std::string> verification_names() {
  return {"hydrostatic", "laplace", "oscillation", "contact-angle", "contact-line-force", "film-at-rest", "momentum", "dambreak",
          "no-penetration", "early-spreading", "early-spreading-symmetric", "time-order", "contact-temperature", "slab", "stefan1",
          "stefan2", "stefan-front", "energy", "latent-plateau", "heat-schemes"};
}

std::vector<std::string> other_verification_names() {
  std::vector<std::string> names{"surface-band", "surface-band-settled", "oscillation-damping", "oscillation-decay", "drop-energy",
                                 "sessile-energy", "contact-angle-long",
                                 "contact-angle-long-symmetric",
                                 "early-spreading-3d"};
  for (const char* base :
       {"laplace", "oscillation", "oscillation-damping", "oscillation-decay", "drop-energy", "contact-angle", "sessile-energy",
        "contact-line-force"})
    for (SurfaceForce f : {SurfaceForce::consistent, SurfaceForce::consistent_normal}) names.push_back(base + form_suffix(f));
  return names;
}

namespace {

// The cells of a case at `scale` times its CI resolution.
struct Cells {
  double scale;
  int operator()(int n) const { return static_cast<int>(std::lround(n * scale)); }
};

// The cases that judge the surface force, for one closure of it (`f`) and one profile (`m`); the cases of
// the other closures and profiles carry their suffixes (form_suffix): laplace-consistent,
// contact-angle-consistent-normal, oscillation-damping-settling, ...
std::vector<Verification> surface_cases(const std::string& base, SurfaceForce f, ModelProfile m, Cells cells) {
  if (base == "laplace")
    return {verify_laplace({.radius = 1e-3, .cells = cells(20), .surface_force = f, .model = m}),
            verify_laplace({.radius = 1.3e-3, .cells = cells(20), .surface_force = f, .model = m})};
  if (base == "oscillation") return {verify_oscillation({.cells = cells(30), .surface_force = f, .model = m})};
  if (base == "oscillation-damping")
    return {verify_oscillation_damping({.cells = cells(30), .periods = 3.0, .surface_force = f, .model = m})};
  if (base == "oscillation-decay")
    return {verify_oscillation_decay({.cells = cells(20), .periods = 8.0, .surface_force = f, .model = m})};
  // 10.5 periods of 9.56 ms: the 100 ms
  if (base == "drop-energy") return {verify_free_drop_energy({.cells = cells(20), .periods = 10.5, .surface_force = f, .model = m})};
  if (base == "contact-angle") {
    std::vector<Verification> v;
    for (double theta : {60.0, 90.0, 120.0})
      v.push_back(verify_contact_angle({.cells = cells(20), .theta_deg = theta, .surface_force = f, .model = m}));
    if (f == SurfaceForce::shepard && m == ModelProfile::studies)
      v.push_back(verify_contact_angle({.cells = cells(20), .theta_deg = 90.0, .wetting = WettingModel::paper}));
    return v;
  }
  if (base == "sessile-energy") {
    std::vector<Verification> v;
    for (double theta : {30.0, 60.0, 90.0, 120.0, 150.0})
      v.push_back(verify_sessile_energy(
          {.cells = cells(20), .theta_deg = theta, .t_end = 100e-3, .surface_force = f, .model = m, .viscosity_factor = 1.0}));
    return v;
  }
  // the film cases are set in spacings (their thickness in spacings is what they test): no scale
  if (base == "contact-line-force" && m == ModelProfile::studies) {
    std::vector<Verification> v;
    for (double theta : {60.0, 90.0, 120.0}) v.push_back(verify_contact_line_force({.theta_deg = theta, .surface_force = f}));
    return v;
  }
  return {};
}

// The fluid and surface cases; empty for another name.
std::vector<Verification> fluid_verification(const std::string& name, Cells cells, ModelProfile m) {
  if (name == "hydrostatic") return verify_hydrostatic({.cells = cells(20)});
  if (name == "surface-band") return verify_surface_band({.cells = cells(20)});
  if (name == "surface-band-settled") {
    auto rows = verify_surface_band({.cells = cells(20), .capillary_times = 3.0});
    for (auto& v : rows) v.name.insert(std::string("surface-band").size(), "-settled");
    return rows;
  }
  for (SurfaceForce f : {SurfaceForce::consistent_normal, SurfaceForce::consistent, SurfaceForce::shepard}) {
    const std::string suffix = form_suffix(f);
    if (name.size() < suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    if (auto v = surface_cases(name.substr(0, name.size() - suffix.size()), f, m, cells); !v.empty()) return v;
  }
  // the same drops run three times as long: with the studies' terms the angle at 120 deg does not hold
  // (README, Limitations); -symmetric: with the wall viscosity of the paper's studies
  if (name == "contact-angle-long" || name == "contact-angle-long-symmetric") {
    const bool symmetric = name.ends_with("-symmetric");
    std::vector<Verification> v;
    for (double theta : {60.0, 90.0, 120.0}) {
      v.push_back(verify_contact_angle({.cells = cells(20), .theta_deg = theta, .t_end = 36e-3,
                                        .wall_viscosity = symmetric ? WallViscosity::symmetric : WallViscosity::approaching_only,
                                        .model = m}));
      v.back().name = "contact-angle-" + fmt_num(theta) + "-long" + (symmetric ? "-symmetric" : "") + form_suffix(m);
      // a profile's long cases are judged: holding the angle is what a profile is chosen by
      const bool judged = m != ModelProfile::studies;
      if (!judged) v.back().note += " (reported, not judged)";
      v.back().judged = judged;
    }
    return v;
  }
  return {};
}

// The impact and flow cases; empty for another name.
std::vector<Verification> flow_verification(const std::string& name, Cells cells, const std::string& data_dir) {
  if (name == "film-at-rest") return {verify_film_at_rest({.layers = 2}), verify_film_at_rest({.layers = 4})};
  if (name == "momentum")
    return {verify_momentum({.cells = cells(15)}), verify_momentum({.cells = cells(15), .surface_tension = true}),
            verify_momentum({.cells = cells(15), .kernel_correction = false, .surface_tension = true})};
  if (name == "dambreak") {
    auto results = verify_dambreak({.cells = cells(20), .data_dir = data_dir});
    results.push_back(verify_dambreak({.cells = cells(20), .data_dir = data_dir, .peer_matched = true}).front());
    return results;
  }
  if (name == "no-penetration") return {verify_no_penetration({.cells = cells(10)})};
  if (name == "early-spreading")
    return {verify_early_spreading({.cells = cells(40)}), verify_early_spreading({.cells = cells(40), .speed = 2.0})};
  if (name == "early-spreading-symmetric")
    return {verify_early_spreading({.cells = cells(40), .wall_viscosity = WallViscosity::symmetric}),
            verify_early_spreading({.cells = cells(40), .speed = 2.0, .wall_viscosity = WallViscosity::symmetric})};
  if (name == "early-spreading-3d") return {verify_early_spreading({.cells = cells(8), .dimension = 3})};
  if (name == "time-order")
    return {verify_time_order({.cells = cells(10)}), verify_time_order({.cells = cells(10), .integrator = Integrator::verlet}),
            verify_time_order({.cells = cells(10), .integrator = Integrator::verlet, .verlet_joins = 40})};
  return {};
}

// The heat and phase-change cases; empty for another name.
std::vector<Verification> thermal_verification(const std::string& name, Cells cells) {
  if (name == "contact-temperature")
    return {verify_contact_temperature({.metal = "aluminium", .cells = cells(5)}),
            verify_contact_temperature({.metal = "copper", .cells = cells(5)}),
            verify_contact_temperature({.metal = "aluminium", .harmonic = false, .cells = cells(5)})};
  if (name == "slab") return {verify_slab({.cells = cells(40)})};
  if (name == "stefan1" || name == "stefan2") {
    const bool one = name == "stefan1";
    StefanParams p{.T_wall = -20.0, .T_initial = one ? 0.0 : 20.0, .cells = cells(one ? 60 : 80)};
    StefanParams fast = p, front_side = p, mixture = p;
    fast.scheme = front_side.scheme = mixture.scheme = HeatScheme::implicit;
    front_side.mushy = MushyConductivity::front_side;
    mixture.mushy = MushyConductivity::mixture;
    return {verify_stefan(p), verify_stefan(fast), verify_stefan(front_side), verify_stefan(mixture)};
  }
  // the front's lag at the layers of a Hu lamella at R/dx = 20, 40 and 80 (set in spacings: no scale)
  if (name == "stefan-front") {
    std::vector<Verification> v;
    for (auto mushy : {MushyConductivity::kirchhoff, MushyConductivity::front_side})
      for (double layers : {7.0, 14.0, 28.0}) v.push_back(verify_stefan_front({.front_layers = layers, .mushy = mushy}));
    v.push_back(verify_stefan_front({.front_layers = 14.0, .v0 = 0.0}));
    return v;
  }
  if (name == "energy") {
    auto all = verify_energy(cells(16));
    for (auto& v : verify_energy(cells(16), HeatScheme::implicit)) all.push_back(v);
    return all;
  }
  if (name == "heat-schemes") return {verify_heat_schemes({.cells = cells(6)})};
  if (name == "latent-plateau") return {verify_latent_plateau(cells(20))};
  return {};
}
}  // namespace

std::vector<std::string> profile_verification_names() {
  return {"laplace", "oscillation", "oscillation-damping", "oscillation-decay", "drop-energy", "contact-angle", "sessile-energy",
          "contact-angle-long", "contact-angle-long-symmetric"};
}

bool verification_takes_profile(const std::string& name) {
  const auto bases = profile_verification_names();
  for (SurfaceForce f : {SurfaceForce::consistent_normal, SurfaceForce::consistent, SurfaceForce::shepard}) {
    const std::string suffix = form_suffix(f);
    if (!name.ends_with(suffix)) continue;
    const std::string base = name.substr(0, name.size() - suffix.size());
    if (std::find(bases.begin(), bases.end(), base) != bases.end()) return true;
  }
  return false;
}

std::vector<Verification> run_verification(const std::string& name, double scale, const std::string& data_dir, ModelProfile profile) {
  const Cells cells{scale};
  if (auto v = fluid_verification(name, cells, profile); !v.empty()) return v;
  if (profile != ModelProfile::studies && !verification_takes_profile(name))
    throw InputError("verification case '" + name + "' does not take a model profile");
  if (auto v = flow_verification(name, cells, data_dir); !v.empty()) return v;
  if (auto v = thermal_verification(name, cells); !v.empty()) return v;
  throw InputError("unknown verification case '" + name + "'");
}

}  // namespace rime
