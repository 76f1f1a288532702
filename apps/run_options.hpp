// SPDX-License-Identifier: MIT
// The options of `rime run` and `rime sweep`. An option that sets a droplet parameter is checked against
// the case layer's range for it (parameter_ranges), so a flag, a case file and a DropletImpact are held to
// one range with one message; the run's own options (its time, output and checkpoints) check their own.
// Include it after every other header: it imports rime.cases.
#pragma once
#include "commands.hpp"
#include <CLI/CLI.hpp>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>
import rime.cases;

namespace rime::app {

// A value that is no number is left to the option's own conversion, which names it.
inline bool as_number(const std::string& value, double& x) {
  char* end = nullptr;
  x = std::strtod(value.c_str(), &end);
  return end != value.c_str() && *end == '\0';
}

// The check of an option that sets a droplet parameter: the case layer's, for the parameter it sets.
inline CLI::Validator parameter_check(std::string_view option) {
  const std::string input(parameter_of(option));
  return CLI::Validator(
      [input](std::string& value) {
        double x = 0.0;
        return as_number(value, x) ? parameter_problem(input, x) : std::string{};
      },
      range_text(input));
}

// "> 0", for the options whose 0 would read as "not given"
inline CLI::Validator positive() {
  return CLI::Validator(
      [](std::string& value) {
        double x = 0.0;
        return as_number(value, x) && !(x > 0.0) ? "must be > 0, got " + value : std::string{};
      },
      "> 0");
}

template <class T> CLI::Option* add_parameter_option(CLI::App* c, const std::string& option, T& value, const std::string& help) {
  return c->add_option(option, value, help)->check(parameter_check(option));
}
// The same for an option whose absence leaves the case's value (its default is no number of its own).
template <class T> void add_override_option(CLI::App* c, const std::string& option, T& value, const std::string& help) {
  add_parameter_option(c, option, value, help)->default_str("the case's");
}

inline void add_checkpoint_options(CLI::App* c, RunArgs& r) {
  c->add_option("--checkpoint-steps", r.checkpoint_steps, "write a checkpoint every N steps (0: off)")->check(CLI::Range(0L, 1000000000L));
  c->add_option("--checkpoint-seconds", r.checkpoint_seconds, "write a checkpoint every T s of wall time (0: off)")
      ->check(CLI::Range(0.0, 1e7));
}

// The options that set a parameter of the droplet case.
inline void add_case_options(CLI::App* c, RunArgs& r) {
  add_parameter_option(c, "--velocity", r.velocity, "impact speed, m/s");
  add_parameter_option(c, "--wall-temperature", r.wall_temperature, "wall temperature, C");
  add_parameter_option(c, "--weber", r.weber, "Weber number rho v^2 D / sigma (sets sigma)")->default_str("the case's sigma");
  add_parameter_option(c, "--resolution", r.resolution, "droplet radius / particle spacing");
  add_override_option(c, "--radius", r.radius, "droplet radius R_d, m");
  add_override_option(c, "--droplet-temperature", r.droplet_temperature, "droplet temperature, C");
  add_override_option(c, "--contact-angle", r.contact_angle, "static contact angle, degrees");
  std::vector<std::string> materials;
  for (const auto& m : wall_materials) materials.emplace_back(m.name);
  c->add_option("--wall-material", r.wall_material, "wall material (data/wall_materials.csv): " + wall_material_names())
      ->check(CLI::IsMember(materials))->default_str("the case's");
  c->add_flag("--physical-ice", r.physical_ice, "ice keeps its own conductivity (the paper's eq. 31-33 correction off)");
  c->add_option("--model", r.model,
                "a named set of the numerics: settling (the default: to rest, then frozen) | studies (docs/studies.md's: "
                "held at 4 R/U) | paper (as printed); docs/model.md")
      ->check(CLI::IsMember({"studies", "paper", "settling"}))->default_str("the case file's, else settling");
  c->add_option("--wall-viscosity", r.wall_viscosity,
                "eq. 9 against the wall: symmetric (the presets', README) | approaching_only (the paper's switch)")
      ->check(CLI::IsMember({"approaching_only", "symmetric"}));
  add_override_option(c, "--artificial-viscosity", r.artificial_viscosity,
                      "alpha of eq. 9 (the paper's 0.1; its viscosity alpha h c / 8 goes with h)");
  add_override_option(c, "--artificial-viscosity-resolution", r.artificial_viscosity_resolution,
                      "alpha is --artificial-viscosity's at this R/dx and goes with R/dx, holding alpha h c / 8 at every R/dx; 0: "
                      "alpha at every R/dx, the paper's model (the presets hold it on finer lattices than R/dx = 20, Chen's 16: README)");
  add_override_option(c, "--particle-shifting", r.particle_shifting, "A of Lind's particle shifting (0: off, the paper's model)");
  add_override_option(c, "--band-ramp", r.band_ramp, "the surface band's weight rises over this past eq. 21's cut in |n| h (0: a switch)");
  add_override_option(c, "--particle-shifting-resolution", r.particle_shifting_resolution,
                      "A is --particle-shifting's at this R/dx and goes with R/dx, holding its diffusivity A h |v| (README)");
}

inline void add_run_options(CLI::App* c, RunArgs& r) {
  c->add_option("--case", r.preset, "hu | chen | copper | weber")->check(CLI::IsMember({"hu", "chen", "copper", "weber"}));
  c->add_option("--file", r.case_file, "TOML case file (see cases/*.toml)")->check(CLI::ExistingFile);
  add_case_options(c, r);
  c->add_option("--dimensions", r.dimensions, "2 (the paper's setting) or 3")->check(CLI::IsMember({2, 3}));
  c->add_option("--t-end", r.t_end, "end time, s (a run stops once frozen)")->check(CLI::Range(1e-6, 1e4));
  // > 0: a zero would read as "not given" and run the default 4 R/U
  auto* until = c->add_option("--flow-until", r.flow_until, "latest start of the heat stage, s")
                    ->check(positive())->check(CLI::Range(0.0, 1e4))->default_str("4 R/U");
  c->add_option("--flow-times", r.flow_times, "the same in droplet times R/U")
      ->check(positive())->check(CLI::Range(0.0, 1e3))->excludes(until)->default_str("4");
  c->add_option("--every", r.every, "field snapshot interval in the flow stage, s")->check(CLI::Range(1e-7, 1.0));
  c->add_option("--out", r.out, "output directory");
  c->add_flag("--quiet", r.quiet, "no progress lines");
  c->add_option("--threads", r.threads, "OpenMP threads of a run (a sweep: of all its runs together)")
      ->check(CLI::Range(1, 1024))->default_str("all cores");
  c->add_flag("--flow-only", r.flow_only, "no heat transfer or freezing: the run ends at --flow-until / --flow-times (default 4 R/U)");
}

// `rime sweep`'s options but --resume: a resumed sweep parses its stored arguments with these.
inline void add_sweep_options(CLI::App* c, SweepArgs& s) {
  add_run_options(c, s.base);
  add_checkpoint_options(c, s.base);
  c->add_option("--vary", s.vary, "NAME=v1,v2,...: velocity, wall_temperature, weber, radius, contact_angle, droplet_temperature (numbers) or "
                "wall_material (names, e.g. wall_material=aluminium,stainless_steel,ptfe); required but with --resume");
  c->add_option("--data", s.data_dir, "reference data directory");
}

}  // namespace rime::app
