// SPDX-License-Identifier: MIT
// From impact to rest: a drop left to run after its impact never gains mechanical energy and settles.
// Hidden (75 s on 2 threads): OMP_NUM_THREADS=2 ./build/default/tests/rime_acceptance "[rest]". Marked mayfail:
// with the studies' model the drop does not come to rest (docs/limitations.md).
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <limits>
import rime;

using namespace rime;

namespace {
struct AfterImpact {
  double energy_rise = 0.0;     // largest rise of kinetic + potential + surface energy over its running minimum after 2 R/U, J/m
  double impact_energy = 0.0;   // the impact's kinetic energy, J/m
  double highest_late = 0.0;    // the highest liquid after 10 R/U, m
  double final_kinetic = 0.0, peak_kinetic = 0.0;  // J/m
};

// Hu's drop at `speed` flowed (no heat) for `droplet_times` R/U at R/dx = `cells`, its numerics changed by
// `change` (on the studies profile's).
AfterImpact flow_after_impact(double speed, int cells, double droplet_times, void (*change)(DropletImpact&) = nullptr) {
  DropletImpact d = hu_case(speed, cells);
  d.heat = false;
  apply_profile(d, ModelProfile::studies);
  if (change) change(d);
  RunOptions o = impact_run(d);
  o.heat_stage = false;
  o.t_end = droplet_times * droplet_time(d);
  o.every = 0.05 * droplet_time(d);
  AfterImpact r;
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& s : simulate(droplet_on_wall<2>(d), o)) {
    const double tau = s.t / droplet_time(d);
    const double mechanical = s.obs.kinetic_energy + s.obs.potential_energy + s.obs.surface_energy;
    if (s.step == 0) r.impact_energy = s.obs.kinetic_energy;
    if (tau >= 2.0) {
      lowest = std::min(lowest, mechanical);
      r.energy_rise = std::max(r.energy_rise, mechanical - lowest);
    }
    if (tau >= 10.0) r.highest_late = std::max(r.highest_late, s.obs.height);
    r.peak_kinetic = std::max(r.peak_kinetic, s.obs.kinetic_energy);
    r.final_kinetic = s.obs.kinetic_energy;
  }
  return r;
}
}  // namespace

// Measured with the studies' model (2 m/s, R/dx = 20, 30 R/U): the energy rises by 0.105 of the impact's
// kinetic energy, liquid is thrown 20.2 R_d up, and the kinetic energy ends at 6.9 % of the impact's.
TEST_CASE("a drop left to run after its impact never gains mechanical energy and comes to rest", "[.][rest][acceptance][!mayfail]") {
  const double R = hu_case(2.0).radius;
  const AfterImpact r = flow_after_impact(2.0, 20, 30.0);
  INFO("energy rise " << r.energy_rise / r.impact_energy << " of the impact's kinetic energy; highest liquid after 10 R/U "
                      << r.highest_late / R << " R_d; final kinetic energy " << r.final_kinetic / r.peak_kinetic << " of its peak");
  CHECK(r.energy_rise <= 0.01 * r.impact_energy);
  CHECK(r.highest_late <= 1.5 * R);
  CHECK(r.final_kinetic <= 0.01 * r.peak_kinetic);
}

// The settling profile (docs/model.md): the colour-normal closure and particle shifting.
TEST_CASE("with the settling profile a drop comes to rest", "[.][rest][acceptance]") {
  const double R = hu_case(2.0).radius;
  const AfterImpact r = flow_after_impact(2.0, 20, 30.0, [](DropletImpact& d) { apply_profile(d, ModelProfile::settling); });
  INFO("energy rise " << r.energy_rise / r.impact_energy << " of the impact's kinetic energy; highest liquid after 10 R/U "
                      << r.highest_late / R << " R_d; final kinetic energy " << r.final_kinetic / r.peak_kinetic << " of its peak");
  CHECK(r.energy_rise <= 0.01 * r.impact_energy);
  CHECK(r.highest_late <= 1.5 * R);
  CHECK(r.final_kinetic <= 0.01 * r.peak_kinetic);
}

namespace {
// The closest two liquid particles come, over `droplet_times` R/U of Hu's 2 m/s drop at R/dx = `cells`
// with the settling profile, in spacings.
double closest_liquid_pair(int cells, double droplet_times, void (*change)(DropletImpact&) = nullptr) {
  DropletImpact d = hu_case(2.0, cells);
  d.heat = false;
  apply_profile(d, ModelProfile::settling);
  if (change) change(d);
  RunOptions o = impact_run(d);
  o.heat_stage = false;
  o.t_end = droplet_times * droplet_time(d);
  o.every = 0.1 * droplet_time(d);
  const Case<2> c = droplet_on_wall<2>(d);
  double closest = std::numeric_limits<double>::infinity();
  for (const auto& s : simulate(c, o))
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      if (s.kind[i] != Kind::fluid) continue;
      for (std::size_t j = i + 1; j < s.x.size(); ++j)
        if (s.kind[j] == Kind::fluid) closest = std::min(closest, (s.x[i] - s.x[j]).norm());
    }
  return closest / c.dx;
}
}  // namespace

// By the no-slip wall the liquid is slow; shifted at its own speed, liquid particles there draw together
// onto single points from R/dx = 20 on (0.0048 spacings within 3 R/U; none closer than 0.15 at R/dx = 12
// or 16), and a frozen one of such a pair throws the other into the wall (docs/limitations.md). Shifted
// at its support's speed, as the profile does, the closest pair keeps 0.175 spacings apart (8.5 s).
TEST_CASE("with the settling profile no two liquid particles of an impact draw onto one point", "[acceptance][rest]") {
  const double closest = closest_liquid_pair(20, 3.0);
  INFO("closest liquid pair " << closest << " spacings");
  CHECK(closest >= 0.1);
}

// The same run shifted at each particle's own speed: the pairing the profile's choice removes.
TEST_CASE("shifted at their own speed, liquid particles by the wall draw onto one point", "[.][acceptance][rest]") {
  const double closest = closest_liquid_pair(20, 3.0, [](DropletImpact& d) { d.shifting_speed = ShiftingSpeed::particle; });
  INFO("closest liquid pair " << closest << " spacings");
  CHECK(closest < 0.1);
}
