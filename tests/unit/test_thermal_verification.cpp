// SPDX-License-Identifier: MIT
// The thermal verification cases at the CI resolution. Judged rows must hold their tolerance; the rows a
// case marks "reported, not judged" are printed, not asserted.
#include <catch2/catch_test_macros.hpp>
#include <string>
#include "../common/verification_check.hpp"
import rime;
import rime.verify;

using namespace rime;
using rime_test::check_verification_rows;

// At 0.6 of the registry's resolution (3 particles across the water's diffusion length), 11 s: errors
// 0.16 / 0.12 % of dT (aluminium / copper); `rime verify contact-temperature` runs 5 (72 s): 0.15 / 0.10 %.
TEST_CASE("water against aluminium and copper takes the effusivity-weighted contact temperature", "[thermal][verification]") {
  const auto results = run_verification("contact-temperature", 0.6);
  check_verification_rows(results);
  // the paper's arithmetic interface conductance over-states the contact conductance
  CHECK(results.back().error > results.front().error);
}

TEST_CASE("transient conduction in a slab follows the erf solution", "[thermal][verification]") {
  check_verification_rows(run_verification("slab"));
}

// At half the registry's column (30 layers), 6 s: worst front error 0.090 % (explicit), 0.037 % (implicit);
// `rime verify stefan1` runs 60 layers (45 s): 0.18 / 0.17 %.
TEST_CASE("the one-phase Stefan front follows 2 lambda sqrt(alpha t)", "[thermal][verification]") {
  check_verification_rows(run_verification("stefan1", 0.5));
}

// At half the registry's column (40 layers of 1e-4 m), 14 s on one thread: worst front error 0.97 %;
// `rime verify stefan2` runs the registry's 80 layers (109 s): 0.56 %.
TEST_CASE("the two-phase Stefan front follows the Neumann solution", "[thermal][verification]") {
  check_verification_rows(run_verification("stefan2", 0.5));
}

TEST_CASE("the Stefan front of the paper's ice converges at first order in the spacing", "[thermal][verification]") {
  // Liquid at 20 C, ice of eq. 31-33 at 2 m/s: the front outruns the liquid's thermal layer. Through
  // Kirchhoff's potential it lags by a third of a spacing; with the sides' harmonic mean (front_side) the
  // liquid just ahead of it cools too slowly and it lags by most of one (README, Limitations).
  const auto v = run_verification("stefan-front");  // Kirchhoff at 7, 14, 28 layers; front_side; ice of its own conductivity
  REQUIRE(v.size() == 7);
  check_verification_rows(v);  // judged: Kirchhoff at 28 layers
  for (const auto& r : v) CHECK(r.measured < r.expected);
  CHECK(v[1].error < 0.6 * v[0].error);
  CHECK(v[2].error < 0.7 * v[1].error);
  for (int k = 0; k < 3; ++k) CHECK(v[3 + k].error > 2.0 * v[k].error);
}

TEST_CASE("energy is conserved to round-off and the wall's heat closes the budget", "[thermal][verification]") {
  check_verification_rows(run_verification("energy"));
}

TEST_CASE("a freezing particle stays in the mushy range while its liquid fraction goes from 1 to 0", "[thermal][verification]") {
  check_verification_rows(run_verification("latent-plateau"));
}

TEST_CASE("the implicit heat stage gives the explicit stage's icing time within 2 %", "[thermal][verification][heat-stage]") {
  check_verification_rows(run_verification("heat-schemes"));
}
