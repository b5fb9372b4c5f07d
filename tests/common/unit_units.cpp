// The report's unit constants (SSC-423 §4.1 and Table 7 footing).
#include <gtest/gtest.h>

#include "gw/units.h"

using namespace gw::units;

TEST(Units, Conversions) {
  EXPECT_DOUBLE_EQ(kn_to_ms(1.0), 0.514444444444444444);
  EXPECT_DOUBLE_EQ(ft_to_m(24.6), 7.49808);
  EXPECT_DOUBLE_EQ(deg_to_rad(180.0), pi);
  EXPECT_DOUBLE_EQ(atm_ssc423_to_pa(1.0), 1.01e5);
  EXPECT_DOUBLE_EQ(atm_to_pa(1.0), 101325.0);
  // SSC-423 Table 7 MPa = Table 6 atm x 0.101 (e.g. 4.173 atm -> 0.421 MPa).
  EXPECT_NEAR(atm_ssc423_to_pa(4.173) / mega, 0.421, 0.0005);
}
