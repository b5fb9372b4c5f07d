// scripts/summary.py (the study's final tables, SSC-423 Tables 4-7 next to ours) checked through
// its self-test: synthetic relmotion/loads/structcheck files written with h5py under the
// registry's dataset names, the produced CSV/Markdown tables compared with the values put in,
// the bad-file and bad-study exits, determinism, and the reference transcription's consistency
// (every Table 5 row reaches Table 4's threshold; Table 7's pressures match Table 6's).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include <sys/wait.h>

namespace {
int run(const std::string& cmd) {
  int rc = std::system(cmd.c_str());
  return (rc != -1 && WIFEXITED(rc)) ? WEXITSTATUS(rc) : -1;
}
const std::string script = std::string("/usr/bin/python3 ") + GW_SOURCE_DIR + "/scripts/summary.py";
}  // namespace

TEST(Summary, SelfTestPasses) { EXPECT_EQ(run(script + " --self-test"), 0); }

TEST(Summary, MissingStudyIsBadInput) {
  // docs/exit-codes.md: 3 = bad input; the output directory must not appear.
  std::string out = std::string(GW_BINARY_DIR) + "/test_tmp/summary/no_study_out";
  run("rm -rf '" + out + "'");
  EXPECT_EQ(run(script + " -q --runs " + GW_BINARY_DIR + "/test_tmp/summary/none --study " + GW_BINARY_DIR +
                "/test_tmp/summary/none.toml --out '" + out + "' 2>/dev/null"),
            3);
  EXPECT_NE(run("test -e '" + out + "'"), 0);
}

TEST(Summary, MissingArgumentsIsUsage) { EXPECT_EQ(run(script + " --runs x 2>/dev/null"), 2); }
