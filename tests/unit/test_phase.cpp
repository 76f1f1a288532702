// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <cmath>
import rime;
import rime.verify;

using namespace rime;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("T(e) and e(T) are exact inverses across all three branches", "[thermal][phase]") {
  const auto curve = water().curve;
  for (double T = -40.0; T <= 40.0; T += 0.0371) CHECK_THAT(curve.temperature(curve.enthalpy(T)), WithinAbs(T, 1e-10));
  for (double e = -8e4; e <= 5e5; e += 1234.5) CHECK_THAT(curve.enthalpy(curve.temperature(e)), WithinAbs(e, 1e-7));
}

TEST_CASE("the enthalpy jump across the mushy range is the latent heat plus the mean sensible heat (eq. 30)",
          "[thermal][phase]") {
  const auto c = water().curve;
  CHECK_THAT(c.enthalpy(c.T_l) - c.enthalpy(c.T_s), WithinRel(c.L + 0.5 * (c.c_s + c.c_l) * (c.T_l - c.T_s), 1e-12));
  CHECK(c.liquid_fraction(c.enthalpy(c.T_s - 1.0)) == 0.0);
  CHECK(c.liquid_fraction(c.enthalpy(c.T_l + 1.0)) == 1.0);
  CHECK_THAT(c.liquid_fraction(c.enthalpy(0.5 * (c.T_s + c.T_l))), WithinAbs(0.5, 1e-12));
}

TEST_CASE("the ice conductivity correction follows eq. 32-33 and is off by default", "[thermal][phase]") {
  IceConductivityCorrection k;
  CHECK(k.lambda_ice(237.0, 2.22, 2.0) == 2.22);
  k.enabled = true;
  k.alpha0 = 1.1; k.X = 0.5;
  const double expected = 2.0 / (1.1 * (0.5 / 237.0 + 0.5 / 2.22));
  CHECK_THAT(k.lambda_ice(237.0, 2.22, 2.0), WithinRel(expected, 1e-12));
  CHECK_THAT(k.lambda_ice(237.0, 2.22, 1.0), WithinRel(expected / std::pow(0.5, -0.99), 1e-12));
}

TEST_CASE("the paper's studies run with the ice conductivity correction, a bare droplet without", "[thermal][phase][cases]") {
  CHECK(droplet_on_wall<2>(hu_case(1.0, 8)).model.ice.enabled);
  CHECK(copper_case(-15.0).ice.enabled);
  CHECK(weber_case(100.0).ice.enabled);
  CHECK(chen_case().ice.enabled);
  CHECK_FALSE(droplet_on_wall<2>(DropletImpact{}).model.ice.enabled);
}

TEST_CASE("the wetting threshold follows eq. 24", "[fluid][wetting]") {
  CHECK_THAT(wetting_threshold(60.0), WithinAbs(0.2021, 1e-12));
  CHECK(WallWetting<2>{wetting_threshold(90.0)}.colour(0.3) == 1.0);
  CHECK(WallWetting<2>{wetting_threshold(120.0)}.colour(0.3) == 0.0);
}

TEST_CASE("the repulsive force shape of eq. 27 is continuous and vanishes at eta = 2", "[fluid][wall]") {
  CHECK_THAT(repulsion_shape(2.0 / 3.0 - 1e-12), WithinAbs(repulsion_shape(2.0 / 3.0 + 1e-12), 1e-9));
  CHECK_THAT(repulsion_shape(1.0 - 1e-12), WithinAbs(repulsion_shape(1.0 + 1e-12), 1e-9));
  CHECK(repulsion_shape(2.0) == 0.0);
  CHECK(repulsion_shape(0.0) == 0.0);
  CHECK_THAT(repulsion_shape(0.5), WithinAbs(2.0 / 3.0, 1e-15));
}

TEST_CASE("a freezing particle conducts as ice toward colder neighbours and as water toward warmer ones", "[thermal][phase]") {
  const auto w = water();
  Particles<2> P;
  const double e_mushy = w.curve.enthalpy(0.5 * (w.curve.T_s + w.curve.T_l));  // phi = 1/2
  P.add(Kind::fluid, Vec<2>(0.0, 0.0), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, e_mushy, 0, false);
  P.add(Kind::ice, Vec<2>(0.0, -1e-4), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, w.curve.enthalpy(-10.0), 0, false);
  P.add(Kind::fluid, Vec<2>(0.0, 1e-4), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, w.curve.enthalpy(10.0), 0, false);
  Conductivity l;
  l.resize(3);
  auto& cold = l.cold;
  auto& warm = l.warm;
  const Pair<2> down{0, 1, 1e-4, 0.0, Vec<2>(0.0, 1e-4), Vec<2>::Zero(), Vec<2>::Zero()};
  const Pair<2> up{0, 2, 1e-4, 0.0, Vec<2>(0.0, -1e-4), Vec<2>::Zero(), Vec<2>::Zero()};
  using Conduction = HeatConduction<2, HarmonicInterface>;

  update_thermodynamic_state(P, {w}, l, w.lambda_s, MushyConductivity::front_side);
  REQUIRE_THAT(P.phi[0], WithinAbs(0.5, 1e-12));
  CHECK_THAT(cold[0], WithinRel(w.lambda_s, 1e-12));
  CHECK_THAT(warm[0], WithinRel(w.lambda_l, 1e-12));
  // continuous in phi: halfway between the pure phase's value and the other at phi = 7/8 and 1/8
  P.e[0] = w.curve.enthalpy(w.curve.T_s + 0.875 * (w.curve.T_l - w.curve.T_s));
  update_thermodynamic_state(P, {w}, l, w.lambda_s, MushyConductivity::front_side);
  CHECK_THAT(cold[0], WithinRel(0.5 * (w.lambda_s + w.lambda_l), 1e-9));
  CHECK_THAT(warm[0], WithinRel(w.lambda_l, 1e-12));
  P.e[0] = w.curve.enthalpy(w.curve.T_s + 0.125 * (w.curve.T_l - w.curve.T_s));
  update_thermodynamic_state(P, {w}, l, w.lambda_s, MushyConductivity::front_side);
  CHECK_THAT(cold[0], WithinRel(w.lambda_s, 1e-12));
  CHECK_THAT(warm[0], WithinRel(0.5 * (w.lambda_s + w.lambda_l), 1e-9));
  P.e[0] = e_mushy;
  update_thermodynamic_state(P, {w}, l, w.lambda_s, MushyConductivity::front_side);
  CHECK(cold[1] == warm[1]);  // a pure phase has one conductivity
  // toward the ice below, ice against ice; toward the water above, water against water
  CHECK_THAT(Conduction::conductance(P, l, down), WithinRel(2.0 * w.lambda_s, 1e-12));
  CHECK_THAT(Conduction::conductance(P, l, up), WithinRel(2.0 * w.lambda_l, 1e-12));
  // the pair's conductance is the same read from either end, so the heat that leaves one enters the other
  const Pair<2> from_ice{1, 0, 1e-4, 0.0, Vec<2>(0.0, -1e-4), Vec<2>::Zero(), Vec<2>::Zero()};
  CHECK(Conduction::conductance(P, l, from_ice) == Conduction::conductance(P, l, down));

  // at equal temperatures too, where neither end is colder: an aluminium particle at the freezing one's
  const auto al = aluminium();
  P.add(Kind::wall, Vec<2>(1e-4, 0.0), Vec<2>::Zero(), 1e-5, 1e-5, 2700.0, al.curve.enthalpy(P.T[0]), 1, false);
  l.resize(4);
  update_thermodynamic_state(P, {w, al}, l, w.lambda_s, MushyConductivity::front_side);
  P.T[3] = P.T[0];  // exactly (e(T) and T(e) agree to round-off)
  const Pair<2> to_wall{0, 3, 1e-4, 0.0, Vec<2>(-1e-4, 0.0), Vec<2>::Zero(), Vec<2>::Zero()};
  const Pair<2> from_wall{3, 0, 1e-4, 0.0, Vec<2>(1e-4, 0.0), Vec<2>::Zero(), Vec<2>::Zero()};
  CHECK(Conduction::conductance(P, l, to_wall) == Conduction::conductance(P, l, from_wall));

  update_thermodynamic_state(P, {w, al}, l, w.lambda_s, MushyConductivity::mixture);
  const double mixed = 0.5 * (w.lambda_s + w.lambda_l);
  CHECK_THAT(cold[0], WithinRel(mixed, 1e-12));
  CHECK(warm[0] == cold[0]);
}

TEST_CASE("two particles of freezing water conduct through Kirchhoff's potential", "[thermal][phase]") {
  const auto w = water();
  const auto& c = w.curve;
  // Phi = int lambda dT, lambda linear in T across the mushy range: continuous, and its slope lambda
  const auto Phi = [&](double T) { return kirchhoff_potential(c, w.lambda_s, w.lambda_l, T); };
  CHECK_THAT(Phi(c.T_s), WithinAbs(0.0, 1e-15));
  CHECK_THAT(Phi(c.T_l), WithinRel(0.5 * (w.lambda_s + w.lambda_l) * (c.T_l - c.T_s), 1e-12));
  CHECK_THAT((Phi(-5.0) - Phi(-6.0)), WithinRel(w.lambda_s, 1e-12));
  CHECK_THAT((Phi(6.0) - Phi(5.0)), WithinRel(w.lambda_l, 1e-12));
  CHECK_THAT((Phi(c.T_l + 1e-7) - Phi(c.T_l - 1e-7)) / 2e-7, WithinRel(w.lambda_l, 1e-6));

  Particles<2> P;
  const double e_mushy = c.enthalpy(0.5 * (c.T_s + c.T_l));
  P.add(Kind::fluid, Vec<2>(0.0, 0.0), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, e_mushy, 0, false);
  P.add(Kind::ice, Vec<2>(0.0, -1e-4), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, c.enthalpy(-10.0), 0, false);
  P.add(Kind::fluid, Vec<2>(0.0, 1e-4), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, c.enthalpy(10.0), 0, false);
  P.add(Kind::fluid, Vec<2>(0.0, 2e-4), Vec<2>::Zero(), 1e-5, 1e-5, 1000.0, c.enthalpy(12.0), 0, false);
  Conductivity l;
  l.resize(4);
  update_thermodynamic_state(P, {w}, l, w.lambda_s, MushyConductivity::kirchhoff);
  using Conduction = HeatConduction<2, HarmonicInterface>;
  const auto pair = [](std::size_t i, std::size_t j) { return Pair<2>{i, j, 1e-4, 0.0, Vec<2>::Zero(), Vec<2>::Zero(), Vec<2>::Zero()}; };
  // within one phase 2 lambda, the harmonic form's value
  CHECK_THAT(Conduction::conductance(P, l, pair(2, 3)), WithinRel(2.0 * w.lambda_l, 1e-12));
  // across the front, the temperature each phase spans weights its conductivity
  const double across = (w.lambda_l * 9.5 + 0.5 * (w.lambda_s + w.lambda_l) + w.lambda_s * 9.5) / 20.0;
  CHECK_THAT(Conduction::conductance(P, l, pair(2, 1)), WithinRel(2.0 * across, 1e-9));
  // the freezing particle conducts nearly as ice toward the ice, nearly as water toward the water
  const double to_ice = 2.0 * (Phi(P.T[0]) - Phi(-10.0)) / (P.T[0] + 10.0);
  CHECK_THAT(Conduction::conductance(P, l, pair(0, 1)), WithinRel(to_ice, 1e-9));
  CHECK(to_ice > 1.95 * w.lambda_s);
  CHECK(Conduction::conductance(P, l, pair(0, 2)) < 1.1 * 2.0 * w.lambda_l);
  // the same read from either end
  CHECK(Conduction::conductance(P, l, pair(1, 2)) == Conduction::conductance(P, l, pair(2, 1)));
  CHECK(Conduction::conductance(P, l, pair(1, 0)) == Conduction::conductance(P, l, pair(0, 1)));
}

TEST_CASE("the freezing front conducts through its own ice", "[thermal][verification]") {
  // The one-phase Stefan front at 15 layers: with the mixed conductivity it lags by about half a
  // spacing (5 %), with the front-side conductivity and with Kirchhoff's potential it is within 1 %.
  StefanParams p{.T_wall = -20.0, .T_initial = 0.0, .cells = 30, .scheme = HeatScheme::implicit};
  const double kirchhoff = verify_stefan(p).error;
  p.mushy = MushyConductivity::front_side;
  const double front_side = verify_stefan(p).error;
  p.mushy = MushyConductivity::mixture;
  const double mixture = verify_stefan(p).error;
  CHECK(kirchhoff < 0.01);
  CHECK(front_side < 0.01);
  CHECK(mixture > 0.04);
}
