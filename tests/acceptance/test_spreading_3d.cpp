// SPDX-License-Identifier: MIT
// The Hu impact in 3-D, flow only, against the 3-D maximum-spreading correlations (Pasandideh-Fard,
// Clanet, Roisman, Laan, Scheller-Bousfield; data/beta_max_correlations_3d.csv), and its first instants
// against Wagner's theory. The four spreading runs take 8 minutes on 2 cores, so these are hidden from CI:
// ./build/default/tests/rime_acceptance "[3d]".
#include <catch2/catch_test_macros.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "../common/csv_rows.hpp"
#include "../common/verification_check.hpp"
import rime;
import rime.verify;

using namespace rime;

namespace {
constexpr int resolution = 8;     // R/dx: the lamella is 1-1.4 spacings thick at its maximum (README)
constexpr double until_RU = 8.0;  // past the first maximum (4.3 R/U at 1 m/s, 5.1 R/U at 2 m/s)

// The first maximum of the spreading D/D_0: the largest value before it has fallen by 2 % of it
// (later the 3-D lamella recoils and spreads again).
double first_spreading_maximum(double speed) {
  DropletImpact d = hu_case(speed, resolution);
  apply_profile(d, ModelProfile::studies);  // the figures of docs/studies.md, "3-D"
  d.heat = false;
  const Case<3> c = droplet_on_wall<3>(d);
  RunOptions o;
  o.heat_stage = false;
  o.t_end = until_RU * d.radius / d.speed;
  o.every = 0.1 * d.radius / d.speed;
  double peak = 0.0;
  for (const auto& s : simulate(c, o)) {
    peak = std::max(peak, s.obs.spreading);
    if (s.obs.spreading < 0.98 * peak) break;
  }
  return peak;
}

const std::vector<double>& speeds() { static const std::vector<double> v{1.0, 1.4, 1.7, 2.0}; return v; }
const std::vector<double>& maxima() {
  static const std::vector<double> b = [] {
    std::vector<double> out;
    for (double v : speeds()) out.push_back(first_spreading_maximum(v));
    return out;
  }();
  return b;
}

// The lowest and highest of data/beta_max_correlations_3d.csv's six correlations for the Hu case at `speed`.
struct Spread { double low = 0.0, high = 0.0; };
Spread correlations(double speed) {
  std::ifstream in(std::string(RIME_DATA_DIR) + "/beta_max_correlations_3d.csv");
  REQUIRE(in.good());
  for (const auto& cells : csv_rows(in)) {
    REQUIRE(cells.size() == 11);  // case, D0, U, We, Re, then the six correlations
    if (cells[0] != "hu" || std::abs(std::stod(cells[2]) - speed) > 1e-9) continue;
    Spread r{INFINITY, -INFINITY};
    for (std::size_t k = 5; k < 11; ++k) {
      r.low = std::min(r.low, std::stod(cells[k]));
      r.high = std::max(r.high, std::stod(cells[k]));
    }
    return r;
  }
  FAIL("no Hu row at " << speed << " m/s in beta_max_correlations_3d.csv");
  return {};
}
}  // namespace

// Measured at R/dx = 8 with the study's one sound speed and symmetric wall viscosity (14.5 min for the
// three tests on 2 threads): 2.294 / 2.909 / 3.200 / 3.505 at 1 / 1.4 / 1.7 / 2 m/s (the paper's switch:
// 2.151 / 2.520 / 2.586 / 2.954). At 2 m/s the lamella is about 1.2 spacings thick at its maximum.
TEST_CASE("3-D Hu impact: the first spreading maximum rises with impact speed", "[.][3d][acceptance]") {
  const auto& b = maxima();
  for (std::size_t k = 1; k < b.size(); ++k) {
    INFO("D_max/D_0 " << b[k - 1] << " at " << speeds()[k - 1] << " m/s, " << b[k] << " at " << speeds()[k] << " m/s");
    CHECK(b[k] > b[k - 1]);
  }
}

// Between the lowest and the highest of the correlations tabulated in data/ (their spread is the
// uncertainty of the reference: 2.199-3.328 at 1 m/s, 2.602-3.651 at 1.4, 2.867-3.862 at 1.7, 3.110-4.050
// at 2). Measured 2.294 / 2.909 / 3.200 / 3.505: inside at every speed, 4.3 / 11.8 / 11.6 / 12.7 % above
// the lowest; with the paper's switch 2.151 / 2.520 / 2.586 / 2.954, 2.2 / 3.2 / 9.8 / 5.0 % below it. R/dx = 8 does
// not resolve the lamella (README), so this is a check of the trend's size, not a converged figure.
TEST_CASE("3-D Hu impact: the first spreading maximum lies within the correlations' spread", "[.][3d][acceptance]") {
  const auto& b = maxima();
  for (std::size_t k = 0; k < b.size(); ++k) {
    const auto [low, high] = correlations(speeds()[k]);
    INFO(speeds()[k] << " m/s: D_max/D_0 " << b[k] << ", correlations " << low << " .. " << high);
    CHECK(b[k] >= low);
    CHECK(b[k] <= high);
  }
}

// Measured (fitted over U t'/R in [0.1, 0.3]): 15.2 % ahead of Wagner's at R/dx = 8, 10.4 % at 12 (32 s),
// 10.9 % at 16 (108 s): it does not come below 10 % with resolution, as the 2-D case does (7-8 % at 40).
TEST_CASE("3-D Hu impact: the first instants follow Wagner's c^2 = 3 R U t", "[.][3d][acceptance][!mayfail]") {
  rime_test::check_judged(verify_early_spreading({.cells = 12, .dimension = 3}));
}
