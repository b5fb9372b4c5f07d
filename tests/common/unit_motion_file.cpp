// motion.h5 round trip and the Euler-rate kinematics against finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "gw/errors.h"
#include "gw/motion_file.h"

namespace fs = std::filesystem;

TEST(MotionFile, OmegaAlphaMatchRotationMatrixDerivative) {
  // Angles e(t) = e0 + e1 t + e2 t^2; omega from the skew part of R^T dR/dt.
  auto e = [](double t) { return Eigen::Vector3d(0.2 + 0.3 * t - 0.1 * t * t, -0.1 + 0.2 * t + 0.05 * t * t, 0.3 - 0.4 * t); };
  auto ed = [](double t) { return Eigen::Vector3d(0.3 - 0.2 * t, 0.2 + 0.1 * t, -0.4); };
  auto edd = [](double) { return Eigen::Vector3d(-0.2, 0.1, 0.0); };
  const double t = 0.7, h = 1e-5;
  Eigen::Matrix3d R = gw::euler_to_matrix(e(t));
  Eigen::Matrix3d dR = (gw::euler_to_matrix(e(t + h)) - gw::euler_to_matrix(e(t - h))) / (2 * h);
  Eigen::Matrix3d W = R.transpose() * dR;  // skew(omega_body)
  Eigen::Vector3d w_fd(W(2, 1), W(0, 2), W(1, 0));
  Eigen::Vector3d w = gw::euler_rates_to_omega(e(t), ed(t));
  EXPECT_LT((w - w_fd).norm(), 1e-8);
  Eigen::Vector3d a_fd = (gw::euler_rates_to_omega(e(t + h), ed(t + h)) - gw::euler_rates_to_omega(e(t - h), ed(t - h))) / (2 * h);
  EXPECT_LT((gw::euler_to_alpha(e(t), ed(t), edd(t)) - a_fd).norm(), 1e-8);
}

TEST(MotionFile, RoundTripAndMissingDeckEdge) {
  fs::path dir = fs::path(GW_BINARY_DIR) / "test-tmp" / "motion_file";
  fs::create_directories(dir);
  gw::MotionRecord m;
  m.resize(5, 2);
  for (size_t i = 0; i < 5; ++i) {
    m.time[i] = 0.17 * double(i);
    m.euler[3 * i + 1] = 0.01 * double(i);
    m.euler_rate[3 * i + 1] = 0.01 / 0.17;
    m.rel_elev[2 * i + 1] = 0.1 * double(i);
  }
  m.edge_side = {1, -1};
  m.ship = "test";
  m.speed_ms = 5.0;
  m.heading_rad = 3.14159;
  m.fill_body_rates();
  auto prov = gw::Provenance::make("test", "unit_motion_file");
  gw::write_motion(dir / "m.h5", m, prov);
  auto r = gw::read_motion(dir / "m.h5");
  EXPECT_EQ(r.n_time(), 5u);
  EXPECT_EQ(r.n_point(), 2u);
  EXPECT_EQ(r.rel_elev, m.rel_elev);
  EXPECT_EQ(r.omega, m.omega);
  EXPECT_EQ(r.ship, "test");
  // Non-monotone time is a bad file.
  m.time[3] = m.time[2];
  gw::write_motion(dir / "bad.h5", m, prov);
  EXPECT_THROW(gw::read_motion(dir / "bad.h5"), gw::BadFile);
}
