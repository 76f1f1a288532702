// SPDX-License-Identifier: MIT
// Checkpoint and resume: a run resumed from a checkpoint file ends bit for bit where the
// uninterrupted run ends, from the flow stage and from the implicit heat stage.
#include <catch2/catch_test_macros.hpp>
#include <catch2/generators/catch_generators.hpp>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>
import rime;

using namespace rime;

namespace {
struct Final {
  std::vector<Vec<2>> x, v;
  std::vector<double> rho, e, p, T, phi;
  std::vector<Kind> kind;
  std::vector<std::uint32_t> id;
  double t = 0.0, heat = 0.0;
  long step = 0;
  bool operator==(const Final&) const = default;
};

Case<2> small_case(Integrator integrator) {
  DropletImpact d = hu_case(2.0, 6);
  d.wall_model = WallModel::conducting;
  Case<2> c = droplet_on_wall<2>(d);
  c.model.reorder_every = 25;  // reorderings by cell before and after the flow checkpoint (step 60)
  c.model.integrator = integrator;
  c.model.verlet_euler_every = 40;  // a first-order join before and after it
  return c;
}
RunOptions options() {
  RunOptions o;
  o.t_end = 0.2;
  o.flow_until = 3e-4;
  return o;
}

// Runs to the end; saves a checkpoint at step `flow_step` and at the `heat_step`-th step of the heat stage.
Final run(Integrator integrator, std::optional<Checkpoint<2>> from, long flow_step = -1, const std::string& flow_path = "", long heat_step = -1,
          const std::string& heat_path = "") {
  Final f;
  long in_heat = 0;
  for (const auto& s : simulate(small_case(integrator), options(), std::move(from))) {
    if (s.stage == Stage::heat) ++in_heat;
    if (s.step == flow_step) save_checkpoint(flow_path, s.checkpoint());
    if (s.stage == Stage::heat && in_heat == heat_step) save_checkpoint(heat_path, s.checkpoint());
    const auto& P = s.solver->particles();
    f = {P.x, P.v, P.rho, P.e, P.p, P.T, P.phi, P.kind, P.id, s.t, s.obs.heat_to_wall, s.step};
  }
  return f;
}
}  // namespace

TEST_CASE("a run resumed from a checkpoint ends bit-identical to the uninterrupted run", "[restart]") {
  const Integrator integrator = GENERATE(Integrator::predictor_corrector, Integrator::verlet);
  INFO("integrator " << (integrator == Integrator::verlet ? "verlet" : "predictor-corrector"));
  const auto dir = std::filesystem::temp_directory_path() / "rime_test_restart";
  std::filesystem::create_directories(dir);
  const std::string flow = (dir / "flow.h5").string(), heat = (dir / "heat.h5").string();
  const Final whole = run(integrator, std::nullopt, 60, flow, 8, heat);
  const Checkpoint<2> at_flow = load_checkpoint<2>(flow), at_heat = load_checkpoint<2>(heat);
  REQUIRE(at_flow.stepper.stage == Stage::flow);
  REQUIRE(at_heat.stepper.stage == Stage::heat);
  CHECK(run(integrator, at_flow) == whole);
  CHECK(run(integrator, at_heat) == whole);
  std::filesystem::remove_all(dir);
}

TEST_CASE("a checkpoint of another case or dimension is refused with a message", "[restart][input]") {
  const auto dir = std::filesystem::temp_directory_path() / "rime_test_restart_bad";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "c.h5").string();
  run(Integrator::predictor_corrector, std::nullopt, 5, path);
  Checkpoint<2> c = load_checkpoint<2>(path);
  DropletImpact other = hu_case(2.0, 8);
  RunOptions o = options();
  auto resumed = [&] { for (const auto& s : simulate(droplet_on_wall<2>(other), o, c)) (void)s; };
  CHECK_THROWS_AS(resumed(), InputError);
  CHECK_THROWS_AS(load_checkpoint<3>(path), InputError);
  CHECK_THROWS_AS(load_checkpoint<2>((dir / "missing.h5").string()), InputError);
  std::filesystem::remove_all(dir);
}
