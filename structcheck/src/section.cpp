#include <algorithm>
#include <cmath>
#include <regex>

#include "gw/config.h"
#include "gw/errors.h"
#include "gw/schema.h"
#include "gw/structcheck/structcheck.h"
#include "gw/units.h"

namespace gw::structcheck {

namespace fs = std::filesystem;

std::vector<Material> load_materials(const fs::path& path) {
  if (!fs::exists(path)) throw BadInput(path.string(), "file", "a materials table (no such file)");
  auto cf = cfg::CaseFile::load(path);
  auto root = cf.root();
  std::vector<Material> out;
  for (const auto& t : root.tables("material")) {
    Material m;
    m.name = t.string("name");
    m.yield_pa = t.number("yield_mpa", 1.0, 5000.0, "MPa") * units::mega;
    m.haz_yield_pa = t.number_or("haz_yield_mpa", 0.0, 0.0, 5000.0, "MPa") * units::mega;
    m.youngs_pa = t.number("youngs_modulus_gpa", 1.0, 1000.0, "GPa") * 1e3 * units::mega;
    m.source = t.string_or("source", "");
    for (const auto& o : out)
      if (o.name == m.name) t.fail("name", "a unique material name ('" + m.name + "' appears twice)");
    out.push_back(m);
  }
  if (out.empty()) throw BadInput(path.string(), "material", "at least one [[material]] table");
  cf.check_unknown();
  return out;
}

const Material& find_material(const std::vector<Material>& table, const std::string& name, const std::string& file,
                              const std::string& field) {
  for (const auto& m : table)
    if (m.name == name) return m;
  std::string known;
  for (const auto& m : table) known += (known.empty() ? "" : ", ") + m.name;
  throw BadInput(file, field, "'" + name + "' is not in the materials table; expected one of " + known);
}

namespace {
fs::path beside(const fs::path& file, const std::string& rel) {
  fs::path p(rel);
  return p.is_absolute() ? p : file.parent_path() / p;
}

std::vector<DesignPressure> load_design(const fs::path& path) {
  if (!fs::exists(path)) throw BadInput(path.string(), "file", "a design-pressure table (no such file)");
  auto cf = cfg::CaseFile::load(path);
  std::vector<DesignPressure> out;
  for (const auto& t : cf.root().tables("design_pressure")) {
    DesignPressure d;
    d.name = t.string("name");
    d.pressure_pa = t.number("pressure_kpa", 0.001, 1e5, "kPa") * 1e3;
    d.source = t.string_or("source", "");
    out.push_back(d);
  }
  cf.check_unknown();
  return out;
}
}  // namespace

Section load_section(const fs::path& path) {
  if (!fs::exists(path)) throw BadInput(path.string(), "file", "a section file (no such file)");
  auto cf = cfg::CaseFile::load(path);
  auto root = cf.root();
  Section s;
  s.file = path;
  s.inputs.push_back(path);
  s.name = root.string("name");
  s.surface = root.string_or("surface", "");
  if (!s.surface.empty()) {
    const auto& groups = schema::surface_group_names();
    if (std::find(groups.begin(), groups.end(), s.surface) == groups.end()) {
      std::string known;
      for (const auto& g : groups) known += (known.empty() ? "" : ", ") + g;
      root.fail("surface", "one of " + known + " (got '" + s.surface + "')");
    }
  }
  const fs::path mat_file = beside(path, root.string_or("materials", "materials.toml"));
  const fs::path des_file = beside(path, root.string_or("design_pressures", "design_pressures.toml"));
  const auto materials = load_materials(mat_file);
  s.inputs.push_back(mat_file);
  s.design = load_design(des_file);
  s.inputs.push_back(des_file);

  static const std::regex name_re("[A-Za-z0-9_-]+");
  for (const auto& t : root.tables("member")) {
    Member m;
    m.name = t.string("name");
    if (!std::regex_match(m.name, name_re)) t.fail("name", "letters, digits, '_' or '-' only");
    for (const auto& o : s.members)
      if (o.name == m.name) t.fail("name", "a unique member name ('" + m.name + "' appears twice)");
    m.kind = t.choice("kind", {"plate", "stiffener"}) == "plate" ? Kind::plate : Kind::stiffener;
    m.material = find_material(materials, t.string("material"), path.string(), t.field("material"));
    m.check_haz = t.choice("check_zone", {"parent", "haz"}, std::string("parent")) == "haz";
    if (m.check_haz && !(m.material.haz_yield_pa > 0))
      t.fail("check_zone", "'parent': material " + m.material.name + " has no haz_yield_mpa");
    // Dimensions: a positive lower bound makes negative or zero sizes an error with the range.
    constexpr double tmin = 1e-4, tmax = 0.2, lmin = 1e-3, lmax = 50.0;
    if (m.kind == Kind::plate) {
      m.thickness = t.number("thickness_m", tmin, tmax, "m");
      m.short_side = t.number("short_side_m", lmin, lmax, "m");
      m.long_side = t.number("long_side_m", lmin, lmax, "m");
      if (m.long_side < m.short_side)
        t.fail("long_side_m", "a value >= short_side_m (" + std::to_string(m.short_side) +
                                  " m): b is the short side, a/b >= 1");
    } else {
      m.span = t.number("span_m", lmin, lmax, "m");
      m.spacing = t.number("spacing_m", lmin, lmax, "m");
      m.plate_thickness = t.number("plate_thickness_m", tmin, tmax, "m");
      m.effective_breadth = t.number_or("effective_breadth_m", m.spacing, lmin, lmax, "m");
      if (m.effective_breadth > m.spacing)
        t.fail("effective_breadth_m", "a value <= spacing_m (" + std::to_string(m.spacing) + " m)");
      m.web_height = t.number("web_height_m", lmin, 5.0, "m");
      m.web_thickness = t.number("web_thickness_m", tmin, tmax, "m");
      m.flange_width = t.number_or("flange_width_m", 0.0, 0.0, 5.0, "m");
      m.flange_thickness = t.number_or("flange_thickness_m", 0.0, 0.0, tmax, "m");
      if ((m.flange_width > 0) != (m.flange_thickness > 0))
        t.fail(m.flange_width > 0 ? "flange_thickness_m" : "flange_width_m",
               "both flange_width_m and flange_thickness_m > 0, or both 0 (a flat bar)");
    }
    s.members.push_back(m);
  }
  if (s.members.empty()) throw BadInput(path.string(), "member", "at least one [[member]] table");
  cf.check_unknown();
  s.resolved = cf.resolved();
  return s;
}

std::vector<MemberResult> check_section(const Section& s, double p) {
  std::vector<MemberResult> out;
  out.reserve(s.members.size());
  for (const auto& m : s.members) out.push_back(check_member(m, p));
  return out;
}

}  // namespace gw::structcheck
