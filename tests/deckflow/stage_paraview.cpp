// deckflow.xdmf opens in ParaView as a user expects (issue 13): the deck in the x-y plane at its
// body coordinates, depth and the velocity vector over time. A ship-deck run and a scenario
// with a raised bed block are checked by tests/deckflow/paraview_check.py, which opens the
// sidecar with pvpython (under xvfb-run) and compares it with deckflow.h5 read by h5py.
// ParaView is not in the default install (it is large): `apt-get install -y paraview xvfb`
// enables the test; without pvpython it is skipped with one line (docs/deckflow.md).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gw/deckflow/deck.h"
#include "gw/deckflow/scenario.h"
#include "gw/h5.h"
#include "helpers.h"
#include "motion_fixture.h"

namespace fs = std::filesystem;

namespace {

bool on_path(const std::string& exe) {
  return std::system(("command -v " + exe + " >/dev/null 2>&1").c_str()) == 0;
}

// Runs the checker; returns its exit code (77: skipped) and prints its report.
int check(const fs::path& h5, std::string& report) {
  const std::string script = std::string(GW_SOURCE_DIR) + "/tests/deckflow/paraview_check.py";
  FILE* p = popen(("/usr/bin/python3 " + script + " " + h5.string() + " 2>&1").c_str(), "r");
  if (!p) return -1;
  char buf[4096];
  while (fgets(buf, sizeof buf, p)) report += buf;
  const int st = pclose(p);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

}  // namespace

class ParaView : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!on_path("pvpython")) GTEST_SKIP() << "pvpython not found (apt-get install -y paraview xvfb): ParaView check skipped";
    if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0)
      GTEST_SKIP() << "/usr/bin/python3 has no h5py: ParaView check skipped";
  }
};

TEST_F(ParaView, ShipDeckInTheXYPlaneWithDepthAndVelocity) {
  const gw::DeckModel deck = dftest::test_deck();
  const fs::path motion = dftest::write_motion("motion_pv.h5", deck, 8.0);
  const fs::path out = dftest::tmp_dir() / "deckflow_pv.h5";
  gw::deckflow::DeckRunOptions o;
  o.grid.target_cells = 600;
  o.grid.ship_file = "test_deck";
  o.params.h_min = 1e-4;
  o.out = out;
  gw::deckflow::run_deck(deck, motion, o, gw::Provenance::make("deckflow", "test"));
  // The test deck spans x 20..70 m forward of midships, |y| <= 9 m, deck at 5..7.7 m.
  gw::h5::Reader f(out, "greenwater.deckflow");
  const auto xyz = f.read_f64("/grid/node_xyz");
  double zmin = 1e300, zmax = -1e300;
  for (size_t n = 2; n < xyz.size(); n += 3) zmin = std::min(zmin, xyz[n]), zmax = std::max(zmax, xyz[n]);
  EXPECT_GT(zmin, 4.9);
  EXPECT_LT(zmax, 7.8);
  std::string report;
  const int rc = check(out, report);
  std::printf("%s", report.c_str());
  if (rc == 77) GTEST_SKIP() << report;
  EXPECT_EQ(rc, 0) << report;
  EXPECT_NE(report.find("bounds ['20', '70', '-9', '9'"), std::string::npos) << report;
}

TEST_F(ParaView, ScenarioWithABedBlock) {
  const fs::path out = dftest::tmp_dir() / "bed_block_pv.h5";
  gw::deckflow::RunOptions ro;
  ro.out = out;
  ro.field_every = 20;
  auto sc = gw::deckflow::load_scenario(dftest::validation("bed_block"));
  gw::deckflow::run_scenario(sc, ro);
  std::string report;
  const int rc = check(out, report);
  std::printf("%s", report.c_str());
  if (rc == 77) GTEST_SKIP() << report;
  EXPECT_EQ(rc, 0) << report;
}
