// Particle kinematics of the synthesised sea: the linear free-surface conditions, continuity,
// finite-depth bottom condition and the earth/seakeeping frame relation.
#include <gtest/gtest.h>

#include <cmath>

#include "gw/seastate.h"
#include "gw/units.h"

using namespace gw::sea;
using gw::units::pi;

namespace {
SeaParams params(double depth, double spreading) {
  SeaParams p;
  p.spectrum.hs_m = 5.0;
  p.spectrum.tp_s = 12.0;
  p.heading_rad = 150 * gw::units::degree;
  p.spreading_s = spreading;
  p.n_components = 60;
  p.depth_m = depth;
  p.speed_ms = gw::units::kn_to_ms(15);
  p.seed = 11;
  return p;
}
}  // namespace

TEST(Kinematics, SurfaceConditionsAndContinuity) {
  for (double depth : {deep, 30.0}) {
    for (double s : {0.0, 4.0}) {
      Sea sea(params(depth, s));
      const double rho = 1025, t = 123.4;
      const Eigen::Vector3d r0(12.0, -3.0, 0.0);
      const auto K = sea.evaluate(r0, t, Frame::earth, rho);
      // Linear kinematic condition w = d eta/dt and dynamic condition p_d = rho g eta at z = 0.
      EXPECT_NEAR(K.velocity.z(), K.deta_dt, 1e-12);
      EXPECT_NEAR(K.p_dynamic, rho * gw::units::g * K.eta, 1e-9);
      EXPECT_NEAR(K.eta, sea.elevation(r0.x(), r0.y(), t, Frame::earth), 1e-12);
      // d eta/dt, the slope and the acceleration against central differences.
      const double h = 1e-4;
      EXPECT_NEAR(K.slope.x(),
                  (sea.elevation(r0.x() + h, r0.y(), t, Frame::earth) - sea.elevation(r0.x() - h, r0.y(), t, Frame::earth)) /
                      (2 * h),
                  1e-7);
      EXPECT_NEAR(K.slope.y(),
                  (sea.elevation(r0.x(), r0.y() + h, t, Frame::earth) - sea.elevation(r0.x(), r0.y() - h, t, Frame::earth)) /
                      (2 * h),
                  1e-7);
      EXPECT_NEAR(K.deta_dt,
                  (sea.elevation(r0.x(), r0.y(), t + h, Frame::earth) - sea.elevation(r0.x(), r0.y(), t - h, Frame::earth)) /
                      (2 * h),
                  1e-6);
      const Eigen::Vector3d r(12.0, -3.0, -6.0);
      const auto Kp = sea.evaluate(r, t + h, Frame::earth), Km = sea.evaluate(r, t - h, Frame::earth);
      EXPECT_LT(((Kp.velocity - Km.velocity) / (2 * h) - sea.evaluate(r, t, Frame::earth).acceleration).norm(), 1e-6);
      // Continuity: div u = 0.
      const double d = 1e-3;
      auto u = [&](const Eigen::Vector3d& q) { return sea.evaluate(q, t, Frame::earth).velocity; };
      const double div = (u(r + Eigen::Vector3d(d, 0, 0)).x() - u(r - Eigen::Vector3d(d, 0, 0)).x() +
                          u(r + Eigen::Vector3d(0, d, 0)).y() - u(r - Eigen::Vector3d(0, d, 0)).y() +
                          u(r + Eigen::Vector3d(0, 0, d)).z() - u(r - Eigen::Vector3d(0, 0, d)).z()) /
                         (2 * d);
      EXPECT_NEAR(div, 0.0, 1e-7);
      // Irrotational in the vertical plane of each component: du/dz = dw/dx.
      const double dudz = (u(r + Eigen::Vector3d(0, 0, d)).x() - u(r - Eigen::Vector3d(0, 0, d)).x()) / (2 * d);
      const double dwdx = (u(r + Eigen::Vector3d(d, 0, 0)).z() - u(r - Eigen::Vector3d(d, 0, 0)).z()) / (2 * d);
      EXPECT_NEAR(dudz, dwdx, 1e-7);
    }
  }
}

TEST(Kinematics, FiniteDepthBottom) {
  Sea sea(params(30.0, 0.0));
  const auto K = sea.evaluate(Eigen::Vector3d(5, 5, -30.0), 50.0, Frame::earth);
  EXPECT_NEAR(K.velocity.z(), 0.0, 1e-14);
  EXPECT_GT(K.velocity.head<2>().norm(), 0.0);
}

// A seakeeping point (x, y, z) is at earth (x + U t, y, z); d eta/dt following it uses omega_e.
TEST(Kinematics, SeakeepingFrame) {
  Sea sea(params(deep, 0.0));
  const double U = sea.params().speed_ms;
  for (double t : {0.0, 17.0, 900.0}) {
    const Eigen::Vector3d rs(40.0, 6.0, -2.0);
    const auto Ks = sea.evaluate(rs, t, Frame::seakeeping);
    const auto Ke = sea.evaluate(rs + Eigen::Vector3d(U * t, 0, 0), t, Frame::earth);
    EXPECT_NEAR(Ks.eta, Ke.eta, 1e-9);
    EXPECT_LT((Ks.velocity - Ke.velocity).norm(), 1e-9);
    EXPECT_NEAR(Ks.deta_dt, Ke.deta_dt, 1e-9);
    const double h = 1e-4;
    EXPECT_NEAR(Ks.deta_dt_frame,
                (sea.elevation(rs.x(), rs.y(), t + h) - sea.elevation(rs.x(), rs.y(), t - h)) / (2 * h), 1e-6);
  }
  // Head seas raise the encounter frequency of every component.
  SeaParams p = params(deep, 0.0);
  p.heading_rad = pi;
  Sea head(p);
  for (const auto& c : head.components()) EXPECT_NEAR(c.omega_e, c.omega + c.k * p.speed_ms, 1e-12);
}

// cos-2s directions: their spread matches the density (circular variance check).
TEST(Kinematics, SpreadingDirections) {
  SeaParams p = params(deep, 2.0);
  p.n_components = 4000;
  Sea sea(p);
  double c = 0;
  for (const auto& k : sea.components()) c += std::cos(k.direction - p.heading_rad);
  c /= p.n_components;
  // E[cos theta] under cos^{2s}(theta/2) is s/(s+1) (= 2/3 at s = 2); 5 standard errors.
  double var = 0;
  for (const auto& k : sea.components()) var += std::pow(std::cos(k.direction - p.heading_rad) - c, 2);
  var /= p.n_components;
  EXPECT_NEAR(c, 2.0 / 3.0, 5 * std::sqrt(var / p.n_components));
  // Long-crested: every component travels along the heading.
  Sea lc(params(deep, 0.0));
  for (const auto& k : lc.components()) EXPECT_EQ(k.direction, lc.params().heading_rad);
}

// FixedPoints (precomputed spatial phases) equals the direct sum to round-off.
TEST(Kinematics, FixedPointsMatchDirect) {
  for (double depth : {deep, 30.0}) {
    SeaParams p = params(depth, 3.0);
    Sea sea(p);
    std::vector<Eigen::Vector3d> pts = {{0, 0, 0}, {50, -8, -3}, {-70, 10, 2}, {20, 3, -25}};
    for (Frame f : {Frame::earth, Frame::seakeeping}) {
      FixedPoints fp(sea, pts, f, 1025);
      for (double t : {0.0, 33.3, 1799.83}) {
        std::vector<double> eta(pts.size());
        std::vector<Kinematics> K(pts.size());
        fp.elevation(t, eta.data());
        fp.evaluate(t, K.data());
        for (size_t k = 0; k < pts.size(); ++k) {
          const auto D = sea.evaluate(pts[k], t, f, 1025);
          EXPECT_NEAR(eta[k], D.eta, 1e-9);
          EXPECT_NEAR(K[k].eta, D.eta, 1e-9);
          EXPECT_NEAR(K[k].deta_dt, D.deta_dt, 1e-9);
          EXPECT_NEAR(K[k].deta_dt_frame, D.deta_dt_frame, 1e-9);
          EXPECT_LT((K[k].velocity - D.velocity).norm(), 1e-9);
          EXPECT_LT((K[k].slope - D.slope).norm(), 1e-9);
          EXPECT_LT((K[k].acceleration - D.acceleration).norm(), 1e-9);
          EXPECT_NEAR(K[k].p_dynamic, D.p_dynamic, 1e-5);
        }
      }
    }
  }
}
