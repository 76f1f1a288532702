// SPDX-License-Identifier: MIT
// Verification cases 4-8 of the fluid model: contact angle, momentum, dam break, penetration, early spreading, time order.
module;
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>
module rime.verify;
import rime.cases;

namespace rime {

namespace {
// Rows of a CSV whose comment lines start with '#', after its header line.
std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open reference data " + path);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::vector<double> row;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}
}  // namespace

namespace {
// A cap on the wall without gravity, from the 90-degree cap of the drop's area, sampled 40 times: its
// angle from cap height and base, its mechanical energy, and why it stopped where it blew up.
struct SessileRun { std::vector<double> t, angle_deg, energy; std::string failure; };
SessileRun run_sessile(const ContactAngleParams& p) {
  DropletImpact d;
  apply_profile(d, ModelProfile::studies);  // the case's own terms; a --model profile goes on c.model
  d.radius = p.radius; d.speed = 0.0; d.cells = p.cells; d.heat = false; d.contact_angle_deg = p.theta_deg;
  d.wall_width = 8.0; d.gap = 0.0; d.wall_viscosity = p.wall_viscosity;
  Case<2> c = droplet_on_wall<2>(d);
  c.gravity = 0.0;
  c.model.wetting = p.wetting;
  c.model.surface_force = p.surface_force;
  apply_profile(c.model, p.model);
  c.materials[0].mu = p.viscosity_factor * c.materials[0].mu;
  c.sound_speed = 1.5 * default_sound_speed(c);  // stiffer, so the contact line does not compress particles
  // every angle starts from the same 90-degree cap of the drop's area: a half disc of radius sqrt(2) R
  c.bodies.front().shape = Ball<2>{Vec<2>::Zero(), std::sqrt(2.0) * p.radius, 0.0};
  RunOptions o;
  o.t_end = p.t_end;
  o.every = p.t_end / 40.0;
  SessileRun r;
  try {
    for (const auto& s : simulate(c, o)) {
      r.t.push_back(s.t);
      r.angle_deg.push_back(2.0 * std::atan2(s.obs.height, s.obs.spreading * p.radius) * 180.0 / pi);
      r.energy.push_back(s.obs.kinetic_energy + s.obs.surface_energy);
    }
  } catch (const InstabilityError& e) {
    r.failure = std::string("; the run became unstable: ") + e.what();
  }
  return r;
}
std::string sessile_name(const std::string& base, const ContactAngleParams& p) {
  const bool paper = p.wetting == WettingModel::paper, symmetric = p.wall_viscosity == WallViscosity::symmetric;
  return base + (paper ? "-paper-" : "-") + fmt_num(p.theta_deg) + form_suffix(p.surface_force) + (symmetric ? "-symmetric" : "") +
         form_suffix(p.model);
}
std::string sessile_note(const ContactAngleParams& p) {
  return "R = " + fmt_num(p.radius) + " m, R/dx = " + std::to_string(p.cells) + ", no gravity, from a 90-degree cap, " + fmt_num(p.t_end) +
         " s, " + fmt_num(p.viscosity_factor) + " times water's viscosity";
}
}  // namespace

Verification verify_contact_angle(const ContactAngleParams& p) {
  const SessileRun r = run_sessile(p);
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= 0.5 * p.t_end) { sum += r.angle_deg[k]; ++n; }
  const double measured = r.failure.empty() && n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
  const bool paper = p.wetting == WettingModel::paper, symmetric = p.wall_viscosity == WallViscosity::symmetric;
  return {sessile_name("contact-angle", p), "static contact angle from cap height and base, deg", measured, p.theta_deg,
          std::abs(measured - p.theta_deg), 10.0,
          sessile_note(p) + ", mean over the last half (error in degrees)" +
              (paper ? "; the paper's wetting rule: reported, not judged" : "") +
              (symmetric ? "; the studies' symmetric wall viscosity (reported, not judged)" : "") + r.failure,
          !paper && !symmetric};
}

Verification verify_sessile_energy(const ContactAngleParams& p) {
  const SessileRun r = run_sessile(p);
  const double start = r.energy.empty() ? 0.0 : r.energy.front();
  const double rise = largest_rise(r.t, r.energy, 0.1 * p.t_end) / std::abs(start);
  return energy_rise_row(sessile_name("sessile-energy", p), rise, r.failure, sessile_note(p) + ", from 0.1 of it on");
}

// Without surface tension every momentum term is antisymmetric in i, j: momentum is conserved to
// round-off. CSF (eq. 23) is a body force, not a pair force, so with it the drift is reported.
Verification verify_momentum(const MomentumParams& p) {
  Case<2> c;
  c.name = "momentum";
  c.dx = p.radius / p.cells;
  c.gravity = 0.0;
  c.sigma = p.surface_tension ? 0.072 : 0.0;
  c.sound_speed = 3.0;
  c.model.heat = false;
  c.model.kernel_correction = p.kernel_correction;
  c.reference.droplet_radius = p.radius;
  const double U = 0.05;
  auto rng = std::make_shared<std::mt19937>(3u);
  c.bodies = {Body<2>{Ball<2>{Vec<2>::Zero(), p.radius}}};
  c.bodies.front().velocity_field = [rng, U](const Vec<2>&) {
    std::uniform_real_distribution<double> u(-U, U);
    return Vec<2>(u(*rng), u(*rng));
  };
  RunOptions o;
  o.t_end = p.t_end;
  Vec<2> P0 = Vec<2>::Zero();
  double M = 0.0, drift = 0.0;
  for (const auto& s : simulate(c, o)) {
    const auto& Pt = s.solver->particles();
    Vec<2> P = Vec<2>::Zero();
    double m = 0.0;
    for (std::size_t i = 0; i < Pt.size(); ++i) { P += Pt.v[i] * Pt.m[i]; m += Pt.m[i]; }
    if (s.step == 0) { P0 = P; M = m; }
    drift = std::max(drift, (P - P0).norm());
  }
  const double scale = M * U;
  const std::string name = std::string("momentum") + (p.surface_tension ? "-csf" : "") + (p.kernel_correction ? "" : "-uncorrected");
  return {name, "max |P(t) - P(0)| / (M U), free drop, random velocities", drift / scale, 0.0, drift / scale, 1e-10,
          "R/dx = " + std::to_string(p.cells) + ", U = 0.05 m/s, " + fmt_num(p.t_end) + " s" +
              (p.surface_tension ? " (CSF is not a pair force: reported, not judged)" : ""),
          !p.surface_tension};
}

namespace {
// Linear interpolation of a sampled record y(t) at t; NaN outside it.
double sampled_at(const std::vector<double>& t, const std::vector<double>& y, double at) {
  const auto it = std::lower_bound(t.begin(), t.end(), at);
  if (it == t.begin() || it == t.end()) return std::numeric_limits<double>::quiet_NaN();
  const auto k = static_cast<std::size_t>(it - t.begin());
  return y[k - 1] + (y[k] - y[k - 1]) * (at - t[k - 1]) / (t[k] - t[k - 1]);
}

struct Worst { double error = 0.0, at = 0.0; };
// The largest relative miss of the record against rows (time column t_col, value column y_col) up to t_end.
Worst worst_miss(const std::vector<std::vector<double>>& rows, std::size_t t_col, std::size_t y_col, double t_end,
                 const std::vector<double>& t, const std::vector<double>& y) {
  Worst w;
  for (const auto& r : rows) {
    const double at = r[t_col], model = at <= t_end ? sampled_at(t, y, at) : std::numeric_limits<double>::quiet_NaN();
    if (!std::isfinite(model)) continue;
    if (const double e = std::abs(model - r[y_col]) / r[y_col]; e > w.error) w = {e, at};
  }
  return w;
}
}  // namespace

std::vector<Verification> verify_dambreak(const DamBreakParams& p) {
  const double a = p.a, dx = a / p.cells;
  const Case<2> c = dam_break_case({.a = a, .dx = dx, .tank = 5.0, .walls = 2.5, .peer_matched = p.peer_matched});
  const double tscale = std::sqrt(2.0 * c.gravity / a);
  RunOptions o;
  o.t_end = p.T_end / tscale;
  o.every = 0.02 / tscale;
  // Z: the outermost liquid particle / a; H: the highest one within a spacing of the back wall / 2a
  std::vector<double> T, Z, H;
  for (const auto& s : simulate(c, o)) {
    double front = 0.0, column = 0.0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.kind[i] != Kind::fluid) continue;
      front = std::max(front, s.x[i][0]);
      if (s.x[i][0] < dx) column = std::max(column, s.x[i][1]);
    }
    T.push_back(s.t * tscale);
    Z.push_back((front + 0.5 * dx) / a);
    H.push_back((column + 0.5 * dx) / (2.0 * a));
  }
  const std::string where = "a/dx = " + std::to_string(p.cells) +
                            (p.peer_matched ? "; DualSPHysics' configuration (Wendland C2, Verlet) as in bench/, "
                                              "reported, not judged" : "");
  const bool judged = !p.peer_matched;
  const std::string suffix = p.peer_matched ? "-peer" : "";
  const auto front_mm = worst_miss(read_csv(p.data_dir + "/dambreak_front_martin_moyce_1952.csv"), 1, 2, p.T_end, T, Z);
  const auto front_ko = worst_miss(read_csv(p.data_dir + "/dambreak_front_koshizuka_oka_1996.csv"), 0, 1, p.T_end, T, Z);
  // the height table is in tau = t sqrt(g / a) = T / sqrt(2)
  std::vector<double> tau(T.size());
  std::transform(T.begin(), T.end(), tau.begin(), [](double x) { return x / std::sqrt(2.0); });
  const auto height = worst_miss(read_csv(p.data_dir + "/dambreak_height_martin_moyce_1952.csv"), 0, 1, p.T_end / std::sqrt(2.0), tau, H);
  return {
      {"dambreak" + suffix, "surge front Z = x/a, worst relative error for T <= " + fmt_num(p.T_end), front_mm.error, 0.0,
       front_mm.error, 0.10, where + ", Martin & Moyce 1952 (both column sizes), worst at T = " + fmt_num(front_mm.at), judged},
      {"dambreak-front-ko" + suffix, "surge front Z = x/L, worst relative error for T <= " + fmt_num(p.T_end), front_ko.error, 0.0,
       front_ko.error, 0.10, where + ", Koshizuka & Oka 1996, worst at T = " + fmt_num(front_ko.at), judged},
      {"dambreak-height" + suffix, "residual column height at the back wall / 2a, worst relative error for T <= " + fmt_num(p.T_end),
       height.error, 0.0, height.error, 0.10, where + ", Martin & Moyce 1952 (2.25 in), worst at tau = t sqrt(g/a) = " + fmt_num(height.at),
       judged}};
}

Verification verify_no_penetration(const PenetrationParams& p) {
  DropletImpact d;
  apply_profile(d, ModelProfile::studies);  // the verification table's terms (docs/verification.md)
  d.radius = p.radius; d.speed = p.speed; d.cells = p.cells; d.heat = false;
  Case<2> c = droplet_on_wall<2>(d);
  RunOptions o;
  o.t_end = p.t_end;
  double lowest = 1.0;
  for (const auto& s : simulate(c, o))
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (s.kind[i] == Kind::fluid) lowest = std::min(lowest, s.x[i][1]);
  const double top_layer = -0.5 * c.dx;
  return {"no-penetration", "lowest liquid particle above the wall's top layer, in dx", (lowest - top_layer) / c.dx, 0.0,
          lowest > top_layer ? 0.0 : 1.0, 0.0,
          fmt_num(p.speed) + " m/s impact, R/dx = " + std::to_string(p.cells) + ", every step to " + fmt_num(p.t_end) + " s"};
}

namespace {
// c^2 / (R U t') fitted through the origin over the window, c the observed wetted half-width
template <int D> double early_spreading_coefficient(const EarlySpreadingParams& p) {
  DropletImpact d;
  apply_profile(d, p.model);  // studies: the verification table's terms (docs/verification.md)
  d.radius = p.radius; d.speed = p.speed; d.cells = p.cells; d.heat = false; d.wall_viscosity = p.wall_viscosity;
  d.wall_width = std::ceil(2.0 * std::sqrt(4.0 * p.tau_to) + 1.0);  // the wetted width at tau_to and a radius, in whole R
  const Case<D> c = droplet_on_wall<D>(d);
  const double time_scale = droplet_time(d), tau_contact = d.gap / p.cells;
  RunOptions o;
  o.t_end = (p.tau_to + tau_contact) * time_scale;
  o.every = 0.01 * time_scale;
  double c2_tau = 0.0, tau2 = 0.0;
  for (const auto& s : simulate(c, o)) {
    const double tau = s.t / time_scale - tau_contact;
    if (tau < p.tau_from - 1e-9 || tau > p.tau_to + 1e-9) continue;
    c2_tau += s.obs.spreading * s.obs.spreading * tau;
    tau2 += tau * tau;
  }
  return tau2 > 0.0 ? c2_tau / tau2 : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

Verification verify_early_spreading(const EarlySpreadingParams& p) {
  require(p.dimension == 2 || p.dimension == 3, "dimension", p.dimension, "2 or 3");
  require(p.speed > 0.0, "speed", p.speed, "> 0 m/s (Wagner's theory is for an impact)");
  require(p.tau_from > 0.0 && p.tau_to > p.tau_from, "tau_to", p.tau_to, "above tau_from > 0");
  const double k = p.dimension == 2 ? early_spreading_coefficient<2>(p) : early_spreading_coefficient<3>(p);
  const double wagner = p.dimension == 2 ? 4.0 : 3.0;
  const bool judged = p.wall_viscosity == WallViscosity::approaching_only;
  return {std::string(p.dimension == 2 ? "early-spreading" : "early-spreading-3d") + (judged ? "" : "-symmetric") + form_suffix(p.model),
          "c^2 / (R U t') of the wetted half-width c, fitted", k, wagner, std::abs(std::sqrt(k / wagner) - 1.0), 0.10,
          fmt_num(p.speed) + " m/s, R = " + fmt_num(p.radius) + " m, R/dx = " + std::to_string(p.cells) + ", U t'/R in [" +
              fmt_num(p.tau_from) + ", " + fmt_num(p.tau_to) + "], Wagner's " +
              (p.dimension == 2 ? "2-D c^2 = 4 R U t'" : "3-D c^2 = 3 R U t'") +
              " (error relative on c)" + (judged ? "" : "; the studies' symmetric wall viscosity (reported, not judged)"),
          judged};
}

Verification verify_time_order(const ConvergenceParams& p) {
  const double R = p.radius, omega = std::sqrt(6.0 * 0.072 / (1000.0 * R * R * R)), A = 0.05 * omega;
  auto drop = [&](double dt) {
    Case<2> c;
    c.name = "time-order";
    c.dx = R / p.cells;
    c.gravity = 0.0;
    c.model.heat = false;
    c.model.dt_fixed = dt;
    c.model.integrator = p.integrator;
    c.model.verlet_euler_every = p.verlet_joins;
    c.bodies = {Body<2>{Ball<2>{Vec<2>::Zero(), R}}};
    c.bodies.front().velocity_field = [A](const Vec<2>& x) { return Vec<2>(A * x[0], -A * x[1]); };
    return c;
  };
  // n steps of t_end / n: counted, since n dt summed step by step may fall short of t_end by a rounding
  // and take one step more (a step's displacement, 6e-8 m at R/dx = 20, against errors of 1e-9 m)
  auto run = [&](long n) {
    RunOptions o;
    o.t_end = 2.0 * p.t_end;
    o.max_steps = n;
    const double dt = p.t_end / static_cast<double>(n);
    std::vector<Vec<2>> x;  // by set-up index: the solver reorders its particles every few hundred steps
    for (const auto& s : simulate(drop(dt), o)) {
      x.resize(s.x.size());
      for (std::size_t i = 0; i < s.x.size(); ++i) x[s.id[i]] = s.x[i];
    }
    return x;
  };
  // The stable step (eq. 37 at the start) is reported beside dt: it falls as dx^1.5 (the surface bound),
  // so at R/dx = 20 dt is 2.6 times it and the Verlet's coarsest run is not yet asymptotic (its finer
  // pair reads 2.38). At or below the stable step the errors, 1e-9 m and less, sit on a floor of single
  // particles' jumps (the same 2.5e-9 m against dt/8 and dt/16) and the order scatters from 0.1 to 3.4.
  double stable = 0.0;
  for (const auto& s : simulate(drop(0.0), RunOptions{.t_end = p.t_end, .max_steps = 1}))
    if (s.step == 1) stable = s.dt;
  const long n0 = p.steps;
  const double dt0 = p.t_end / static_cast<double>(n0);
  const auto ref = run(8 * n0);
  double e[3];
  for (int k = 0; k < 3; ++k) {
    const auto x = run(n0 << k);
    double worst = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, (x[i] - ref[i]).norm());
    e[k] = worst;
  }
  const double order = std::log2(e[0] / e[1]);
  const double order2 = std::log2(e[1] / e[2]);
  const double measured = std::min(order, order2);
  const bool verlet = p.integrator == Integrator::verlet;
  const bool joins = verlet && p.verlet_joins > 0;  // a first-order step every few: first order overall, reported
  return {joins ? "time-order-verlet-joins" : verlet ? "time-order-verlet" : "time-order",
          std::string("observed order of the ") + (verlet ? "Verlet leapfrog" : "predictor-corrector") + " in dt", measured, 2.0,
          std::max(0.0, 2.0 - measured), 0.2,
          (verlet ? "first-order joins every " + std::to_string(p.verlet_joins) + " steps (0: the first only); " : std::string()) +
          "oscillating drop, R/dx = " + std::to_string(p.cells) + ", dt = " + fmt_num(dt0) + " (stable step " + fmt_num(stable) +
              "), /2, /4 against /8; errors " +
              fmt_num(e[0]) + ", " + fmt_num(e[1]) + ", " + fmt_num(e[2]) + " m" + (joins ? " (reported, not judged)" : ""),
          !joins};
}

}  // namespace rime
