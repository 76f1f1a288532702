// SPDX-License-Identifier: MIT
// The observers on hand-placed particles: what wets the wall and what does not.
#include <catch2/catch_approx.hpp>
#include <catch2/catch_test_macros.hpp>
import rime;

using namespace rime;

namespace {
// A wall top layer from -half to +half (centres at z = -dx/2) and droplet particles at (x, z).
Particles<2> wall_with(double half, double dx, std::initializer_list<Vec<2>> droplet) {
  Particles<2> P;
  for (double x = -half + 0.5 * dx; x < half; x += dx) P.add(Kind::wall, Vec<2>(x, -0.5 * dx), Vec<2>::Zero(), 1.0, 1.0, 1000.0, 0.0, 1, true);
  for (const auto& x : droplet) P.add(Kind::fluid, x, Vec<2>::Zero(), 1.0, 1.0, 1000.0, 0.0, 0, false);
  return P;
}
}  // namespace

TEST_CASE("the spreading is the outermost contact-layer particle over the wall", "[unit][observe]") {
  const double dx = 1e-4, R = 1e-3;
  Reference<2> ref;
  ref.droplet_radius = R;
  // in the contact layer 3 mm out, above the layer at 1.5 dx, and one past the wall's 5 mm edge
  const auto P = wall_with(5e-3, dx, {Vec<2>(3e-3, 0.5 * dx), Vec<2>(4e-3, 1.5 * dx), Vec<2>(-5.5e-3, 0.5 * dx)});
  const Observables o = observe(P, ref, dx);
  CHECK(o.spreading == Catch::Approx((3e-3 + 0.5 * dx) / R));
  CHECK(o.extent == Catch::Approx((5.5e-3 + 0.5 * dx) / R));  // the extent counts every droplet particle
}

TEST_CASE("without wall particles every contact-layer particle wets", "[unit][observe]") {
  const double dx = 1e-4, R = 1e-3;
  Reference<2> ref;
  ref.droplet_radius = R;
  Particles<2> P;
  P.add(Kind::fluid, Vec<2>(7e-3, 0.5 * dx), Vec<2>::Zero(), 1.0, 1.0, 1000.0, 0.0, 0, false);
  CHECK(observe(P, ref, dx).spreading == Catch::Approx((7e-3 + 0.5 * dx) / R));
}
