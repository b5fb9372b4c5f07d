#include "schemas.h"

namespace gw::schema {

// Owned by `motion hydro` (issue 3). Datasets required by outside scripts are fixed by the issue.
FileSchema hydro_schema() {
  FileSchema s;
  s.name = "greenwater.hydro";
  s.version = 1;
  s.producer = "motion hydro";
  s.make_target = "make -f Makefile.pipeline hydro";
  s.description = "Zero-speed frequency-domain radiation/diffraction coefficients of one rigid body.";
  s.datasets = {
      {"/omega", "f64", "[n_omega]", "rad/s", "none", "wave (= encounter at zero speed) frequencies"},
      {"/heading", "f64", "[n_heading]", "rad", "body", "wave headings beta (direction of travel, from +x to port)"},
      {"/added_mass", "f64", "[n_omega, 6, 6]", "kg, kg m, kg m^2", "body", "added mass A(omega) about the reference point"},
      {"/radiation_damping", "f64", "[n_omega, 6, 6]", "kg/s, kg m/s, kg m^2/s", "body", "radiation damping B(omega)"},
      {"/added_mass_inf", "f64", "[6, 6]", "kg, kg m, kg m^2", "body", "infinite-frequency added mass"},
      {"/excitation_re", "f64", "[n_heading, n_omega, 6]", "N/m, N m/m", "body", "real part of the excitation per metre of wave amplitude"},
      {"/excitation_im", "f64", "[n_heading, n_omega, 6]", "N/m, N m/m", "body", "imaginary part of the excitation"},
  };
  return s;
}

}  // namespace gw::schema
