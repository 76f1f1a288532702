// SPDX-License-Identifier: MIT
// toml++ is used for parsing (a well-kept, Debian-packaged TOML 1.0 parser with line/column errors);
// the checks are ours, because toml++'s value_or silently falls back to the default on a type mismatch.
#include <toml++/toml.h>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
import rime;

namespace rime::app {

namespace {
std::string where(const std::string& path, const toml::node& n) {
  std::ostringstream s;
  s << path << ':' << n.source().begin.line << ':' << n.source().begin.column;
  return s.str();
}

double number(const std::string& path, const toml::table& t, const std::string& section, const std::string& key, double lo,
              double hi, bool lo_open = false, bool hi_open = false) {
  const toml::node& n = *t.get(key);
  const std::string name = section + "." + key;
  if (!n.is_number()) throw InputError(where(path, n) + ": " + name + " must be a number");
  const double v = n.is_integer() ? static_cast<double>(*n.value<std::int64_t>()) : *n.value<double>();
  const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  if (!ok) {
    std::ostringstream range;
    range << (lo_open ? "(" : "[") << lo << ", " << hi << (hi_open ? ")" : "]");
    throw InputError(where(path, n) + ": " + name + " = " + std::to_string(v) + " is out of range (allowed: " + range.str() + ")");
  }
  return v;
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

void known_keys(const std::string& path, const toml::table& t, const std::string& section, const std::set<std::string>& keys) {
  for (const auto& [k, v] : t)
    if (!keys.count(std::string(k.str())))
      throw InputError(where(path, v) + ": unknown key " + (section.empty() ? "" : section + ".") + std::string(k.str()));
}
}  // namespace

// Applies the keys of a case file to `d`; throws InputError naming the file, key, value and range.
void apply_case_file(const std::string& path, DropletImpact& d) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    std::ostringstream s;
    s << path << ':' << e.source().begin.line << ':' << e.source().begin.column << ": " << e.description();
    throw InputError(s.str());
  }
  known_keys(path, root, "", {"droplet", "wall", "surface", "numerics"});
  for (const auto& [k, v] : root)
    if (!v.is_table()) throw InputError(where(path, v) + ": " + std::string(k.str()) + " must be a table ([" + std::string(k.str()) + "])");
  if (auto* t = root["droplet"].as_table()) {
    known_keys(path, *t, "droplet", {"radius", "speed", "temperature"});
    if (t->contains("radius")) d.radius = number(path, *t, "droplet", "radius", 0.0, 0.01, true);
    if (t->contains("speed")) d.speed = number(path, *t, "droplet", "speed", 0.0, 50.0, false, true);
    if (t->contains("temperature")) d.droplet_temperature = number(path, *t, "droplet", "temperature", 0.5, 100.0, false, true);
  }
  if (auto* t = root["wall"].as_table()) {
    known_keys(path, *t, "wall", {"material", "temperature", "model"});
    if (t->contains("material")) d.wall_material = text(path, *t, "wall", "material", {"aluminium", "copper"}) == "copper" ? copper() : aluminium();
    if (t->contains("temperature")) d.wall_temperature = number(path, *t, "wall", "temperature", -150.0, 0.0, false, true);
    if (t->contains("model"))
      d.wall_model = text(path, *t, "wall", "model", {"isothermal", "conducting"}) == "conducting" ? WallModel::conducting : WallModel::isothermal;
  }
  if (auto* t = root["surface"].as_table()) {
    known_keys(path, *t, "surface", {"sigma", "weber", "contact_angle"});
    if (t->contains("sigma") && t->contains("weber")) throw InputError(path + ": give surface.sigma or surface.weber, not both");
    if (t->contains("sigma")) d.sigma = number(path, *t, "surface", "sigma", 0.0, 1.0, true);
    if (t->contains("weber")) d.sigma = water().rho * d.speed * d.speed * 2.0 * d.radius / number(path, *t, "surface", "weber", 0.0, 1e5, true);
    if (t->contains("contact_angle")) d.contact_angle_deg = number(path, *t, "surface", "contact_angle", 0.0, 180.0, true, true);
  }
  if (auto* t = root["numerics"].as_table()) {
    known_keys(path, *t, "numerics", {"resolution"});
    if (t->contains("resolution")) {
      const double r = number(path, *t, "numerics", "resolution", 4.0, 400.0);
      if (r != std::floor(r)) throw InputError(where(path, *t->get("resolution")) + ": numerics.resolution must be a whole number");
      d.cells = static_cast<int>(r);
    }
  }
}

}  // namespace rime::app
