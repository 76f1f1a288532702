// SPDX-License-Identifier: MIT
// The preset, then the case file's keys, then the command line's options: the case a run resolves.
#include "commands.hpp"
#include <algorithm>
#include <string>
#include <string_view>
#include <vector>
#include "case_resolution.hpp"  // last: it imports rime
import rime;

namespace rime::app {

namespace {
bool given(const RunArgs& a, std::string_view option) { return std::find(a.given.begin(), a.given.end(), option) != a.given.end(); }

DropletImpact preset_of(const RunArgs& a) {
  DropletImpact d;
  if (a.preset == "hu") d = hu_case(a.velocity, a.resolution);
  else if (a.preset == "chen") { d = chen_case(); d.cells = a.resolution; }
  else if (a.preset == "copper") d = copper_case(a.wall_temperature, a.velocity, a.resolution);
  else if (a.preset == "weber") d = weber_case(a.weber > 0.0 ? a.weber : 140.0, a.velocity, a.resolution);
  else throw InputError("case '" + a.preset + "' is not one of hu, chen, copper, weber");
  if (a.preset == "hu" || a.preset == "weber") d.wall_temperature = a.wall_temperature;
  if (a.weber > 0.0) d.sigma = sigma_for_weber(d, a.weber);
  return d;
}

// A sweep's variable, over the case file and the options (the sweep checked its values before any run).
void apply_swept(const RunArgs& a, DropletImpact& d) {
  if (a.swept.empty()) return;
  if (a.swept == "wall_material") return set_wall_material(d, a.swept_value);
  const double v = std::stod(a.swept_value);
  if (a.swept == "velocity") d.speed = v;
  else if (a.swept == "wall_temperature") d.wall_temperature = v;
  else if (a.swept == "weber") d.sigma = sigma_for_weber(d, v);
  else if (a.swept == "radius") d.radius = v;
  else if (a.swept == "contact_angle") d.contact_angle_deg = v;
  else if (a.swept == "droplet_temperature") d.droplet_temperature = v;
  else throw InputError("sweep variable '" + a.swept + "' is not known");
}

// The command line over the case file: the options it names, then a sweep's variable, then the switches.
void apply_options(const RunArgs& a, DropletImpact& d) {
  if (!a.model.empty()) apply_profile(d, *profile_named(a.model));  // first: the options below override it
  if (given(a, "--velocity")) d.speed = a.velocity;
  if (given(a, "--resolution")) d.cells = a.resolution;
  if (given(a, "--wall-temperature")) d.wall_temperature = a.wall_temperature;
  if (given(a, "--radius")) d.radius = a.radius;
  if (given(a, "--droplet-temperature")) d.droplet_temperature = a.droplet_temperature;
  if (given(a, "--contact-angle")) d.contact_angle_deg = a.contact_angle;
  if (given(a, "--wall-material")) set_wall_material(d, a.wall_material);
  if (given(a, "--weber")) d.sigma = sigma_for_weber(d, a.weber);
  apply_swept(a, d);
  if (a.physical_ice) d.ice.enabled = false;
  if (a.flow_only) d.heat = false;
  if (a.particle_shifting >= 0.0) d.particle_shifting = a.particle_shifting;
  if (a.band_ramp >= 0.0) d.band_ramp = a.band_ramp;
  if (given(a, "--particle-shifting-resolution")) d.particle_shifting_cells = a.particle_shifting_resolution;  // 0 too
  if (a.artificial_viscosity > 0.0) d.artificial_viscosity = a.artificial_viscosity;
  if (a.artificial_viscosity_resolution >= 0) {
    d.artificial_viscosity_cells = a.artificial_viscosity_resolution;
    d.artificial_viscosity_held_coarser = true;
  }
  d.sweep_speed = std::max(d.sweep_speed, a.sweep_speed);
  if (!a.wall_viscosity.empty()) d.wall_viscosity = wall_viscosity_named(a.wall_viscosity);
}

bool named_by_option(const RunArgs& a, std::string_view parameter) {
  for (const auto& [option, name] : option_parameters)
    if (parameter_set_by(name) == parameter && given(a, option)) return true;
  return false;
}

}  // namespace

ResolvedCase resolve(const RunArgs& a) {
  const DropletImpact preset = preset_of(a);
  DropletImpact file = preset;
  std::vector<std::string> in_file;
  if (!a.case_file.empty()) apply_case_file(a.case_file, file, &in_file);
  const auto named_in_file = [&](const std::string& name) { return std::find(in_file.begin(), in_file.end(), name) != in_file.end(); };
  ResolvedCase r{file, {}};
  apply_options(a, r.impact);
  const auto from_preset = case_parameters(preset), from_file = case_parameters(file), as_run = case_parameters(r.impact);
  for (std::size_t k = 0; k < as_run.size(); ++k) {
    const auto& p = as_run[k];
    const char* source = p.value != from_file[k].value || named_by_option(a, p.name) ? "flag"
                       : from_file[k].value != from_preset[k].value || named_in_file(p.name) ? "file" : "preset";
    r.parameters.push_back({p.name, p.value, source});
  }
  return r;
}

}  // namespace rime::app
