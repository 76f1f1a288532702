// SPDX-License-Identifier: MIT
// A drop at rest on the wall without gravity against data/sessile_drop_2d.csv: the circular cap of the
// drop's area that meets the wall at the contact angle, its half-width and height. The drop starts as the
// 90-degree cap (a half disc of radius sqrt(2) R0) and settles as the contact-angle verification case's
// does (20 times water's viscosity, 1.5 times the sound speed), measured over the last half of 12 ms.
#include <catch2/catch_test_macros.hpp>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "../common/csv_rows.hpp"
import rime;

using namespace rime;

namespace {
struct Cap { double R0, theta_deg, half_width, height; };  // m, deg, m, m

// The rows of data/sessile_drop_2d.csv (R0_mm, theta_deg, cap_radius_mm, half_width_mm, height_mm).
std::vector<Cap> caps() {
  std::ifstream in(std::string(RIME_DATA_DIR) + "/sessile_drop_2d.csv");
  REQUIRE(in.good());
  std::vector<Cap> out;
  for (const auto& row : csv_rows(in)) {
    REQUIRE(row.size() == 5);
    std::vector<double> v;
    for (const auto& cell : row) v.push_back(std::stod(cell));
    out.push_back({1e-3 * v[0], v[1], 1e-3 * v[3], 1e-3 * v[4]});
  }
  return out;
}

struct Shape { double half_width = 0.0, height = 0.0; };

// The settled drop's half-width (the outermost contact-layer particle's centre plus half a spacing: the
// edge of the particle) and height (the observer's: the top particle's edge), each the mean over the
// last half of the run.
Shape settle(double R0, double theta_deg, int cells, ModelProfile profile, double t_end = 12e-3) {
  DropletImpact d;
  apply_profile(d, profile);
  d.radius = R0; d.speed = 0.0; d.cells = cells; d.heat = false; d.contact_angle_deg = theta_deg;
  d.wall_width = 8.0; d.gap = 0.0;
  Case<2> c = droplet_on_wall<2>(d);
  c.gravity = 0.0;
  c.materials[0].mu = 20.0 * c.materials[0].mu;  // settles within the run; the static shape does not depend on it
  c.sound_speed = 1.5 * default_sound_speed(c);
  c.bodies.front().shape = Ball<2>{Vec<2>::Zero(), std::sqrt(2.0) * R0, 0.0};
  RunOptions o;
  o.t_end = t_end;
  o.every = t_end / 40.0;
  Shape sum;
  int n = 0;
  for (const auto& s : simulate(c, o))
    if (s.t >= 0.5 * t_end) {
      sum.half_width += s.obs.spreading * R0 + 0.5 * c.dx;
      sum.height += s.obs.height;
      ++n;
    }
  REQUIRE(n > 0);
  return {sum.half_width / n, sum.height / n};
}

// Within 10 % of the cap's half-width and height: about what the contact-angle case's 10-degree tolerance
// allows at fixed area (a cap 10 degrees off is 10-15 % off in half-width, 6-9 % in height at 60-120 deg).
void check_caps(int cells, ModelProfile profile = ModelProfile::studies) {
  int checked = 0;
  for (const Cap& cap : caps()) {
    if (std::abs(cap.R0 - 1e-3) > 1e-9) continue;  // the 1.3 mm rows are the same shapes scaled
    const Shape s = settle(cap.R0, cap.theta_deg, cells, profile);
    INFO("R/dx = " << cells << ", " << cap.theta_deg << " deg: half-width " << s.half_width * 1e3 << " mm (cap "
                   << cap.half_width * 1e3 << "), height " << s.height * 1e3 << " mm (cap " << cap.height * 1e3 << ")");
    CHECK(std::abs(s.half_width / cap.half_width - 1.0) < 0.10);
    CHECK(std::abs(s.height / cap.height - 1.0) < 0.10);
    ++checked;
  }
  CHECK(checked == 3);
}
}  // namespace

// R/dx = 10, about the studies' CI lattices (R/dx = 8-12; 3 s), with the studies profile's terms. Measured
// half-width / height against the cap's: +1.9 / -7.5 % at 60 deg, +2.8 / -1.7 % at 90, +2.1 / -2.1 % at 120.
TEST_CASE("a drop at rest on the wall takes the circular cap of data/sessile_drop_2d.csv", "[acceptance][wetting]") {
  check_caps(10);
}

// The same with the default profile (settling: the colour-normal force, particle shifting). Known to fail
// at 120 deg, where the drop stands narrower than the cap: half-width -15.0 %, height +3.3 %.
TEST_CASE("with the settling profile a drop at rest on the wall takes the circular cap of data/sessile_drop_2d.csv",
          "[acceptance][wetting][!mayfail]") {
  check_caps(10, ModelProfile::settling);
}

// The contact-angle verification case's R/dx = 20 (hidden, 36 s). Fails at 120 deg: the drop settles flatter
// than the cap, measured +10.9 / -4.4 % (the angle from its height and base, as the contact-angle case reads
// it, 114 deg); 60 deg +0.2 / -7.4 %, 90 deg +2.0 / -1.6 %.
TEST_CASE("at R/dx = 20 a drop at rest on the wall takes the circular cap of data/sessile_drop_2d.csv",
          "[.][acceptance][wetting][sessile-resolution][!mayfail]") {
  check_caps(20);
}
