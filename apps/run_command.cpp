// SPDX-License-Identifier: MIT
// `rime run`: one droplet impact to complete freezing, with progress, HDF5 + XDMF + CSV output and a summary.
#include "commands.hpp"
#include "svg_plot.hpp"
#include <algorithm>
#include <chrono>
#include <csignal>
#include <memory>
#include <optional>
#include <string_view>
#include <utility>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <omp.h>
#include <string>
#include <vector>
#include "case_resolution.hpp"  // last: it imports rime
import rime;

namespace rime::app {

namespace {
// Frozen particles red, liquid blue (mushy in between by liquid fraction), wall grey: the paper's fig. 3;
// in 3-D the particles within half a spacing of the plane y = 0 through the impact axis.
template <int D> void cloud_chart(const Snapshot<D>& s, const std::string& path, double dx) {
  constexpr int up = D - 1;
  std::vector<double> x, y;
  std::vector<std::string> colour;
  double reach = 0.0;
  for (std::size_t i = 0; i < s.x.size(); ++i) if (s.kind[i] != Kind::wall) reach = std::max(reach, std::abs(s.x[i][0]));
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (up == 2 && std::abs(s.x[i][1]) > 0.5 * dx) continue;
    // the top wall layers under the droplet are enough
    if (s.kind[i] == Kind::wall && (s.x[i][up] < -2.0 * dx || std::abs(s.x[i][0]) > reach + 3.0 * dx)) continue;
    x.push_back(s.x[i][0]);
    y.push_back(s.x[i][up]);
    const int red = static_cast<int>(std::lround(220 * (1.0 - s.phi[i]))), blue = static_cast<int>(std::lround(220 * s.phi[i]));
    colour.push_back(s.kind[i] == Kind::wall ? std::string("#999999") : fmt::format("rgb({},40,{})", red, blue));
  }
  write_svg_particles(path, fmt::format("t = {:.4g} s: frozen (red) and liquid (blue)", s.t), x, y, colour, 0.5 * dx);
}

// The loop's own variables, saved in a checkpoint in this order.
struct LoopState {
  double next_fields = 0.0, next_row = 0.0, charted_heat_start = 0.0, charted_half = 0.0, beta_max = 0.0, extent_max = 0.0,
         wall_before = 0.0, beta_max_connected = 0.0;
  double flow_end = 0.0;  // a run resumed in the heat stage has no flow snapshot of its own: the spreading curve ends here
  std::vector<double> values() const {
    return {next_fields, next_row, charted_heat_start, charted_half, beta_max, extent_max, wall_before, beta_max_connected, flow_end};
  }
  static LoopState from(const std::vector<double>& v) {
    require(v.size() == 9, "checkpoint loop values", static_cast<double>(v.size()), "9 (a checkpoint of another rime version?)");
    return {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]};
  }
};
}  // namespace

namespace {
RunOptions run_options(const RunArgs& a, const DropletImpact& d) {
  RunOptions o = impact_run(d, a.t_end);
  if (a.flow_until > 0.0) o.flow_until = a.flow_until;
  if (a.flow_times > 0.0) o.flow_until = a.flow_times * droplet_time(d);
  if (a.flow_only) { o.heat_stage = false; o.t_end = o.flow_until; }
  // snapshots at the flow's row interval (write_output), not every step: the observers' surface energy
  // (rime.observe outline_length) costs more than a flow step; and at each checkpoint step
  o.every = a.every / 10.0;
  o.every_steps = a.checkpoint_steps;
  return o;
}

// A resumed run continues from its checkpoint: the solver's state, the loop's variables and the output
// files as they were when it was saved.
template <int D> struct RunStart {
  std::optional<Checkpoint<D>> resume;
  std::unique_ptr<RunWriter<D>> writer;
  LoopState loop;
};
template <int D>
RunStart<D> start_run(const RunArgs& a, const Case<D>& c, const std::string& stem, const std::string& checkpoint_path) {
  RunStart<D> start;
  if (a.resume.empty()) {
    start.writer = std::make_unique<RunWriter<D>>(a.out, stem, c);
    return start;
  }
  CheckpointExtras extras;
  start.resume = load_checkpoint<D>(checkpoint_path, &extras);
  start.loop = LoopState::from(extras.values);
  start.writer = std::make_unique<RunWriter<D>>(a.out, stem, c, extras.writer);
  if (!a.quiet)
    fmt::print("  resuming at step {} (t = {:.6e} s) from {}\n", start.resume->solver.step, start.resume->solver.t, checkpoint_path);
  if (!start.writer->notice().empty()) fmt::print(stderr, "rime: {}\n", start.writer->notice());
  return start;
}

// A resumed run's maxima start from those of the run before it.
template <int D> RunSummary summary_at_start(const ResolvedCase& resolved, const Case<D>& c, const LoopState& loop) {
  RunSummary r;
  for (const auto& p : resolved.parameters) r.resolved_case.push_back(fmt::format("{} = {} ({})", p.name, p.value, p.source));
  r.sound_speed = c.sound_speed;
  const ImpactNumbers numbers = impact_numbers(resolved.impact);
  r.weber = numbers.weber;
  r.reynolds = numbers.reynolds;
  r.ohnesorge = numbers.ohnesorge;
  r.stefan = numbers.stefan;
  r.alpha = c.model.artificial_viscosity;
  r.alpha_viscosity = artificial_viscosity_of(c);
  r.beta_max = loop.beta_max;
  r.beta_max_connected = loop.beta_max_connected;
  r.extent_max = loop.extent_max;
  r.flow_end = loop.flow_end;
  return r;
}

// The wall time of the run, the part before its resume included.
struct WallClock {
  double before = 0.0;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double operator()() const { return before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
};

template <int D> void record(const Snapshot<D>& s, int cells, RunSummary& r) {
  r.beta_max = std::max(r.beta_max, s.obs.spreading);
  r.beta_max_connected = std::max(r.beta_max_connected, s.obs.connected_spreading);
  r.extent_max = std::max(r.extent_max, s.obs.extent);
  r.steps = s.step;
  r.particles = static_cast<long>(s.x.size());
  r.cells = cells;
  r.final_frozen = s.obs.frozen_fraction;
  r.icing_time = s.obs.icing_time;
  const auto& times = s.solver->times();
  const double solver_times[] = {times.neighbours, times.wall_sweep, times.colour_sweep, times.normal_sweep,
                                 times.rates_sweep, times.update, times.heat_solve};
  std::copy(std::begin(solver_times), std::end(solver_times), r.solver_seconds);
}

// The loop's flags say which charts are drawn, so that a resumed run does not draw them again.
template <int D> void chart_milestones(const Snapshot<D>& s, bool last, const std::string& prefix, double dx, LoopState& loop) {
  if (s.stage == Stage::heat && loop.charted_heat_start == 0.0) {
    cloud_chart(s, prefix + "_cloud_spread.svg", dx);
    loop.charted_heat_start = 1.0;
  }
  if (s.obs.frozen_fraction >= 0.5 && loop.charted_half == 0.0) {
    cloud_chart(s, prefix + "_cloud_half_frozen.svg", dx);
    loop.charted_half = 1.0;
  }
  if (last) cloud_chart(s, prefix + "_cloud_final.svg", dx);
}

// Freezing is slow after the flow stage: the field snapshots then grow further apart and the rows come
// every ms.
// In the flow stage the stepper yields a snapshot a row (run_options), each one a row.
template <int D> void write_output(const Snapshot<D>& s, bool last, double every, RunWriter<D>& writer, LoopState& loop, RunSummary& r) {
  const double row_interval = s.stage == Stage::flow ? every / 10.0 : 1e-3;
  const bool fields = s.t >= loop.next_fields || last, row = fields || s.stage == Stage::flow || s.t >= loop.next_row;
  if (fields) {
    writer.write_fields(s);
    loop.next_fields = s.stage == Stage::flow ? s.t + every : s.t * 1.5 + every;
  } else if (row) {
    writer.write_observers(s);
  }
  if (row) {
    loop.next_row = s.t + row_interval;
    r.t.push_back(s.t);
    r.spreading.push_back(s.obs.spreading);
    r.frozen_fraction.push_back(s.obs.frozen_fraction);
  }
  if (s.stage == Stage::flow) r.flow_end = s.t;
  if (s.stepper) r.heat_from = s.stepper->heat_from;
  if (s.stage == Stage::heat) r.detached_fraction = s.obs.detached_fraction;  // fixed when the heat stage starts
  r.lost_fraction = s.obs.lost_fraction;
}

// Where a run is: the share done (the flow stage to its end, then the heat stage to the frozen fraction
// the run stops at, each half of a run that has both) and each stage's ETA, from the wall time the stage
// has taken so far. The heat stage's time is unknown until freezing is under way; a flow that ends at rest
// gets the ETA of its limit as a bound.
struct Progress {
  double heat_began = -1.0;  // wall time at the heat stage's first snapshot, s
  template <int D> double done(const Snapshot<D>& s, const RunOptions& o) const {
    const double flow = std::min(1.0, s.t / o.flow_until);
    if (!o.heat_stage) return flow;
    return s.stage == Stage::flow ? 0.5 * flow : 0.5 + 0.5 * std::min(1.0, s.obs.frozen_fraction / o.stop_frozen_fraction);
  }
  template <int D> std::string line(const Snapshot<D>& s, const RunOptions& o, const WallClock& wall) {
    std::string eta = "     - ";
    if (s.stage == Stage::flow && s.t > 0.0) {
      // a flow that waits for rest (settle_hold) ends by flow_until, but when is not known; a flow-only run
      // (no heat stage) ends at flow_until, at rest or not
      const double to_limit = wall() * std::max(0.0, o.flow_until - s.t) / s.t;
      const bool to_rest = o.settle_hold > 0.0 && o.heat_stage;
      eta = to_rest ? fmt::format("<= {:.1f} s (flow, to rest)", to_limit) : fmt::format("{:6.1f} s (flow)", to_limit);
    } else if (s.stage == Stage::heat) {
      if (heat_began < 0.0) heat_began = wall();
      const double frozen = s.obs.frozen_fraction;
      if (frozen > 0.01)
        eta = fmt::format("{:6.1f} s (heat)", (wall() - heat_began) * std::max(0.0, o.stop_frozen_fraction - frozen) / frozen);
    }
    return fmt::format("t = {:9.4e} s  step {:7d}  {:5}  spreading {:5.2f}  frozen {:5.1f} %  wall {:6.1f} s  ETA {}", s.t, s.step,
                       s.stage == Stage::flow ? "flow" : "heat", s.obs.spreading, 100.0 * s.obs.frozen_fraction, wall(), eta);
  }
};

// The loop's variables go with the solver's state, so that a resumed run continues as if never stopped.
template <int D>
void save(const Snapshot<D>& s, const RunArgs& a, const std::string& path, const WallClock& wall, RunWriter<D>& writer, LoopState& loop,
          RunSummary& r) {
  loop.beta_max = r.beta_max;
  loop.beta_max_connected = r.beta_max_connected;
  loop.extent_max = r.extent_max;
  loop.flow_end = r.flow_end;
  loop.wall_before = wall();
  const Stopwatch watch(r.output_seconds);
  writer.flush();
  save_checkpoint(path, s.checkpoint(), {a.command, loop.values(), writer.state()});
  ++r.checkpoints;
}

template <int D>
RunSummary run_case_in(const RunArgs& a, const ResolvedCase& resolved, const std::string& stem, const volatile std::sig_atomic_t* stop,
                       const ProgressSink* sink) {
  const DropletImpact& d = resolved.impact;
  const Case<D> c = droplet_on_wall<D>(d);
  const RunOptions o = run_options(a, d);
  const std::string checkpoint_path = a.out + "/checkpoint.h5";
  auto [resume, writer, loop] = start_run(a, c, stem, checkpoint_path);
  writer->write_parameters(resolved.parameters);
  RunSummary r = summary_at_start(resolved, c, loop);
  r.flow_until = o.flow_until;
  r.droplet_time = droplet_time(d);
  const WallClock wall{loop.wall_before};
  Progress progress;
  double next_print = 0.0, next_checkpoint = a.checkpoint_seconds > 0.0 ? a.checkpoint_seconds : 1e300;
  for (const auto& s : simulate(c, o, std::move(resume))) {
    if (!s.failure.empty()) {  // the run is unstable: keep its last good state for inspection
      const Stopwatch watch(r.output_seconds);
      writer->write_fields(s);
      fmt::print(stderr, "rime: unstable; the last good state (step {}, t = {:.6e} s) is the last field snapshot of {}\n",
                 s.step, s.t, writer->h5_path());
      continue;  // the generator throws next
    }
    const bool last = s.obs.frozen_fraction >= o.stop_frozen_fraction || s.t >= o.t_end;
    if (s.scheduled) {  // the others come at checkpoint steps only: the output is the same with or without them
      record(s, d.cells, r);
      const Stopwatch watch(r.output_seconds);
      chart_milestones(s, last, a.out + "/" + stem, c.dx, loop);
      write_output(s, last, a.every, *writer, loop, r);
    }
    if ((!a.quiet || sink) && (wall() >= next_print || last)) {
      const std::string line = progress.line(s, o, wall);
      if (sink) (*sink)(line, progress.done(s, o));
      else fmt::print("  {}\n", line);
      next_print = wall() + 2.0;
    }
    if (stop && *stop) {  // SIGINT or SIGTERM: a final checkpoint, the output closed, then out
      save(s, a, checkpoint_path, wall, *writer, loop, r);
      r.interrupted = static_cast<int>(*stop);
      break;
    }
    if (!last && ((a.checkpoint_steps > 0 && s.step > 0 && s.step % a.checkpoint_steps == 0) || wall() >= next_checkpoint)) {
      save(s, a, checkpoint_path, wall, *writer, loop, r);
      next_checkpoint = wall() + a.checkpoint_seconds;
    }
  }
  {
    const Stopwatch watch(r.output_seconds);
    writer->close();
  }
  r.wall_seconds = wall();
  r.h5 = writer->h5_path();
  r.xdmf = writer->xdmf_path();
  r.csv = writer->csv_path();
  return r;
}
}  // namespace

void write_curve_plots(const std::string& stem, const std::string& what, const std::vector<LabelledRun>& runs, bool heat) {
  std::vector<Series> spreading, frozen;
  for (const auto& [label, r] : runs) {
    Series beta{label, {}, {}, false, false}, phi{label, {}, {}, false, false};
    for (std::size_t i = 0; i < r->t.size(); ++i) {
      if (r->t[i] <= r->flow_end) { beta.x.push_back(1e3 * r->t[i]); beta.y.push_back(r->spreading[i]); }
      phi.x.push_back(r->t[i]);
      phi.y.push_back(r->frozen_fraction[i]);
    }
    spreading.push_back(std::move(beta));
    frozen.push_back(std::move(phi));
  }
  write_svg_plot(stem + "_spreading.svg", "spreading in the flow stage, " + what, "t, ms", "R / R_d", spreading);
  if (heat) write_svg_plot(stem + "_frozen_fraction.svg", "frozen fraction, " + what, "t, s", "frozen fraction", frozen);
}

RunSummary run_case(const RunArgs& a, const std::string& stem, const volatile std::sig_atomic_t* stop, const ProgressSink* sink) {
  const ResolvedCase resolved = resolve(a);
  require(a.t_end > 0.0, "t_end", a.t_end, "> 0 s");
  require(a.dimensions == 2 || a.dimensions == 3, "dimensions", a.dimensions, "2 or 3");
  return a.dimensions == 3 ? run_case_in<3>(a, resolved, stem, stop, sink) : run_case_in<2>(a, resolved, stem, stop, sink);
}

namespace {
// LAMMPS-style: where the wall time of this process went.
void print_performance(const RunSummary& r) {
  const char* names[] = {"neighbour search", "wall sweep", "colour + correction sweep", "normal + curvature sweep", "rates sweep",
                         "update (integrate, phase)", "implicit heat solve"};
  double accounted = r.output_seconds;
  fmt::print("\nperformance: {} steps, {:.1f} steps/s, {:.3e} particle-steps/s, {:.2f} s wall\n", r.steps,
             r.wall_seconds > 0 ? r.steps / r.wall_seconds : 0.0, r.wall_seconds > 0 ? r.steps * double(r.particles) / r.wall_seconds : 0.0,
             r.wall_seconds);
  fmt::print("  {:<28} {:>10} {:>7}\n", "section", "time (s)", "share");
  auto line = [&](const char* name, double t) {
    fmt::print("  {:<28} {:>10.3f} {:>6.1f}%\n", name, t, r.wall_seconds > 0 ? 100.0 * t / r.wall_seconds : 0.0);
  };
  for (int k = 0; k < 7; ++k) { line(names[k], r.solver_seconds[k]); accounted += r.solver_seconds[k]; }
  line("output (HDF5, CSV, charts)", r.output_seconds);
  line("other (observers, checks)", std::max(0.0, r.wall_seconds - accounted));
}

// A signal handler may only set a flag of this type; the run loop polls it at every snapshot.
// It is the app's one global: nothing else is reachable from a handler.
volatile std::sig_atomic_t received_signal = 0;
extern "C" void on_stop_signal(int signal) { received_signal = signal; }
}  // namespace

const volatile std::sig_atomic_t* catch_stop_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return &received_signal;
}

int run(const RunArgs& a) {
  if (a.threads > 0) omp_set_num_threads(a.threads);
  const RunSummary r = run_case(a, "run", catch_stop_signals());
  if (r.interrupted) {
    fmt::print(stderr,
               "rime: stopped by signal {} at step {}; output closed, checkpoint {}/checkpoint.h5 (continue with rime run --resume {})\n",
               r.interrupted, r.steps, a.out, a.out);
    return 128 + r.interrupted;
  }
  if (a.resume.empty())  // a resumed run has this process's rows only: its curves are in run.csv
    write_curve_plots(a.out + "/run", "case " + (a.case_file.empty() ? a.preset : a.case_file),
                      {{a.dimensions == 3 ? "rime (3-D)" : "rime (2-D)", &r}}, !a.flow_only);
  fmt::print("\ncase as run (where each value came from: preset, file or flag)\n");
  for (const auto& line : r.resolved_case) fmt::print("  {}\n", line);
  fmt::print("\nsummary\n");
  fmt::print("  beta_max (wetted R/R_d)      {:.3f}\n", r.beta_max);
  fmt::print("  the same, connected band     {:.3f}\n", r.beta_max_connected);
  fmt::print("  max lateral extent / R_d     {:.3f}\n", r.extent_max);
  const std::string icing = a.flow_only ? std::string("none (--flow-only)")
                           : std::isnan(r.icing_time) ? std::string("not reached") : fmt::format("{:.4f} s", r.icing_time);
  if (!a.flow_only && !std::isnan(r.heat_from))
    fmt::print("  flow stage                   {:.3f} ms ({:.1f} R/U), {}\n", 1e3 * r.heat_from, r.heat_from / r.droplet_time,
               r.heat_from < r.flow_until ? "ended at rest" : "ended at its limit (--flow-until), not at rest");
  if (!std::isnan(r.detached_fraction))
    fmt::print("  detached in the heat stage   {:.3g} % of the droplet's mass\n", 100.0 * r.detached_fraction);
  if (r.lost_fraction > 0.0)
    fmt::print("  splashed out of the domain   {:.3g} % of the droplet's mass, taken out of the run\n", 100.0 * r.lost_fraction);
  fmt::print("  icing time                   {}\n", icing);
  fmt::print("  frozen fraction at the end   {:.4f}\n", r.final_frozen);
  fmt::print("  steps                        {}\n", r.steps);
  fmt::print("  particles                    {}\n", r.particles);
  fmt::print("  sound speed                  {:.4g} m/s\n", r.sound_speed);
  fmt::print("  artificial viscosity alpha   {:.4g} (alpha h c / 8 = {:.3g} m^2/s)\n", r.alpha, r.alpha_viscosity);
  fmt::print("  wall time                    {:.2f} s\n", r.wall_seconds);
  fmt::print("  particle-steps per second    {:.3e}\n", r.wall_seconds > 0 ? r.steps * double(r.particles) / r.wall_seconds : 0.0);
  print_performance(r);
  constexpr const char* indent = "\n                               ";
  fmt::print("  output                       {}{}{}{}{}\n", r.h5, indent, r.xdmf, indent, r.csv);
  return 0;
}

}  // namespace rime::app
