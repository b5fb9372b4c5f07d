// `motion hydrostatics` end to end: exit codes and one-line errors for bad ship files and
// broken meshes, and no output file left behind on failure (docs/exit-codes.md: 3 bad input,
// 4 bad file).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {
struct Result {
  int code;
  std::string err;
};
Result run(const std::string& args) {
  const fs::path dir = fs::path(GW_BINARY_DIR) / "test_tmp" / "hull";
  fs::create_directories(dir);
  const fs::path err = dir / "stderr.txt";
  const std::string cmd = std::string(GW_BINARY_DIR) + "/bin/motion hydrostatics " + args + " >/dev/null 2>" + err.string();
  int st = std::system(cmd.c_str());
  std::ifstream i(err);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, std::string(std::istreambuf_iterator<char>(i), {})};
}
fs::path tmp(const std::string& n) { return fs::path(GW_BINARY_DIR) / "test_tmp" / "hull" / n; }
std::string ship(const std::string& n) { return (fs::path(GW_SOURCE_DIR) / "data/ships" / (n + ".toml")).string(); }
void write_edit(const std::string& from, const std::string& a, const std::string& b, const fs::path& to) {
  std::ifstream i(ship(from));
  std::string t(std::istreambuf_iterator<char>(i), {});
  auto k = t.find(a);
  ASSERT_NE(k, std::string::npos);
  t.replace(k, a.size(), b);
  std::ofstream(to) << t;
}
}  // namespace

TEST(HullCli, GoodShipWritesMesh) {
  fs::remove(tmp("cli_hull.gdf"));
  Result r = run("--ship " + ship("uscg378") + " --write-mesh " + tmp("cli_hull.gdf").string() + " --wetted");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(tmp("cli_hull.gdf")));
  EXPECT_FALSE(fs::exists(tmp("cli_hull.gdf.tmp")));
}

TEST(HullCli, BadInputExitCodes) {
  // misspelt key -> 3, one line naming file, line and key
  write_edit("uscg378", "camber_m = 0.26", "camber_m = 0.26\ncamberr_m = 0.3", tmp("cli_misspelt.toml"));
  fs::remove(tmp("cli_out.gdf"));
  Result r = run("--ship " + tmp("cli_misspelt.toml").string() + " --write-mesh " + tmp("cli_out.gdf").string());
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("cli_misspelt.toml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("camberr_m"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(tmp("cli_out.gdf")));
  // negative draft -> 3
  write_edit("uscg378", "draft_m = 4.61", "draft_m = -1.0", tmp("cli_negdraft.toml"));
  r = run("--ship " + tmp("cli_negdraft.toml").string());
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.err.find("table1.draft_m"), std::string::npos) << r.err;
  // user hull with open edges -> 4
  std::ofstream(tmp("cli_open.gdf")) << "open\n1 9.81\n0 0\n1\n0 0 0  1 0 0  1 1 -1  0 1 -1\n";
  write_edit("uscg378", "sheer_start_x_m = 0.0", "sheer_start_x_m = 0.0\nmesh_file = \"cli_open.gdf\"", tmp("cli_user.toml"));
  r = run("--ship " + tmp("cli_user.toml").string());
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("cli_open.gdf"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("open edge"), std::string::npos) << r.err;
  // truncated user hull -> 4
  std::ofstream(tmp("cli_open.gdf")) << "cut\n1 9.81\n0 0\n10\n0 0 0  1 0 0\n";
  r = run("--ship " + tmp("cli_user.toml").string());
  EXPECT_EQ(r.code, 4);
  EXPECT_NE(r.err.find("truncated"), std::string::npos) << r.err;
}
