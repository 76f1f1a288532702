// SPDX-License-Identifier: MIT
// The library's reference functions against the tables in data/ (computed independently).
#include <catch2/catch_test_macros.hpp>
#include <catch2/matchers/catch_matchers_floating_point.hpp>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>
import rime;
import rime.verify;

using namespace rime;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
std::vector<std::vector<std::string>> rows(const std::string& file) {
  const char* dir = std::getenv("RIME_DATA_DIR");
  std::ifstream in(std::string(dir ? dir : "data") + "/" + file);
  REQUIRE(in.good());
  std::vector<std::vector<std::string>> out;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) { header = false; continue; }
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) cells.push_back(c);
    out.push_back(cells);
  }
  return out;
}
}  // namespace

TEST_CASE("the one- and two-phase Stefan constants match the tabulated Neumann solutions", "[thermal][reference]") {
  const Material w = water();
  int checked = 0;
  for (const auto& r : rows("stefan_neumann_lambda.csv")) {
    const double Tw = std::stod(r[0]), Ti = std::stod(r[1]), lambda = std::stod(r[3]);
    const double St = w.curve.c_s * (0.0 - Tw) / w.curve.L;
    CHECK_THAT(St, WithinRel(std::stod(r[2]), 1e-4));
    if (Ti <= 0.0) {
      CHECK_THAT(stefan_one_phase_lambda(St), WithinRel(lambda, 1e-5));
    } else {
      const NeumannProblem p{w.lambda_s, w.curve.c_s, w.rho, w.lambda_l, w.curve.c_l, w.rho, w.curve.L, 0.0, Tw, Ti};
      CHECK_THAT(p.lambda(), WithinRel(lambda, 1e-5));
      CHECK_THAT(p.front(1.0) * 1e3, WithinRel(std::stod(r[4]), 1e-4));
    }
    ++checked;
  }
  CHECK(checked == 10);
}

TEST_CASE("the contact-temperature reference matches the effusivity formula", "[thermal][reference]") {
  // equal bodies meet halfway; a body of 4x the effusivity pulls the interface 4/5 of the way
  CHECK_THAT(contact_temperature(1, 1, 1, 10, 1, 1, 1, 0), WithinAbs(5.0, 1e-12));
  CHECK_THAT(contact_temperature(1, 1, 1, 10, 16, 1, 1, 0), WithinAbs(2.0, 1e-12));
}

TEST_CASE("the spreading correlations match the tabulated values", "[reference]") {
  int checked = 0;
  for (const auto& r : rows("beta_max_correlations_3d.csv")) {
    const SpreadingCorrelations k{std::stod(r[3]), std::stod(r[4])};
    CHECK_THAT(k.pasandideh_fard(90.0), WithinRel(std::stod(r[5]), 2e-3));
    CHECK_THAT(k.pasandideh_fard(60.0), WithinRel(std::stod(r[6]), 2e-3));
    CHECK_THAT(k.clanet(), WithinRel(std::stod(r[7]), 2e-3));
    CHECK_THAT(k.roisman(), WithinRel(std::stod(r[8]), 2e-3));
    CHECK_THAT(k.laan(), WithinRel(std::stod(r[9]), 2e-3));
    CHECK_THAT(k.scheller_bousfield(), WithinRel(std::stod(r[10]), 2e-3));
    ++checked;
  }
  CHECK(checked == 5);
}

TEST_CASE("the library-generated tables in data/ are what `rime reference` prints now", "[reference]") {
  const char* dir = std::getenv("RIME_DATA_DIR");
  for (const auto& [name, file] : {std::pair{"stefan", "stefan_front_rime.csv"}, {"contact-temperature", "contact_temperature_rime.csv"}}) {
    std::ifstream in(std::string(dir ? dir : "data") + "/" + file);
    REQUIRE(in.good());
    std::stringstream text;
    text << in.rdbuf();
    INFO(file << " differs from `rime reference " << name << "`: regenerate it with the command in its header");
    CHECK(text.str() == reference_table(name));
  }
  // the one-phase rows agree with the independently computed table
  const auto shared = rows("stefan_neumann_lambda.csv");
  for (const auto& r : rows("stefan_front_rime.csv"))
    for (const auto& s : shared)
      if (r[0] == s[0] && r[1] == "0" && s[1] == "0") CHECK_THAT(std::stod(r[2]), WithinRel(std::stod(s[3]), 1e-5));
}

TEST_CASE("the surface-energy observer gives sigma times the perimeter of a drop", "[observe]") {
  // measured: 1.03, 1.11 and 0.95 of 2 pi R sigma at R/dx = 10, 20, 40 (the lattice disc's staircase edge)
  for (const int cells : {10, 20, 40}) {
    Case<2> c;
    const double R = 1e-3;
    c.dx = R / cells;
    c.gravity = 0.0;
    c.materials = {water()};
    c.model.heat = false;
    c.bodies.push_back({Ball<2>{Vec<2>::Zero(), R}, Kind::fluid, 0, Vec<2>::Zero(), 20.0});
    for (const auto& s : simulate(c, RunOptions{})) {
      INFO("R/dx = " << cells);
      CHECK_THAT(s.obs.surface_energy, WithinRel(c.sigma * 2.0 * pi * R, 0.15));
      break;
    }
  }
}
