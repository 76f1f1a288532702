// SPDX-License-Identifier: MIT
// Verification cases 1-4 of the fluid model: hydrostatic tank, Laplace law, drop oscillation, contact angle.
module;
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>
module rime.verify;

namespace rime {

namespace {
Case<2> quiet_case(const std::string& name, double dx) {
  Case<2> c;
  c.name = name;
  c.dx = dx;
  c.model.heat = false;
  return c;
}

// An open tank: bottom and two side walls around a liquid block [0, W] x [0, H].
void add_tank(Case<2>& c, double W, double wall_height) {
  const double dx = c.dx;
  const int L = wall_layers(Gaussian<2>{c.model.h_over_dx * dx}.support(), dx);
  const double t = L * dx;
  c.bodies.push_back({Box<2>{Vec<2>(-t, -t), Vec<2>(W + t, 0.0)}, Kind::wall});
  c.bodies.push_back({Box<2>{Vec<2>(-t, 0.0), Vec<2>(0.0, wall_height)}, Kind::wall});
  c.bodies.push_back({Box<2>{Vec<2>(W, 0.0), Vec<2>(W + t, wall_height)}, Kind::wall});
}

Case<2> free_drop(const std::string& name, double R, int cells) {
  Case<2> c = quiet_case(name, R / cells);
  c.gravity = 0.0;
  c.bodies = {Body<2>{Ball<2>{Vec<2>::Zero(), R}}};
  c.reference.droplet_radius = R;
  return c;
}

double mean_inner_pressure(const Snapshot<2>& s, double R) {
  double sum = 0.0;
  int n = 0;
  Vec<2> centre = Vec<2>::Zero();
  int nf = 0;
  for (std::size_t i = 0; i < s.x.size(); ++i) if (s.kind[i] == Kind::fluid) { centre += s.x[i]; ++nf; }
  centre /= std::max(nf, 1);
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (s.kind[i] == Kind::fluid && (s.x[i] - centre).norm() < 0.5 * R) { sum += s.p[i]; ++n; }
  return n ? sum / n : 0.0;
}
}  // namespace

std::vector<Verification> verify_hydrostatic(const HydrostaticParams& p) {
  const double H = p.height, dx = H / p.cells;
  Case<2> c = quiet_case("hydrostatic", dx);
  c.sigma = 0.0;
  c.model.density_diffusion = p.density_diffusion;
  c.bodies.push_back({Box<2>{Vec<2>(0.0, 0.0), Vec<2>(H, H)}, Kind::fluid});
  c.bodies.back().hydrostatic = true;
  add_tank(c, H, 1.25 * H);
  const double c0 = default_sound_speed(c);
  RunOptions o;
  o.t_end = p.crossings * H / c0;
  o.every = o.t_end / 50.0;
  double vmax_late = 0.0, p_bottom = 0.0;
  for (const auto& s : simulate(c, o)) {
    if (s.t < 0.5 * o.t_end) continue;
    double vmax = 0.0, psum = 0.0;
    int n = 0;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.kind[i] != Kind::fluid) continue;
      vmax = std::max(vmax, s.v[i].norm());
      if (s.x[i][1] < dx && std::abs(s.x[i][0] - 0.5 * H) < 0.25 * H) { psum += s.p[i]; ++n; }
    }
    vmax_late = std::max(vmax_late, vmax);
    p_bottom = psum / n;
  }
  const double rho = c.materials[0].rho, g = c.gravity;
  const double expected_p = rho * g * (H - 0.5 * dx);  // the bottom layer sits dx/2 above the floor
  const std::string note = "H = " + std::to_string(H) + " m, H/dx = " + std::to_string(p.cells) + ", " +
                           std::to_string(p.crossings) + " acoustic crossings, c = " + std::to_string(c0) + " m/s";
  const std::string form = form_suffix(p.density_diffusion);
  Verification still{"hydrostatic-rest" + form, "max |v| / sqrt(g H) over the second half", vmax_late / std::sqrt(g * H), 0.0,
                     vmax_late / std::sqrt(g * H), 0.01, note};
  Verification bottom{"hydrostatic-pressure" + form, "bottom-layer pressure, Pa", p_bottom, expected_p,
                      std::abs(p_bottom - expected_p) / expected_p, 0.02, note};
  return {still, bottom};
}

Verification verify_laplace(const LaplaceParams& p) {
  Case<2> c = free_drop("laplace", p.radius, p.cells);
  c.model.surface_force = p.surface_force;
  c.model.density_diffusion = p.density_diffusion;
  apply_profile(c.model, p.model);
  // The drop starts at zero pressure and rings: at R/dx = 40 about one period a capillary time, still
  // +-0.5 sigma/R after four. A plain mean over the last two thirds covers under three periods and
  // moved by several % with the sampling, so the level is fitted with its damped ringing (settled_level).
  const double t_cap = std::sqrt(c.materials[0].rho * std::pow(p.radius, 3) / c.sigma);
  RunOptions o;
  o.t_end = p.capillary_times * t_cap;
  o.every = o.t_end / 600.0;
  std::vector<double> t, inner;
  for (const auto& s : simulate(c, o))
    if (s.t > o.t_end / 3.0) { t.push_back(s.t); inner.push_back(mean_inner_pressure(s, p.radius)); }
  double plain = 0.0;
  for (double v : inner) plain += v;
  plain /= static_cast<double>(std::max<std::size_t>(inner.size(), 1));
  const double measured = settled_level(t, inner), expected = c.sigma / p.radius;
  return {"laplace-R" + std::to_string(p.radius * 1e3).substr(0, 3) + "mm" + form_suffix(p.surface_force) +
              form_suffix(p.density_diffusion) + form_suffix(p.model), "inside pressure - outside, Pa", measured, expected,
          std::abs(measured - expected) / expected, 0.05,
          "R/dx = " + std::to_string(p.cells) + ", " + fmt_num(p.capillary_times) +
              " capillary times sqrt(rho R^3/sigma), level of the damped ringing over the last two thirds (plain mean " + fmt_num(plain) +
              " Pa)"};
}

double surface_roughness(const std::vector<Vec<2>>& x, const Vec<2>& centre, double dx) {
  double outline = 0.0;
  for (const auto& xi : x) outline = std::max(outline, (xi - centre).norm());
  const int bins = std::max(1, static_cast<int>(2.0 * pi * outline / (2.0 * dx)));
  std::vector<double> outer(bins, 0.0);
  for (const auto& xi : x) {
    const Vec<2> d = xi - centre;
    const int b = std::min(bins - 1, static_cast<int>((std::atan2(d[1], d[0]) + pi) / (2.0 * pi) * bins));
    outer[b] = std::max(outer[b], d.norm());
  }
  double m = 0.0, m2 = 0.0;
  int filled = 0;  // bins with no particle (a gap in the outline) do not count
  for (double r : outer)
    if (r > 0.0) { m += r; m2 += r * r; ++filled; }
  if (filled == 0) return 0.0;
  m /= filled;
  m2 /= filled;
  return std::sqrt(std::max(0.0, m2 - m * m)) / dx;
}

// What the default closure's Laplace agreement cancels (reported, not judged): on the drop at rest, over
// the band of particles with a valid normal, the curvature of both closures (weighted by V |n|) against
// 1/R, sum V |n| (the colour's jump the doubled force assumes) and sum V |s| per unit length against 1/2,
// and the outline's roughness in spacings.
std::vector<Verification> verify_surface_band(const SurfaceBandParams& p) {
  Case<2> c = free_drop("surface-band", p.radius, p.cells);
  const double R = p.radius, t_cap = std::sqrt(c.materials[0].rho * R * R * R / c.sigma);
  RunOptions o;
  o.t_end = p.capillary_times * t_cap;
  o.every = o.t_end;
  double shepard = 0.0, consistent = 0.0, n_sum = 0.0, s_sum = 0.0, roughness = 0.0;
  for (const auto& s : simulate(c, o)) {
    if (s.t < 0.999 * o.t_end) continue;
    const auto& solver = *s.solver;
    const auto& P = solver.particles();
    const auto& aux = solver.aux();
    std::vector<double> inv_rho(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) inv_rho[i] = 1.0 / P.rho[i];
    const Context<2> ctx{P, aux, solver.setup().constants, Gaussian<2>{solver.setup().constants.h}.W(0.0), inv_rho};
    Vec<2> centre = Vec<2>::Zero();
    for (const auto& xi : P.x) centre += xi;
    roughness = surface_roughness(P.x, centre / static_cast<double>(P.size()), c.dx);
    for (std::size_t i = 0; i < P.size(); ++i) {
      if (P.kind[i] != Kind::fluid || aux.nhat[i].isZero()) continue;
      ShepardCurvature<2>::Sum a;
      ConsistentCurvature<2>::Sum b;
      for_each_pair(solver.pairs(), P.x, aux.L, i, [&](const Pair<2>& q) {
        ShepardCurvature<2>{}(ctx, q, a);
        ConsistentCurvature<2>{}(ctx, q, b);
      });
      const double w = ctx.V(i) * aux.n[i].norm();
      shepard -= w * ShepardCurvature<2>::divergence(ctx, i, a);
      consistent -= w * ConsistentCurvature<2>::divergence(b, aux.n[i].norm());
      n_sum += w;
      s_sum += ctx.V(i) * b.s.norm();
    }
  }
  const std::string note = "drop at rest, R = " + fmt_num(R) + " m, R/dx = " + std::to_string(p.cells) + ", after " +
                           fmt_num(p.capillary_times) + " capillary times; over the particles with a valid normal";
  auto row = [&](const std::string& name, const std::string& quantity, double measured, double expected) {
    const double error = expected != 0.0 ? std::abs(measured / expected - 1.0) : measured;
    return Verification{"surface-band-" + name, quantity, measured, expected, error, 0.0, note, false};
  };
  const double perimeter = 2.0 * pi * R;
  return {row("curvature", "curvature x R, default closure (Shepard-renormalised)", shepard / n_sum * R, 1.0),
          row("curvature-consistent", "curvature x R, consistent closure (first-moment corrected)", consistent / n_sum * R, 1.0),
          row("n", "sum V |n| / (2 pi R), the colour jump the doubled force assumes", n_sum / perimeter, 0.5),
          row("s", "sum V |s| / (2 pi R), s = sum V grad W", s_sum / perimeter, 0.5),
          row("roughness", "rms scatter of the outline in spacings (surface_roughness)", roughness, 0.0)};
}

namespace {
// Ixx - Iyy of a drop started from the circle with the mode's velocity field v = eps omega (x, -y), so that
// r(t) = R (1 + eps sin(omega t) cos 2 theta), and its mechanical energy (kinetic + surface), sampled 200
// times a period.
struct Ringing { double period; std::vector<double> t, d, energy; std::string failure; };
Ringing ring_mode_2(const OscillationParams& p) {
  Case<2> c = free_drop("oscillation", p.radius, p.cells);
  c.model.surface_force = p.surface_force;
  apply_profile(c.model, p.model);
  const double R = p.radius, rho = c.materials[0].rho;
  const double omega = std::sqrt(6.0 * c.sigma / (rho * R * R * R));
  Ringing r{2.0 * pi / omega, {}, {}, {}, {}};
  const double A = p.eps * omega;
  c.bodies.front().velocity_field = [A](const Vec<2>& x) { return Vec<2>(A * x[0], -A * x[1]); };
  RunOptions o;
  o.t_end = p.periods * r.period;
  o.every = r.period / 200.0;
  try {
    for (const auto& s : simulate(c, o)) {
      double d = 0.0;
      for (std::size_t i = 0; i < s.x.size(); ++i) d += s.x[i][0] * s.x[i][0] - s.x[i][1] * s.x[i][1];
      r.t.push_back(s.t);
      r.d.push_back(d);
      r.energy.push_back(s.obs.kinetic_energy + s.obs.surface_energy);
    }
  } catch (const InstabilityError& e) {
    r.failure = std::string("; the run became unstable: ") + e.what();
  }
  return r;
}
// The name of a drop case: its base, then the closure's and the profile's suffixes.
std::string named(const std::string& base, const OscillationParams& p) {
  return base + form_suffix(p.surface_force) + form_suffix(p.model);
}
std::string describe(const OscillationParams& p) {
  return "R = " + fmt_num(p.radius) + " m, R/dx = " + std::to_string(p.cells) + ", eps = " + fmt_num(p.eps);
}
}  // namespace

// The period is read off the zero crossings of Ixx - Iyy.
Verification verify_oscillation(const OscillationParams& p) {
  const Ringing r = ring_mode_2(p);
  std::vector<double> crossings;
  for (std::size_t k = 1; k < r.t.size(); ++k)
    if (r.t[k] > 0.1 * r.period && r.d[k - 1] * r.d[k] < 0.0)
      crossings.push_back(r.t[k - 1] + (r.t[k] - r.t[k - 1]) * r.d[k - 1] / (r.d[k - 1] - r.d[k]));
  // a run that blew up is not judged by the crossings it had before
  const double measured = crossings.size() >= 2 && r.failure.empty() ? 2.0 * (crossings[1] - crossings[0])
                                                                      : std::numeric_limits<double>::quiet_NaN();
  return {named("oscillation", p), "mode-2 period, s", measured, r.period,
          std::abs(measured - r.period) / r.period, 0.05,
          describe(p) + ", " + std::to_string(crossings.size()) + " zero crossings of Ixx - Iyy" + r.failure};
}

namespace {
// The largest |Ixx - Iyy| over the last of `periods`, over the first swing's (which peaks at T/4); NaN for
// a run that became unstable.
double last_swing_over_first(const Ringing& r, double periods) {
  double first = 0.0, last = 0.0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    if (r.t[k] <= 0.5 * r.period) first = std::max(first, std::abs(r.d[k]));
    if (r.t[k] >= (periods - 1.0) * r.period) last = std::max(last, std::abs(r.d[k]));
  }
  return first > 0.0 && r.failure.empty() ? last / first : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

Verification verify_oscillation_damping(const OscillationParams& p) {
  const Ringing r = ring_mode_2(p);
  const double ratio = last_swing_over_first(r, p.periods);
  return {named("oscillation-damping", p), "largest |Ixx - Iyy| over the last period / the first swing's", ratio, 1.0,
          std::isfinite(ratio) ? std::max(0.0, ratio - 1.0) : ratio, 0.05,
          describe(p) + ", " + fmt_num(p.periods) + " periods, water's viscosity: an unforced drop cannot gain amplitude" + r.failure};
}

// A viscous drop's swing falls: the largest |Ixx - Iyy| over the last period, over the first swing's, is at
// most exp(-4 nu t / R^2) with water's nu alone (the amplitude's decay rate 2 n (n - 1) nu / R^2 of a 2-D
// mode n, by Lamb's dissipation of the irrotational mode) and t = (periods - 1.25) T, from the first swing's
// peak at T/4 to the start of the last period: the least decay a drop with water's viscosity can have.
Verification verify_oscillation_decay(const OscillationParams& p) {
  const Ringing r = ring_mode_2(p);
  const Material w = water();
  const double nu = w.mu / w.rho, elapsed = (p.periods - 1.25) * r.period;
  const double bound = std::exp(-4.0 * nu * elapsed / (p.radius * p.radius));
  const double ratio = last_swing_over_first(r, p.periods);
  return {named("oscillation-decay", p), "largest |Ixx - Iyy| over the last period / the first swing's", ratio, bound,
          std::isfinite(ratio) ? std::max(0.0, ratio - bound) : ratio, 0.05,
          describe(p) + ", " + fmt_num(p.periods) + " periods: water's viscosity alone lets the swing keep at most " +
              fmt_num(bound) + " of itself; error: the excess over that, in the first swing's units" + r.failure};
}

Verification verify_free_drop_energy(const OscillationParams& p) {
  const Ringing r = ring_mode_2(p);
  const double start = r.energy.empty() ? 0.0 : r.energy.front();
  const double rise = largest_rise(r.t, r.energy, 0.0) / start;
  const double last = r.energy.empty() ? 0.0 : r.energy.back() / start;
  return energy_rise_row(named("drop-energy", p), rise, r.failure,
                         describe(p) + ", " + fmt_num(p.periods) + " periods (" + fmt_num(p.periods * r.period * 1e3) +
                             " ms), water's viscosity; the energy ends at " + fmt_num(last) + " of its start");
}

}  // namespace rime
