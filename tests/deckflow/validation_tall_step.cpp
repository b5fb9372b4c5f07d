// A bed step taller than the water can climb (issue 13, "Bad input"): no special case and no NaN;
// the step face holds the water as a wall does. A 1 m, 5 m/s stream runs onto a raised bed block
// 5 m high (the reflected bore is 2.9511 m deep, benchmarks.md "stream on a wall"): the bore
// depth and the load on the block's face are those of the wall, 1/2 rho g h*^2 = 42.72 kN/m in
// fresh water. A 2 m step, which the bore overtops, stays finite and conserves mass.
#include <gtest/gtest.h>

#include <cmath>

#include "gw/deckflow/scenario.h"
#include "helpers.h"

using namespace gw::deckflow;

namespace {
Scenario stream_onto_step(const std::string& tag, double height) {
  const std::string block = "[[blocks]]\nname = \"step\"\ntype = \"bed\"\nx_min_m = 36.0\nx_max_m = 40.0\n"
                            "y_min_m = 0.0\ny_max_m = 1.0\nheight_m = " + std::to_string(height) + "\n\n";
  // The stream only in front of the block: the block's top starts dry (water on it would run to
  // the tank's east wall, reflect and fall back over the step into the bore).
  const std::string stream = "[initial]\n[[initial.columns]]\nx_min_m = -1.0\nx_max_m = 36.0\ndepth_m = 1.0\nu_ms = 5.0\n";
  return load_scenario(dftest::variant("bore_wall", tag,
                                       {{"[initial]\ndepth_m = 1.0\nu_ms = 5.0\n", block + stream},
                                        {"panel = \"tank_east\"", "panel = \"step_west\""}}));
}
}  // namespace

TEST(TallStep, HoldsTheStreamLikeAWall) {
  Scenario sc = stream_onto_step("tall_step", 5.0);
  ScenarioResult r = run_scenario(sc, {});
  const Domain& d = sc.domain;
  const double hs = 2.9511, F = 0.5 * 1000.0 * 9.81 * hs * hs * d.dy * d.ny;
  // The bore leaves the step face at x = 36 m at 2.563 m/s: 15.4 m upstream after 6 s.
  for (int i = 0; i < d.nx; ++i) {
    ASSERT_TRUE(std::isfinite(r.h[size_t(i)]) && std::isfinite(r.hu[size_t(i)])) << d.xc(i);
    if (d.xc(i) > 28.0 && d.xc(i) < 36.0) {
      EXPECT_NEAR(r.h[size_t(i)], hs, 0.01 * hs) << d.xc(i);
    }
  }
  for (size_t k = 0; k < r.t.size(); ++k)
    if (r.t[k] >= 2.0) {
      EXPECT_NEAR(r.force[k][0], F, 0.02 * F) << "t = " << r.t[k];
    }
  EXPECT_LT(r.mass_error, 1e-12);
}

TEST(TallStep, OvertoppedStepStaysFiniteAndConservesMass) {
  Scenario sc = stream_onto_step("low_step", 2.0);
  ScenarioResult r = run_scenario(sc, {});
  double top = 0;
  for (int i = 0; i < sc.domain.nx; ++i) {
    ASSERT_TRUE(std::isfinite(r.h[size_t(i)]) && std::isfinite(r.hu[size_t(i)])) << i;
    if (sc.domain.xc(i) > 36.0) top = std::max(top, r.h[size_t(i)]);
  }
  EXPECT_GT(top, 0.1);  // the bore (2.95 m) overtops the 2 m step: water runs on the block
  EXPECT_LT(r.mass_error, 1e-12);
}
