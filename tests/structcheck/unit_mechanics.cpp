// Clamped-plate coefficient table, section properties and collapse pressures against
// closed-form cases.
#include <gtest/gtest.h>

#include <cmath>

#include "gw/errors.h"
#include "gw/structcheck/structcheck.h"

using namespace gw::structcheck;

TEST(PlateK, TableNodesExact) {
  // Roark Table 11.4 case 8a beta1 / Hughes Fig. 9.6 k; ../shared/reference/benchmarks.md "Structure".
  const double a[] = {1.0, 1.2, 1.4, 1.6, 1.8, 2.0};
  const double b[] = {0.3078, 0.3834, 0.4356, 0.4680, 0.4872, 0.4974};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(clamped_plate_k(a[i]), b[i]) << a[i];
  EXPECT_EQ(clamped_plate_k(INFINITY), 0.5);
}

TEST(PlateK, InterpolatesBetweenNodesAndTowardsInfinity) {
  EXPECT_NEAR(clamped_plate_k(1.1), 0.5 * (0.3078 + 0.3834), 1e-15);
  EXPECT_NEAR(clamped_plate_k(1.75), 0.4680 + 0.75 * (0.4872 - 0.4680), 1e-15);
  // Beyond 2: linear in b/a from 0.4974 (b/a = 0.5) to 0.5 (b/a = 0).
  EXPECT_NEAR(clamped_plate_k(4.0), 0.5 - 0.0026 * 0.5, 1e-15);
  double prev = 0;
  for (double r = 1.0; r < 20.0; r += 0.01) {
    double k = clamped_plate_k(r);
    EXPECT_GE(k, prev) << r;
    EXPECT_LE(k, 0.5);
    prev = k;
  }
}

TEST(PlateK, RejectsAspectBelowOne) {
  EXPECT_THROW(clamped_plate_k(0.9), gw::InternalError);
  EXPECT_THROW(clamped_plate_k(NAN), gw::InternalError);
}

static Member plate(double t, double b, double a, double fy) {
  Member m;
  m.name = "p";
  m.kind = Kind::plate;
  m.material.yield_pa = fy;
  m.thickness = t;
  m.short_side = b;
  m.long_side = a;
  return m;
}

TEST(Plate, StressAndCollapseLimits) {
  const double fy = 220e6, t = 0.01, b = 0.5;
  auto sq = check_member(plate(t, b, b, fy), 1e5);
  EXPECT_NEAR(sq.stress, 0.3078 * 1e5 * 2500.0, 1e-6);
  // Clamped square plate, yield-line: p_c = 48 M0 / b^2 (Jones, Structural Impact, §2.x).
  const double m0 = fy * t * t / 4;
  EXPECT_NEAR(sq.collapse_pressure, 48 * m0 / (b * b), 1e-6 * sq.collapse_pressure);
  // Very long plate -> clamped strip, three hinges: p_c = 16 M0 / b^2.
  auto strip = check_member(plate(t, b, 1e4, fy), 1e5);
  EXPECT_NEAR(strip.collapse_pressure, 16 * m0 / (b * b), 1e-3 * strip.collapse_pressure);
  // First yield: the elastic stress reaches yield exactly there.
  auto fyp = check_member(plate(t, b, 2 * b, fy), sq.first_yield_pressure);
  EXPECT_NEAR(check_member(plate(t, b, 2 * b, fy), fyp.first_yield_pressure).utilisation, 1.0, 1e-12);
  EXPECT_FALSE(check_member(plate(t, b, b, fy), 1.01 * sq.first_yield_pressure).pass);
  EXPECT_TRUE(check_member(plate(t, b, b, fy), 0.99 * sq.first_yield_pressure).pass);
}

static Member stiffener(double be, double tp, double hw, double tw, double bf, double tf) {
  Member m;
  m.name = "s";
  m.kind = Kind::stiffener;
  m.material.yield_pa = 220e6;
  m.span = 2.0;
  m.spacing = 0.5;
  m.plate_thickness = tp;
  m.effective_breadth = be;
  m.web_height = hw;
  m.web_thickness = tw;
  m.flange_width = bf;
  m.flange_thickness = tf;
  return m;
}

TEST(Stiffener, SingleRectangleSection) {
  // Attached plate as wide as the web: one rectangle 0.01 x 0.3 m.
  auto sp = stiffener_section(stiffener(0.01, 0.02, 0.28, 0.01, 0, 0));
  const double h = 0.3, b = 0.01;
  EXPECT_NEAR(sp.area, b * h, 1e-15);
  EXPECT_NEAR(sp.z_na, h / 2, 1e-12);
  EXPECT_NEAR(sp.inertia, b * h * h * h / 12, 1e-15);
  EXPECT_NEAR(sp.y_flange, h / 2, 1e-12);
  EXPECT_NEAR(sp.y_plate, h / 2, 1e-12);
  EXPECT_NEAR(sp.z_pna, h / 2, 1e-12);
  EXPECT_NEAR(sp.plastic_modulus, b * h * h / 4, 1e-15);
}

TEST(Stiffener, TeeWithPlateByHand) {
  // Plate 400x10, web 200x8, flange 100x12 (mm). Hand calculation, z from the wetted face:
  // A = 4000 + 1600 + 1200 = 6800 mm^2; first moment = 4000*5 + 1600*110 + 1200*216 = 455200
  // -> z_na = 66.941 mm. I = sum(b h^3/12) + sum(A d^2).
  auto sp = stiffener_section(stiffener(0.4, 0.010, 0.200, 0.008, 0.100, 0.012));
  const double zna = 455200.0 / 6800.0;
  const double I = 400 * 1000 / 12.0 + 4000 * std::pow(5 - zna, 2) + 8 * std::pow(200, 3) / 12.0 +
                   1600 * std::pow(110 - zna, 2) + 100 * std::pow(12, 3) / 12.0 + 1200 * std::pow(216 - zna, 2);
  EXPECT_NEAR(sp.area, 6800e-6, 1e-12);
  EXPECT_NEAR(sp.z_na, zna * 1e-3, 1e-12);
  EXPECT_NEAR(sp.inertia, I * 1e-12, 1e-14);
  EXPECT_NEAR(sp.y_flange, (222 - zna) * 1e-3, 1e-12);
  EXPECT_NEAR(sp.y_plate, zna * 1e-3, 1e-12);
  // Plate area 4000 > half of 6800: the plastic NA lies in the plate at z = 3400/400 = 8.5 mm.
  EXPECT_NEAR(sp.z_pna, 8.5e-3, 1e-12);
  const double zp = 400 * (8.5 * 8.5 / 2 + 1.5 * 1.5 / 2) + 1600 * (110 - 8.5) + 1200 * (216 - 8.5);
  EXPECT_NEAR(sp.plastic_modulus, zp * 1e-9, 1e-14);
}

TEST(Stiffener, BeamFormulas) {
  auto m = stiffener(0.4, 0.010, 0.200, 0.008, 0.100, 0.012);
  auto sp = stiffener_section(m);
  const double p = 50e3;
  auto r = check_member(m, p);
  const double w = p * 0.5, M = w * 4.0 / 12.0;  // l = 2 m
  EXPECT_NEAR(r.moment, M, 1e-9);
  EXPECT_NEAR(r.stress_flange, M * sp.y_flange / sp.inertia, 1e-3);
  EXPECT_NEAR(r.stress_plate, M * sp.y_plate / sp.inertia, 1e-3);
  EXPECT_DOUBLE_EQ(r.stress, std::max(r.stress_flange, r.stress_plate));
  // Three-hinge mechanism: w_c = 16 M_p / l^2.
  EXPECT_NEAR(r.collapse_pressure, 16 * 220e6 * sp.plastic_modulus / (0.5 * 4.0), 1e-6);
  EXPECT_NEAR(check_member(m, r.first_yield_pressure).utilisation, 1.0, 1e-12);
  // Collapse is above first yield (shape factor > 1, plus the moment redistribution 16/12).
  EXPECT_GT(r.collapse_pressure, r.first_yield_pressure);
}

TEST(Materials, ShippedTable) {
  auto mats = load_materials(std::string(GW_SOURCE_DIR) + "/data/structure/materials.toml");
  const auto& al = find_material(mats, "AL5383-H116", "x", "y");
  EXPECT_EQ(al.yield_pa, 220e6);      // SSC-423 §4.2
  EXPECT_EQ(al.haz_yield_pa, 145e6);  // benchmarks.md "Structure"
  EXPECT_THROW(find_material(mats, "unobtainium", "x", "y"), gw::BadInput);
}
