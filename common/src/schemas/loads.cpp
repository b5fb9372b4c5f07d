#include "schemas.h"

namespace gw::schema {

// Owned by `loads` (issue 5).
FileSchema loads_schema() {
  FileSchema s;
  s.name = "greenwater.loads";
  s.version = 1;
  s.producer = "loads";
  s.make_target = "make -f Makefile.pipeline loads";
  s.description = "Integrated forces, peak pressures and their statistics per surface group.";
  s.datasets = {
      {"/time", "f64", "[n_time]", "s", "none", "times"},
      {"/surfaces/{group}/normal_force", "f64", "[n_time]", "N", "none", "sum of the panels' normal forces"},
      {"/surfaces/{group}/max_pressure", "f64", "[n_time]", "Pa", "none", "largest panel pressure at each time"},
  };
  return s;
}

}  // namespace gw::schema
