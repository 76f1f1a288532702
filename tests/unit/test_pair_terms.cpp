// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>
import rime;

using namespace rime;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Two liquid particles, i = 0 at the origin and j = 1 at x1, with the Gaussian kernel's cached values.
struct TwoParticles {
  Particles<2> P;
  AuxFields<2> aux;
  FluidConstants<2> k{1.3e-4, 1e-4, 20.0, 1000.0, 1e-3, 0.072, Vec<2>(0.0, -9.81)};
  std::vector<double> inv_rho;
  Gaussian<2> W{1.3e-4};
  TwoParticles(const Vec<2>& x1, double rho0, double rho1) {
    P.add(Kind::fluid, Vec<2>::Zero(), Vec<2>::Zero(), 1e-5, 1e-5, rho0, 0.0, 0, false);
    P.add(Kind::fluid, x1, Vec<2>::Zero(), 1e-5, 1e-5, rho1, 0.0, 0, false);
    aux.resize(2);
    inv_rho = {1.0 / rho0, 1.0 / rho1};
  }
  // closer than the spacing dx = k.dx: where the remedies for the clustering act
  static TwoParticles half_spacing_apart() { return TwoParticles(Vec<2>(0.5e-4, 0.0), 1000.0, 1000.0); }
  double inverse_W_dx() const { return 1.0 / W.W(k.dx); }
  Context<2> context() const { return {P, aux, k, W.W(0.0), inv_rho}; }
  Pair<2> pair() const {
    const Vec<2> xij = P.x[0] - P.x[1];
    const Vec<2> g = W.gradW(xij, xij.norm());
    return {0, 1, xij.norm(), W.W(xij.norm()), xij, g, g};
  }
};
}  // namespace

// An impact packs liquid particles in clusters (see the acceptance test "the impact keeps liquid
// particles apart"); two of them can land on the same point. Chen's case, flow run past 4 R/U,
// did at t = 8.2 ms: psi's 0/0 made a NaN density that spread through the wall.
TEST_CASE("delta-SPH diffusion is finite and zero for coincident particles", "[unit][fluid]") {
  const TwoParticles two(Vec<2>::Zero(), 1001.0, 999.0);
  RateSum<2> s;
  DensityDiffusion<2>{0.1, two.k}(two.context(), two.pair(), s);
  CHECK(std::isfinite(s.drho));
  CHECK(s.drho == 0.0);
}

TEST_CASE("delta-SPH diffusion moves density from the denser particle to the lighter", "[unit][fluid]") {
  // side by side (no hydrostatic part), spacing dx: D_i = delta h c V_j 2 (rho_i - rho_j) x.gradW / r^2
  const double dx = 1e-4;
  const TwoParticles two(Vec<2>(dx, 0.0), 1001.0, 999.0);
  const auto q = two.pair();
  RateSum<2> s;
  DensityDiffusion<2>{0.1, two.k}(two.context(), q, s);
  const double h = two.k.h, expected = 0.1 * h * two.k.c0 * (1e-5 / 999.0) * 2.0 * 2.0 * q.xij.dot(q.gradW) / (dx * dx);
  CHECK(s.drho < 0.0);
  CHECK_THAT(s.drho, WithinRel(expected, 1e-12));
}

// Monaghan's artificial stress (an option against the clustering, not the paper's model).
TEST_CASE("artificial stress pushes apart close particles only where the pressure is negative", "[unit][fluid]") {
  TwoParticles two = TwoParticles::half_spacing_apart();
  const double inverse_W_dx = two.inverse_W_dx();
  const ArtificialStress<2> stress{0.2, inverse_W_dx};
  const auto q = two.pair();
  SECTION("no force at positive pressure") {
    two.P.p = {100.0, 50.0};
    RateSum<2> s;
    stress(two.context(), q, s);
    CHECK(s.dv.isZero());
  }
  SECTION("at negative pressure: -m_j (R_i + R_j) (W / W(dx))^4 grad W, R = 0.2 |p| / rho^2, away from j") {
    two.P.p = {-400.0, 100.0};  // only i is under tension
    RateSum<2> s;
    stress(two.context(), q, s);
    const double Ri = 0.2 * 400.0 / (1000.0 * 1000.0), f = q.W * inverse_W_dx;
    const Vec<2> expected = -q.gradW * (1e-5 * Ri * f * f * f * f);
    CHECK(s.dv[0] < 0.0);  // j sits at +x: i is pushed towards -x
    CHECK_THAT(s.dv[0], WithinRel(expected[0], 1e-12));
    CHECK(s.dv[1] == 0.0);
  }
}

// Particle shifting (Lind et al. 2012; an option against the clustering, not the paper's model).
TEST_CASE("particle shifting moves a particle away from a close neighbour, along the surface only near it", "[unit][fluid]") {
  TwoParticles two = TwoParticles::half_spacing_apart();
  const double inverse_W_dx = two.inverse_W_dx();
  const ParticleShifting<2> shifting{2.0, inverse_W_dx};
  const auto q = two.pair();
  RateSum<2> s;
  shifting(two.context(), q, s);
  const double f = q.W * inverse_W_dx;
  CHECK_THAT(s.gradC[0], WithinRel(q.gradW[0] * (1e-5 / 1000.0) * (1.0 + 0.2 * f * f * f * f), 1e-12));
  two.aux.cbar = {1.0, 1.0};  // inside the liquid
  SECTION("a particle at rest stays") { CHECK(shifting.velocity(two.context(), 0, s).isZero()); }
  SECTION("inside the liquid: -A h |v| grad C, away from j (at +x)") {
    two.P.v[0] = Vec<2>(0.0, -3.0);
    const Vec<2> u = shifting.velocity(two.context(), 0, s);
    CHECK(u[0] < 0.0);
    CHECK_THAT(u[0], WithinRel(-2.0 * two.k.h * 3.0 * s.gradC[0], 1e-12));
  }
  SECTION("near the free surface: no part along its normal") {
    two.P.v[0] = Vec<2>(0.0, -3.0);
    two.aux.nhat[0] = Vec<2>(1.0, 1.0).normalized();
    const Vec<2> u = shifting.velocity(two.context(), 0, s);
    CHECK(u.norm() > 0.0);
    CHECK(std::abs(u.dot(two.aux.nhat[0])) < 1e-12 * u.norm());
  }
  SECTION("on the free surface: none") {
    two.P.v[0] = Vec<2>(0.0, -3.0);
    two.aux.cbar[0] = 0.6;
    CHECK(shifting.velocity(two.context(), 0, s).isZero());
  }
}

// With support the shift goes with the fastest liquid speed the particle's kernel sees: a particle slowed
// by a no-slip wall is shifted as its faster neighbours are, and a liquid wholly at rest is left where it is.
TEST_CASE("shifted at its support's speed, a slow particle moves away from a close neighbour", "[unit][fluid]") {
  TwoParticles two = TwoParticles::half_spacing_apart();
  const ParticleShifting<2> shifting{2.0, two.inverse_W_dx(), true};
  two.aux.cbar = {1.0, 1.0};
  two.P.v[0] = Vec<2>(0.0, -0.01);
  two.P.v[1] = Vec<2>(3.0, 0.0);
  RateSum<2> s;
  shifting(two.context(), two.pair(), s);
  const Vec<2> u = shifting.velocity(two.context(), 0, s);
  CHECK(u[0] < 0.0);
  CHECK_THAT(u[0], WithinRel(-2.0 * two.k.h * 3.0 * s.gradC[0], 1e-12));
  SECTION("a wall particle's zero speed does not count") {
    two.P.kind[1] = Kind::wall;
    RateSum<2> by_wall;
    shifting(two.context(), two.pair(), by_wall);
    CHECK_THAT(shifting.velocity(two.context(), 0, by_wall)[0], WithinRel(-2.0 * two.k.h * 0.01 * by_wall.gradC[0], 1e-12));
  }
  SECTION("at rest, none") {
    two.P.v = {Vec<2>::Zero(), Vec<2>::Zero()};
    RateSum<2> still;
    shifting(two.context(), two.pair(), still);
    CHECK(shifting.velocity(two.context(), 0, still).isZero());
  }
}

// Wall normal n_w = +y; the liquid normal points into the liquid (-y on a film's top).
TEST_CASE("the contact-angle normal is turned only where the surface leans on the wall", "[unit][fluid][wetting]") {
  const double theta = 60.0 * pi / 180.0;
  const ContactAngleNormal<2> blended{theta, 0.02, 0.06}, full{theta};
  const Vec<2> n_w(0.0, 1.0);
  auto leaning = [](double t) { return Vec<2>(-t, -std::sqrt(1.0 - t * t)); };  // lateral part t, outward +x
  SECTION("a flat top keeps its normal; the full turn gives it the contact angle with a direction set by noise") {
    const Vec<2> flat = leaning(0.01);
    CHECK((blended(flat, n_w) - flat).norm() == 0.0);
    CHECK_THAT(-full(flat, n_w).dot(n_w), WithinRel(std::cos(theta), 1e-12));
    CHECK(full(flat, n_w)[0] < 0.0);
    CHECK(full(leaning(-0.01), n_w)[0] > 0.0);  // noise of the other sign: the opposite turn
  }
  SECTION("past the ramp the turn is complete, inside it the normal stays a unit vector between the two") {
    const Vec<2> steep = leaning(0.3);
    CHECK((blended(steep, n_w) - full(steep, n_w)).norm() < 1e-15);
    const Vec<2> mid = leaning(0.05), b = blended(mid, n_w);
    CHECK_THAT(b.norm(), WithinRel(1.0, 1e-12));
    CHECK(-b.dot(n_w) < -mid.dot(n_w));
    CHECK(-b.dot(n_w) > -full(mid, n_w).dot(n_w));
  }
}

namespace {
// Particle 0 at the origin of a half lattice (y <= 0, spacing 1e-4 m) cut at the kernel's support: the
// one-sided neighbourhood of a particle on a flat free surface. Normals set by the caller.
struct HalfLattice {
  Particles<2> P;
  AuxFields<2> aux;
  FluidConstants<2> k{1.3e-4, 1e-4, 20.0, 1000.0, 1e-3, 0.072, Vec<2>(0.0, 0.0)};
  std::vector<double> inv_rho;
  Gaussian<2> W{1.3e-4};
  HalfLattice() {
    P.add(Kind::fluid, Vec<2>::Zero(), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, 0.0, 0, false);
    for (int a = -4; a <= 4; ++a)
      for (int b = -4; b <= 0; ++b)
        if ((a || b) && std::hypot(a, b) * 1e-4 < W.support()) P.add(Kind::fluid, Vec<2>(a * 1e-4, b * 1e-4), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, 0.0, 0, false);
    aux.resize(P.size());
    inv_rho.assign(P.size(), 1e-3);
  }
  Context<2> context() const { return {P, aux, k, W.W(0.0), inv_rho}; }
  template <class F> void pairs(F&& f) const {
    for (std::size_t j = 1; j < P.size(); ++j) {
      const Vec<2> xij = P.x[0] - P.x[j];
      const Vec<2> g = W.gradW(xij, xij.norm());
      f(Pair<2>{0, j, xij.norm(), W.W(xij.norm()), xij, g, g});
    }
  }
};

// normals of a circle of radius R through the particle, centred below it
HalfLattice on_circle(double R) {
  HalfLattice L;
  const Vec<2> centre(0.0, -R);
  for (std::size_t j = 0; j < L.P.size(); ++j) {
    L.aux.nhat[j] = -(L.P.x[j] - centre).normalized();
    L.aux.n[j] = L.aux.nhat[j] * 2000.0;
  }
  return L;
}
}  // namespace

// The consistent closure's curvature is the divergence of nhat with the first-moment correction over
// the valid pairs: exact for a linear field on a one-sided support, whatever the |n| weights. The
// Shepard-renormalised sum of the default closure is not (it is why that curvature reads about 1.3 / R on a drop).
TEST_CASE("the consistent curvature is exact for a linear normal field on a one-sided support", "[unit][fluid][surface]") {
  HalfLattice L;
  Mat<2> A;
  A << 300.0, 120.0, -80.0, 500.0;  // 1/m: div = 800 /m
  for (std::size_t j = 0; j < L.P.size(); ++j) {
    L.aux.nhat[j] = Vec<2>(0.1, -0.9) + A * L.P.x[j];
    L.aux.n[j] = L.aux.nhat[j] * (1.0 + 0.3 * std::sin(static_cast<double>(j)));  // uneven weights
  }
  ConsistentCurvature<2>::Sum s;
  ShepardCurvature<2>::Sum shepard;
  const auto c = L.context();
  L.pairs([&](const Pair<2>& q) { ConsistentCurvature<2>{}(c, q, s); ShepardCurvature<2>{}(c, q, shepard); });
  CHECK_THAT(ConsistentCurvature<2>::divergence(s, L.aux.n[0].norm()), WithinRel(A.trace(), 1e-9));
  const double shepard_div = ShepardCurvature<2>::divergence(c, 0, shepard);
  CHECK(std::abs(shepard_div / A.trace() - 1.0) > 0.1);
}

// The point of the consistent closure: in a uniform pressure P = sigma kappa the symmetric pressure
// term's push on a free-surface particle and the surface force cancel, on any arrangement. The one-sided
// fit of a curved normal field is first order in h / R.
TEST_CASE("the consistent surface force balances the pressure term at P = sigma kappa", "[unit][fluid][surface]") {
  auto curvature = [](const HalfLattice& L, ConsistentCurvature<2>::Sum& s) {
    const auto c = L.context();
    L.pairs([&](const Pair<2>& q) { ConsistentCurvature<2>{}(c, q, s); });
    return -ConsistentCurvature<2>::divergence(s, L.aux.n[0].norm());
  };
  const double R = 1e-3;
  HalfLattice L = on_circle(R), far = on_circle(4.0 * R);
  ConsistentCurvature<2>::Sum s, s_far;
  const double kappa = curvature(L, s), error = std::abs(kappa * R - 1.0);
  const double error_far = std::abs(curvature(far, s_far) * 4.0 * R - 1.0);
  CHECK(error < 0.13);  // h / R; measured 0.081 at R / h = 7.7 and 0.020 at 4 R
  CHECK(error_far < 0.35 * error);
  for (auto& p : L.P.p) p = L.k.sigma * kappa;
  RateSum<2> r;
  const auto c = L.context();
  L.pairs([&](const Pair<2>& q) { PressureGradient<2>{}(c, q, r); });
  const Vec<2> a = ConsistentCurvature<2>{}.acceleration(c, 0, s);
  CHECK(a[1] < 0.0);  // into the liquid
  CHECK((r.dv + a).norm() < 1e-12 * a.norm());
}

// eq. 21's cut as a switch: a particle entering the band at |n| h = epsilon meets a force of finite size,
// 2 sigma epsilon kappa / (rho h) for the default closure. With a ramp (BandWeight) its force starts from
// zero and reaches the switch's at epsilon + ramp, in both closures.
TEST_CASE("with a band ramp the surface force is continuous where a particle enters the band", "[unit][fluid][surface]") {
  const double epsilon = 0.05, ramp = 0.1;
  const BandWeight band{epsilon, ramp};
  CHECK(band.of(epsilon) == 0.0);
  CHECK_THAT(band.of(epsilon + 0.5 * ramp), WithinRel(0.5, 1e-12));
  CHECK(band.of(epsilon + ramp) == 1.0);
  CHECK(BandWeight{epsilon, 0.0}.of(epsilon + 1e-9) == 1.0);  // no ramp: the switch
  auto forces = [&](double nh, double ramp_) {  // |a| of both closures with |n_0| h = nh
    HalfLattice L = on_circle(1e-3);
    L.aux.n[0] = L.aux.nhat[0] * (nh / L.k.h);
    const auto c = L.context();
    const BandWeight w{epsilon, ramp_};
    typename ShepardCurvature<2>::Sum a;
    typename ConsistentCurvature<2>::Sum b;
    L.pairs([&](const Pair<2>& q) { ShepardCurvature<2>{w}(c, q, a); ConsistentNormalCurvature<2>{{w}}(c, q, b); });
    return std::pair{ShepardCurvature<2>{w}.acceleration(c, 0, a).norm(), ConsistentNormalCurvature<2>{{w}}.acceleration(c, 0, b).norm()};
  };
  const auto [shepard_switch, normal_switch] = forces(epsilon + 1e-6, 0.0);
  const auto [shepard_ramp, normal_ramp] = forces(epsilon + 1e-6, ramp);
  CHECK(shepard_switch > 1.0);  // m/s^2: the jump
  CHECK(normal_switch > 1.0);
  CHECK(shepard_ramp < 1e-8 * shepard_switch);
  CHECK(normal_ramp < 1e-8 * normal_switch);
  const auto [shepard_full, normal_full] = forces(epsilon + ramp, ramp);
  const auto [shepard_full_switch, normal_full_switch] = forces(epsilon + ramp, 0.0);
  CHECK_THAT(shepard_full, WithinRel(shepard_full_switch, 1e-12));
  CHECK_THAT(normal_full, WithinRel(normal_full_switch, 1e-12));
}

// The colour-normal closure (SurfaceForce::consistent_normal) has the consistent force's size and eq. 23's
// direction: the same push where s_i and n_i agree (here on a circle's normal field), and along n_i, not
// s_i, where they part (as at a contact line, where the wall's colour bends n_i).
TEST_CASE("the colour-normal surface force is the consistent one turned onto the colour normal", "[unit][fluid][surface]") {
  HalfLattice L = on_circle(1e-3);
  ConsistentCurvature<2>::Sum s;
  const auto c = L.context();
  L.pairs([&](const Pair<2>& q) { ConsistentCurvature<2>{}(c, q, s); });
  const Vec<2> consistent = ConsistentCurvature<2>{}.acceleration(c, 0, s);
  const Vec<2> along_n = ConsistentNormalCurvature<2>{}.acceleration(c, 0, s);
  CHECK((along_n - consistent).norm() < 1e-12 * consistent.norm());

  const double tilt = 10.0 * std::numbers::pi / 180.0;
  L.aux.n[0] = Vec<2>(std::sin(tilt), -std::cos(tilt)) * 2000.0;  // same |n_0|: the curvature's floor is unchanged
  const Vec<2> turned = ConsistentNormalCurvature<2>{}.acceleration(L.context(), 0, s);
  CHECK_THAT(turned.norm(), WithinRel(consistent.norm(), 1e-12));
  CHECK(std::abs(turned.normalized().dot(L.aux.n[0].normalized())) > 1.0 - 1e-12);
  CHECK(std::abs(turned.normalized().dot(consistent.normalized())) < std::cos(0.5 * tilt));
}

namespace {
// eq. 9's acceleration on a liquid particle half a spacing above a flat wall lattice (spacing 1e-4 m,
// columns symmetric about the particle), moving at v.
Vec<2> wall_viscosity_on(const Vec<2>& v, bool symmetric_at_walls) {
  Particles<2> P;
  AuxFields<2> aux;
  const FluidConstants<2> k{1.3e-4, 1e-4, 20.0, 1000.0, 1e-3, 0.072, Vec<2>(0.0, 0.0)};
  const Gaussian<2> W{1.3e-4};
  P.add(Kind::fluid, Vec<2>(0.0, 0.5e-4), v, 1e-5, 1e-5, 1000.0, 0.0, 0, false);
  for (int a = -5; a <= 5; ++a)
    for (int b = 0; b < 4; ++b) P.add(Kind::wall, Vec<2>(a * 1e-4, -(b + 0.5) * 1e-4), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, 0.0, 0, false);
  aux.resize(P.size());
  const std::vector<double> inv_rho(P.size(), 1e-3);
  const Context<2> c{P, aux, k, W.W(0.0), inv_rho};
  RateSum<2> s;
  for (std::size_t j = 1; j < P.size(); ++j) {
    const Vec<2> xij = P.x[0] - P.x[j];
    if (xij.norm() >= W.support()) continue;
    const Vec<2> g = W.gradW(xij, xij.norm());
    ArtificialViscosity<2>{0.1, symmetric_at_walls}(c, Pair<2>{0, j, xij.norm(), W.W(xij.norm()), xij, g, g}, s);
  }
  return s.dv;
}
}  // namespace

// Why the wall's artificial viscosity has a symmetric option (WallViscosity): with the paper's switch the wall
// particles ahead push a sliding particle back and up, and nothing pulls it down again.
TEST_CASE("the artificial viscosity of a wall does not lift a particle sliding along it", "[unit][fluid]") {
  const Vec<2> slide(1.0, 0.0);
  const Vec<2> paper = wall_viscosity_on(slide, false);
  const Vec<2> symmetric = wall_viscosity_on(slide, true);
  INFO("switched: " << paper[0] << ", " << paper[1] << "; symmetric: " << symmetric[0] << ", " << symmetric[1] << " m/s^2");
  CHECK(paper[0] < 0.0);
  CHECK(paper[1] > 0.5 * std::abs(paper[0]));          // the lift, of the order of the friction
  CHECK_THAT(symmetric[0], WithinRel(paper[0], 1e-12));  // the same friction on a symmetric lattice
  CHECK(std::abs(symmetric[1]) < 1e-12 * std::abs(symmetric[0]));
  // a head-on approach is damped at half the switched strength
  const Vec<2> down(0.0, -1.0);
  CHECK_THAT(wall_viscosity_on(down, true)[1], WithinRel(0.5 * wall_viscosity_on(down, false)[1], 1e-12));
}

// Ice forms where the liquid is, so a liquid particle can sit on new ice; there eq. 25-28's push of
// order 0.01 c^2 / r throws it (docs/limitations.md, "Liquid on ice"). ice_repulsion = false keeps
// the push off walls only.
TEST_CASE("eq. 25-28 pushes a liquid particle off walls, and off ice unless ice_repulsion is off", "[unit][fluid][wall]") {
  TwoParticles two(Vec<2>(0.0, -1e-4 * 1e-4), 1000.0, 1000.0);  // 1e-4 spacings under particle 0
  const auto push = [&](Kind kind, bool against_ice) {
    two.P.kind[1] = kind;
    RateSum<2> s;
    WallRepulsion<2>{against_ice}(two.context(), two.pair(), s);
    return s.dv;
  };
  const double expected = 0.01 * two.k.c0 * two.k.c0 * (1.0 - 1e-4) * (2.0 / 3.0) / 1e-8;  // chi f / r
  CHECK_THAT(push(Kind::ice, true)[1], WithinRel(expected, 1e-9));
  CHECK(push(Kind::ice, true)[1] > 1e8);  // m/s^2: hundreds of m/s within one step of 1e-7 s
  CHECK(push(Kind::ice, false).isZero());
  CHECK_THAT(push(Kind::wall, false)[1], WithinRel(expected, 1e-9));
  CHECK(push(Kind::fluid, true).isZero());
}
