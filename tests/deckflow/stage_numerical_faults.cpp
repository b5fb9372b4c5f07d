// Numerical faults (issue 12): a deck-flow run driven outside what water on a deck can do stops
// with the simulated time, the offending cell and its values and a hint, exit code 5
// (gw::Exit::numerical, docs/exit-codes.md), and leaves no output file.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <string>

#include "gw/deckflow/deck.h"
#include "gw/deckflow/scenario.h"
#include "gw/deckflow/solver.h"
#include "gw/errors.h"
#include "helpers.h"
#include "motion_fixture.h"

using namespace gw::deckflow;
namespace fs = std::filesystem;

namespace {

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A still 10 x 4 m tank, 1 m deep, 20 x 8 cells.
Domain tank() {
  Domain d;
  d.nx = 20, d.ny = 8, d.dx = 0.5, d.dy = 0.5;
  d.fluid.assign(size_t(d.nx) * d.ny, 1);
  d.zb.assign(d.fluid.size(), 0.0);
  d.faces = d.boundary_candidates();
  return d;
}

class Gravity : public Environment {
 public:
  Eigen::Vector3d g;
  explicit Gravity(Eigen::Vector3d gv) : g(gv) {}
  Field field(double) const override {
    Field f;
    f.c0 = g;
    return f;
  }
};

}  // namespace

// Ten thousand g along the deck (no ship does that): the water runs away within a few
// sub-steps and the run stops while the values are still finite, naming the cell.
TEST(NumericalFaults, RunawayFlowStopsWithTheCellAndItsValues) {
  Gravity env(Eigen::Vector3d(1e5, 0, -9.81));
  Params p;
  p.h_abort = 10.0;
  Solver s(tank(), p, env);
  std::vector<double> h(160, 1.0), z(160, 0.0);
  s.set_state(h, z, z);
  try {
    s.advance_to(1.0);
    FAIL() << "no error";
  } catch (const gw::NumericalFailure& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_EQ(e.code(), gw::Exit::numerical);
    EXPECT_TRUE(has(m, "the flow ran away at t = ")) << m;
    EXPECT_TRUE(has(m, "cell (i ")) << m;
    EXPECT_TRUE(has(m, "u = ")) << m;
    EXPECT_TRUE(has(m, "speed 100 m/s")) << m;
    EXPECT_TRUE(has(m, "hint:")) << m;
    EXPECT_LT(s.time(), 1e-2);  // stopped early, not after a second of garbage
  }
}

// A NaN in the state (as from a corrupted restart) is caught within a sub-step and named.
TEST(NumericalFaults, NonFiniteValueIsNamed) {
  Gravity env(Eigen::Vector3d(0, 0, -9.81));
  Solver s(tank(), Params{}, env);
  std::vector<double> h(160, 1.0), hu(160, 0.0), z(160, 0.0);
  hu[3 * 20 + 7] = std::numeric_limits<double>::quiet_NaN();
  s.set_state(h, hu, z);
  try {
    s.advance_to(1.0);
    FAIL() << "no error";
  } catch (const gw::NumericalFailure& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_TRUE(has(m, "non-finite")) << m;
    EXPECT_TRUE(has(m, "cell (i ")) << m;
  }
}

// A motion.h5 whose heave acceleration is 1e5 times the harmonic one (a diverged motion run
// written out): deckflow stops with the time, the cell, the motion file's largest acceleration,
// and writes nothing.
TEST(NumericalFaults, AbsurdMotionStopsTheDeckRunWithNoOutput) {
  const gw::DeckModel deck = dftest::test_deck();
  const fs::path motion = dftest::write_motion("motion_absurd.h5", deck, 8.0, true, 1e5);
  const fs::path out = dftest::tmp_dir() / "deckflow_absurd.h5";
  fs::remove(out);
  DeckRunOptions o;
  o.grid.target_cells = 600;
  o.grid.ship_file = "test_deck";
  o.params.h_min = 1e-4;
  o.out = out;
  try {
    run_deck(deck, motion, o, gw::Provenance::make("deckflow", "test"));
    FAIL() << "no error";
  } catch (const gw::NumericalFailure& e) {
    const std::string m = e.what();
    std::printf("%s\n", m.c_str());
    EXPECT_TRUE(has(m, "at t = ")) << m;
    EXPECT_TRUE(has(m, "cell (i ")) << m;
    EXPECT_TRUE(has(m, "largest body acceleration")) << m;
    EXPECT_TRUE(has(m, motion.string())) << m;
  }
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  EXPECT_FALSE(fs::exists(dftest::tmp_dir() / "deckflow_absurd.xdmf"));
}

// Through the executable: a bound below the dam break's speeds stops it with exit 5, one error
// line, no output.
TEST(NumericalFaults, CommandLineExitCodeAndNoOutput) {
  const fs::path out = dftest::tmp_dir() / "fault_cli.h5", err = dftest::tmp_dir() / "fault_cli.err";
  fs::remove(out);
  auto sc = dftest::variant("stoker", "slowbound", {{"[output]", "[numerics]\nabort_speed_ms = 1.0\n[output]"}});
  const std::string cmd = std::string(GW_BINARY_DIR) + "/bin/deckflow -q scenario " + sc.string() + " --out " +
                          out.string() + " 2>" + err.string();
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 5);
  const std::string e = dftest::read_text(err);
  EXPECT_TRUE(has(e, "deckflow: error: ")) << e;
  EXPECT_TRUE(has(e, "bounds: depth")) << e;
  EXPECT_EQ(std::count(e.begin(), e.end(), '\n'), 1) << e;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}
