// SPDX-License-Identifier: MIT
// `rime run`: one droplet impact to complete freezing, with progress, HDF5 + XDMF + CSV output and a summary.
#include "commands.hpp"
#include "svg_plot.hpp"
#include <algorithm>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <string>
#include <vector>
import rime;

namespace rime::app {

void apply_case_file(const std::string& path, DropletImpact& d);  // case_file.cpp

namespace {
// Frozen particles red, liquid blue (mushy in between by liquid fraction), wall grey: the paper's fig. 3.
template <class S> void cloud_chart(const S& s, const std::string& path, double dx) {
  std::vector<double> x, y;
  std::vector<std::string> colour;
  double reach = 0.0;
  for (std::size_t i = 0; i < s.x.size(); ++i) if (s.kind[i] != Kind::wall) reach = std::max(reach, std::abs(s.x[i][0]));
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    // the top wall layers under the droplet are enough
    if (s.kind[i] == Kind::wall && (s.x[i][1] < -2.0 * dx || std::abs(s.x[i][0]) > reach + 3.0 * dx)) continue;
    x.push_back(s.x[i][0]);
    y.push_back(s.x[i][1]);
    const int red = static_cast<int>(std::lround(220 * (1.0 - s.phi[i]))), blue = static_cast<int>(std::lround(220 * s.phi[i]));
    colour.push_back(s.kind[i] == Kind::wall ? std::string("#999999") : fmt::format("rgb({},40,{})", red, blue));
  }
  write_svg_particles(path, fmt::format("t = {:.4g} s: frozen (red) and liquid (blue)", s.t), x, y, colour, 0.5 * dx);
}

DropletImpact impact_from(const RunArgs& a) {
  DropletImpact d;
  if (a.preset == "hu") d = hu_case(a.velocity, a.resolution);
  else if (a.preset == "chen") { d = chen_case(); d.cells = a.resolution; }
  else if (a.preset == "copper") d = copper_case(a.wall_temperature, a.velocity, a.resolution);
  else if (a.preset == "weber") d = weber_case(a.weber > 0.0 ? a.weber : 140.0, a.velocity, a.resolution);
  else throw InputError("case '" + a.preset + "' is not one of hu, chen, copper, weber");
  if (a.preset == "hu" || a.preset == "weber") d.wall_temperature = a.wall_temperature;
  if (a.weber > 0.0) d.sigma = water().rho * d.speed * d.speed * 2.0 * d.radius / a.weber;
  if (!a.case_file.empty()) apply_case_file(a.case_file, d);
  return d;
}
}  // namespace

RunSummary run_case(const RunArgs& a, const std::string& stem) {
  const DropletImpact d = impact_from(a);
  require(d.wall_temperature < 0.0, "wall temperature", d.wall_temperature, "< 0 C for a freezing study");
  require(a.t_end > 0.0, "t_end", a.t_end, "> 0 s");
  const Case<2> c = droplet_on_wall<2>(d);
  RunOptions o;
  o.t_end = a.t_end;
  o.stop_frozen_fraction = 0.999;
  o.flow_until = a.flow_until > 0.0 ? a.flow_until : 4.0 * d.radius / std::max(d.speed, 0.1);
  o.settle_fraction = 0.01;
  RunWriter<2> writer(a.out, stem, c);
  RunSummary r;
  const auto t0 = std::chrono::steady_clock::now();
  double next_fields = 0.0, next_row = 0.0, next_print = 0.0;
  bool charted_heat_start = false, charted_half = false;
  for (const auto& s : simulate(c, o)) {
    r.beta_max = std::max(r.beta_max, s.obs.spreading);
    r.extent_max = std::max(r.extent_max, s.obs.extent);
    r.steps = s.step;
    r.particles = static_cast<long>(s.x.size());
    r.final_frozen = s.obs.frozen_fraction;
    r.icing_time = s.obs.icing_time;
    const bool last = s.obs.frozen_fraction >= o.stop_frozen_fraction || s.t >= a.t_end;
    if (s.stage == Stage::heat && !charted_heat_start) {
      cloud_chart(s, a.out + "/" + stem + "_cloud_spread.svg", c.dx);
      charted_heat_start = true;
    }
    if (s.obs.frozen_fraction >= 0.5 && !charted_half) {
      cloud_chart(s, a.out + "/" + stem + "_cloud_half_frozen.svg", c.dx);
      charted_half = true;
    }
    if (last) cloud_chart(s, a.out + "/" + stem + "_cloud_final.svg", c.dx);
    const double row_interval = s.stage == Stage::flow ? a.every / 10.0 : 1e-3;
    if (s.t >= next_fields || last) {
      writer.write_fields(s);
      next_fields = s.stage == Stage::flow ? s.t + a.every : s.t * 1.5 + a.every;
      next_row = s.t + row_interval;
    } else if (s.t >= next_row) {
      writer.write_observers(s);
      next_row = s.t + row_interval;
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!a.quiet && (wall >= next_print || last)) {
      const double progress = std::max(s.obs.frozen_fraction, s.stage == Stage::flow ? 0.0 : 0.01);
      const double eta = progress > 0.01 ? wall * (1.0 - progress) / progress : std::numeric_limits<double>::quiet_NaN();
      fmt::print("  t = {:9.4e} s  step {:7d}  {:5}  spreading {:5.2f}  frozen {:5.1f} %  wall {:6.1f} s  ETA {:6.1f} s\n", s.t, s.step,
                 s.stage == Stage::flow ? "flow" : "heat", s.obs.spreading, 100.0 * s.obs.frozen_fraction, wall, eta);
      next_print = wall + 2.0;
    }
  }
  writer.close();
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.h5 = writer.h5_path();
  r.xdmf = writer.xdmf_path();
  r.csv = writer.csv_path();
  return r;
}

int run(const RunArgs& a) {
  const RunSummary r = run_case(a, "run");
  fmt::print("\nsummary\n");
  fmt::print("  beta_max (wetted R/R_d)      {:.3f}\n", r.beta_max);
  fmt::print("  max lateral extent / R_d     {:.3f}\n", r.extent_max);
  fmt::print("  icing time                   {}\n", std::isnan(r.icing_time) ? std::string("not reached") : fmt::format("{:.4f} s", r.icing_time));
  fmt::print("  frozen fraction at the end   {:.4f}\n", r.final_frozen);
  fmt::print("  steps                        {}\n", r.steps);
  fmt::print("  particles                    {}\n", r.particles);
  fmt::print("  wall time                    {:.2f} s\n", r.wall_seconds);
  fmt::print("  particle-steps per second    {:.3e}\n", r.wall_seconds > 0 ? r.steps * double(r.particles) / r.wall_seconds : 0.0);
  fmt::print("  output                       {}\n                               {}\n                               {}\n", r.h5, r.xdmf, r.csv);
  return 0;
}

}  // namespace rime::app
