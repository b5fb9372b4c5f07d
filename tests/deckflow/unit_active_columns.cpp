// The sweep computes only the active columns of each row (cells within 3 of water or of a
// possible inflow, row by row); the cells it skips are dry with dry cells all around, so the
// result must be the one of sweeping the whole active box (Params::active_columns = false) bit
// for bit: state, budget, sub-steps and load maxima. Two cases: separate water columns sloshing
// in a tank with a solid block and a free-fall edge (spans much narrower than the box), and the
// mass-budget scenario (inflow, wall block, raised bed with step faces, oscillating gravity).
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "gw/deckflow/scenario.h"
#include "gw/deckflow/solver.h"
#include "helpers.h"

using namespace gw::deckflow;

namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct SloshRun {
  std::vector<double> h, hu, hv, deck_max, wall_max;
  double in = 0, out = 0, active = 0, box = 0;
  long substeps = 0;
};

SloshRun slosh(bool active_columns) {
  Domain d;
  d.nx = 80, d.ny = 40, d.dx = d.dy = 0.5;
  d.fluid.assign(size_t(d.nx) * d.ny, 1);
  d.zb.assign(d.fluid.size(), 0.0);
  for (int j = 0; j < d.ny; ++j)
    for (int i = 0; i < d.nx; ++i) {
      const size_t k = size_t(j) * d.nx + i;
      if (i >= 35 && i < 45 && j >= 15 && j < 25) d.fluid[k] = 0;  // a solid block
      d.zb[k] = 0.01 * i + 0.02 * (j % 7 == 0);                     // a slope and ridges
    }
  d.faces = d.boundary_candidates();
  d.wall_panels.push_back(Panel{});
  for (auto& f : d.faces) {
    f.panel = 0;
    if (f.dir == 0 && f.side < 0 && f.i == 0 && f.j < 20) f.kind = FaceKind::edge, f.crest = 0.0, f.panel = -1;  // free fall
  }
  ScenarioGravity g;
  g.amplitude = Eigen::Vector3d(2.0, 1.0, 0.0);
  g.period = 3.0;
  Params p;
  p.threads = 1;
  p.active_columns = active_columns;
  Solver s(d, p, g);
  std::vector<double> h(d.fluid.size(), 0.0), z(h.size(), 0.0);
  for (int j = 2; j < 9; ++j)
    for (int i = 2; i < 11; ++i) h[size_t(j) * d.nx + i] = 1.0;
  for (int j = 30; j < 38; ++j)
    for (int i = 65; i < 76; ++i) h[size_t(j) * d.nx + i] = 0.8;
  s.set_state(h, z, z);
  SloshRun r;
  s.reset_interval(true);
  for (int k = 1; k <= 40; ++k) {
    s.reset_interval(false);
    s.advance_to(0.1 * k);
    r.deck_max.insert(r.deck_max.end(), s.deck_force_max().begin(), s.deck_force_max().end());
    r.wall_max.insert(r.wall_max.end(), s.wall_force_max().begin(), s.wall_force_max().end());
  }
  r.h = s.h(), r.hu = s.hu(), r.hv = s.hv();
  r.in = s.inflow(), r.out = s.outflow(), r.substeps = s.total_substeps();
  r.active = s.timing().active_cells, r.box = s.timing().box_cells;
  return r;
}

void expect_same(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  size_t differ = 0;
  for (size_t k = 0; k < a.size(); ++k) differ += !same_bits(a[k], b[k]);
  EXPECT_EQ(differ, 0u) << what << ": " << differ << " of " << a.size() << " values differ";
}

}  // namespace

TEST(ActiveColumns, SameBitsAsTheWholeBoxInASloshingTank) {
  const SloshRun a = slosh(true), b = slosh(false);
  expect_same(a.h, b.h, "h");
  expect_same(a.hu, b.hu, "hu");
  expect_same(a.hv, b.hv, "hv");
  expect_same(a.deck_max, b.deck_max, "deck load maxima");
  expect_same(a.wall_max, b.wall_max, "wall load maxima");
  EXPECT_TRUE(same_bits(a.out, b.out));
  EXPECT_EQ(a.substeps, b.substeps);
  double hmax = 0;
  for (double v : a.h) hmax = std::max(hmax, v);
  ASSERT_GT(hmax, 0.05);   // water left on deck
  ASSERT_GT(a.out, 0.0);   // and some fell off the edge
  // The test exercises the skipping: far fewer cells swept than in the whole box.
  EXPECT_LT(a.active, 0.7 * b.active) << a.active << " vs " << b.active;
  EXPECT_EQ(a.box, b.box);
}

TEST(ActiveColumns, SameBitsAsTheWholeBoxInTheMassBudgetScenario) {
  auto path = dftest::variant("mass_budget", "active", {{"t_end_s = 20.0", "t_end_s = 4.0"}});
  Scenario sc = load_scenario(path);
  RunOptions o;
  o.threads = 1;
  ScenarioResult a = run_scenario(sc, o);
  sc.params.active_columns = false;
  ScenarioResult b = run_scenario(sc, o);
  expect_same(a.h, b.h, "h");
  expect_same(a.hu, b.hu, "hu");
  expect_same(a.hv, b.hv, "hv");
  expect_same(a.inflow, b.inflow, "inflow");
  expect_same(a.outflow, b.outflow, "outflow");
  for (size_t k = 0; k < a.force.size(); ++k) expect_same(a.force[k], b.force[k], "force probes");
  EXPECT_EQ(a.substeps, b.substeps);
}
