#include "schemas.h"

namespace gw::schema {

// Owned by `motion rao` (issue 3).
FileSchema rao_schema() {
  FileSchema s;
  s.name = "greenwater.rao";
  s.version = 1;
  s.producer = "motion rao";
  s.make_target = "make -f Makefile.pipeline rao";
  s.description = "Linear frequency-domain motion RAOs at forward speed.";
  s.datasets = {
      {"/omega", "f64", "[n_omega]", "rad/s", "none", "wave frequency"},
      {"/omega_e", "f64", "[n_heading, n_omega]", "rad/s", "none", "encounter frequency"},
      {"/heading", "f64", "[n_heading]", "rad", "body", "wave headings"},
      {"/rao_re", "f64", "[n_heading, n_omega, 6]", "m/m, rad/m", "body", "real part of the RAO"},
      {"/rao_im", "f64", "[n_heading, n_omega, 6]", "m/m, rad/m", "body", "imaginary part of the RAO"},
  };
  return s;
}

}  // namespace gw::schema
