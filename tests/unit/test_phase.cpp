// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <cmath>
import rime;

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
