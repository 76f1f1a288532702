// SPDX-License-Identifier: MIT
// The rime app's subcommands; each returns the process exit code.
#pragma once
#include <csignal>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace rime::app {

struct VerifyArgs {
  std::vector<std::string> names;  // empty: all
  bool list = false;               // list the cases instead of running them
  double scale = 1.0;              // resolution multiplier
  std::string data_dir = "data";
  std::string model = "studies";   // the ModelProfile the surface cases take
};
int verify(const VerifyArgs&);

// The parameter each option sets, by its case-file name (case_parameters, parameter_ranges): the option is
// checked against that parameter's range, and the run summary says the option set it. --weber sets the
// dimensionless surface.weber, and with it surface.sigma (parameter_set_by).
inline constexpr std::pair<std::string_view, std::string_view> option_parameters[] = {
    {"--velocity", "droplet.speed"}, {"--resolution", "numerics.resolution"}, {"--wall-temperature", "wall.temperature"},
    {"--weber", "surface.weber"}, {"--physical-ice", "ice.correction"}, {"--flow-only", "run.heat"},
    {"--particle-shifting", "numerics.particle_shifting"}, {"--band-ramp", "numerics.band_ramp"},
    {"--particle-shifting-resolution", "numerics.particle_shifting_resolution"},
    {"--artificial-viscosity", "numerics.artificial_viscosity"},
    {"--artificial-viscosity-resolution", "numerics.artificial_viscosity_resolution"},
    {"--wall-viscosity", "numerics.wall_viscosity"},
    {"--model", "numerics.model"},
    {"--radius", "droplet.radius"}, {"--contact-angle", "surface.contact_angle"}, {"--droplet-temperature", "droplet.temperature"},
    {"--wall-material", "wall.material"}};
inline std::string_view parameter_of(std::string_view option) {
  for (const auto& [o, name] : option_parameters)
    if (o == option) return name;
  throw std::logic_error("the option " + std::string(option) + " sets no parameter of option_parameters");
}

// A droplet-impact run as the user describes it (command line or case file).
struct RunArgs {
  std::string preset = "hu";       // hu | chen | copper | weber
  std::string case_file;           // TOML case file: the keys it names replace the preset's values
  std::vector<std::string> given;  // the options named on the command line ("--velocity"): they replace the file's values
  double velocity = 2.0;           // m/s
  double wall_temperature = -25.0; // C
  double weber = 0.0;              // > 0: set sigma from We = rho v^2 D / sigma
  double radius = 0.0;             // m; the options from here to wall_material set the case's value where given
  double contact_angle = 0.0;      // degrees
  double droplet_temperature = 0.0;  // C
  std::string wall_material;       // a name of rime::wall_materials (data/wall_materials.csv)
  int resolution = 10;             // R_d / dx
  int dimensions = 2;              // 2 (the paper's setting) or 3
  double t_end = 10.0;             // s (the run stops earlier once frozen)
  double flow_until = 0.0;         // s: the heat stage starts by then (0: impact_run's 4 R_d / U)
  double flow_times = 0.0;         // > 0: the same in droplet times R_d / U, so a speed sweep flows alike
  double every = 2e-4;             // s between field snapshots during the flow stage
  std::string out = "out";
  int threads = 0;                 // > 0: OpenMP threads (a sweep: for all its runs together); 0: all cores
  bool quiet = false;
  bool physical_ice = false;        // ice keeps its own conductivity: the paper's eq. 31-33 correction off
  bool flow_only = false;           // no heat transfer or freezing: the run ends at flow_until (a spreading study)
  std::string wall_viscosity;       // non-empty: WallViscosity by name (else the case's, symmetric for the presets)
  std::string model;                // non-empty: the ModelProfile by name, applied before the other options
  double artificial_viscosity = 0.0;  // > 0: alpha of eq. 9 (else the case's, 0.1 for the presets)
  // > 0: alpha is that at this R/dx and goes with R/dx at every R/dx; 0: alpha at every R/dx (the paper's);
  // < 0: the case's (the presets hold the paper's alpha on lattices finer than their own: DropletImpact)
  int artificial_viscosity_resolution = -1;
  double particle_shifting = -1.0;  // >= 0: A of ParticleShifting (else the case's, 0 for the presets)
  double band_ramp = -1.0;          // >= 0: the surface band's ramp (else the case's, 0 for the presets)
  int particle_shifting_resolution = 0;  // > 0: A is that at this R/dx and goes with R/dx (DropletImpact)
  long checkpoint_steps = 0;        // > 0: a checkpoint every this many steps
  double checkpoint_seconds = 60.0; // > 0: a checkpoint every this many seconds of wall time
  std::string resume;               // non-empty: continue the run whose checkpoint is in this directory
  std::vector<std::string> command; // the command line, saved in checkpoints to rebuild the case on resume
  // A sweep's variable (sweep_variables, empty: none) and value, as given (a number, or a wall material's
  // name): set after the case file, so that a sweep over a file's case varies what it says it varies.
  std::string swept;
  std::string swept_value;
  double sweep_speed = 0.0;  // a velocity sweep's fastest speed, m/s (DropletImpact::sweep_speed), 0: none
};

// What `rime sweep --vary NAME=...` can vary: the option of each name (--wall-temperature for
// wall_temperature) and the case parameter it sets.
inline constexpr std::string_view sweep_variables[] = {"velocity", "wall_temperature", "weber", "radius", "contact_angle",
                                                       "droplet_temperature", "wall_material"};
inline std::string option_of_variable(std::string_view name) {
  std::string option = "--" + std::string(name);
  for (char& ch : option)
    if (ch == '_') ch = '-';
  return option;
}

struct RunSummary {
  double beta_max = 0.0, beta_max_connected = 0.0, extent_max = 0.0, icing_time = 0.0, final_frozen = 0.0, wall_seconds = 0.0;
  long steps = 0, particles = 0, checkpoints = 0;
  int cells = 0;                    // R_d / dx as run (a case file may set it)
  double sound_speed = 0.0;         // c of eq. 7 as run, m/s
  double alpha = 0.0, alpha_viscosity = 0.0;  // eq. 9's alpha as run and its viscosity alpha h c / 8, m^2/s
  // the case's dimensionless numbers as run (rime::ImpactNumbers): We, Re, Oh and the Stefan number
  double weber = 0.0, reynolds = 0.0, ohnesorge = 0.0, stefan = 0.0;
  int interrupted = 0;              // the signal that stopped the run, 0 if none
  double output_seconds = 0.0;      // writing HDF5, CSV, checkpoints and charts
  double solver_seconds[7] = {};    // StepTimes: neighbours, wall, colour, normal, rates sweeps, update, heat solve
  std::string h5, xdmf, csv;
  // the observers at each row of run.csv written by this process (a resumed run: from its resume on)
  std::vector<double> t, spreading, frozen_fraction;
  double flow_end = 0.0;            // s, the last flow-stage snapshot's time
  double flow_until = 0.0, droplet_time = 0.0;  // s: the flow stage's limit (RunOptions) and R/U
  double heat_from = std::numeric_limits<double>::quiet_NaN();  // s: when the heat stage began (NaN: it did not)
  // the droplet's mass off the wall and the drop (splashed) in the heat stage, a fraction (NaN: no heat stage)
  double detached_fraction = std::numeric_limits<double>::quiet_NaN();
  // the droplet's mass that splashed past the domain's edge and left the run, a fraction (rime::Observables)
  double lost_fraction = 0.0;
  std::vector<std::string> resolved_case;  // "name = value (source)", every parameter of the case as run
};
// A run's progress every 2 s of wall time: its progress line and the share of the run done, in [0, 1].
using ProgressSink = std::function<void(const std::string& line, double done)>;
// `stop`: polled at every snapshot (each row of the flow stage, each heat step); non-zero ends the run with a
// checkpoint (the signal number). `progress`, where given, takes the progress lines instead of the standard
// output (even for a quiet run).
RunSummary run_case(const RunArgs&, const std::string& stem, const volatile std::sig_atomic_t* stop = nullptr,
                    const ProgressSink* progress = nullptr);
int run(const RunArgs&);
// Sets the handlers of SIGINT and SIGTERM; they set the flag returned, which run_case polls (`stop`).
const volatile std::sig_atomic_t* catch_stop_signals();

// The runs' curves, one plot each: `stem`_spreading.svg (R/R_d through the flow stage against t in ms;
// in the heat stage the liquid is held where it lies) and, with `heat`, `stem`_frozen_fraction.svg.
struct LabelledRun { std::string label; const RunSummary* run; };
void write_curve_plots(const std::string& stem, const std::string& what, const std::vector<LabelledRun>& runs, bool heat);

struct SweepArgs {
  RunArgs base;
  std::string vary;                // name=v1,v2,...: one of sweep_variables
  std::string data_dir = "data";
  std::string resume;              // non-empty: continue the sweep in this directory (base.out)
  std::vector<std::string> command;  // the arguments after `sweep`, stored in DIR/sweep_args.txt for --resume
};
int sweep(const SweepArgs&);

}  // namespace rime::app
