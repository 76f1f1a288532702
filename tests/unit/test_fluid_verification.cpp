// SPDX-License-Identifier: MIT
// The fluid verification cases at the CI resolution; each compares with theory or experiment. Judged rows
// must hold their tolerance; the rows a case marks "reported, not judged" are printed, not asserted.
#include <catch2/catch_test_macros.hpp>
#include <cmath>
#include "../common/verification_check.hpp"
#include <cstdlib>
#include <string>
#include <vector>
import rime;
import rime.verify;

using namespace rime;

namespace {
std::string data_dir() {
  const char* d = std::getenv("RIME_DATA_DIR");
  return d ? d : "data";
}
using rime_test::check_judged;
using rime_test::check_verification_rows;
}  // namespace

TEST_CASE("a water column at rest stays at rest with a hydrostatic bottom pressure", "[fluid][verification]") {
  check_verification_rows(run_verification("hydrostatic"));
}

TEST_CASE("a circular drop settles to the 2-D Laplace pressure sigma/R", "[fluid][verification]") {
  check_verification_rows(run_verification("laplace"));
}

// Not converged with the default closure of the surface force: +10.2 / -1.7 / -8.2 / -9.2 % at
// R/dx = 10 / 20 / 40 / 80 (the curvature's excess and the band's missing |n| cancel at 20 only, README).
// Hidden (4 min; not tagged [verification], whose ctest spec would select it): rime_unit "[convergence]". Fails.
TEST_CASE("the Laplace pressure holds at R/dx = 40", "[.][fluid][convergence][!mayfail]") {
  check_verification_rows(run_verification("laplace", 2.0));
}

// The consistent closure converges at first order (+13.5 / +6.0 / -1.0 %, 1.3 mm +3.5 % at R/dx = 40): passes.
TEST_CASE("the Laplace pressure of the consistent surface force holds at R/dx = 40", "[.][fluid][convergence]") {
  check_verification_rows(run_verification("laplace-consistent", 2.0));
}

// The consistent curvature and weight along the colour normal (SurfaceForce::consistent_normal, an
// option): the 120-degree angle the consistent closure misses (134.0 deg) and the Laplace law at the CI
// resolution. Measured: 121.2 deg; +3.5 / +3.5 % (R = 1 / 1.3 mm).
TEST_CASE("the surface force along the colour normal holds the 120-degree angle and the Laplace law", "[fluid][verification][surface]") {
  check_judged(verify_contact_angle({.cells = 20, .theta_deg = 120.0, .surface_force = SurfaceForce::consistent_normal}));
  check_verification_rows(run_verification("laplace-consistent-normal"));
}

// Its convergence: +12.0 / +3.5 / -2.0 / -4.4 % at R/dx = 10 / 20 / 40 / 80 (1.3 mm: +12.1 / +3.5 / -2.5 /
// -3.4 %): passes at 40, but still falls at 80.
TEST_CASE("the Laplace pressure of the surface force along the colour normal holds at R/dx = 40", "[.][fluid][convergence]") {
  check_verification_rows(run_verification("laplace-consistent-normal", 2.0));
}

// With Antuono's delta-SPH (an option) in place of eq. 17 (R = 1 mm): +4.3 / -1.4 % at R/dx = 20 / 40
// along the colour normal; the default closure -6.1 / -13.2 % (with eq. 17 -1.7 / -8.2 %: the paper's
// form carries the default's CI pass). Hidden, 72 s on 2 threads: -1.40 %.
TEST_CASE("with Antuono's delta-SPH the surface force along the colour normal holds the Laplace law at R/dx = 40",
          "[.][fluid][convergence]") {
  check_judged(verify_laplace({.radius = 1e-3, .cells = 40, .surface_force = SurfaceForce::consistent_normal,
                                .density_diffusion = DensityDiffusionForm::antuono}));
}

// The diagnosis behind the default closure's drifting Laplace pressure (README): on the drop at rest the
// consistent curvature converges to 1/R (R/dx = 10 / 20: 1.132 / 1.037) and sum V |s| to 1/2 (0.480 /
// 0.489), while the default curvature stays far above (1.565 / 1.390) and sum V |n| near 1/3.
TEST_CASE("on a drop at rest the consistent curvature converges to 1/R, the default's does not", "[fluid][verification][surface]") {
  const auto coarse = run_verification("surface-band", 0.5), fine = run_verification("surface-band", 1.0);
  REQUIRE(coarse.size() == 5);
  REQUIRE(fine.size() == 5);
  CHECK(fine[1].error < 0.5 * coarse[1].error);
  CHECK(fine[1].error < 0.05);
  CHECK(fine[3].error < coarse[3].error);
  CHECK(fine[0].measured > 1.2);
  CHECK(fine[2].measured < 0.4);
}

// The outline's roughness measure: zero on a circle or half of one, R eps / sqrt(2) on r = R (1 + eps cos 2 theta).
TEST_CASE("the surface roughness is the rms scatter of a drop's outline", "[fluid][verification][surface]") {
  const double R = 1e-3, dx = R / 40.0, eps = 0.01;
  auto outline = [&](double e, double arc = 2.0 * pi) {
    std::vector<Vec<2>> x{Vec<2>::Zero(), Vec<2>(0.3 * R, 0.1 * R)};  // interior points do not count
    for (int k = 0; k < 20000; ++k) {
      const double t = arc * k / 20000.0, r = R * (1.0 + e * std::cos(2.0 * t));
      x.emplace_back(r * std::cos(t), r * std::sin(t));
    }
    return x;
  };
  CHECK(surface_roughness(outline(0.0), Vec<2>::Zero(), dx) < 1e-9);
  CHECK(surface_roughness(outline(0.0, pi), Vec<2>::Zero(), dx) < 1e-9);  // a half outline: no empty-bin zeros
  const double rms = surface_roughness(outline(eps), Vec<2>::Zero(), dx);
  CHECK(std::abs(rms / (R * eps / std::sqrt(2.0) / dx) - 1.0) < 0.01);
}

TEST_CASE("a mode-2 drop oscillation has the period 2 pi sqrt(rho R^3 / 6 sigma)", "[fluid][verification]") {
  check_verification_rows(run_verification("oscillation"));
}

// The mode-2 drop left to ring for three periods (R/dx = 30, water's viscosity). The default closure's
// weight 2 |n_i| pumps it: the amplitude grows to 1.89 times the first swing's (1.92 with every time-step
// coefficient halved, so not the integrator; 1.13 with 20 times water's viscosity, where 2-D viscous
// theory has it fall to a ninth). R/dx = 15 / 60: 1.27 / 1.84.
// Hidden: 40 s on 2 threads; the default fails.
TEST_CASE("a free drop's mode-2 oscillation does not grow", "[.][fluid][oscillation-damping][!mayfail]") {
  check_verification_rows(run_verification("oscillation-damping"));
}
// The colour normal alone (consistent_normal, no shifting): 0.97 at R/dx = 30; at R/dx = 20 it grows to
// 1.14 and fails (`rime verify --scale 0.6667 oscillation-damping-consistent-normal`). Hidden, 46 s on 2
// threads: the settling profile's drop below carries the colour normal's CI check at R/dx = 20.
TEST_CASE("along the colour normal a free drop's mode-2 oscillation does not grow", "[.][fluid][oscillation-damping][surface]") {
  check_verification_rows(run_verification("oscillation-damping-consistent-normal"));
}
// The settling profile's drop (the colour normal with particle shifting) at R/dx = 20, 13 s on 2 threads:
// 0.864 (`rime verify --model settling --scale 0.6667 oscillation-damping`); at the registry's R/dx = 30
// 0.973.
TEST_CASE("with the settling profile a free drop's mode-2 oscillation does not grow", "[fluid][verification][surface]") {
  const auto rows = run_verification("oscillation-damping", 2.0 / 3.0, "data", ModelProfile::settling);
  REQUIRE(rows.size() == 1);
  CHECK(rows.front().name == "oscillation-damping-settling");
  check_verification_rows(rows);
}

// The settling profile's drop against the decay water's viscosity alone gives it (R/dx = 20, 8 periods,
// hidden: 30 s on 2 threads). Known to fail: the swing keeps 0.894 of itself over the last period, where
// exp(-4 nu t / R^2) allows 0.773.
TEST_CASE("with the settling profile a free drop's swing decays at least as water's viscosity makes it", "[.][fluid][oscillation-decay][!mayfail]") {
  check_verification_rows(run_verification("oscillation-decay", 1.0, "data", ModelProfile::settling));
}

// An unforced drop never gains mechanical energy (kinetic + surface): over 100 ms (10.5 mode-2 periods,
// R/dx = 20, water's viscosity) it may rise by at most 0.5 % of its start over its running minimum.
// Hidden, 55 s a profile on 2 threads. Measured: the studies' numerics 2.4 %, the energy ending at 1.014 of
// its start; the settling profile 0.67 % until a particle leaves the drop at 91.6 ms; `consistent_normal`
// alone 0.41 % until a particle leaves it at 99 ms.
TEST_CASE("a free drop never gains mechanical energy over 100 ms", "[.][fluid][energy][!mayfail]") {
  for (const ModelProfile m : {ModelProfile::studies, ModelProfile::settling})
    check_verification_rows(run_verification("drop-energy", 1.0, "data", m));
}
// The same for caps on the wall at 30 / 60 / 90 / 120 / 150 deg, from the 90-degree cap, water's viscosity
// (hidden, 4 min). Measured with the settling profile: the 30 / 120 / 150-degree caps lose a particle at
// 26.3 / 36.2 / 61.0 ms, the 60 / 90-degree caps gain 16.2 / 14.9 % of their energy.
TEST_CASE("a drop on the wall never gains mechanical energy over 100 ms", "[.][fluid][energy][!mayfail]") {
  check_verification_rows(run_verification("sessile-energy", 1.0, "data", ModelProfile::settling));
}

// The default wetting model (contact-angle normals); the paper's rule is reported alongside, not judged:
// with it a resting drop lifts off the wall.
TEST_CASE("a drop on the wall settles to the requested static contact angle", "[fluid][verification]") {
  check_verification_rows(run_verification("contact-angle"));
}

// The same drops run three times as long (hidden, not [verification]: ctest selects that tag, hidden or not;
// 63 s on 2 threads). The registry reports these rows (`rime verify` does not judge them); this study judges
// them against the same 10 degrees. Known to fail: the angles drift toward 90 deg, measured 64.6 / 88.9 / 106.7 deg over 18-36 ms for 60 / 90 / 120.
// With the bottom row alone turned the normals give about half of Young's force (`contact-line-force`).
TEST_CASE("the static contact angle holds to 36 ms", "[.][fluid][contact-angle-long][!mayfail]") {
  for (const auto& v : run_verification("contact-angle-long")) {
    INFO(v.describe());
    CHECK(v.within_tolerance());
  }
}
// With the studies' symmetric wall viscosity the same drops read 65.3 / 89.0 / 111.7 deg: within 10 deg,
// but the 120-degree cap still swings by 104-119 deg over the last half, and the swing is chaotic (a
// halved time step moves the switch's mean by 2 deg): a margin of 1.7 deg (README, Limitations).
TEST_CASE("with the studies' wall viscosity the static contact angle holds to 36 ms", "[.][fluid][contact-angle-long]") {
  for (const auto& v : run_verification("contact-angle-long-symmetric")) {
    INFO(v.describe());
    CHECK(v.within_tolerance());
  }
}
// With the default profile (settling) the angles hold: measured 60.9 / 90.4 / 121.1 deg over 18-36 ms
// (144 s on 2 threads; R/dx = 40 in docs/verification.md, "Model profiles").
TEST_CASE("with the settling profile the static contact angle holds to 36 ms", "[.][fluid][contact-angle-long]") {
  check_verification_rows(run_verification("contact-angle-long", 1.0, "data", ModelProfile::settling));
}

// The film's end is pulled in by sigma (1 - cos theta) at every angle. Measured (16 x 80 spacings):
// 2.02 / 1.26 / 1.00 times that at 60 / 90 / 120 degrees; the 60 and 90 degree cases are known to fail.
TEST_CASE("the surface force on a film's end is sigma (cos theta - 1) at 120 degrees", "[fluid][verification][wetting]") {
  check_judged(verify_contact_line_force({.theta_deg = 120.0}));
}
TEST_CASE("the surface force on a film's end is sigma (cos theta - 1) at 60 and 90 degrees", "[fluid][verification][wetting][!mayfail]") {
  check_judged(verify_contact_line_force({.theta_deg = 60.0}));
  check_judged(verify_contact_line_force({.theta_deg = 90.0}));
}

// A film thinner than the band where normals are turned to the contact angle (about 2h): with the turn
// everywhere its flat top's normals got the contact angle with a lateral direction set by lattice noise
// and its kinetic energy grew (2 spacings: x93 in 5 ms); the blend of ContactAngleNormal keeps the flat
// top unturned (measured: 1.9e-4 at 2 spacings, 1.1e-3 at 4).
TEST_CASE("a film 4 spacings thick stays at rest", "[fluid][verification][wetting]") { check_judged(verify_film_at_rest({.layers = 4})); }
TEST_CASE("a film 2 spacings thick stays at rest", "[fluid][verification][wetting]") { check_judged(verify_film_at_rest({.layers = 2})); }

TEST_CASE("linear momentum is conserved to round-off without surface tension", "[fluid][verification]") {
  check_verification_rows(run_verification("momentum"));
}

TEST_CASE("the dam break follows the experiments: surge front (Martin & Moyce 1952, Koshizuka & Oka 1996) and residual column", "[fluid][verification]") {
  check_verification_rows(run_verification("dambreak", 1.0, data_dir()));
}

TEST_CASE("no liquid particle crosses the wall in a 2 m/s impact", "[fluid][verification]") {
  check_verification_rows(run_verification("no-penetration"));
}

// R/dx = 40 (13 s a speed): 7-8 % ahead of Wagner's; at 10 / 20 / 80 13.9 / 12.8 / 17.7 % (1 m/s), not
// converged: the finer lattice resolves the ejecta sheet ahead of the turnover point (README, Limitations)
TEST_CASE("the first instants of an impact follow Wagner's c^2 = 4 R U t", "[fluid][verification]") {
  const auto runs = run_verification("early-spreading");
  REQUIRE(runs.size() == 2);
  check_verification_rows(runs);
  // inviscid and incompressible at leading order, the wetted width depends on U t / R only
  INFO(runs[0].describe() << "\n" << runs[1].describe());
  CHECK(std::abs(runs[1].measured / runs[0].measured - 1.0) < 0.03);
}

// The same with the default profile's drop (settling: the colour-normal force, particle shifting). Known to
// fail: measured 20.0 / 13.8 % ahead at 1 / 2 m/s (c^2 / (R U t') = 5.756 / 5.180), and 10 % apart.
TEST_CASE("with the settling profile the first instants of an impact follow Wagner's c^2 = 4 R U t",
          "[.][fluid][early-spreading-settling][!mayfail]") {
  const Verification slow = verify_early_spreading({.cells = 40, .model = ModelProfile::settling}),
                     fast = verify_early_spreading({.cells = 40, .speed = 2.0, .model = ModelProfile::settling});
  check_verification_rows(std::vector<Verification>{slow, fast});
  INFO(slow.describe() << "\n" << fast.describe());
  CHECK(std::abs(fast.measured / slow.measured - 1.0) < 0.03);
}

TEST_CASE("the predictor-corrector and the Verlet leapfrog are second order in dt", "[fluid][verification]") {
  check_verification_rows(run_verification("time-order"));
}
