// Scenario files: unknown keys and bad values are rejected with file:line and field; the
// command line maps errors to exit codes and leaves no output; probes go to CSV.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "gw/deckflow/scenario.h"
#include "gw/errors.h"
#include "helpers.h"

using namespace gw::deckflow;
namespace fs = std::filesystem;

namespace {
std::string error_of(const fs::path& p) {
  try {
    load_scenario(p);
  } catch (const gw::BadInput& e) {
    return e.what();
  }
  return "";
}
int run_cli(const std::string& args) {
  const std::string cmd = std::string(GW_BINARY_DIR) + "/bin/deckflow -q " + args + " 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST(ScenarioInput, AllShippedScenariosLoad) {
  for (auto& e : fs::directory_iterator(fs::path(GW_SOURCE_DIR) / "data" / "validation"))
    if (e.path().extension() == ".toml") {
      EXPECT_NO_THROW(load_scenario(e.path())) << e.path();
    }
}

TEST(ScenarioInput, UnknownKeyIsAnErrorWithItsLine) {
  auto p = dftest::variant("stoker", "typo", {{"cells_y = 1", "cells_y = 1\ncels_z = 3"}});
  const std::string e = error_of(p);
  EXPECT_NE(e.find("tank.cels_z"), std::string::npos) << e;
  EXPECT_NE(e.find("unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("stoker_typo.toml:13:"), std::string::npos) << e;  // file:line
}

TEST(ScenarioInput, BadValues) {
  EXPECT_NE(error_of(dftest::variant("stoker", "neg", {{"cells_x = 41", "cells_x = -4"}})).find("tank.cells_x"),
            std::string::npos);
  EXPECT_NE(error_of(dftest::variant("stoker", "dt", {{"dt_s = 0.1", "dt_s = 0.3"}})).find("output.dt_s"),
            std::string::npos);
  EXPECT_NE(error_of(dftest::variant("bore_wall", "panel", {{"panel = \"tank_east\"", "panel = \"tank_up\""}}))
                .find("force_probes[0].panel"),
            std::string::npos);
  EXPECT_NE(error_of(dftest::variant("stoker", "kind", {{"cells_y = 1", "cells_y = 1\nwest = \"sponge\""}}))
                .find("tank.west"),
            std::string::npos);
  EXPECT_NE(error_of(dftest::variant("lake_at_rest", "cfl", {{"[initial]", "[numerics]\ncfl = 0.9\n[initial]"}}))
                .find("numerics.cfl"),
            std::string::npos);
  // A bed block reaching over the tank walls, a still-water level below the whole bed.
  EXPECT_NE(error_of(dftest::variant("bed_block", "tall", {{"height_m = 0.3", "height_m = 12.0"}})).find("blocks[0].height_m"),
            std::string::npos);
  EXPECT_NE(error_of(dftest::variant("lake_at_rest", "dry", {{"level_m = 0.8", "level_m = -5.0"}})).find("initial.level_m"),
            std::string::npos);
  // A block whose top would lie below the bed it stands on (issue 13): a height > 0 is required.
  EXPECT_NE(error_of(dftest::variant("bed_block", "sunk", {{"height_m = 0.3", "height_m = -0.3"}})).find("blocks[0].height_m"),
            std::string::npos);
  // A bed slope that puts the still water below the whole bed, and a tank with no water and no
  // inflow: dry by construction.
  const std::string tank = "[tank]\nlength_m = 10.0\nwidth_m = 1.0\ncells_x = 10\ncells_y = 1\nbed_slope_x = 0.2\n"
                           "[output]\nt_end_s = 1.0\ndt_s = 0.5\n";
  const std::string sloped = error_of(dftest::write_file("sloped_dry.toml", tank + "[initial]\nlevel_m = 0.05\n"));
  EXPECT_NE(sloped.find("initial.level_m"), std::string::npos) << sloped;
  EXPECT_NE(sloped.find("start dry"), std::string::npos) << sloped;
  const std::string empty = error_of(dftest::write_file("empty_tank.toml", tank));
  EXPECT_NE(empty.find("initial"), std::string::npos) << empty;
  EXPECT_NE(empty.find("stay dry"), std::string::npos) << empty;
}

TEST(ScenarioInput, CommandLineExitCodesAndNoPartialOutput) {
  const fs::path out = dftest::tmp_dir() / "cli_out.h5", csv = dftest::tmp_dir() / "cli_out.csv";
  fs::remove(out), fs::remove(csv);
  auto typo = dftest::variant("stoker", "typo2", {{"cells_y = 1", "cells_y = 1\ncels_z = 3"}});
  EXPECT_EQ(run_cli("scenario " + typo.string() + " --out " + out.string()), 3);  // gw::Exit::bad_input
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(run_cli("scenario --out " + out.string()), 2);  // usage
  // CFL limit not met: a fast bore with one sub-step allowed per output step -> exit 5.
  auto cfl = dftest::variant("bore_wall", "cfl", {{"[initial]", "[numerics]\nmax_substeps = 1\n[initial]"}});
  EXPECT_EQ(run_cli("scenario " + cfl.string() + " --out " + out.string()), 5);  // gw::Exit::numerical
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
  // A good run: output, XDMF sidecar and probe CSV (t, then one column per probe).
  EXPECT_EQ(run_cli("scenario " + dftest::validation("bore_wall").string() + " --out " + out.string() +
                    " --probes-csv " + csv.string()),
            0);
  EXPECT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(dftest::tmp_dir() / "cli_out.xdmf"));
  std::ifstream c(csv);
  std::string header, line;
  std::getline(c, header);
  EXPECT_EQ(header, "t,x30,wall");
  int n = 0;
  while (std::getline(c, line)) ++n;
  EXPECT_EQ(n, 13);  // t = 0, 0.5, ..., 6
}
