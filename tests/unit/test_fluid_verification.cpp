// SPDX-License-Identifier: MIT
// The fluid verification cases at the CI resolution; each compares with theory or experiment.
#include <catch2/catch_test_macros.hpp>
#include <cstdlib>
#include <string>
import rime;

using namespace rime;

namespace {
std::string data_dir() {
  const char* d = std::getenv("RIME_DATA_DIR");
  return d ? d : "data";
}
void check(const Verification& v) {
  INFO(v.describe());
  CHECK(v.passed());
}
}  // namespace

TEST_CASE("a water column at rest stays at rest with a hydrostatic bottom pressure", "[fluid][verification]") {
  for (const auto& v : run_verification("hydrostatic")) check(v);
}

TEST_CASE("a circular drop settles to the 2-D Laplace pressure sigma/R", "[fluid][verification]") {
  for (const auto& v : run_verification("laplace")) check(v);
}

TEST_CASE("a mode-2 drop oscillation has the period 2 pi sqrt(rho R^3 / 6 sigma)", "[fluid][verification]") {
  for (const auto& v : run_verification("oscillation")) check(v);
}

// The default wetting model (contact-angle normals); the paper's rule is reported alongside, not judged:
// with it a resting drop lifts off the wall.
TEST_CASE("a drop on the wall settles to the requested static contact angle", "[fluid][verification]") {
  for (const auto& v : run_verification("contact-angle")) check(v);
}

TEST_CASE("linear momentum is conserved to round-off without surface tension", "[fluid][verification]") {
  for (const auto& v : run_verification("momentum")) check(v);
}

TEST_CASE("the dam-break surge front follows Martin and Moyce (1952)", "[fluid][verification]") {
  for (const auto& v : run_verification("dambreak", 1.0, data_dir())) check(v);
}

TEST_CASE("no liquid particle crosses the wall in a 2 m/s impact", "[fluid][verification]") {
  for (const auto& v : run_verification("no-penetration")) check(v);
}

TEST_CASE("the predictor-corrector and the Verlet leapfrog are second order in dt", "[fluid][verification]") {
  for (const auto& v : run_verification("time-order")) check(v);
}
