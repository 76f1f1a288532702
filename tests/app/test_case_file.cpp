// SPDX-License-Identifier: MIT
// The TOML case format: every key reaches the case, and every mistake is an InputError that names it.
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_string.hpp>
#include <string>
#include <string_view>
import rime;

using namespace rime;
using Catch::Matchers::ContainsSubstring;

namespace {
DropletImpact parse(std::string_view text) {
  DropletImpact d = hu_case(2.0, 10);
  apply_case_text(text, "case.toml", d);
  return d;
}
std::string error_of(std::string_view text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("every case-file key reaches the case", "[case-file]") {
  const DropletImpact d = parse(R"(
[droplet]
radius = 1e-3
speed = 1.5
temperature = 10
viscosity = 2e-3
[wall]
material = "copper"
temperature = -30
model = "conducting"
width = 12
layers = 6
[surface]
sigma = 0.05
contact_angle = 75
[ice]
correction = false
alpha0 = 1.2
influence = 0.8
repulsion = false
[numerics]
resolution = 12
sound_speed = 30
gap = 0.5
artificial_stress = 0.3
)");
  CHECK(d.radius == 1e-3);
  CHECK(d.speed == 1.5);
  CHECK(d.droplet_temperature == 10.0);
  CHECK(d.viscosity == 2e-3);
  CHECK(d.wall_material == "copper");
  CHECK(d.wall_temperature == -30.0);
  CHECK(d.wall_model == WallModel::conducting);
  CHECK(d.wall_width == 12.0);
  CHECK(d.wall_layers == 6);
  CHECK(d.sigma == 0.05);
  CHECK(d.contact_angle_deg == 75.0);
  CHECK_FALSE(d.ice.enabled);
  CHECK(d.ice.alpha0 == 1.2);
  CHECK(d.ice.X == 0.8);
  CHECK_FALSE(d.ice_repulsion);
  CHECK(parse("").ice_repulsion);
  CHECK(d.cells == 12);
  CHECK(d.sound_speed == 30.0);
  CHECK(d.gap == 0.5);
  CHECK(d.artificial_stress == 0.3);
}

// A profile sets its choices first; the section's own keys, wherever they stand, override them.
TEST_CASE("a model profile is read from [numerics] and its keys override it", "[case-file]") {
  const DropletImpact paper = parse("[numerics]\nmodel = \"paper\"\n");
  CHECK(paper.model == ModelProfile::paper);
  CHECK(paper.wall_viscosity == WallViscosity::approaching_only);
  CHECK(paper.artificial_viscosity_cells == 0);
  const Case<2> printed = droplet_on_wall<2>(paper);
  CHECK(printed.model.normal_threshold == 0.01);
  CHECK(printed.model.wetting == WettingModel::paper);
  CHECK(droplet_on_wall<2>(parse("")).model.wetting == WettingModel::contact_angle_normal);
  const DropletImpact settling = parse("[numerics]\nparticle_shifting = 1.0\nband_ramp = 0.2\nmodel = \"settling\"\n");
  CHECK(settling.surface_force == SurfaceForce::consistent_normal);
  CHECK(settling.band_ramp == 0.2);
  CHECK(settling.particle_shifting == 1.0);  // the key, though written before the profile
  // unnamed, a case runs the settling profile; studies sets back its own choices
  CHECK(parse("").model == ModelProfile::settling);
  const DropletImpact studies = parse("[numerics]\nmodel = \"studies\"\n");
  CHECK(studies.surface_force == SurfaceForce::shepard);
  CHECK(studies.particle_shifting == 0.0);
  CHECK(studies.shifting_speed == ShiftingSpeed::particle);
  CHECK(impact_run(studies).flow_until == 4.0 * droplet_time(studies));
  CHECK_FALSE(impact_run(studies).settle_shape);
  CHECK(impact_run(parse("")).settle_shape);
  CHECK(impact_run(parse("")).flow_until == 60.0 * droplet_time(parse("")));  // a limit: the heat stage starts at rest
  CHECK_THAT(error_of("[numerics]\nmodel = \"best\"\n"), ContainsSubstring("numerics.model"));
}

TEST_CASE("particle shifting is read from [numerics]", "[case-file]") {
  CHECK(parse("[numerics]\nparticle_shifting = 1.5\n").particle_shifting == 1.5);
  CHECK_THAT(error_of("[numerics]\nparticle_shifting = 7\n"), ContainsSubstring("numerics.particle_shifting = 7.000000 is out of range"));
  const DropletImpact held = parse("[numerics]\nresolution = 40\nparticle_shifting = 0.25\nparticle_shifting_resolution = 20\n");
  CHECK(held.particle_shifting_cells == 20);
  CHECK(droplet_on_wall<2>(held).model.particle_shifting == 0.5);
  CHECK_THAT(error_of("[numerics]\nparticle_shifting_resolution = 2\n"), ContainsSubstring("numerics.particle_shifting_resolution"));
  CHECK(droplet_on_wall<2>(parse("[numerics]\nshifting_speed = \"support\"\n")).model.shifting_speed == ShiftingSpeed::support);
  CHECK(droplet_on_wall<2>(parse("")).model.shifting_speed == ShiftingSpeed::support);  // settling's
  CHECK(droplet_on_wall<2>(parse("[numerics]\nshifting_speed = \"particle\"\n")).model.shifting_speed == ShiftingSpeed::particle);
  CHECK(parse("[numerics]\nmodel = \"settling\"\n").shifting_speed == ShiftingSpeed::support);
  CHECK(parse("[numerics]\nmodel = \"settling\"\nshifting_speed = \"particle\"\n").shifting_speed == ShiftingSpeed::particle);
  CHECK_THAT(error_of("[numerics]\nshifting_speed = \"slowest\"\n"), ContainsSubstring("numerics.shifting_speed"));
  CHECK(parse("[numerics]\nsurface_force = \"consistent\"\n").surface_force == SurfaceForce::consistent);
  CHECK(parse("[numerics]\nsurface_force = \"consistent_normal\"\n").surface_force == SurfaceForce::consistent_normal);
  CHECK(parse("").surface_force == SurfaceForce::consistent_normal);  // settling's
  CHECK(parse("[numerics]\nsurface_force = \"shepard\"\n").surface_force == SurfaceForce::shepard);
  CHECK(droplet_on_wall<2>(parse("[numerics]\nband_ramp = 0.1\n")).model.band_ramp == 0.1);
  CHECK(droplet_on_wall<2>(parse("")).model.band_ramp == 0.0);
  CHECK_THAT(error_of("[numerics]\nband_ramp = 0.6\n"), ContainsSubstring("numerics.band_ramp = 0.600000 is out of range"));
  CHECK(parse("[numerics]\ndensity_diffusion = \"antuono\"\n").density_diffusion == DensityDiffusionForm::antuono);
  CHECK(parse("").density_diffusion == DensityDiffusionForm::molteni_colagrossi);
  CHECK(parse("[numerics]\nwall_viscosity = \"approaching_only\"\n").wall_viscosity == WallViscosity::approaching_only);
  CHECK(parse("").wall_viscosity == WallViscosity::symmetric);  // the presets' (hu_case)
  CHECK_THAT(error_of("[numerics]\nwall_viscosity = \"both\"\n"), ContainsSubstring("wall_viscosity"));
}

TEST_CASE("the artificial viscosity is read from [numerics] and reaches the model", "[case-file]") {
  const DropletImpact d = parse("[numerics]\nartificial_viscosity = 0.2\n");
  CHECK(d.artificial_viscosity == 0.2);
  CHECK(droplet_on_wall<2>(d).model.artificial_viscosity == 0.2);
  CHECK(droplet_on_wall<2>(parse("")).model.artificial_viscosity == 0.1);
  CHECK_THAT(error_of("[numerics]\nartificial_viscosity = 0\n"), ContainsSubstring("numerics.artificial_viscosity = 0.000000 is out of range"));
  const DropletImpact held = parse("[numerics]\nresolution = 40\nartificial_viscosity_resolution = 20\n");
  CHECK(held.artificial_viscosity_cells == 20);
  CHECK(droplet_on_wall<2>(held).model.artificial_viscosity == 0.2);
  // the preset holds alpha on finer lattices only; a file's artificial_viscosity_resolution holds it at every R/dx
  CHECK(droplet_on_wall<2>(parse("[numerics]\nresolution = 40\n")).model.artificial_viscosity == 0.2);
  CHECK(droplet_on_wall<2>(parse("[numerics]\nresolution = 10\n")).model.artificial_viscosity == 0.1);
  CHECK(droplet_on_wall<2>(parse("[numerics]\nresolution = 40\nartificial_viscosity_resolution = 0\n")).model.artificial_viscosity == 0.1);
  CHECK(droplet_on_wall<2>(parse("[numerics]\nresolution = 10\nartificial_viscosity_resolution = 20\n")).model.artificial_viscosity == 0.05);
  CHECK(droplet_on_wall<2>(parse("[numerics]\nresolution = 10\nartificial_viscosity_resolution = 20\nartificial_viscosity_held_coarser = false\n"))
            .model.artificial_viscosity == 0.1);
  CHECK_THAT(error_of("[numerics]\nartificial_viscosity_held_coarser = 1\n"), ContainsSubstring("artificial_viscosity_held_coarser"));
}

TEST_CASE("the dimensionless alternatives set sigma and mu", "[case-file]") {
  const DropletImpact d = parse("[droplet]\nspeed = 2.0\nradius = 1.3e-3\nreynolds = 5200\n[surface]\nweber = 144.4\n");
  CHECK(std::abs(water().rho * 2.0 * 2.6e-3 / d.viscosity - 5200.0) < 1e-9 * 5200.0);
  CHECK(std::abs(water().rho * 4.0 * 2.6e-3 / d.sigma - 144.4) < 1e-9 * 144.4);
}

// A wall's thickness in metres replaces the layers a preset gave, and layers replace a preset's thickness
// (Chen's preset gives its wall as 3.125e-4 m).
TEST_CASE("wall.thickness and wall.layers each replace the other", "[case-file]") {
  DropletImpact layered = chen_case();
  apply_case_text("[wall]\nlayers = 6\n", "case.toml", layered);
  CHECK(layered.wall_layers == 6);
  CHECK(layered.wall_thickness == 0.0);
  const DropletImpact metres = parse("[wall]\nthickness = 4e-4\n");
  CHECK(metres.wall_thickness == 4e-4);
  CHECK(metres.wall_layers == 0);
}

TEST_CASE("case-file mistakes name the file, line, key, value and range", "[case-file][input]") {
  CHECK_THAT(error_of("[droplet]\nradius = -1\n"), ContainsSubstring("case.toml:2:10") && ContainsSubstring("droplet.radius") &&
                                                       ContainsSubstring("out of range"));
  CHECK_THAT(error_of("[droplet]\nspeed = \"fast\"\n"), ContainsSubstring("droplet.speed must be a number"));
  CHECK_THAT(error_of("[droplet]\nsped = 2\n"), ContainsSubstring("unknown key droplet.sped"));
  CHECK_THAT(error_of("[surface]\ncontact_angle = 180\n"), ContainsSubstring("surface.contact_angle"));
  CHECK_THAT(error_of("[surface]\ncontact_angle_rows = 2\n"), ContainsSubstring("unknown key surface.contact_angle_rows"));
  CHECK_THAT(error_of("[wall]\ntemperature = 5\n"), ContainsSubstring("wall.temperature"));
  CHECK_THAT(error_of("[numerics]\nresolution = 10.5\n"), ContainsSubstring("whole number"));
  CHECK_THAT(error_of("[numerics]\nartificial_stress = 1.0\n"), ContainsSubstring("numerics.artificial_stress = 1.000000 is out of range"));
  CHECK_THAT(error_of("[surface]\nsigma = 0.07\nweber = 100\n"), ContainsSubstring("not both"));
  CHECK_THAT(error_of("[wall]\nlayers = 6\nthickness = 3e-4\n"), ContainsSubstring("not both"));
  CHECK_THAT(error_of("[wall]\nthickness = -1e-4\n"), ContainsSubstring("wall.thickness"));
  CHECK_THAT(error_of("[ice]\ncorrection = 1\n"), ContainsSubstring("ice.correction must be true or false"));
  CHECK_THAT(error_of("[surface]\nwall_contact_normals = true\n"), ContainsSubstring("unknown key surface.wall_contact_normals"));
  CHECK_THAT(error_of("[ice]\ninfluence = 1.5\n"), ContainsSubstring("ice.influence"));
  CHECK_THAT(error_of("[droplet\n"), ContainsSubstring("case.toml:1"));
  CHECK_THAT(error_of("droplet = 3\n"), ContainsSubstring("must be a table"));
}

TEST_CASE("non-ASCII text is refused outside comments and ignored inside them", "[case-file][input]") {
  CHECK(parse("# 20 \xC2\xB0" "C, a degree sign in a comment\n[droplet]\ntemperature = 20 # \xC2\xB0" "C\n").droplet_temperature == 20.0);
  CHECK_THAT(error_of("[wall]\nmaterial = \"alumini\xC2\xB5m\"\n"), ContainsSubstring("case.toml:2:20: a non-ASCII character"));
  // the inputs the fuzzer found: toml++ 3.3.0 reached __builtin_unreachable on them
  CHECK_THAT(error_of("\xEF\xBB\xBF\xEF\xBB\xB7u = 1\n"), ContainsSubstring("non-ASCII"));
  CHECK_THAT(error_of("s = \"\"\"\\\n\xC2\xA7\"\"\"\n"), ContainsSubstring("non-ASCII"));
}

TEST_CASE("the wall's material and the liquid's properties are read from [wall] and [droplet]", "[case-file][materials]") {
  const DropletImpact d = parse(R"(
[droplet]
density = 1050
conductivity = 0.55
heat_capacity = 4000
latent_heat = 3.0e5
melting_point = -2
[wall]
conductivity = 16.2
material = "stainless_steel"
)");
  CHECK(d.density == 1050.0);
  CHECK(d.conductivity == 0.55);
  CHECK(d.heat_capacity == 4000.0);
  CHECK(d.latent_heat == 3.0e5);
  CHECK(d.melting_point == -2.0);
  CHECK(d.wall_material == "stainless_steel");
  CHECK(d.wall_density == 7900.0);        // the table's
  CHECK(d.wall_heat_capacity == 477.0);
  CHECK(d.wall_conductivity == 16.2);     // the file's own, though written before the material
  for (const auto& m : wall_materials) CHECK(parse("[wall]\nmaterial = \"" + std::string(m.name) + "\"\n").wall_density == m.density);
  // the Reynolds number reads the file's density
  CHECK(std::abs(parse("[droplet]\ndensity = 800\nreynolds = 5200\n").viscosity - 800.0 * 2.0 * 2.6e-3 / 5200.0) < 1e-15);
}

TEST_CASE("a bad material or property names the file, line, key, value and range", "[case-file][input][materials]") {
  CHECK_THAT(error_of("[wall]\nmaterial = \"steel\"\n"),
             ContainsSubstring("case.toml:2:12: wall.material = \"steel\" is not one of aluminium, aluminium_2024, copper"));
  CHECK_THAT(error_of("[wall]\nconductivity = 0\n"),
             ContainsSubstring("case.toml:2:16: wall.conductivity = 0.000000 is out of range for the wall conductivity (allowed: (0, 5000] W/(m K))"));
  CHECK_THAT(error_of("[wall]\ndensity = 1e6\n"), ContainsSubstring("case.toml:2:11: wall.density"));
  CHECK_THAT(error_of("[wall]\nheat_capacity = \"high\"\n"), ContainsSubstring("wall.heat_capacity must be a number"));
  CHECK_THAT(error_of("[droplet]\ndensity = 10\n"), ContainsSubstring("case.toml:2:11: droplet.density = 10.000000 is out of range"));
  CHECK_THAT(error_of("[droplet]\nlatent_heat = 0\n"), ContainsSubstring("droplet.latent_heat") && ContainsSubstring("(0, 5e+06] J/kg"));
  CHECK_THAT(error_of("[droplet]\nmelting_point = 150\n"), ContainsSubstring("droplet.melting_point"));
  CHECK_THAT(error_of("[droplet]\nsurface_tension = 0.05\n"), ContainsSubstring("case.toml:2:19: unknown key droplet.surface_tension (surface tension is [surface] sigma)"));
}
