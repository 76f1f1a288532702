// SPDX-License-Identifier: MIT
// delta-SPH's two forms on a block at rest whose density rises linearly with depth, no gravity: the
// continuity term is zero, so the density rate is the diffusion alone, which for a linear field should be.
#include <catch2/catch_test_macros.hpp>
#include <cmath>
#include "../common/verification_check.hpp"
import rime;
import rime.verify;

using namespace rime;

namespace {
struct DiffusionAt { double interior, surface; };

// drho/dt, relative to rho_0 c / h, at a particle in the middle and one on the second layer below the top
DiffusionAt linear_field_rates(DensityDiffusionForm form) {
  Case<2> c;
  c.dx = 1e-3;
  c.sigma = 0.0; c.gravity = 0.0; c.sound_speed = 10.0;
  c.model.heat = false;
  c.model.density_diffusion = form;
  c.bodies = {Body<2>{Box<2>{Vec<2>(0, 0), Vec<2>(0.03, 0.02)}}};
  SolverSetup<2> setup = make_setup(c);
  const double rho0 = setup.constants.rho0;
  for (std::size_t i = 0; i < setup.particles.size(); ++i)
    setup.particles.rho[i] = rho0 * (1.0 + 1e-3 * (0.02 - setup.particles.x[i][1]) / 0.02);
  const Solver<2> s(std::move(setup));
  const auto& P = s.particles();
  auto at = [&](const Vec<2>& x) {
    std::size_t best = 0;
    for (std::size_t i = 0; i < P.size(); ++i)
      if ((P.x[i] - x).norm() < (P.x[best] - x).norm()) best = i;
    return s.rates().drho[best] * s.setup().constants.h / (rho0 * s.setup().constants.c0);
  };
  return {at(Vec<2>(0.015, 0.010)), at(Vec<2>(0.015, 0.02 - 1.5e-3))};
}
// The paper's form's rates, which both tests below read: computed once per test process.
const DiffusionAt& paper_rates() {
  static const DiffusionAt r = linear_field_rates(DensityDiffusionForm::molteni_colagrossi);
  return r;
}
}  // namespace

TEST_CASE("the paper's delta-SPH diffuses a linear density field where the support is cut by the surface",
          "[unit][fluid]") {
  const DiffusionAt& r = paper_rates();
  INFO("interior " << r.interior << ", near the surface " << r.surface << " (units of rho_0 c / h)");
  CHECK(std::abs(r.interior) < 1e-3 * std::abs(r.surface));  // V_j = m / rho_j leaves O(drho^2) in the interior
  CHECK(std::abs(r.surface) > 1e-6);
}

TEST_CASE("Antuono's delta-SPH leaves a linear density field alone, near the surface too", "[unit][fluid]") {
  const DiffusionAt& paper = paper_rates();
  const DiffusionAt r = linear_field_rates(DensityDiffusionForm::antuono);
  INFO("interior " << r.interior << ", near the surface " << r.surface << " (paper's form there: " << paper.surface << ")");
  CHECK(std::abs(r.interior) < 1e-3 * std::abs(paper.surface));
  CHECK(std::abs(r.surface) < 1e-8 * std::abs(paper.surface));  // round-off
}

// Without Fourtakas et al.'s hydrostatic part, which the paper's form needs: the renormalised gradients
// take the column's linear density rise out by themselves.
TEST_CASE("with Antuono's delta-SPH a water column at rest stays hydrostatic", "[fluid][verification]") {
  rime_test::check_verification_rows(verify_hydrostatic({.density_diffusion = DensityDiffusionForm::antuono}));
}
