// SSC-423 Table 7 (stress in the sample CG-47 bulwark section) reproduced from its own
// pressures with the nominal section of data/structure/cg47_bulwark.toml (backed out of the
// same table, docs/structcheck.md). Table 7's "Green Water Pressure, MN" column is MPa.
// Tolerance (issue 5): 2 % or half a unit of the last printed digit, whichever is larger.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gw/structcheck/structcheck.h"

using namespace gw::structcheck;

namespace {
struct Row {
  double p_mpa, plate_mpa, m_mnm, flange_mpa, plate_fibre_mpa;
  double m_digit;  // last printed digit of the moment column
};
// SSC-423 Table 7 (moment column printed negative: -w l^2/12; we compare magnitudes).
const Row rows[] = {
    {0.421, 584, 0.027, 253, 74, 0.001},  {0.598, 829, 0.039, 360, 105, 0.001},
    {1.576, 2183, 0.103, 947, 275, 0.001}, {0.041, 57, 0.003, 25, 7, 0.001},
    {0.281, 389, 0.018, 169, 49, 0.001},
};
double tol(double ref, double digit) { return std::max(0.02 * std::abs(ref), 0.5 * digit); }
}  // namespace

TEST(Table7, CG47BulwarkStresses) {
  Section s = load_section(std::string(GW_SOURCE_DIR) + "/data/structure/cg47_bulwark.toml");
  ASSERT_EQ(s.members.size(), 2u);
  for (const auto& r : rows) {
    auto res = check_section(s, r.p_mpa * 1e6);
    const auto& pl = res[0];
    const auto& st = res[1];
    ASSERT_EQ(pl.kind, Kind::plate);
    ASSERT_EQ(st.kind, Kind::stiffener);
    EXPECT_NEAR(pl.stress / 1e6, r.plate_mpa, tol(r.plate_mpa, 1)) << r.p_mpa;
    EXPECT_NEAR(st.moment / 1e6, r.m_mnm, tol(r.m_mnm, r.m_digit)) << r.p_mpa;
    EXPECT_NEAR(st.stress_flange / 1e6, r.flange_mpa, tol(r.flange_mpa, 1)) << r.p_mpa;
    EXPECT_NEAR(st.stress_plate / 1e6, r.plate_fibre_mpa, tol(r.plate_fibre_mpa, 1)) << r.p_mpa;
    // The report's yield statement: 220 MPa for 5383-H116; bold entries exceed it.
    EXPECT_EQ(pl.pass, r.plate_mpa <= 220) << r.p_mpa;
    EXPECT_EQ(st.pass, r.flange_mpa <= 220) << r.p_mpa;
  }
}

TEST(Table7, PressureColumnIsTable6AtmShiftedOneRow) {
  // Table 6 CG47 bulwark (atm, 1 atm = 1.01e5 Pa) for 150/10, 150/15, 150/18, 165/15, 165/18:
  // Table 7's rows labelled 150/15, 150/18, 165/15, 165/18, 180/18 carry these, one row down.
  const double t6[] = {4.173, 5.925, 15.603, 0.409, 2.783};
  const double t7[] = {0.421, 0.598, 1.576, 0.041, 0.281};
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(t6[i] * 1.01e5 / 1e6, t7[i], 0.0005 + 1e-12) << i;
}
