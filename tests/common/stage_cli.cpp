// Every executable answers --version and --help with 0 and rejects an unknown option with
// the documented usage exit code 2.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <string>

static int run(const std::string& cmd) {
  int st = std::system((cmd + " >/dev/null 2>&1").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

TEST(Cli, VersionHelpAndUsageErrors) {
  for (const char* tool : {"motion", "relmotion", "deckflow", "loads", "structcheck"}) {
    std::string exe = std::string(GW_BINARY_DIR) + "/bin/" + tool;
    EXPECT_EQ(run(exe + " --version"), 0) << tool;
    EXPECT_EQ(run(exe + " --help"), 0) << tool;
    EXPECT_EQ(run(exe + " --no-such-option"), 2) << tool;
  }
}
