#include "schemas.h"

namespace gw::schema {

// Owned by `structcheck` (issue 5). Methods: docs/structcheck.md.
FileSchema structcheck_schema() {
  FileSchema s;
  s.name = "greenwater.structcheck";
  s.version = 1;
  s.producer = "structcheck";
  s.make_target = "make -f Makefile.pipeline structcheck";
  s.description = "Plate and stiffener stresses of a stiffened panel under the loads' pressures.";
  s.datasets = {
      {"/pressure", "f64", "[n_case]", "Pa", "none",
       "pressures checked: the peaks of the surface's largest-panel-pressure record, largest first (case 0 is "
       "the record maximum; a record without peaks gives one case, its maximum)"},
      {"/case_time", "f64", "[n_case]", "s", "none", "time of each case in the loads record"},
      {"/plate_stress", "f64", "[n_case]", "Pa", "none",
       "clamped plate stress at the middle of the long edge, of the section's first plate member", true},
      {"/member_names", "str", "[n_member]", "-", "none", "members in section-file order"},
      {"/members/{member}/stress", "f64", "[n_case]", "Pa", "none",
       "governing elastic stress (plate: long-edge stress; stiffener: larger of flange and plate fibre)"},
      {"/members/{member}/utilisation", "f64", "[n_case]", "1", "none", "stress / allowable"},
      {"/members/{member}/pass", "u8", "[n_case]", "1", "none", "1 when utilisation <= 1"},
      {"/members/{member}/collapse_ratio", "f64", "[n_case]", "1", "none", "pressure / plastic collapse pressure"},
      {"/members/{member}/moment", "f64", "[n_case]", "N m", "none",
       "stiffener end moment w l^2 / 12 per stiffener (magnitude; hogging at the clamped ends)", true},
      {"/members/{member}/stress_flange", "f64", "[n_case]", "Pa", "none", "stiffener stress at the flange face",
       true},
      {"/members/{member}/stress_plate", "f64", "[n_case]", "Pa", "none",
       "stiffener stress at the wetted face of the attached plate", true},
      {"/members/{member}/allowable", "f64", "scalar", "Pa", "none",
       "yield stress used (parent or heat-affected zone, per the section file)"},
      {"/members/{member}/first_yield_pressure", "f64", "scalar", "Pa", "none",
       "pressure at which the elastic stress reaches the allowable"},
      {"/members/{member}/collapse_pressure", "f64", "scalar", "Pa", "none",
       "plastic collapse pressure: yield-line (plate) or three-hinge mechanism (stiffener)"},
      {"/members/{member}/utilisation_series", "f64", "[n_time]", "1", "none",
       "utilisation under the largest panel pressure at each time of the loads record"},
      {"/time", "f64", "[n_time]", "s", "none", "times of the loads record"},
      {"/design/name", "str", "[n_design]", "-", "none", "green-sea design pressures compared with"},
      {"/design/pressure", "f64", "[n_design]", "Pa", "none", "design pressure"},
      {"/design/load_ratio", "f64", "[n_design]", "1", "none", "largest load pressure / design pressure"},
      {"/design/utilisation", "f64", "[n_design, n_member]", "1", "none",
       "utilisation of each member under each design pressure"},
  };
  s.attributes = {
      {"/", "surface", "str", "-", "surface group of the loads file that was checked"},
      {"/", "section", "str", "-", "section name from the section file"},
  };
  s.notes = {"Stresses are magnitudes from linear elastic formulas; above 1 the utilisation only says the "
             "formula's stress exceeds yield: read collapse_ratio for the margin against plastic collapse."};
  return s;
}

}  // namespace gw::schema
