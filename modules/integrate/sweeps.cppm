// SPDX-License-Identifier: MIT
// rime.integrate:sweeps: how each sweep of a Scheme (rime.integrate:scheme) runs over the particles:
// walls, correction and colour, normals, curvature, then the rates of every term.
module;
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
import :solver;
import rime.fluid;
import rime.thermal;
import rime.kernel;

namespace rime {

// Sweep 1, wall and ice particles: Adami pressure and (with surface tension) the wetting colour.
template <int D> template <class Pairs> void Solver<D>::sweep(const SolidSweep<D>& sweep, const Pairs& pairs) {
  const auto c = context();
  std::vector<double> p(P_.size()), colour(P_.size());
  for_each_particle(P_.size(), [&](std::size_t i) {
    if (!is_solid(P_.kind[i])) return;
    typename WallPressure<D>::Sum s;
    double cover = 0.0;
    if (!search_.still(i))  // else only walls around: both sums stay empty
      for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) {
        WallPressure<D>{}(c, q, s);
        if (P_.kind[q.j] != Kind::wall) cover += c.V(q.j) * q.W;
      });
    p[i] = WallPressure<D>::pressure(s);
    colour[i] = P_.kind[i] == Kind::ice || sweep.solid_is_liquid ? 1.0 : sweep.wetting.colour(cover);
  });
  const auto& k = S_.constants;
  for_each_particle_light(P_.size(), [&](std::size_t i) {
    if (!is_solid(P_.kind[i])) return;
    P_.p[i] = p[i];
    P_.rho[i] = k.rho0 + p[i] / (k.c0 * k.c0);
    inv_rho_[i] = 1.0 / P_.rho[i];
    aux_.c[i] = colour[i];
  });
}

// Sweep 2: kernel correction matrices (eq. 11) of liquid particles and the smoothed colour (eq. 19).
template <int D> template <class Pairs> void Solver<D>::sweep(const ColourSweep<D>& sweep, const Pairs& pairs) {
  const auto c = context();
  const bool correct = sweep.correct, colour = sweep.colour;
  for_each_particle(P_.size(), [&](std::size_t i) {
    // a wall with only walls around: no liquid particle reads its cbar or wall normal (nor does the
    // observer), so they are left as they were
    if (search_.still(i)) return;
    Mat<D> B = Mat<D>::Zero();
    double cbar = colour ? SmoothedColour<D>{}.self(c, i) : 0.0, wall_cover = 0.0;
    Vec<D> wall_grad = Vec<D>::Zero();
    for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) {
      // element by element: Eigen's outer product went through a stack copy of the pair and stalled
      const double Vj = c.V(q.j);
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) B(a, b) -= q.gradW[a] * q.xij[b] * Vj;
      if (colour) cbar += SmoothedColour<D>{}(c, q);
      if (P_.kind[q.j] == Kind::wall) { wall_cover += c.V(q.j) * q.W; wall_grad -= q.gradW * c.V(q.j); }
    });
    // next to a wall, its outward normal from the gradient of the wall's Shepard sum, where that sum passes
    // near_wall_cover (on a flat lattice 0.28, 0.043, 0.002 at 0.5, 1.5, 2.5 spacings up: 0.05 takes the
    // bottom row, 0.02 two rows; ModelOptions)
    aux_.wall_normal[i] = wall_cover > sweep.near_wall_cover && wall_grad.norm() > 0.0 ? Vec<D>(wall_grad / wall_grad.norm()) : Vec<D>::Zero();
    bool fell_back = true;
    aux_.L[i] = correct && P_.kind[i] == Kind::fluid ? sweep.correction.inverse(B, fell_back) : Mat<D>::Identity();
    aux_.cbar[i] = cbar;
  });
}

// Sweeps 2b and 2c, with Antuono's delta-SPH only: the renormalised density gradient of liquid particles,
// then the diffusion D_i (RenormalisedDensityDiffusion), which the rates sweep adds to d rho_i/dt.
template <int D> template <class Pairs> void Solver<D>::sweep(const RenormalisedDiffusionSweeps<D>& sweep, const Pairs& pairs) {
  const auto c = context();
  aux_.grad_rho.assign(P_.size(), Vec<D>::Zero());
  aux_.density_diffusion.assign(P_.size(), 0.0);
  for_each_particle(P_.size(), [&](std::size_t i) {
    if (P_.kind[i] != Kind::fluid) return;
    Vec<D> g = Vec<D>::Zero();
    for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) { g += q.gradW * (c.V(q.j) * (P_.rho[q.j] - P_.rho[i])); });
    aux_.grad_rho[i] = aux_.L[i] * g;
  });
  const RenormalisedDensityDiffusion<D> diffusion = sweep.diffusion;
  for_each_particle(P_.size(), [&](std::size_t i) {
    if (P_.kind[i] != Kind::fluid) return;
    double D_i = 0.0;
    for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) { diffusion(c, q, D_i); });
    aux_.density_diffusion[i] = D_i;
  });
}

// Sweep 3, liquid particles: colour gradient and unit normal (eq. 20-21); with the contact-angle wetting
// model, also the wall particles at the liquid's edge (WallContactNormal).
template <int D> template <class Pairs> void Solver<D>::sweep(const NormalSweep<D>& sweep, const Pairs& pairs) {
  const auto c = context();
  const double h = S_.constants.h;
  const bool turn = sweep.turn, wall_normals = sweep.wall_normals;
  const ContactAngleNormal<D> contact = sweep.contact;
  const WallContactNormal<D> wall_contact = sweep.wall_contact;
  for_each_particle(P_.size(), [&](std::size_t i) {
    Vec<D> n = Vec<D>::Zero(), nhat = Vec<D>::Zero();
    if (P_.kind[i] == Kind::fluid) {
      for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) { n += ColourGradient<D>{}(c, q); });
      nhat = ColourGradient<D>::unit(n, h, sweep.normal_threshold);
      if (turn && !nhat.isZero() && !aux_.wall_normal[i].isZero()) {
        nhat = contact(nhat, aux_.wall_normal[i]);
        n = nhat * n.norm();
      }
    } else if (wall_normals && P_.kind[i] == Kind::wall && !search_.still(i) && !aux_.wall_normal[i].isZero()) {
      double cover = 0.0;  // n: the liquid's Shepard gradient on the wall particle, towards the liquid
      for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) {
        if (P_.kind[q.j] != Kind::fluid) return;
        n += q.gradW * c.V(q.j);
        cover += c.V(q.j) * q.W;
      });
      nhat = wall_contact(n, cover, aux_.wall_normal[i]);
      n = nhat * n.norm();
    }
    aux_.n[i] = n;
    aux_.nhat[i] = nhat;
  });
}

// Sweep 3b, liquid particles with a valid normal: curvature and surface-tension acceleration (eq. 22-23).
template <int D> template <class Curvature, class Pairs> void Solver<D>::sweep(const CurvatureSweep<D, Curvature>& sweep, const Pairs& pairs) {
  const auto c = context();
  const Curvature curvature = sweep.curvature;
  for_each_particle(P_.size(), [&](std::size_t i) {
    if (P_.kind[i] != Kind::fluid || aux_.nhat[i].isZero()) { aux_.surface[i] = Vec<D>::Zero(); return; }
    typename Curvature::Sum s;
    for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) { curvature(c, q, s); });
    aux_.surface[i] = without_push_into_wall<D>(curvature.acceleration(c, i, s), aux_.wall_normal[i]);
  });
}

// Sweep 4: the rates of density, velocity and enthalpy (eq. 12-17, 22-28, 6/14), with the terms of
// the sweep's type; in the heat stage (flow false) conduction only.
template <int D> template <class Rates, class Pairs> void Solver<D>::sweep(const Rates& r, const Pairs& pairs, bool flow) {
  const auto c = context();
  const auto optional = [](auto on, auto term) {
    if constexpr (decltype(on)::value) return std::make_tuple(term);
    else return std::tuple<>{};
  };
  const auto flow_terms = std::tuple_cat(
      std::make_tuple(Continuity<D>{}, r.density_diffusion, PressureGradient<D>{}, r.artificial_viscosity),
      optional(std::bool_constant<Rates::viscous>{}, LaminarViscosity<D>{}),
      optional(std::bool_constant<Rates::stress>{}, r.artificial_stress),
      optional(std::bool_constant<Rates::shifting>{}, r.particle_shifting),
      std::make_tuple(WallRepulsion<D>{}),
      optional(std::bool_constant<Rates::xsph>{}, r.velocity_correction));
  constexpr bool conducts = Rates::heat != HeatTerms::none;  // held particles too: their rate books the heat they take in
  constexpr bool work_on = Rates::heat == HeatTerms::conduction_and_work;
  const auto hc = heat_context();
  const HeatConduction<D, typename Rates::Interface> conduction{};
  const WorkTerms<D> work{};
  for_each_particle(P_.size(), [&](std::size_t i) {
    RateSum<D> s;
    HeatSum heat;
    const bool liquid = P_.kind[i] == Kind::fluid;
    if (flow && liquid) {
      for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) __attribute__((always_inline)) {
        [&]<std::size_t... t>(std::index_sequence<t...>) __attribute__((always_inline)) {
          (std::get<t>(flow_terms)(c, q, s), ...);
        }(std::make_index_sequence<std::tuple_size_v<decltype(flow_terms)>>{});
        if constexpr (conducts) conduction(hc, q, heat);
        if constexpr (work_on) work(hc, q, heat);
      });
      if (r.renormalised) s.drho += aux_.density_diffusion[i];
      s.dv += S_.constants.g;
      s.dv += aux_.surface[i];  // zero without surface tension
      if constexpr (Rates::shifting) s.dx += r.particle_shifting.velocity(c, i, s);
    } else if constexpr (conducts) {
      // between two temperature-held particles nothing evolves, and their fluxes cancel in the heat
      // booked to held particles: most of an isothermal wall has no other pairs
      const bool held = P_.T_held[i];
      for_each_pair(pairs, P_.x, aux_.L, i, [&](const Pair<D>& q) { conduction(hc, q, heat); },
                    [&](std::size_t j) { return held && P_.T_held[j]; });
    }
    rates_.drho[i] = s.drho;
    rates_.dv[i] = s.dv;
    rates_.dx[i] = liquid ? Vec<D>(P_.v[i] + s.dx) : Vec<D>::Zero();
    rates_.de[i] = conducts ? heat.de + heat.heat / P_.m_th[i] : 0.0;
  });
  double held = 0.0;
  for (std::size_t i = 0; i < P_.size(); ++i)
    if (P_.T_held[i]) held += P_.m_th[i] * rates_.de[i];
  heat_rate_to_held_ = held;
  bounds_ = stable_bounds(flow);
}

}  // namespace rime
