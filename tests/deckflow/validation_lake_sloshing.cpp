// Lake at rest on a tilted, accelerated deck (benchmarks.md: still water must stay at rest to
// round-off) and the linear sloshing frequency omega_1 = pi sqrt(g h) / L (benchmarks.md).
#include <gtest/gtest.h>

#include <cmath>

#include "gw/deckflow/scenario.h"
#include "gw/units.h"
#include "helpers.h"

using namespace gw::deckflow;

TEST(LakeAtRest, TiltedAcceleratedDeckWithIslandsAndWalls) {
  Scenario sc = load_scenario(dftest::validation("lake_at_rest"));
  Solver s(sc.domain, sc.params, *sc.gravity);
  s.set_at_rest(sc.level);
  const auto h0 = s.h();
  int dry = 0, wet = 0;
  for (double v : h0) (v > 0 ? wet : dry)++;
  ASSERT_GT(dry, 20);  // the island and the high corner emerge: wet/dry shorelines exist
  ASSERT_GT(wet, 500);
  for (size_t k = 1; k < sc.times.size(); ++k) s.advance_to(sc.times[k]);
  const auto h = s.h(), hu = s.hu(), hv = s.hv();
  double umax = 0, dh = 0;
  for (size_t k = 0; k < h.size(); ++k) {
    if (h[k] > sc.params.h_min) umax = std::max(umax, std::hypot(hu[k], hv[k]) / h[k]);
    dh = std::max(dh, std::abs(h[k] - h0[k]));
  }
  EXPECT_LT(umax, 1e-12);  // |u| below 1e-12 m/s after 10 s (benchmarks.md: to round-off)
  EXPECT_LT(dh, 1e-12);
  EXPECT_GT(s.total_substeps(), 100);
}

TEST(Sloshing, FirstModeFrequency) {
  Scenario sc = load_scenario(dftest::validation("sloshing"));
  ScenarioResult r = run_scenario(sc, {});
  // Surface at the west wall: mean depth 1 m, cos(omega t) response; the period from the
  // times of its upward zero crossings (linear interpolation between output samples).
  std::vector<double> up;
  for (size_t k = 1; k < r.t.size(); ++k) {
    const double a = r.depth[k - 1][0] - 1.0, b = r.depth[k][0] - 1.0;
    if (a < 0 && b >= 0) up.push_back(r.t[k - 1] + (r.t[k] - r.t[k - 1]) * (-a) / (b - a));
  }
  ASSERT_GE(up.size(), 4u);
  const double T = (up.back() - up.front()) / double(up.size() - 1);
  const double T_exact = 2 * 10.0 / std::sqrt(9.81 * 1.0);  // 2 pi / omega_1, omega_1 = pi sqrt(g h) / L
  EXPECT_NEAR(T, T_exact, 0.01 * T_exact) << "T = " << T;
}
