// SPDX-License-Identifier: MIT
// The Verlet leapfrog (the DualSPHysics benchmark's integrator) against the paper's predictor-corrector.
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <vector>
import rime;

using namespace rime;

namespace {
// Surge front x/a of the peer-matched dam break at T = t sqrt(2 g / a) = 0.25, 0.5, ... 3.
std::vector<double> front(Integrator integrator) {
  Case<2> c = dam_break_case({.a = 0.1, .dx = 0.01, .peer_matched = true});
  c.model.integrator = integrator;
  const double tscale = std::sqrt(2.0 * c.gravity / 0.1);
  RunOptions o;
  o.t_end = 3.0 / tscale;
  o.every = 0.25 / tscale;
  std::vector<double> Z;
  for (const auto& s : simulate(c, o)) {
    double x = 0.0;
    for (std::size_t i = 0; i < s.x.size(); ++i)
      if (s.kind[i] == Kind::fluid) x = std::max(x, s.x[i][0]);
    Z.push_back(x / 0.1);
  }
  return Z;
}
}  // namespace

TEST_CASE("the Verlet leapfrog follows the predictor-corrector's dam-break front", "[unit][integrate]") {
  const auto verlet = front(Integrator::verlet), midpoint = front(Integrator::predictor_corrector);
  REQUIRE(verlet.size() == midpoint.size());
  REQUIRE(verlet.size() >= 12);
  CHECK(verlet.back() > 3.0);  // the surge has run out over the tank floor
  for (std::size_t k = 0; k < verlet.size(); ++k) {
    INFO("frame " << k << ": Verlet " << verlet[k] << ", predictor-corrector " << midpoint[k]);
    CHECK(std::abs(verlet[k] - midpoint[k]) <= 1e-3 * midpoint[k]);  // measured: 1e-5
  }
}
