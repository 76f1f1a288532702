// SPDX-License-Identifier: MIT
// rime.io: the TOML case-file reader. toml++ is used for parsing (a well-kept, Debian-packaged TOML 1.0 parser with line/column errors);
// the type checks are ours, because toml++'s value_or silently falls back to the default on a type mismatch, and the
// ranges are the case layer's (parameter_ranges), so that a file, a flag and a DropletImpact are held to the same.
module;
#include <toml++/toml.h>
#include <cstdint>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
module rime.io;
import rime.cases;
import rime.particles;

namespace rime {

namespace {
std::string where(const std::string& path, const toml::node& n) {
  std::ostringstream s;
  s << path << ':' << n.source().begin.line << ':' << n.source().begin.column;
  return s.str();
}

// A number key's value, checked against the case layer's range for it (parameter_ranges); the message
// gains the key's file, line and column.
double number(const std::string& path, const toml::table& t, const std::string& section, const std::string& key) {
  const toml::node& n = *t.get(key);
  const std::string name = section + "." + key;
  if (!n.is_number()) throw InputError(where(path, n) + ": " + name + " must be a number");
  const double v = n.is_integer() ? static_cast<double>(*n.value<std::int64_t>()) : *n.value<double>();
  if (const std::string problem = parameter_problem(name, v); !problem.empty()) throw InputError(where(path, n) + ": " + problem);
  return v;
}

int whole(const std::string& path, const toml::table& t, const std::string& section, const std::string& key) {
  return static_cast<int>(number(path, t, section, key));  // the range says it is whole
}

// A parameter that a dimensionless key sets (droplet.reynolds the viscosity), checked with the key's position.
void check_derived(const std::string& path, const toml::table& t, const std::string& section, const std::string& key, double value) {
  const std::string input = section + "." + key;
  if (const std::string problem = parameter_problem(parameter_set_by(input), value); !problem.empty())
    throw InputError(where(path, *t.get(key)) + ": from " + input + ": " + problem);
}

std::string text(const std::string& path, const toml::table& t, const std::string& section, const std::string& key,
                 const std::set<std::string>& allowed) {
  const toml::node& n = *t.get(key);
  if (!n.is_string()) throw InputError(where(path, n) + ": " + section + "." + key + " must be a string");
  const std::string v = *n.value<std::string>();
  if (!allowed.count(v)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    throw InputError(where(path, n) + ": " + section + "." + key + " = \"" + v + "\" is not one of " + list);
  }
  return v;
}

bool boolean(const std::string& path, const toml::table& t, const std::string& section, const std::string& key) {
  const toml::node& n = *t.get(key);
  if (!n.is_boolean()) throw InputError(where(path, n) + ": " + section + "." + key + " must be true or false");
  return *n.value<bool>();
}

void known_keys(const std::string& path, const toml::table& t, const std::string& section, const std::set<std::string>& keys) {
  for (const auto& [k, v] : t)
    if (!keys.count(std::string(k.str())))
      throw InputError(where(path, v) + ": unknown key " + (section.empty() ? "" : section + ".") + std::string(k.str()));
}
// toml++ 3.3.0 (Debian 12) reaches __builtin_unreachable on some non-ASCII input outside comments
// (upstream issues 190 and 295, fixed in 2026; found here by tests/fuzz). Case files need no non-ASCII
// outside comments, so it is refused there with its position, and blanked inside comments.
std::string ascii_outside_comments(std::string_view in, const std::string& path) {
  std::string out(in);
  if (out.starts_with("\xEF\xBB\xBF")) out.replace(0, 3, "   ");  // a UTF-8 byte-order mark
  enum { code, comment, basic, literal, basic3, literal3 } state = code;
  int line = 1, column = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const char ch = out[k];
    ++column;
    if (ch == '\n') { ++line; column = 0; if (state == comment || state == basic || state == literal) state = code; continue; }
    auto ahead = [&](std::string_view w) { return std::string_view(out).substr(k).starts_with(w); };
    auto skip_escaped = [&] {  // the character after a backslash, unless it needs the checks above
      if (k + 1 < out.size() && out[k + 1] != '\n' && static_cast<unsigned char>(out[k + 1]) < 0x80) { ++k; ++column; }
    };
    if (static_cast<unsigned char>(ch) >= 0x80) {
      if (state == comment) { out[k] = ' '; continue; }
      throw InputError(path + ":" + std::to_string(line) + ":" + std::to_string(column) +
                       ": a non-ASCII character outside a comment (case files are ASCII)");
    }
    switch (state) {
      case code:
        if (ch == '#') state = comment;
        else if (ahead("\"\"\"")) { state = basic3; k += 2; column += 2; }
        else if (ahead("'''")) { state = literal3; k += 2; column += 2; }
        else if (ch == '"') state = basic;
        else if (ch == '\'') state = literal;
        break;
      case basic: if (ch == '\\') skip_escaped(); else if (ch == '"') state = code; break;
      case literal: if (ch == '\'') state = code; break;
      case basic3: if (ch == '\\') skip_escaped(); else if (ahead("\"\"\"")) { state = code; k += 2; column += 2; } break;
      case literal3: if (ahead("'''")) { state = code; k += 2; column += 2; } break;
      case comment: break;
    }
  }
  return out;
}
}  // namespace

WallViscosity wall_viscosity_named(const std::string& name) {
  return name == "symmetric" ? WallViscosity::symmetric : WallViscosity::approaching_only;
}

namespace {
// The parameters a parsed file names, by case_parameters' names.
std::vector<std::string> names_of(const toml::table& root) {
  std::vector<std::string> names;
  for (const auto& [section, table] : root)
    for (const auto& [key, value] : *table.as_table()) {
      const std::string name = std::string(section.str()) + "." + std::string(key.str());
      names.emplace_back(parameter_set_by(name));
    }
  return names;
}

// The liquid's properties: each key is the DropletImpact field of its name (droplet.density: d.density).
void apply_liquid(const toml::table& t, const std::string& path, DropletImpact& d) {
  const std::pair<const char*, double DropletImpact::*> keys[] = {
      {"density", &DropletImpact::density}, {"conductivity", &DropletImpact::conductivity},
      {"heat_capacity", &DropletImpact::heat_capacity}, {"latent_heat", &DropletImpact::latent_heat},
      {"melting_point", &DropletImpact::melting_point}};
  for (const auto& [key, field] : keys)
    if (t.contains(key)) d.*field = number(path, t, "droplet", key);
}

void apply_droplet(const toml::table& t, const std::string& path, DropletImpact& d) {
  if (t.contains("surface_tension"))  // one name a parameter: the liquid's surface tension is surface.sigma
    throw InputError(where(path, *t.get("surface_tension")) + ": unknown key droplet.surface_tension (surface tension is [surface] sigma)");
  known_keys(path, t, "droplet",
             {"radius", "speed", "temperature", "viscosity", "reynolds", "density", "conductivity", "heat_capacity", "latent_heat",
              "melting_point"});
  if (t.contains("radius")) d.radius = number(path, t, "droplet", "radius");
  if (t.contains("speed")) d.speed = number(path, t, "droplet", "speed");
  if (t.contains("temperature")) d.droplet_temperature = number(path, t, "droplet", "temperature");
  apply_liquid(t, path, d);  // before reynolds, which reads the density
  if (t.contains("viscosity") && t.contains("reynolds"))
    throw InputError(path + ": give droplet.viscosity or droplet.reynolds, not both");
  if (t.contains("viscosity")) d.viscosity = number(path, t, "droplet", "viscosity");
  if (t.contains("reynolds")) {  // Re = rho v D / mu sets the viscosity
    const double Re = number(path, t, "droplet", "reynolds");
    if (!(d.speed > 0.0)) throw InputError(path + ": droplet.reynolds needs droplet.speed > 0");
    d.viscosity = viscosity_for_reynolds(d, Re);
    check_derived(path, t, "droplet", "reynolds", d.viscosity);
  }
}

void apply_wall(const toml::table& t, const std::string& path, DropletImpact& d) {
  known_keys(path, t, "wall",
             {"material", "density", "heat_capacity", "conductivity", "temperature", "model", "width", "layers", "thickness"});
  if (t.contains("width")) d.wall_width = number(path, t, "wall", "width");
  if (t.contains("layers") && t.contains("thickness")) throw InputError(path + ": give wall.layers or wall.thickness, not both");
  // either replaces the other, as a preset may have set it
  if (t.contains("layers")) { d.wall_layers = whole(path, t, "wall", "layers"); d.wall_thickness = 0.0; }
  if (t.contains("thickness")) { d.wall_thickness = number(path, t, "wall", "thickness"); d.wall_layers = 0; }
  if (t.contains("material")) {
    std::set<std::string> names;
    for (const auto& m : wall_materials) names.emplace(m.name);
    set_wall_material(d, text(path, t, "wall", "material", names));
  }
  // the material's properties first, then those the file gives itself
  if (t.contains("density")) d.wall_density = number(path, t, "wall", "density");
  if (t.contains("heat_capacity")) d.wall_heat_capacity = number(path, t, "wall", "heat_capacity");
  if (t.contains("conductivity")) d.wall_conductivity = number(path, t, "wall", "conductivity");
  if (t.contains("temperature")) d.wall_temperature = number(path, t, "wall", "temperature");
  if (t.contains("model"))
    d.wall_model =
        text(path, t, "wall", "model", {"isothermal", "conducting"}) == "conducting" ? WallModel::conducting : WallModel::isothermal;
}

void apply_surface(const toml::table& t, const std::string& path, DropletImpact& d) {
  known_keys(path, t, "surface", {"sigma", "weber", "contact_angle"});
  if (t.contains("sigma") && t.contains("weber")) throw InputError(path + ": give surface.sigma or surface.weber, not both");
  if (t.contains("sigma")) d.sigma = number(path, t, "surface", "sigma");
  if (t.contains("weber")) {
    d.sigma = sigma_for_weber(d, number(path, t, "surface", "weber"));
    check_derived(path, t, "surface", "weber", d.sigma);
  }
  if (t.contains("contact_angle")) d.contact_angle_deg = number(path, t, "surface", "contact_angle");
}

void apply_ice(const toml::table& t, const std::string& path, DropletImpact& d) {
// eq. 31-33
  known_keys(path, t, "ice", {"correction", "alpha0", "influence", "repulsion"});
  if (t.contains("correction")) d.ice.enabled = boolean(path, t, "ice", "correction");
  if (t.contains("alpha0")) d.ice.alpha0 = number(path, t, "ice", "alpha0");
  if (t.contains("influence")) d.ice.X = number(path, t, "ice", "influence");
  if (t.contains("repulsion")) d.ice_repulsion = boolean(path, t, "ice", "repulsion");
}

void apply_numerics(const toml::table& t, const std::string& path, DropletImpact& d) {
  known_keys(path, t, "numerics",
             {"resolution", "sound_speed", "gap", "artificial_stress", "particle_shifting", "surface_force", "band_ramp", "model",
              "density_diffusion", "wall_viscosity", "artificial_viscosity", "artificial_viscosity_resolution",
              "artificial_viscosity_held_coarser",
              "particle_shifting_resolution", "shifting_speed"});
  // the profile first: the section's other keys override its choices
  if (t.contains("model")) apply_profile(d, *profile_named(text(path, t, "numerics", "model", {"studies", "paper", "settling"})));
  if (t.contains("resolution")) d.cells = whole(path, t, "numerics", "resolution");
  if (t.contains("sound_speed")) d.sound_speed = number(path, t, "numerics", "sound_speed");
  if (t.contains("gap")) d.gap = number(path, t, "numerics", "gap");
  if (t.contains("artificial_stress")) d.artificial_stress = number(path, t, "numerics", "artificial_stress");
  if (t.contains("artificial_viscosity")) d.artificial_viscosity = number(path, t, "numerics", "artificial_viscosity");
  if (t.contains("artificial_viscosity_resolution")) {  // held at every R/dx unless the next key says otherwise
    d.artificial_viscosity_cells = whole(path, t, "numerics", "artificial_viscosity_resolution");
    d.artificial_viscosity_held_coarser = true;
  }
  if (t.contains("artificial_viscosity_held_coarser"))
    d.artificial_viscosity_held_coarser = boolean(path, t, "numerics", "artificial_viscosity_held_coarser");
  if (t.contains("particle_shifting")) d.particle_shifting = number(path, t, "numerics", "particle_shifting");
  if (t.contains("band_ramp")) d.band_ramp = number(path, t, "numerics", "band_ramp");
  if (t.contains("particle_shifting_resolution")) d.particle_shifting_cells = whole(path, t, "numerics", "particle_shifting_resolution");
  if (t.contains("shifting_speed"))
    d.shifting_speed = text(path, t, "numerics", "shifting_speed", {"particle", "support"}) == "support" ? ShiftingSpeed::support
                                                                                                      : ShiftingSpeed::particle;
  if (t.contains("surface_force")) {
    const auto form = text(path, t, "numerics", "surface_force", {"shepard", "consistent", "consistent_normal"});
    d.surface_force = form == "consistent" ? SurfaceForce::consistent
                    : form == "consistent_normal" ? SurfaceForce::consistent_normal : SurfaceForce::shepard;
  }
  if (t.contains("density_diffusion"))
    d.density_diffusion = text(path, t, "numerics", "density_diffusion", {"molteni_colagrossi", "antuono"}) == "antuono"
                              ? DensityDiffusionForm::antuono : DensityDiffusionForm::molteni_colagrossi;
  if (t.contains("wall_viscosity"))
    d.wall_viscosity = wall_viscosity_named(text(path, t, "numerics", "wall_viscosity", {"approaching_only", "symmetric"}));
}

// Each section's keys, in the order a later key may read an earlier one (weber and reynolds read the speed)
void apply_sections(const toml::table& root, const std::string& path, DropletImpact& d) {
  if (auto* t = root["droplet"].as_table()) apply_droplet(*t, path, d);
  if (auto* t = root["wall"].as_table()) apply_wall(*t, path, d);
  if (auto* t = root["surface"].as_table()) apply_surface(*t, path, d);
  if (auto* t = root["ice"].as_table()) apply_ice(*t, path, d);  // eq. 31-33
  if (auto* t = root["numerics"].as_table()) apply_numerics(*t, path, d);
}
}  // namespace

void apply_case_text(std::string_view content, const std::string& path, DropletImpact& d, std::vector<std::string>* named) {
  toml::table root;
  try {
    root = toml::parse(ascii_outside_comments(content, path), path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ':' << e.source().begin.line << ':' << e.source().begin.column << ": " << e.description();
    throw InputError(s.str());
  }
  known_keys(path, root, "", {"droplet", "wall", "surface", "ice", "numerics"});
  for (const auto& [k, v] : root)
    if (!v.is_table()) throw InputError(where(path, v) + ": " + std::string(k.str()) + " must be a table ([" + std::string(k.str()) + "])");
  apply_sections(root, path, d);
  if (named) *named = names_of(root);
}

void apply_case_file(const std::string& path, DropletImpact& d, std::vector<std::string>* named) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  std::ostringstream content;
  content << in.rdbuf();
  apply_case_text(content.str(), path, d, named);
}

}  // namespace rime
