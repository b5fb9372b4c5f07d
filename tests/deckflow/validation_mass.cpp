// Mass conservation with inflow and outflow accounted: V_end - V_0 = inflow - outflow to a
// relative 1e-12 over a whole run (issue 4).
#include <gtest/gtest.h>

#include <cmath>

#include "gw/deckflow/scenario.h"
#include "helpers.h"

using namespace gw::deckflow;

TEST(MassBudget, InflowFreeFallBlocksOscillatingGravity) {
  Scenario sc = load_scenario(dftest::validation("mass_budget"));
  ScenarioResult r = run_scenario(sc, {});
  ASSERT_GT(r.inflow.back(), 100.0);   // a real budget: more water passes than the tank holds
  ASSERT_GT(r.outflow.back(), 100.0);
  for (size_t k = 0; k < r.t.size(); ++k) {
    const double err = std::abs(r.volume[k] - r.volume[0] - r.inflow[k] + r.outflow[k]);
    EXPECT_LT(err, 1e-12 * std::max(r.volume[0], r.inflow[k])) << "t = " << r.t[k];
  }
  EXPECT_LT(r.mass_error, 1e-12);
  for (double v : r.h) EXPECT_GE(v, 0.0);
}
