// SPDX-License-Identifier: MIT
// The fast (implicit) heat stage against the explicit one on the same droplet freeze.
module;
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
module rime.verify;

namespace rime {

namespace {
struct Freeze { double icing_time = std::numeric_limits<double>::quiet_NaN(); long heat_steps = 0; double heat_wall_s = 0.0; };

Freeze freeze(const DropletImpact& d, HeatScheme scheme) {
  const Case<2> c = droplet_on_wall<2>(d);
  RunOptions o = impact_run(d);
  o.heat_scheme = scheme;
  Freeze f;
  long first_heat_step = -1;
  auto heat_start = std::chrono::steady_clock::now();
  for (const auto& s : simulate(c, o)) {
    if (s.stage == Stage::heat && first_heat_step < 0) { first_heat_step = s.step; heat_start = std::chrono::steady_clock::now(); }
    f.icing_time = s.obs.icing_time;
    f.heat_steps = first_heat_step < 0 ? 0 : s.step - first_heat_step;
  }
  f.heat_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - heat_start).count();
  return f;
}
}  // namespace

Verification verify_heat_schemes(const HeatSchemeParams& p) {
  DropletImpact d = hu_case(p.speed, p.cells);
  apply_profile(d, ModelProfile::studies);  // the heat stage from 4 R/U, as the verification table ran it
  d.wall_model = p.wall;
  const Freeze slow = freeze(d, HeatScheme::explicit_midpoint), fast = freeze(d, HeatScheme::implicit);
  std::ostringstream note;
  note << "Hu droplet " << p.speed << " m/s, R/dx = " << p.cells << ", "
       << (p.wall == WallModel::conducting ? "conducting" : "isothermal") << " aluminium wall at -25 C; heat stage: explicit "
       << slow.heat_steps << " steps in " << slow.heat_wall_s << " s, implicit " << fast.heat_steps << " steps in "
       << fast.heat_wall_s << " s";
  return {"heat-schemes", "icing time, implicit heat stage (expected: explicit), s", fast.icing_time, slow.icing_time,
          std::abs(fast.icing_time - slow.icing_time) / slow.icing_time, 0.02, note.str()};
}

}  // namespace rime
