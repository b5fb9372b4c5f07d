#include <string>
#include <utility>

#include "schemas.h"

namespace gw::schema {

// Owned by `loads` (issue 5). Methods: docs/loads.md.
FileSchema loads_schema() {
  FileSchema s;
  s.name = "greenwater.loads";
  s.version = 1;
  s.producer = "loads";
  s.make_target = "make -f Makefile.pipeline loads";
  s.description = "Integrated forces, peak pressures and their statistics per surface group.";
  const std::string am = "/surfaces/{group}/at_max_pressure/";
  s.datasets = {
      {"/time", "f64", "[n_time]", "s", "none", "times (those of deckflow.h5)"},
      {"/surface_names", "str", "[n_group]", "-", "none", "surface groups present, in registry order"},
      {"/surfaces/{group}/normal_force", "f64", "[n_time]", "N", "none",
       "sum of the panels' normal forces p A (SSC-423 §2.5 'normal force'; >= 0 pushes on the structure). On a "
       "curved surface this is not the magnitude of the total force: see force_vector"},
      {"/surfaces/{group}/force_vector", "f64", "[n_time, 3]", "N", "body",
       "total force on the group, sum of -p A n over its panels"},
      {"/surfaces/{group}/max_pressure", "f64", "[n_time]", "Pa", "none",
       "largest panel pressure of the group at each time (SSC-423 §4.1)"},
      {"/surfaces/{group}/max_pressure_panel", "i32", "[n_time]", "1", "none",
       "index of the panel carrying max_pressure (first such panel on ties)"},
      {am + "time", "f64", "scalar", "s", "none", "time of the record maximum of max_pressure", true},
      {am + "panel", "i32", "scalar", "1", "none", "panel index", true},
      {am + "pressure", "f64", "scalar", "Pa", "none", "the pressure P", true},
      {am + "submergence", "f64", "scalar", "m", "none",
       "relative elevation h at the deck-edge point nearest the panel (SSC-423 §4.1 'submergence')", true},
      {am + "acceleration", "f64", "[3]", "m/s^2", "body",
       "rigid-body acceleration of the panel centre (gravity excluded)", true},
      {am + "hydrostatic", "f64", "scalar", "Pa", "none", "rho g h", true},
      {am + "inertial", "f64", "scalar", "Pa", "none", "rho h sqrt(a_y^2 + a_z^2) as in SSC-423 §4.1", true},
      {am + "hydrodynamic", "f64", "scalar", "Pa", "none", "P - hydrostatic - inertial", true},
      {am + "v_dyn", "f64", "scalar", "m/s", "none", "sqrt(2 hydrodynamic / rho)", true},
      {am + "v_dyn_over_v_ship", "f64", "scalar", "1", "none", "v_dyn / ship speed (absent at zero speed)", true},
  };
  for (const auto& [record, u] : {std::pair<std::string, std::string>{"normal_force", "N"}, {"max_pressure", "Pa"}}) {
    const std::string st = "/surfaces/{group}/stats/" + record + "/";
    s.datasets.insert(s.datasets.end(), {
      {st + "peaks", "f64", "[n_peak]", u, "none",
         "peak of each excursion above the threshold (one per up-crossing), sorted largest first"},
        {st + "peak_times", "f64", "[n_peak]", "s", "none", "time of each peak, same order"},
        {st + "threshold", "f64", "scalar", u, "none", "up-crossing level that separates peaks"},
        {st + "count", "i32", "scalar", "1", "none", "number of peaks"},
        {st + "maximum", "f64", "scalar", u, "none", "largest value of the record"},
        {st + "mean_highest_third", "f64", "scalar", u, "none",
         "mean of the largest ceil(n/3) peaks (0 without peaks)"},
        {st + "gpd_shape", "f64", "scalar", "1", "none",
         "generalised Pareto shape xi of the peak excesses over the threshold (probability-weighted moments)", true},
        {st + "gpd_scale", "f64", "scalar", u, "none", "generalised Pareto scale sigma", true},
        {st + "peak_rate", "f64", "scalar", "1/s", "none", "peaks per second of record", true},
        {st + "mpm_3h", "f64", "scalar", u, "none",
         "most probable largest peak in 3 hours: threshold + GPD quantile at exceedance 1/N, N = 3 h x peak_rate",
         true},
        {st + "mpm_3h_ci", "f64", "[2]", u, "none",
         "bootstrap percentile interval of mpm_3h (level in ci_level), fixed seed", true},
        {st + "ci_level", "f64", "scalar", "1", "none", "confidence level of mpm_3h_ci", true},
    });
  }
  s.attributes = {
      {"/", "rho", "f64", "kg/m^3", "water density used in the §4.1 split"},
      {"/", "g", "f64", "m/s^2", "gravity used in the §4.1 split"},
      {"/", "speed_ms", "f64", "m/s", "ship speed (0 when unknown)"},
  };
  s.notes = {"Peak statistics need at least 20 peaks for the fitted (gpd_*, mpm_3h*) datasets; with fewer they "
             "are absent, as in SSC-423, whose records were too short."};
  return s;
}

}  // namespace gw::schema
