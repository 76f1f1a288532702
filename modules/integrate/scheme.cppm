// SPDX-License-Identifier: MIT
// rime.integrate:scheme: a flow evaluation as data. make_scheme reads the model options once, at
// set-up, into an ordered list of neighbour sweeps, each holding the parameters of its terms, and one
// rates sweep whose term list is fixed at compile time; the pair loops then read no option.
module;
#include <cstddef>
#include <variant>
#include <vector>
export module rime.integrate:scheme;
import :options;
import rime.fluid;
import rime.thermal;
import rime.kernel;

export namespace rime {

// Sweep 1, wall and ice particles: Adami's wall pressure and the wall colour of eq. 18/24 (every solid
// counts as liquid with the contact-angle wetting model).
template <int D> struct SolidSweep {
  WallWetting<D> wetting;
  bool solid_is_liquid;
};
// Sweep 2: the correction matrices L_i (eq. 11) of liquid particles, the smoothed colour (eq. 19) and,
// where the wall's Shepard sum on a particle passes near_wall_cover, the wall's outward normal.
template <int D> struct ColourSweep {
  KernelCorrection<D> correction;
  bool correct, colour;
  double near_wall_cover;
};
// Sweeps 2b, 2c (Antuono's delta-SPH): the renormalised density gradient, then the diffusion D_i.
template <int D> struct RenormalisedDiffusionSweeps {
  RenormalisedDensityDiffusion<D> diffusion;
};
// Sweep 3: the colour gradient and unit normal of liquid particles (eq. 20-21), turned to the contact
// angle next to the wall where `turn`.
template <int D> struct NormalSweep {
  double normal_threshold;
  bool turn;
  ContactAngleNormal<D> contact;
};
// Sweep 3b: curvature and surface-tension acceleration (eq. 22-23) by one closure.
template <int D, class Curvature> struct CurvatureSweep {
  Curvature curvature{};
};
template <int D>
using FlowSweep = std::variant<SolidSweep<D>, ColourSweep<D>, RenormalisedDiffusionSweeps<D>, NormalSweep<D>,
                               CurvatureSweep<D, ShepardCurvature<D>>,
                               CurvatureSweep<D, ConsistentCurvature<D>>, CurvatureSweep<D, ConsistentNormalCurvature<D>>>;

enum class HeatTerms { none, conduction, conduction_and_work };

// Sweep 4, the rates (eq. 12-17, 22-28, 6/14). Which optional terms it sums is part of its type: the
// terms are Continuity, DensityDiffusion, PressureGradient, ArtificialViscosity, [LaminarViscosity],
// [ArtificialStress], [ParticleShifting], WallRepulsion, [VelocityCorrection], then [HeatConduction],
// [WorkTerms], in that order a pair.
template <int D, class Interface_, bool viscous_, bool stress_, bool shifting_, bool xsph_, HeatTerms heat_> struct RatesSweep {
  using Interface = Interface_;
  static constexpr bool viscous = viscous_, stress = stress_, shifting = shifting_, xsph = xsph_;
  static constexpr HeatTerms heat = heat_;
  DensityDiffusion<D> density_diffusion;
  ArtificialViscosity<D> artificial_viscosity;
  ArtificialStress<D> artificial_stress;
  ParticleShifting<D> particle_shifting;
  WallRepulsion<D> wall_repulsion;
  VelocityCorrection<D> velocity_correction;
  bool renormalised;  // Antuono's D_i, from RenormalisedDiffusionSweeps, is added a particle
};

// The term lists a rates sweep is compiled for: one for each of the configurations the library runs
// (the paper's studies with and without heat, and the DualSPHysics-matched dam break), and, for any
// other choice of options, a list with every optional term, where an option that is off leaves its
// term's strength at 0 and the term adds exact zeros (the same sums, a little more work a pair).
template <int D> using WaterWithHeat = RatesSweep<D, HarmonicInterface, true, false, false, true, HeatTerms::conduction_and_work>;
template <int D> using WaterFlow = RatesSweep<D, HarmonicInterface, true, false, false, true, HeatTerms::none>;
template <int D> using InviscidFlow = RatesSweep<D, HarmonicInterface, false, false, false, false, HeatTerms::none>;
template <int D, class Interface, HeatTerms heat> using EveryTerm = RatesSweep<D, Interface, true, true, true, true, heat>;
template <int D>
using AnyRatesSweep = std::variant<WaterWithHeat<D>, WaterFlow<D>, InviscidFlow<D>, EveryTerm<D, HarmonicInterface, HeatTerms::none>,
                                   EveryTerm<D, HarmonicInterface, HeatTerms::conduction>,
                                   EveryTerm<D, HarmonicInterface, HeatTerms::conduction_and_work>,
                                   EveryTerm<D, ArithmeticInterface, HeatTerms::conduction>,
                                   EveryTerm<D, ArithmeticInterface, HeatTerms::conduction_and_work>>;

template <int D> struct Scheme {
  std::vector<FlowSweep<D>> flow;  // in order, before the rates sweep of a flow evaluation
  AnyRatesSweep<D> rates;          // also the heat stage's only sweep
};

// The scheme of `o` for a liquid of constants `k` on walls of contact angle contact_angle_deg;
// W_dx is the kernel at one spacing, W(dx).
template <int D> Scheme<D> make_scheme(const ModelOptions& o, const FluidConstants<D>& k, double contact_angle_deg, double W_dx);

}  // namespace rime

namespace rime {
namespace detail {
template <class Rates, int D> Rates rates_sweep_of(const ModelOptions& o, const FluidConstants<D>& k, double inverse_W_dx) {
  const bool renormalised = o.density_diffusion == DensityDiffusionForm::antuono;
  return Rates{DensityDiffusion<D>{renormalised ? 0.0 : o.delta, k},
               ArtificialViscosity<D>{o.artificial_viscosity, o.wall_viscosity == WallViscosity::symmetric},
               ArtificialStress<D>{o.artificial_stress, inverse_W_dx},
               ParticleShifting<D>{o.particle_shifting, inverse_W_dx, o.shifting_speed == ShiftingSpeed::support},
               WallRepulsion<D>{o.ice_repulsion}, VelocityCorrection<D>{o.beta_xsph}, renormalised};
}

template <int D> AnyRatesSweep<D> rates_sweep_for(const ModelOptions& o, const FluidConstants<D>& k, double inverse_W_dx) {
  const HeatTerms heat = !o.heat ? HeatTerms::none : o.work_terms ? HeatTerms::conduction_and_work : HeatTerms::conduction;
  const bool harmonic = o.interface == InterfaceConductance::harmonic;
  const bool plain = o.artificial_stress == 0.0 && o.particle_shifting == 0.0 && (harmonic || heat == HeatTerms::none);
  const bool viscous = k.mu > 0.0, xsph = o.beta_xsph != 0.0;
  using H = HarmonicInterface;
  using A = ArithmeticInterface;
  if (plain && viscous && xsph && heat == HeatTerms::conduction_and_work) return rates_sweep_of<WaterWithHeat<D>>(o, k, inverse_W_dx);
  if (plain && viscous && xsph && heat == HeatTerms::none) return rates_sweep_of<WaterFlow<D>>(o, k, inverse_W_dx);
  if (plain && !viscous && !xsph && heat == HeatTerms::none) return rates_sweep_of<InviscidFlow<D>>(o, k, inverse_W_dx);
  switch (heat) {
    case HeatTerms::none: return rates_sweep_of<EveryTerm<D, H, HeatTerms::none>>(o, k, inverse_W_dx);
    case HeatTerms::conduction:
      if (harmonic) return rates_sweep_of<EveryTerm<D, H, HeatTerms::conduction>>(o, k, inverse_W_dx);
      return rates_sweep_of<EveryTerm<D, A, HeatTerms::conduction>>(o, k, inverse_W_dx);
    case HeatTerms::conduction_and_work: break;
  }
  if (harmonic) return rates_sweep_of<EveryTerm<D, H, HeatTerms::conduction_and_work>>(o, k, inverse_W_dx);
  return rates_sweep_of<EveryTerm<D, A, HeatTerms::conduction_and_work>>(o, k, inverse_W_dx);
}

template <int D>
void add_surface_sweeps(const ModelOptions& o, const FluidConstants<D>& k, double contact_angle_deg, std::vector<FlowSweep<D>>& flow) {
  const double theta = contact_angle_deg * pi / 180.0;
  const bool turn = o.wetting == WettingModel::contact_angle_normal;
  flow.push_back(NormalSweep<D>{o.normal_threshold, turn, ContactAngleNormal<D>{theta, o.turn_start, o.turn_ramp}});
  if (!(k.sigma > 0.0)) return;
  const BandWeight band{o.normal_threshold, o.band_ramp};
  switch (o.surface_force) {
    case SurfaceForce::shepard: flow.push_back(CurvatureSweep<D, ShepardCurvature<D>>{{band}}); break;
    case SurfaceForce::consistent: flow.push_back(CurvatureSweep<D, ConsistentCurvature<D>>{{band}}); break;
    case SurfaceForce::consistent_normal: flow.push_back(CurvatureSweep<D, ConsistentNormalCurvature<D>>{{band}}); break;
  }
}
}  // namespace detail

template <int D> Scheme<D> make_scheme(const ModelOptions& o, const FluidConstants<D>& k, double contact_angle_deg, double W_dx) {
  Scheme<D> s{{}, detail::rates_sweep_for<D>(o, k, 1.0 / W_dx)};
  s.flow.push_back(SolidSweep<D>{WallWetting<D>{wetting_threshold(contact_angle_deg)}, o.wetting == WettingModel::contact_angle_normal});
  // the correction matrices, smoothed colour and normals serve kernel correction and surface tension
  // only, and particle shifting, which keeps to the free surface where the normals say it is near;
  // Antuono's delta-SPH takes L_i for its gradients
  const bool normals = k.sigma > 0.0 || o.particle_shifting > 0.0;
  const bool renormalised = o.density_diffusion == DensityDiffusionForm::antuono;
  if (o.kernel_correction || normals || renormalised)
    s.flow.push_back(ColourSweep<D>{KernelCorrection<D>{o.min_correction_eigenvalue}, o.kernel_correction, normals, o.near_wall_cover});
  if (renormalised) s.flow.push_back(RenormalisedDiffusionSweeps<D>{RenormalisedDensityDiffusion<D>{o.delta}});
  if (normals) detail::add_surface_sweeps<D>(o, k, contact_angle_deg, s.flow);
  return s;
}

}  // namespace rime
