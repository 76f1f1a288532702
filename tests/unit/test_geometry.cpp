// SPDX-License-Identifier: MIT
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <cmath>
#include <utility>
#include <variant>
import rime;

using namespace rime;
using Catch::Matchers::WithinRel;

TEST_CASE("a disc is sampled symmetrically on the lattice", "[geometry]") {
  const double R = 1.3e-3, dx = R / 20.0;
  const auto pts = sample(Ball<2>{Vec<2>(0.0, 2e-3), R}, dx);
  CHECK_THAT(static_cast<double>(pts.size()) * dx * dx, WithinRel(pi * R * R, 0.02));
  Vec<2> mean = Vec<2>::Zero();
  for (const auto& p : pts) { mean += p; CHECK((p - Vec<2>(0.0, 2e-3)).norm() < R); }
  mean /= static_cast<double>(pts.size());
  CHECK((mean - Vec<2>(0.0, 2e-3)).norm() < 1e-12);
  // nearest-neighbour spacing is dx
  double nearest = 1.0;
  for (std::size_t j = 1; j < pts.size(); ++j) nearest = std::min(nearest, (pts[j] - pts[0]).norm());
  CHECK_THAT(nearest, WithinRel(dx, 1e-9));
}

// With FMA (-march=x86-64-v3) R^2 - d^2 at d = R can round below zero: the area must stay finite and exact.
TEST_CASE("a disc's area is finite and exact when the floor is at or below its bottom", "[geometry]") {
  for (const double R : {1e-3, 1.3e-3, 0.7, 3.0}) {
    CHECK_THAT(measure(Ball<2>{Vec<2>(0.1, 0.3), R}), WithinRel(pi * R * R, 1e-15));
    CHECK_THAT(measure(Ball<2>{Vec<2>(0.1, 0.3), R, 0.3 - R}), WithinRel(pi * R * R, 1e-15));
    CHECK_THAT(measure(Ball<2>{Vec<2>(0.1, 0.3), R, 0.3}), WithinRel(0.5 * pi * R * R, 1e-14));
  }
}

TEST_CASE("a droplet's mass equals rho times its area (volume) to 1e-12", "[geometry]") {
  Case<2> c2;
  c2.dx = 1e-4; c2.sound_speed = 10.0;
  c2.bodies = {Body<2>{Ball<2>{Vec<2>(0, 1e-3), 1e-3}}};
  const auto s2 = make_setup(c2);
  double m2 = 0.0;
  for (double m : s2.particles.m) m2 += m;
  CHECK_THAT(m2, WithinRel(1000.0 * pi * 1e-6, 1e-12));

  Case<3> c3;
  c3.dx = 2e-4; c3.sound_speed = 10.0;
  c3.bodies = {Body<3>{Ball<3>{Vec<3>(0, 0, 1e-3), 1e-3}}};
  const auto s3 = make_setup(c3);
  double m3 = 0.0;
  for (double m : s3.particles.m) m3 += m;
  CHECK_THAT(m3, WithinRel(1000.0 * 4.0 / 3.0 * pi * 1e-9, 1e-12));
}

TEST_CASE("a wall slab is deep enough for a full kernel support", "[geometry]") {
  const double dx = 1e-4, h = 1.3 * dx, support = Gaussian<2>{h}.support();
  const int layers = wall_layers(support, dx);
  CHECK(layers * dx >= support);
  CHECK((layers - 1) * dx < support);
  const auto wall = sample(wall_slab<2>(40 * dx, 0.0, layers, dx), dx);
  CHECK(wall.size() == static_cast<std::size_t>(40 * layers));
  double lowest = 0.0, highest = -1.0;
  for (const auto& p : wall) { lowest = std::min(lowest, p[1]); highest = std::max(highest, p[1]); }
  CHECK_THAT(highest, WithinRel(-0.5 * dx, 1e-9));
  CHECK_THAT(lowest, WithinRel(-(layers - 0.5) * dx, 1e-9));
  const auto slab3 = sample(wall_slab<3>(10 * dx, 0.0, layers, dx), dx);
  CHECK(slab3.size() == static_cast<std::size_t>(100 * layers));
}

// A wall given by its thickness keeps it on every lattice, to the nearest layer, and never has fewer layers
// than a kernel support: Chen's 3.125e-4 m wall is 5 layers at the paper's R/dx = 16, 6 at 20, 13 at 40, and
// the support's 4 at 8 (2.5 layers thick there).
TEST_CASE("a wall given by its thickness keeps it on every lattice", "[geometry]") {
  for (const auto& [cells, expected] : {std::pair{8, 4}, std::pair{16, 5}, std::pair{20, 6}, std::pair{40, 13}}) {
    DropletImpact d = chen_case();
    d.cells = cells;
    const Case<2> c = droplet_on_wall<2>(d);
    const double depth = -std::get<Box<2>>(c.bodies[1].shape).lo[1];
    INFO("R/dx = " << cells << ": wall " << depth << " m deep");
    CHECK(std::lround(depth / c.dx) == expected);
    if (cells > 8) CHECK(std::abs(depth - d.wall_thickness) <= 0.5 * c.dx + 1e-12);
  }
}

TEST_CASE("bad geometry input names the problem", "[geometry][input]") {
  CHECK_THROWS_AS(sample(Ball<2>{Vec<2>(0, 0), -1.0}, 1e-4), InputError);
  CHECK_THROWS_AS(sample(Ball<2>{Vec<2>(0, 0), 1e-3}, 0.0), InputError);
  CHECK_THROWS_AS(sample(Box<2>{Vec<2>(0, 0), Vec<2>(1.05e-3, 1e-3)}, 1e-4), InputError);
}
