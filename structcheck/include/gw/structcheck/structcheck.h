// structcheck: elastic stresses, first-yield and plastic-collapse pressures of a stiffened
// panel (clamped plate between stiffeners, clamped-clamped stiffener with attached plating)
// under a uniform lateral pressure, as in SSC-423 §4.2. Methods: docs/structcheck.md.
#pragma once
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace gw::structcheck {

struct Material {
  std::string name;
  double yield_pa = 0;      // parent metal 0.2 % proof / yield stress
  double haz_yield_pa = 0;  // welded heat-affected zone; 0 when the table gives none
  double youngs_pa = 0;
  std::string source;
};

// Reads a materials table (data/structure/materials.toml format; BadInput on errors).
std::vector<Material> load_materials(const std::filesystem::path& path);
const Material& find_material(const std::vector<Material>& table, const std::string& name,
                              const std::string& file, const std::string& field);

// Clamped-plate coefficient beta1 (Roark, all edges fixed, stress at the middle of the long
// edge; Hughes 1988 Fig. 9.6 k) for aspect a/b >= 1: the table nodes exactly, linear in a/b
// between nodes up to 2, linear in b/a between a/b = 2 and infinity.
double clamped_plate_k(double aspect);

enum class Kind { plate, stiffener };

struct Member {
  std::string name;
  Kind kind = Kind::plate;
  Material material;
  bool check_haz = false;  // allowable = HAZ yield instead of parent yield
  // plate: short side b (stiffener spacing), long side a, thickness t
  double thickness = 0, short_side = 0, long_side = 0;
  // stiffener: span l, spacing s, attached plate thickness and effective breadth, web, flange
  double span = 0, spacing = 0, plate_thickness = 0, effective_breadth = 0;
  double web_height = 0, web_thickness = 0, flange_width = 0, flange_thickness = 0;
};

// Stiffener with its attached plating; z measured from the wetted (outer) face of the plate
// towards the flange.
struct SectionProps {
  double area = 0;          // m^2
  double z_na = 0;          // elastic neutral axis, m
  double inertia = 0;       // second moment about the neutral axis, m^4
  double y_flange = 0;      // neutral axis to the flange's outer face, m
  double y_plate = 0;       // neutral axis to the plate's wetted face, m
  double z_pna = 0;         // plastic neutral axis (equal areas), m
  double plastic_modulus = 0;  // Z_p, m^3 (M_p = sigma_y Z_p)
};
SectionProps stiffener_section(const Member& m);

struct MemberResult {
  std::string member;
  Kind kind = Kind::plate;
  double pressure = 0;       // Pa
  double stress = 0;         // governing elastic stress, Pa
  double moment = 0;         // stiffener end moment w l^2/12 (magnitude), N m per stiffener; 0 for plates
  double stress_flange = 0;  // stiffener only, Pa
  double stress_plate = 0;   // stiffener only, Pa
  double allowable = 0;      // yield used for utilisation, Pa
  double utilisation = 0;    // stress / allowable
  bool pass = false;         // utilisation <= 1
  double first_yield_pressure = 0;  // Pa, pressure at which the elastic stress reaches the allowable
  double collapse_pressure = 0;     // Pa, plastic collapse (yield-line plate / three-hinge beam)
};

MemberResult check_member(const Member& m, double pressure_pa);

struct DesignPressure {
  std::string name;
  double pressure_pa = 0;
  std::string source;
};

struct Section {
  std::string name;
  std::filesystem::path file;
  std::string surface;  // loads surface group checked in --loads mode ("" = none given)
  std::vector<Member> members;
  std::vector<DesignPressure> design;
  std::vector<std::filesystem::path> inputs;  // section, materials and design-pressure files
  std::string resolved;
};

// Reads a section file (data/structure/cg47_bulwark.toml format). The materials and
// design-pressure tables are found next to it unless the file names others.
Section load_section(const std::filesystem::path& path);

std::vector<MemberResult> check_section(const Section& s, double pressure_pa);

struct Options {
  std::filesystem::path section;
  std::optional<double> pressure_pa;   // direct mode
  std::filesystem::path csv;           // direct mode, optional
  bool report_units = false;           // direct mode: also a Table 7 style line (MPa, MN m)
  std::filesystem::path loads;         // loads mode
  std::filesystem::path out;           // loads mode
  std::string surface;                 // loads mode; overrides the section's
  std::string command_line;
};

// Direct mode prints one line per member on stdout; loads mode writes structcheck.h5.
int run(const Options& o);

// The one-line text and CSV forms of a result.
std::string format_line(const MemberResult& r);
std::string csv_header();
std::string csv_row(const MemberResult& r);

}  // namespace gw::structcheck
