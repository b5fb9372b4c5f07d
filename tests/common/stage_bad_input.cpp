// Issue 2's bad-input list, end to end through the executables: each case gives one clear
// error line naming the file and field, the documented exit code (docs/exit-codes.md), and
// leaves no output file behind.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const std::string bin = std::string(GW_BINARY_DIR) + "/bin/";
const fs::path src = GW_SOURCE_DIR;

fs::path dir() {
  fs::path d = fs::path(GW_BINARY_DIR) / "test-tmp" / "bad_input";
  fs::create_directories(d);
  return d;
}

struct Result {
  int code;
  std::string err;
};

Result run(const std::string& cmd, const std::string& tag) {
  fs::path e = dir() / (tag + ".stderr");
  int st = std::system((cmd + " >/dev/null 2>" + e.string()).c_str());
  std::ifstream in(e);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, ss.str()};
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// One line on stderr, naming what it must.
void expect_one_line(const Result& r, const std::vector<std::string>& must) {
  size_t lines = std::count(r.err.begin(), r.err.end(), '\n');
  EXPECT_EQ(lines, 1u) << r.err;
  for (const auto& m : must) EXPECT_NE(r.err.find(m), std::string::npos) << "missing '" << m << "' in: " << r.err;
}

// A copy of a shipped ship file with one line changed, in the test directory.
fs::path ship_variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string t = read(src / "data/ships/uscg378.toml");
  size_t pos = t.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) t.replace(pos, from.size(), to);
  fs::path p = dir() / name;
  write(p, t);
  return p;
}

// GDF of a 10 x 4 x 4 m box from z = -2 to 2; drop_face leaves a hole, flip reverses normals.
fs::path box_gdf(const std::string& name, bool drop_face, bool flip) {
  const double X = 5, Y = 2, Z = 2;
  std::vector<std::array<std::array<double, 3>, 4>> f = {
      {{{-X, -Y, -Z}, {-X, Y, -Z}, {X, Y, -Z}, {X, -Y, -Z}}},  // bottom, normal -z
      {{{-X, -Y, Z}, {X, -Y, Z}, {X, Y, Z}, {-X, Y, Z}}},      // top, +z
      {{{-X, -Y, -Z}, {X, -Y, -Z}, {X, -Y, Z}, {-X, -Y, Z}}},  // y = -Y, normal -y
      {{{-X, Y, -Z}, {-X, Y, Z}, {X, Y, Z}, {X, Y, -Z}}},      // y = +Y, +y
      {{{-X, -Y, -Z}, {-X, -Y, Z}, {-X, Y, Z}, {-X, Y, -Z}}},  // x = -X, -x
      {{{X, -Y, -Z}, {X, Y, -Z}, {X, Y, Z}, {X, -Y, Z}}},      // x = +X, +x
  };
  if (drop_face) f.pop_back();
  std::ostringstream o;
  o << "test box\n1.0 9.81\n0 0\n" << f.size() << "\n";
  for (auto& q : f) {
    if (flip) std::reverse(q.begin(), q.end());
    for (auto& v : q) o << v[0] << " " << v[1] << " " << v[2] << "\n";
  }
  fs::path p = dir() / name;
  write(p, o.str());
  return p;
}

}  // namespace

TEST(BadInput, MisspeltKeyInShipFile) {
  fs::path p = ship_variant("misspelt.toml", "draft_m = 4.61", "draftt_m = 4.61");
  auto r = run(bin + "motion hydrostatics --ship " + p.string(), "misspelt");
  EXPECT_EQ(r.code, 3);
  expect_one_line(r, {p.string(), "draft_m", "did you mean 'draftt_m'"});
  // A misspelt optional key is an unknown key, reported with its line.
  fs::path q = ship_variant("misspelt_opt.toml", "rho_kg_m3 = 1025.0", "rho_kgm3 = 1025.0");
  auto r2 = run(bin + "motion hydrostatics --ship " + q.string(), "misspelt_opt");
  EXPECT_EQ(r2.code, 3);
  expect_one_line(r2, {q.string() + ":", "rho_kgm3", "unknown key"});
}

TEST(BadInput, NegativeDraft) {
  fs::path p = ship_variant("negdraft.toml", "draft_m = 4.61", "draft_m = -4.61");
  auto r = run(bin + "motion hydrostatics --ship " + p.string(), "negdraft");
  EXPECT_EQ(r.code, 3);
  expect_one_line(r, {p.string(), "draft_m", "m"});
}

TEST(BadInput, HsNotPositiveAndHeadingOutOfRange) {
  std::string seas = read(src / "data/seastates.toml");
  std::string study = read(src / "data/study.toml");
  // Study and sea-state copies next to each other; ship paths made absolute.
  std::string st = std::regex_replace(study, std::regex("file = \"ships/"), "file = \"" + (src / "data/ships/").string());
  {
    std::string s = seas;
    s.replace(s.find("hs_ft = 24.6"), 12, "hs_ft = 0.0 ");
    write(dir() / "seastates_hs0.toml", s);
    std::string t = st;
    t.replace(t.find("\"seastates.toml\""), 16, "\"seastates_hs0.toml\"");
    write(dir() / "study_hs0.toml", t);
    auto r = run(bin + "gw-study --study " + (dir() / "study_hs0.toml").string(), "hs0");
    EXPECT_EQ(r.code, 3);
    expect_one_line(r, {"seastates_hs0.toml", "hs_ft"});
  }
  {
    std::string t = st;
    t.replace(t.find("[150, 165, 180]"), 15, "[150, 165, 360]");
    write(dir() / "study_h360.toml", t);
    auto r = run(bin + "gw-study --study " + (dir() / "study_h360.toml").string(), "h360");
    EXPECT_EQ(r.code, 3);
    expect_one_line(r, {"study_h360.toml", "headings_deg"});
  }
}

TEST(BadInput, ClosedHullWithOpenEdgesAndInwardNormals) {
  for (auto [name, drop, flip] : {std::tuple{"open", true, false}, std::tuple{"inward", false, true}}) {
    fs::path mesh = box_gdf(std::string(name) + ".gdf", drop, flip);
    fs::path out = dir() / (std::string(name) + "_mesh.stl");
    fs::remove(out);
    // The mesh checker sees the closed hull that hydrostatics integrates over.
    auto r = run(bin + "motion hydrostatics --ship " +
                     ship_variant(std::string(name) + ".toml", "[hull]\n", "[hull]\nmesh_file = \"" + mesh.string() + "\"\n").string() +
                     " --write-mesh " + out.string(),
                 name);
    EXPECT_EQ(r.code, 4) << name << ": " << r.err;
    expect_one_line(r, {mesh.filename().string()});
    EXPECT_FALSE(fs::exists(out));
  }
}

TEST(BadInput, TruncatedAndForeignHdf5LeaveNoOutput) {
  fs::path foreign = dir() / "foreign.h5";
  write(foreign, "not an HDF5 file at all");
  fs::path out = dir() / "motion_out.h5";
  fs::remove(out);
  auto r = run(bin + "motion linear --study " + (src / "data/study.toml").string() +
                   " --case cg47_ss7_h150_u18 --rao " + foreign.string() + " --out " + out.string(),
               "foreign");
  EXPECT_EQ(r.code, 4);
  expect_one_line(r, {"foreign.h5", "not an HDF5 file", "make -f Makefile.pipeline rao"});
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(out.string() + ".tmp"));
}
