// SPDX-License-Identifier: MIT
// The sound speed a droplet impact gets (eq. 7): 20 times the impact speed, or the speed sweep's fastest.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
import rime;

using namespace rime;
using Catch::Matchers::WithinRel;

TEST_CASE("a droplet impact's sound speed is 20 times its speed", "[cases]") {
  DropletImpact d;
  d.speed = 1.0;
  CHECK_THAT(droplet_on_wall<2>(d).sound_speed, WithinRel(20.0, 1e-12));
  d.speed = 2.0;
  CHECK_THAT(droplet_on_wall<3>(d).sound_speed, WithinRel(40.0, 1e-12));
  d.sound_speed = 55.0;  // given: taken as it is
  CHECK(droplet_on_wall<2>(d).sound_speed == 55.0);
}

// The artificial viscosity alpha h c / 8 goes with c: tied to each run's speed, it would make the slow
// impacts of a sweep less viscous than the fast ones, where water's viscosity is the same in all.
TEST_CASE("every run of a speed sweep has the sweep's one sound speed", "[cases]") {
  DropletImpact d;
  d.speed = 1.0;
  d.sweep_speed = 2.0;
  CHECK_THAT(droplet_on_wall<2>(d).sound_speed, WithinRel(40.0, 1e-12));
  d.speed = 3.0;  // faster than the sweep said: its own speed rules
  CHECK_THAT(droplet_on_wall<2>(d).sound_speed, WithinRel(60.0, 1e-12));
  for (double v : {1.0, 1.4, 1.7, 2.0}) CHECK_THAT(droplet_on_wall<2>(hu_case(v, 8)).sound_speed, WithinRel(40.0, 1e-12));
  // the capillary bound still holds where it is larger: a fine lattice's shortest wave
  DropletImpact fine = hu_case(1.0, 400);
  fine.artificial_viscosity_cells = 0;  // the preset's held alpha would be 2 here
  fine.sigma = 1.0;
  CHECK(droplet_on_wall<2>(fine).sound_speed > 40.0);
}

// A resolution study at fixed alpha is one of a wall growing less viscous: alpha h c / 8 halves with h.
// artificial_viscosity_cells holds it at its value at that R/dx instead; the paper's studies hold the
// paper's alpha at R/dx = 20 (Chen's at its 16) on finer lattices and keep it on coarser ones.
TEST_CASE("the artificial viscosity can be held at one resolution's value", "[cases]") {
  DropletImpact coarse = hu_case(1.0, 20), fine = hu_case(1.0, 40);
  coarse.artificial_viscosity_cells = fine.artificial_viscosity_cells = 0;  // alpha at every R/dx
  CHECK(droplet_on_wall<2>(fine).model.artificial_viscosity == 0.1);
  CHECK_THAT(artificial_viscosity_of(droplet_on_wall<2>(fine)), WithinRel(0.5 * artificial_viscosity_of(droplet_on_wall<2>(coarse)), 1e-12));
  coarse.artificial_viscosity_cells = fine.artificial_viscosity_cells = 20;
  CHECK(droplet_on_wall<2>(coarse).model.artificial_viscosity == 0.1);
  CHECK_THAT(droplet_on_wall<2>(fine).model.artificial_viscosity, WithinRel(0.2, 1e-12));
  CHECK_THAT(artificial_viscosity_of(droplet_on_wall<2>(fine)), WithinRel(artificial_viscosity_of(droplet_on_wall<2>(coarse)), 1e-12));
  DropletImpact too_fine = hu_case(1.0, 400);  // alpha 2: beyond eq. 9's range
  CHECK_THROWS_WITH(droplet_on_wall<2>(too_fine), Catch::Matchers::ContainsSubstring("alpha at this resolution"));
}

TEST_CASE("the paper's studies hold the paper's alpha on lattices finer than the paper's", "[cases]") {
  CHECK(droplet_on_wall<2>(hu_case(1.0, 8)).model.artificial_viscosity == 0.1);
  CHECK(droplet_on_wall<2>(hu_case(1.0, 20)).model.artificial_viscosity == 0.1);
  CHECK_THAT(droplet_on_wall<2>(hu_case(1.0, 40)).model.artificial_viscosity, WithinRel(0.2, 1e-12));
  CHECK_THAT(droplet_on_wall<2>(weber_case(90.0, 2.0, 30)).model.artificial_viscosity, WithinRel(0.15, 1e-12));
  CHECK_THAT(droplet_on_wall<2>(copper_case(-15.0, 2.0, 80)).model.artificial_viscosity, WithinRel(0.4, 1e-12));
  DropletImpact chen = chen_case();
  CHECK(droplet_on_wall<2>(chen).model.artificial_viscosity == 0.1);
  chen.cells = 8;
  CHECK(droplet_on_wall<2>(chen).model.artificial_viscosity == 0.1);
  chen.cells = 32;
  CHECK_THAT(droplet_on_wall<2>(chen).model.artificial_viscosity, WithinRel(0.2, 1e-12));
  DropletImpact held_everywhere = hu_case(1.0, 8);
  held_everywhere.artificial_viscosity_held_coarser = true;
  CHECK_THAT(droplet_on_wall<2>(held_everywhere).model.artificial_viscosity, WithinRel(0.04, 1e-12));
}

// The shifting's diffusivity A h |v| halves with h too; particle_shifting_cells holds it as alpha's.
TEST_CASE("the particle shifting can be held at one resolution's value", "[cases]") {
  auto diffusivity = [](const Case<2>& c) { return c.model.particle_shifting * c.model.h_over_dx * c.dx; };  // per |v|
  DropletImpact coarse = hu_case(1.0, 20), fine = hu_case(1.0, 40);
  coarse.particle_shifting = fine.particle_shifting = 0.25;
  CHECK_THAT(diffusivity(droplet_on_wall<2>(fine)), WithinRel(0.5 * diffusivity(droplet_on_wall<2>(coarse)), 1e-12));
  coarse.particle_shifting_cells = fine.particle_shifting_cells = 20;
  CHECK(droplet_on_wall<2>(coarse).model.particle_shifting == 0.25);
  CHECK_THAT(droplet_on_wall<2>(fine).model.particle_shifting, WithinRel(0.5, 1e-12));
  CHECK_THAT(diffusivity(droplet_on_wall<2>(fine)), WithinRel(diffusivity(droplet_on_wall<2>(coarse)), 1e-12));
  // unset: the default profile's A at every resolution; the studies profile's is off
  CHECK(droplet_on_wall<2>(hu_case(1.0, 40)).model.particle_shifting == SettlingChoices{}.particle_shifting);
  DropletImpact studies = hu_case(1.0, 40);
  apply_profile(studies, ModelProfile::studies);
  CHECK(droplet_on_wall<2>(studies).model.particle_shifting == 0.0);
  DropletImpact too_fine = hu_case(1.0, 400);
  too_fine.artificial_viscosity_cells = 0;  // else its held alpha, 2, is refused first
  too_fine.particle_shifting = 0.5;
  too_fine.particle_shifting_cells = 20;  // A 10: beyond Skillen et al.'s range
  CHECK_THROWS_WITH(droplet_on_wall<2>(too_fine), Catch::Matchers::ContainsSubstring("particle shifting A at this resolution"));
}
