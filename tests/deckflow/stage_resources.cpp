// Resources (issue 12): a deck-flow run whose output or memory would exceed the stated limit is
// refused up front with the estimate (exit 3, one line naming the option, no output file); the
// estimate of the output is an upper bound of the file written (docs/deckflow.md).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "gw/deckflow/deck.h"
#include "gw/deckflow/output.h"
#include "gw/errors.h"
#include "helpers.h"
#include "motion_fixture.h"

using namespace gw::deckflow;
namespace fs = std::filesystem;

namespace {
struct Cli {
  int code;
  std::string err;
};
Cli deckflow(const std::string& args, const std::string& tag) {
  const fs::path err = dftest::tmp_dir() / (tag + ".err");
  const int st = std::system((std::string(GW_BINARY_DIR) + "/bin/deckflow -q " + args + " 2>" + err.string()).c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, dftest::read_text(err)};
}
bool has(const std::string& s, const std::string& p) { return s.find(p) != std::string::npos; }
}  // namespace

TEST(Resources, TinyOutputLimitRefusesUpFront) {
  const fs::path out = dftest::tmp_dir() / "res_out.h5";
  fs::remove(out);
  auto r = deckflow("scenario " + dftest::validation("stoker").string() + " --out " + out.string() +
                        " --max-output-gb 1e-6",
                    "res_out");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(has(r.err, "max-output-gb")) << r.err;
  EXPECT_TRUE(has(r.err, "would write about")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}

TEST(Resources, TinyMemoryLimitRefusesUpFront) {
  const fs::path out = dftest::tmp_dir() / "res_mem.h5";
  fs::remove(out);
  auto r = deckflow("scenario " + dftest::validation("stoker").string() + " --out " + out.string() +
                        " --max-memory-gb 1e-6",
                    "res_mem");
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_TRUE(has(r.err, "max-memory-gb")) << r.err;
  EXPECT_TRUE(has(r.err, "needs about")) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// A ship deck run: refused before its first time step with the limit given, and otherwise
// written to a file no larger than the estimate.
TEST(Resources, DeckRunRefusedOrWithinTheEstimate) {
  const gw::DeckModel deck = dftest::test_deck();
  const fs::path motion = dftest::write_motion("motion_res.h5", deck, 8.0);
  const fs::path out = dftest::tmp_dir() / "deckflow_res.h5";
  fs::remove(out);
  DeckRunOptions o;
  o.grid.target_cells = 600;
  o.grid.ship_file = "test_deck";
  o.params.h_min = 1e-4;
  o.out = out;
  o.max_output_gb = 1e-5;  // 10 kB
  try {
    run_deck(deck, motion, o, gw::Provenance::make("deckflow", "test"));
    ADD_FAILURE() << "no error";
  } catch (const gw::BadInput& e) {
    EXPECT_TRUE(has(e.what(), "max-output-gb")) << e.what();
    EXPECT_TRUE(has(e.what(), "81 times")) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
  o.max_output_gb = 0;
  run_deck(deck, motion, o, gw::Provenance::make("deckflow", "test"));
  ASSERT_TRUE(fs::exists(out));
  const MotionInput mi = read_motion(motion);
  const Domain d = build_deck_domain(deck, mi, o.grid);
  const RunSize rs = estimate_run(d, mi.n_time(), 5, mi.n_point());
  const double file = double(fs::file_size(out));
  std::printf("file %.0f bytes, estimate %.0f bytes (output), %.0f bytes (memory): %s\n", file, rs.output_bytes,
              rs.memory_bytes, rs.detail.c_str());
  EXPECT_LE(file, rs.output_bytes) << rs.detail;
  EXPECT_GT(file, 0.05 * rs.output_bytes) << rs.detail;  // a bound, not a wild one
}
