// SPDX-License-Identifier: MIT
// A droplet parameter's allowed range is one entry of the case layer's table, and the case file, the
// command line and droplet_on_wall refuse a value outside it in the same words.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include "../../apps/run_options.hpp"
#include <algorithm>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
import rime;

using namespace rime;
using Catch::Matchers::ContainsSubstring;
using Catch::Matchers::EndsWith;

namespace {
bool is_case_parameter(std::string_view name) {
  const auto all = case_parameters(DropletImpact{});
  return std::any_of(all.begin(), all.end(), [&](const CaseParameter& p) { return p.name == name; });
}
}  // namespace

TEST_CASE("every parameter of the range table is a parameter of the case", "[input]") {
  for (const auto& p : parameter_ranges) {
    INFO(p.name);
    CHECK(is_case_parameter(parameter_set_by(p.name)));
    // read from the case, or a dimensionless input that sets a parameter which is
    CHECK((p.of == nullptr) == !p.sets.empty());
    CHECK(parameter_range(p.name) == &p);  // one entry a name
  }
  CHECK(parameter_set_by("surface.weber") == "surface.sigma");
  CHECK(parameter_set_by("droplet.reynolds") == "droplet.viscosity");
  for (const auto& [option, name] : app::option_parameters) {
    INFO(option);
    CHECK(is_case_parameter(parameter_set_by(name)));
  }
}

TEST_CASE("the presets lie inside every range", "[input]") {
  for (const DropletImpact& d : {DropletImpact{}, hu_case(1.0, 8), chen_case(), copper_case(-35.0), weber_case(60.0)})
    for (const auto& p : parameter_ranges)
      if (p.of) {
        INFO(p.name);
        CHECK(p.allows(p.of(d)));
      }
}

TEST_CASE("a range's ends, its zero and its whole numbers are as the table says", "[input]") {
  CHECK(parameter_problem("droplet.speed", 0.0).empty());
  CHECK_THAT(parameter_problem("droplet.speed", 50.0), ContainsSubstring("out of range"));
  CHECK_THAT(parameter_problem("droplet.radius", 0.0), ContainsSubstring("out of range"));
  CHECK(parameter_problem("droplet.radius", 0.01).empty());
  CHECK(parameter_problem("wall.layers", 0.0).empty());  // 0: the default
  CHECK_THAT(parameter_problem("wall.layers", 0.5), ContainsSubstring("out of range"));
  CHECK(parameter_problem("numerics.particle_shifting_resolution", 0.0).empty());
  CHECK_THAT(parameter_problem("numerics.particle_shifting_resolution", 2.0),
             ContainsSubstring("(allowed: [4, 400] or 0 (0: A at every resolution))"));
  CHECK_THAT(parameter_problem("numerics.resolution", 10.5), ContainsSubstring("numerics.resolution = 10.500000 must be a whole number"));
  CHECK_THAT(parameter_problem("droplet.viscosity", std::numeric_limits<double>::infinity()), ContainsSubstring("out of range"));
  CHECK_THROWS_AS(check_parameter("droplet.colour", 1.0), std::logic_error);  // a name the table lacks is a bug, not bad input
}

namespace {
struct Refusal {
  std::string option, value, file;
  void (*set)(DropletImpact&);
  std::string range;  // the allowed range as every message must give it
};

std::string refusal_of_file(const std::string& text) {
  DropletImpact d = hu_case(2.0, 10);
  try { apply_case_text(text, "case.toml", d); } catch (const InputError& e) { return e.what(); }
  return "no error";
}
std::string refusal_of_flag(const std::string& option, const std::string& value) {
  CLI::App app;
  app::RunArgs r;
  app::add_run_options(&app, r);
  try { app.parse(option + " " + value, false); } catch (const CLI::ValidationError& e) { return e.what(); }
  return "no error";
}
std::string refusal_of_case(void (*set)(DropletImpact&)) {
  DropletImpact d = hu_case(2.0, 10);
  set(d);
  try { (void)droplet_on_wall<2>(d); } catch (const InputError& e) { return e.what(); }
  return "no error";
}
}  // namespace

TEST_CASE("the case file, the command line and droplet_on_wall refuse a value out of range alike", "[input]") {
  const Refusal refusals[] = {
      {"--velocity", "99", "[droplet]\nspeed = 99\n", [](DropletImpact& d) { d.speed = 99.0; }, "[0, 50) m/s"},
      {"--resolution", "2", "[numerics]\nresolution = 2\n", [](DropletImpact& d) { d.cells = 2; }, "[4, 400]"},
      {"--wall-temperature", "5", "[wall]\ntemperature = 5\n", [](DropletImpact& d) { d.wall_temperature = 5.0; }, "[-150, 0) C"},
      {"--artificial-viscosity", "1.5", "[numerics]\nartificial_viscosity = 1.5\n", [](DropletImpact& d) { d.artificial_viscosity = 1.5; },
       "(0, 1] (0 blows up at impact)"},
      {"--particle-shifting-resolution", "2", "[numerics]\nparticle_shifting_resolution = 2\n",
       [](DropletImpact& d) { d.particle_shifting_cells = 2; }, "[4, 400] or 0 (0: A at every resolution)"},
  };
  for (const auto& r : refusals) {
    INFO(r.option);
    const std::string parameter(app::parameter_of(r.option));
    const std::string message = refusal_of_case(r.set);
    CHECK_THAT(message, ContainsSubstring(parameter + " = " + std::to_string(std::stod(r.value)) + " is out of range for the ") &&
                            EndsWith("(allowed: " + r.range + ")"));
    CHECK_THAT(refusal_of_file(r.file), ContainsSubstring("case.toml:2:") && EndsWith(": " + message));
    CHECK(refusal_of_flag(r.option, r.value) == r.option + ": " + message);
  }
}

TEST_CASE("a dimensionless input is held to its own range and to the range of what it sets", "[input]") {
  CHECK_THAT(refusal_of_flag("--weber", "0"), ContainsSubstring("surface.weber = 0.000000 is out of range"));
  CHECK_THROWS_WITH(weber_case(-1.0), ContainsSubstring("surface.weber") && ContainsSubstring("Weber number"));
  // We = 5 at 2 m/s asks for sigma = 2.1 N/m
  CHECK_THAT(refusal_of_file("[surface]\nweber = 5\n"),
             ContainsSubstring("case.toml:2:9: from surface.weber: surface.sigma = 2.080000 is out of range"));
  CHECK_THAT(refusal_of_file("[droplet]\nreynolds = 0.5\n"), ContainsSubstring("from droplet.reynolds: droplet.viscosity"));
}
