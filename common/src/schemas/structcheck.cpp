#include "schemas.h"

namespace gw::schema {

// Owned by `structcheck` (issue 5).
FileSchema structcheck_schema() {
  FileSchema s;
  s.name = "greenwater.structcheck";
  s.version = 1;
  s.producer = "structcheck";
  s.make_target = "make -f Makefile.pipeline structcheck";
  s.description = "Plate and stiffener stresses of a stiffened panel under the loads' pressures.";
  s.datasets = {
      {"/pressure", "f64", "[n_case]", "Pa", "none", "design pressures checked"},
      {"/plate_stress", "f64", "[n_case]", "Pa", "none", "clamped plate stress at the middle of the long edge"},
  };
  return s;
}

}  // namespace gw::schema
