// SPDX-License-Identifier: MIT
// The thermal verification cases at the CI resolution.
#include <catch2/catch_test_macros.hpp>
#include <string>
import rime;

using namespace rime;

namespace {
void check(const Verification& v) {
  INFO(v.describe());
  CHECK(v.passed());
}
}  // namespace

TEST_CASE("water against aluminium and copper takes the effusivity-weighted contact temperature", "[thermal][verification]") {
  const auto results = run_verification("contact-temperature");
  for (const auto& v : results) check(v);
  // the paper's arithmetic interface conductance over-states the contact conductance
  CHECK(results.back().error > results.front().error);
}

TEST_CASE("transient conduction in a slab follows the erf solution", "[thermal][verification]") {
  for (const auto& v : run_verification("slab")) check(v);
}

TEST_CASE("the one-phase Stefan front follows 2 lambda sqrt(alpha t)", "[thermal][verification]") {
  for (const auto& v : run_verification("stefan1")) check(v);
}

TEST_CASE("the two-phase Stefan front follows the Neumann solution", "[thermal][verification]") {
  for (const auto& v : run_verification("stefan2")) check(v);
}

TEST_CASE("energy is conserved to round-off and the wall's heat closes the budget", "[thermal][verification]") {
  for (const auto& v : run_verification("energy")) check(v);
}

TEST_CASE("a freezing particle stays in the mushy range while its liquid fraction goes from 1 to 0", "[thermal][verification]") {
  for (const auto& v : run_verification("latent-plateau")) check(v);
}

TEST_CASE("the implicit heat stage gives the explicit stage's icing time within 2 %", "[thermal][verification][heat-stage]") {
  for (const auto& v : run_verification("heat-schemes")) check(v);
}
