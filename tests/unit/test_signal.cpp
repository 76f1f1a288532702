// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <cmath>
#include <vector>
import rime;
import rime.verify;

using namespace rime;
using Catch::Matchers::WithinAbs;

// The Laplace drop's record: 2.7 periods of a slowly decaying ringing as large as the level itself,
// with a fast jitter on top. Its plain mean is off by several %; the fitted level is not.
TEST_CASE("settled_level finds the level under a damped ringing that a plain mean misses", "[unit][signal]") {
  std::vector<double> t, y;
  double plain = 0.0;
  for (int k = 0; k < 400; ++k) {
    const double s = 1.33 + 2.67 * k / 399.0;  // capillary times 4/3 to 4
    t.push_back(s);
    y.push_back(1.0 + 0.8 * std::exp(-0.25 * s) * std::cos(6.0 * s + 0.7) + 0.03 * std::sin(97.0 * s));
    plain += y.back() / 400.0;
  }
  CHECK(std::abs(plain - 1.0) > 0.02);
  CHECK_THAT(settled_level(t, y), WithinAbs(1.0, 0.005));
}

TEST_CASE("settled_level of a constant record is the constant, of a short one its last value", "[unit][signal]") {
  std::vector<double> t, y;
  for (int k = 0; k < 50; ++k) { t.push_back(k * 1e-3); y.push_back(72.0); }
  CHECK_THAT(settled_level(t, y), WithinAbs(72.0, 1e-9));
  CHECK(settled_level({0.0, 1.0}, {3.0, 4.0}) == 4.0);
}
