// SPDX-License-Identifier: MIT
// rime.integrate:sweeps: how each sweep of a Scheme (rime.integrate:scheme) runs over the particles:
// walls, correction and colour, normals, curvature, then the rates of every term. Each is a function of
// the sweep's parameters and the fields of one evaluation (Evaluation), not of the solver.
module;
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>
export module rime.integrate:sweeps;
import :options;
import :scheme;
import rime.fluid;
import rime.thermal;
import rime.kernel;

namespace rime {

// The fields one evaluation's sweeps read and write.
template <int D> struct Evaluation {
  Particles<D>& P;
  AuxFields<D>& aux;
  Conductivity& lambda;
  Rates<D>& rates;
  std::vector<double>& inv_rho;  // 1/rho of this evaluation; the wall sweep sets the walls'
  const FluidConstants<D>& k;
  double W0;                     // W(0), the self-contribution to kernel sums
  const NeighbourSearch<D>& search;
  Context<D> context() const { return {P, aux, k, W0, inv_rho}; }
  HeatContext<D> heat_context() const { return {P, lambda, k, inv_rho}; }
};

// Sweep 1, wall and ice particles: Adami pressure and (with surface tension) the wetting colour.
template <int D, class Pairs> void run_sweep(const SolidSweep<D>& sweep, Evaluation<D>& ev, const Pairs& pairs) {
  const auto c = ev.context();
  std::vector<double> p(ev.P.size()), colour(ev.P.size());
  for_each_particle(ev.P.size(), [&](std::size_t i) {
    if (!is_solid(ev.P.kind[i])) return;
    typename WallPressure<D>::Sum s;
    double cover = 0.0;
    if (!ev.search.still(i))  // else only walls around: both sums stay empty
      for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) {
        WallPressure<D>{}(c, q, s);
        if (ev.P.kind[q.j] != Kind::wall) cover += c.V(q.j) * q.W;
      });
    p[i] = WallPressure<D>::pressure(s);
    colour[i] = ev.P.kind[i] == Kind::ice || sweep.solid_is_liquid ? 1.0 : sweep.wetting.colour(cover);
  });
  const auto& k = ev.k;
  for_each_particle_light(ev.P.size(), [&](std::size_t i) {
    if (!is_solid(ev.P.kind[i])) return;
    ev.P.p[i] = p[i];
    ev.P.rho[i] = k.rho0 + p[i] / (k.c0 * k.c0);
    ev.inv_rho[i] = 1.0 / ev.P.rho[i];
    ev.aux.c[i] = colour[i];
  });
}

// Sweep 2: kernel correction matrices (eq. 11) of liquid particles and the smoothed colour (eq. 19).
template <int D, class Pairs> void run_sweep(const ColourSweep<D>& sweep, Evaluation<D>& ev, const Pairs& pairs) {
  const auto c = ev.context();
  const bool correct = sweep.correct, colour = sweep.colour;
  for_each_particle(ev.P.size(), [&](std::size_t i) {
    // a wall with only walls around: no liquid particle reads its cbar or wall normal (nor does the
    // observer), so they are left as they were
    if (ev.search.still(i)) return;
    Mat<D> B = Mat<D>::Zero();
    double cbar = colour ? SmoothedColour<D>{}.self(c, i) : 0.0, wall_cover = 0.0;
    Vec<D> wall_grad = Vec<D>::Zero();
    bool liquid_near = false;
    for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) {
      // element by element: Eigen's outer product went through a stack copy of the pair and stalled
      const double Vj = c.V(q.j);
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) B(a, b) -= q.gradW[a] * q.xij[b] * Vj;
      if (colour) cbar += SmoothedColour<D>{}(c, q);
      liquid_near = liquid_near || ev.P.kind[q.j] == Kind::fluid;
      if (ev.P.kind[q.j] == Kind::wall) { wall_cover += c.V(q.j) * q.W; wall_grad -= q.gradW * c.V(q.j); }
    });
    // next to a wall, its outward normal from the gradient of the wall's Shepard sum, where that sum passes
    // near_wall_cover (on a flat lattice 0.28, 0.043, 0.002 at 0.5, 1.5, 2.5 spacings up: 0.05 takes the
    // bottom row, 0.02 two rows; ModelOptions)
    const bool near_wall = wall_cover > sweep.near_wall_cover && wall_grad.norm() > 0.0;
    ev.aux.wall_normal[i] = near_wall ? Vec<D>(wall_grad / wall_grad.norm()) : Vec<D>::Zero();
    // A lone liquid particle (a droplet of one, thrown or left behind) has only solids in its support: their
    // one-sided B, inverted, amplifies its density rate against the wall past what the acoustic step
    // resolves, and at alpha = 0.01 it rings up on the wall from rest (test_lone_particle.cpp); with its
    // plain gradient, or a halved step, it stays at rest.
    bool fell_back = true;
    ev.aux.L[i] = correct && liquid_near && ev.P.kind[i] == Kind::fluid ? sweep.correction.inverse(B, fell_back) : Mat<D>::Identity();
    ev.aux.cbar[i] = cbar;
  });
}

// Sweeps 2b and 2c, with Antuono's delta-SPH only: the renormalised density gradient of liquid particles,
// then the diffusion D_i (RenormalisedDensityDiffusion), which the rates sweep adds to d rho_i/dt.
template <int D, class Pairs> void run_sweep(const RenormalisedDiffusionSweeps<D>& sweep, Evaluation<D>& ev, const Pairs& pairs) {
  const auto c = ev.context();
  ev.aux.grad_rho.assign(ev.P.size(), Vec<D>::Zero());
  ev.aux.density_diffusion.assign(ev.P.size(), 0.0);
  for_each_particle(ev.P.size(), [&](std::size_t i) {
    if (ev.P.kind[i] != Kind::fluid) return;
    Vec<D> g = Vec<D>::Zero();
    for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) { g += q.gradW * (c.V(q.j) * (ev.P.rho[q.j] - ev.P.rho[i])); });
    ev.aux.grad_rho[i] = ev.aux.L[i] * g;
  });
  const RenormalisedDensityDiffusion<D> diffusion = sweep.diffusion;
  for_each_particle(ev.P.size(), [&](std::size_t i) {
    if (ev.P.kind[i] != Kind::fluid) return;
    double D_i = 0.0;
    for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) { diffusion(c, q, D_i); });
    ev.aux.density_diffusion[i] = D_i;
  });
}

// Sweep 3, liquid particles: colour gradient and unit normal (eq. 20-21), turned to the contact angle
// next to the wall with the contact-angle wetting model.
template <int D, class Pairs> void run_sweep(const NormalSweep<D>& sweep, Evaluation<D>& ev, const Pairs& pairs) {
  const auto c = ev.context();
  const double h = ev.k.h;
  const bool turn = sweep.turn;
  const ContactAngleNormal<D> contact = sweep.contact;
  for_each_particle(ev.P.size(), [&](std::size_t i) {
    Vec<D> n = Vec<D>::Zero(), nhat = Vec<D>::Zero();
    if (ev.P.kind[i] == Kind::fluid) {
      for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) { n += ColourGradient<D>{}(c, q); });
      nhat = ColourGradient<D>::unit(n, h, sweep.normal_threshold);
      if (turn && !nhat.isZero() && !ev.aux.wall_normal[i].isZero()) {
        nhat = contact(nhat, ev.aux.wall_normal[i]);
        n = nhat * n.norm();
      }
    }
    ev.aux.n[i] = n;
    ev.aux.nhat[i] = nhat;
  });
}

// Sweep 3b, liquid particles with a valid normal: curvature and surface-tension acceleration (eq. 22-23).
template <int D, class Curvature, class Pairs>
void run_sweep(const CurvatureSweep<D, Curvature>& sweep, Evaluation<D>& ev, const Pairs& pairs) {
  const auto c = ev.context();
  const Curvature curvature = sweep.curvature;
  for_each_particle(ev.P.size(), [&](std::size_t i) {
    if (ev.P.kind[i] != Kind::fluid || ev.aux.nhat[i].isZero()) { ev.aux.surface[i] = Vec<D>::Zero(); return; }
    typename Curvature::Sum s;
    for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) { curvature(c, q, s); });
    ev.aux.surface[i] = without_push_into_wall<D>(curvature.acceleration(c, i, s), ev.aux.wall_normal[i]);
  });
}

// Sweep 4: the rates of density, velocity and enthalpy (eq. 12-17, 22-28, 6/14), with the terms of
// the sweep's type; in the heat stage (flow false) conduction only.
// Returns the heat flowing into temperature-held particles, W (W/m in 2-D).
template <int D, class Rates, class Pairs> double run_sweep(const Rates& r, Evaluation<D>& ev, const Pairs& pairs, bool flow) {
  const auto c = ev.context();
  const auto optional = [](auto on, auto term) {
    if constexpr (decltype(on)::value) return std::make_tuple(term);
    else return std::tuple<>{};
  };
  const auto flow_terms = std::tuple_cat(
      std::make_tuple(Continuity<D>{}, r.density_diffusion, PressureGradient<D>{}, r.artificial_viscosity),
      optional(std::bool_constant<Rates::viscous>{}, LaminarViscosity<D>{}),
      optional(std::bool_constant<Rates::stress>{}, r.artificial_stress),
      optional(std::bool_constant<Rates::shifting>{}, r.particle_shifting),
      std::make_tuple(r.wall_repulsion),
      optional(std::bool_constant<Rates::xsph>{}, r.velocity_correction));
  constexpr bool conducts = Rates::heat != HeatTerms::none;  // held particles too: their rate books the heat they take in
  constexpr bool work_on = Rates::heat == HeatTerms::conduction_and_work;
  const auto hc = ev.heat_context();
  const HeatConduction<D, typename Rates::Interface> conduction{};
  const WorkTerms<D> work{};
  for_each_particle(ev.P.size(), [&](std::size_t i) {
    RateSum<D> s;
    HeatSum heat;
    const bool liquid = ev.P.kind[i] == Kind::fluid;
    if (flow && liquid) {
      for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) __attribute__((always_inline)) {
        [&]<std::size_t... t>(std::index_sequence<t...>) __attribute__((always_inline)) {
          (std::get<t>(flow_terms)(c, q, s), ...);
        }(std::make_index_sequence<std::tuple_size_v<decltype(flow_terms)>>{});
        if constexpr (conducts) conduction(hc, q, heat);
        if constexpr (work_on) work(hc, q, heat);
      });
      if (r.renormalised) s.drho += ev.aux.density_diffusion[i];
      s.dv += ev.k.g;
      s.dv += ev.aux.surface[i];  // zero without surface tension
      if constexpr (Rates::shifting) s.dx += r.particle_shifting.velocity(c, i, s);
    } else if constexpr (conducts) {
      // between two temperature-held particles nothing evolves, and their fluxes cancel in the heat
      // booked to held particles: most of an isothermal wall has no other pairs
      const bool held = ev.P.T_held[i];
      for_each_pair(pairs, ev.P.x, ev.aux.L, i, [&](const Pair<D>& q) { conduction(hc, q, heat); },
                    [&](std::size_t j) { return held && ev.P.T_held[j]; });
    }
    ev.rates.drho[i] = s.drho;
    ev.rates.dv[i] = s.dv;
    ev.rates.dx[i] = liquid ? Vec<D>(ev.P.v[i] + s.dx) : Vec<D>::Zero();
    ev.rates.de[i] = conducts ? heat.de + heat.heat / ev.P.m_th[i] : 0.0;
  });
  double held = 0.0;
  for (std::size_t i = 0; i < ev.P.size(); ++i)
    if (ev.P.T_held[i]) held += ev.P.m_th[i] * ev.rates.de[i];
  return held;
}

// The stable time step of eq. 37 (completed as in the paper notes) from the rates just computed.
template <int D>
TimeStepBounds stable_bounds(const Particles<D>& P, const Rates<D>& rates, const Conductivity& lambda,
                             const std::vector<Material>& materials,
                             const FluidConstants<D>& k, const ModelOptions& options, bool flow) {
  const auto& C = options.dt_coefficients;
  const double h = k.h;
  double vmax = 0.0, fmax = 0.0, diffusivity = 0.0;  // maxima: the same for any thread count
#pragma omp parallel for schedule(static) reduction(max : vmax, fmax, diffusivity) if (P.size() >= light_loop_threads_from)
  for (std::size_t i = 0; i < P.size(); ++i) {
    if (flow && P.kind[i] == Kind::fluid) {
      vmax = std::max(vmax, P.v[i].norm());
      fmax = std::max(fmax, rates.dv[i].norm());
    }
    if (options.heat && !P.T_held[i]) {
      const auto& curve = materials[P.material[i]].curve;
      const double rho_th = P.m_th[i] / P.V(i);
      const double lambda_i = std::max(lambda.cold[i], lambda.warm[i]);
      diffusivity = std::max(diffusivity, lambda_i / (rho_th * std::min(curve.c_s, curve.c_l)));
    }
  }
  TimeStepBounds b;
  if (flow) {
    b.acoustic = C.cfl * h / (k.c0 + vmax);
    if (fmax > 0.0) b.force = C.force * std::sqrt(h / fmax);
    if (k.mu > 0.0) b.viscous = C.viscous * k.rho0 * h * h / k.mu;
    if (k.sigma > 0.0) b.surface = C.surface * std::sqrt(k.rho0 * h * h * h / (2.0 * pi * k.sigma));
  }
  if (diffusivity > 0.0) b.heat = C.heat * h * h / diffusivity;
  return b;
}

}  // namespace rime
