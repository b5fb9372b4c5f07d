// A 1 m deep, 5 m/s stream hits a wall (benchmarks.md: reflected bore 2.9511 m, fresh-water
// wall force 1/2 rho g h*^2 = 42.72 kN/m), and the exact Riemann solver behind the walls.
#include <gtest/gtest.h>

#include <cmath>

#include "gw/deckflow/riemann.h"
#include "gw/deckflow/scenario.h"
#include "helpers.h"

using namespace gw::deckflow;

TEST(Wall, ExactWallDepth) {
  // (h* - h) sqrt(g/2 (h* + h)/(h* h)) = u: h* = 2.9511 m for h = 1 m, u = 5 m/s (benchmarks.md).
  EXPECT_NEAR(wall_depth(1.0, 5.0, 9.81), 2.9511, 5e-5);
  EXPECT_DOUBLE_EQ(wall_depth(2.0, 0.0, 9.81), 2.0);  // still water: the wall sees its own depth
  EXPECT_EQ(wall_depth(1.0, -10.0, 9.81), 0.0);      // water leaving faster than 2c: dry wall
}

TEST(Wall, DamBreakAnalogyAtTheDeckEdge) {
  // Sea reservoir h0 at rest against a dry deck: Ritter at the dam, depth 4 h0 / 9, velocity
  // 2/3 sqrt(g h0), discharge (8/27) sqrt(g h0^3) (benchmarks.md, Buchner's dam-break analogy).
  const double h0 = 1.7, g = 9.81;
  RiemannState r = exact_riemann(0.0, 0.0, h0, 0.0, g);
  EXPECT_NEAR(r.h, 4 * h0 / 9, 1e-12);
  EXPECT_NEAR(-r.u, 2.0 / 3.0 * std::sqrt(g * h0), 1e-12);
  EXPECT_NEAR(-r.h * r.u, 8.0 / 27.0 * std::sqrt(g * h0 * h0 * h0), 1e-12);
  // Stoker's star state from the exact solver: h_m = 3.9617 m, u_m = 7.3408 m/s (sampled
  // just right of the rarefaction tail by moving to the frame of x/t = 2 m/s).
  RiemannState s = exact_riemann(10.0, 0.0 - 2.0, 1.0, 0.0 - 2.0, g);
  EXPECT_NEAR(s.h, 3.9617, 1e-4);
  EXPECT_NEAR(s.u + 2.0, 7.3408, 1e-4);
}

TEST(Wall, StreamOnWallBoreDepthAndForce) {
  Scenario sc = load_scenario(dftest::validation("bore_wall"));
  ScenarioResult r = run_scenario(sc, {});
  const Domain& d = sc.domain;
  const double hs = 2.9511, F = 0.5 * 1000.0 * 9.81 * hs * hs * d.dy * d.ny;  // 42.72 kN per m of wall
  // The bore runs upstream at 1 * 5 / (2.9511 - 1) = 2.563 m/s: after 6 s it is 15.4 m from the
  // wall. Reflected depth within 1 % over the last 8 m.
  for (int i = 0; i < d.nx; ++i)
    if (d.xc(i) > 32.0) {
      EXPECT_NEAR(r.h[size_t(i)], hs, 0.01 * hs) << d.xc(i);
    }
  // Wall force from the wall-face Riemann depth within 2 % once the impact transient is over.
  for (size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= 2.0) {
      EXPECT_NEAR(r.force[k][0], F, 0.02 * F) << "t = " << r.t[k];
    }
  // Upstream of the bore the stream is undisturbed: the probe at 30 m is passed after 3.9 s.
  EXPECT_NEAR(r.depth[2][0], 1.0, 1e-9);  // t = 1 s
  EXPECT_NEAR(r.depth.back()[0], hs, 0.01 * hs);
}
