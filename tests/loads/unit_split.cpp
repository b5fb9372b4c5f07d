// SSC-423 §4.1: the 15.603 atm CG47 bulwark pressure split into hydrostatic, inertial and
// hydrodynamic parts from the report's own inputs (h = 4.5 m, a_z = 0.98 g, a_y = 1.25 g,
// 18 kn). The report rounds the parts to 0.45 and 0.71 atm before subtracting.
#include <gtest/gtest.h>

#include <cmath>

#include "gw/loads/loads.h"
#include "gw/units.h"

using namespace gw;

namespace {
loads::PressureSplit split_with(double atm) {
  const double g = units::g;
  return loads::split_pressure(15.603 * atm, 4.5, 1.25 * g, 0.98 * g, units::rho_sea, g, units::kn_to_ms(18));
}
}  // namespace

TEST(Split, ReportAtmosphere) {
  const double atm = units::atm_ssc423;  // the report's 1 atm = 1.01e5 Pa
  auto s = split_with(atm);
  // SSC-423 §4.1 printed values; tolerance half a unit of the last printed digit.
  EXPECT_NEAR(s.hydrostatic / atm, 0.45, 0.005);
  EXPECT_NEAR(s.inertial / atm, 0.71, 0.005);
  EXPECT_NEAR(s.hydrodynamic / atm, 14.443, 0.0005);
  EXPECT_NEAR(s.v_dyn, 53.35, 0.005);
  EXPECT_NEAR(s.v_ratio, 5.76, 0.005);
}

TEST(Split, StandardAtmosphere) {
  const double atm = units::atm_standard;  // issue 5: 14.447 atm, 53.44 m/s, 5.77 with 101325 Pa
  auto s = split_with(atm);
  EXPECT_NEAR(s.hydrostatic / atm, 0.45, 0.005);
  EXPECT_NEAR(s.inertial / atm, 0.71, 0.005);
  EXPECT_NEAR(s.hydrodynamic / atm, 14.447, 0.0005);
  EXPECT_NEAR(s.v_dyn, 53.44, 0.005);
  EXPECT_NEAR(s.v_ratio, 5.77, 0.005);
}

TEST(Split, Definitions) {
  auto s = loads::split_pressure(1e5, 2.0, 3.0, 4.0, 1000.0, 10.0, 0.0);
  EXPECT_DOUBLE_EQ(s.hydrostatic, 2e4);
  EXPECT_DOUBLE_EQ(s.inertial, 1e4);  // rho h |(a_y, a_z)| = 1000 * 2 * 5
  EXPECT_DOUBLE_EQ(s.hydrodynamic, 7e4);
  EXPECT_DOUBLE_EQ(s.v_dyn, std::sqrt(140.0));
  EXPECT_EQ(s.v_ratio, 0.0);  // no ship speed: no ratio
}
