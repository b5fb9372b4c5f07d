// relmotion end to end: motion files written here (gw::h5::Writer, schema greenwater.motion)
// from prescribed relative elevations with known event counts; and every bad-input case
// (missing dataset, wrong schema, truncated or foreign file) -> BadFile exit code, no output.
#include <gtest/gtest.h>

#include <hdf5.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include <spdlog/spdlog.h>

#include "gw/errors.h"
#include "gw/h5.h"
#include "gw/motion_file.h"
#include "gw/relmotion.h"

namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  const fs::path d = fs::path(GW_BINARY_DIR) / "test-scratch" / "relmotion";
  fs::create_directories(d);
  return d / name;
}

struct Spec {
  size_t nt = 10589;
  double dt = 0.17;
  size_t np = 3;
  std::function<double(size_t, double)> r;
  size_t rel_rows = 0;  // 0 -> nt (set to nt - 1 to make a dims mismatch)
  bool nan = false;
};

// Pulse at point j: 2 s wide, 0.4 m above the edge, centred on the given times.
double pulses(double t, const std::vector<double>& centres) {
  for (double c : centres)
    if (std::abs(t - c) < 1.0) return 0.4;
  return -1.0;
}

void write_motion(const fs::path& path, const Spec& s) {
  gw::Provenance prov = gw::Provenance::make("test", "stage_relmotion");
  gw::h5::Writer w(path, "greenwater.motion", prov);
  std::vector<double> t(s.nt), zeros3(s.nt * 3, 0.0);
  for (size_t i = 0; i < s.nt; ++i) t[i] = i * s.dt;
  w.write("/time", t);
  for (const char* d : {"/body/position", "/body/velocity", "/body/acceleration", "/body/euler", "/body/euler_rate",
                        "/body/euler_accel", "/body/omega", "/body/alpha"})
    w.write(d, zeros3.data(), {s.nt, 3});
  std::vector<double> pts, nrm;
  std::vector<int32_t> side;
  for (size_t j = 0; j < s.np; ++j) {
    pts.insert(pts.end(), {40.0 + j, 5.0, 6.0});
    nrm.insert(nrm.end(), {0.0, 1.0});
    side.push_back(1);
  }
  w.write("/deck_edge/points", pts.data(), {s.np, 3});
  w.write("/deck_edge/side", side);
  w.write("/deck_edge/normal", nrm.data(), {s.np, 2});
  const size_t rows = s.rel_rows ? s.rel_rows : s.nt;
  std::vector<double> rel(rows * s.np);
  for (size_t i = 0; i < rows; ++i)
    for (size_t j = 0; j < s.np; ++j) rel[i * s.np + j] = s.r(j, t[i]);
  if (s.nan) rel[rows / 2] = std::nan("");
  w.write("/deck_edge/relative_elevation", rel.data(), {rows, s.np}, true);
  std::vector<double> vel(s.nt * s.np * 3, 0.0);
  w.write("/deck_edge/water_velocity", vel.data(), {s.nt, s.np, 3});
  w.attr("/", "ship", std::string("testship"));
  w.attr("/", "speed_ms", 7.0);
  w.attr("/", "heading_rad", 3.0);
  w.attr("/", "g", 9.81);
  w.attr("/", "rho", 1025.0);
  w.commit();
}

// Point 0: 12 pulses (every 150 s from 60 s); point 1: 6 of them 0.5 s later (overlapping);
// point 2: 3 pulses at 1700-odd s apart from the others. Events 12 + 6 + 3 = 21; incidents
// 12 + 3 = 15, i.e. 15.0 per 30 min (duration 1799.96 s).
Spec known() {
  Spec s;
  s.r = [](size_t j, double t) {
    std::vector<double> c;
    if (j == 0)
      for (int k = 0; k < 12; ++k) c.push_back(60 + 150 * k);
    if (j == 1)
      for (int k = 0; k < 6; ++k) c.push_back(60.5 + 150 * k);
    if (j == 2)
      for (int k = 0; k < 3; ++k) c.push_back(1000 + 150 * k + 75);
    return pulses(t, c);
  };
  return s;
}

int run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), {"relmotion", "-q"});
  // gw::setup_logging registers the tool's logger once per process; main() runs once, the
  // tests run it many times.
  spdlog::drop("relmotion");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return gw::relmotion::main_entry(static_cast<int>(argv.size()), argv.data());
}
}  // namespace

TEST(Relmotion, KnownCountsEndToEnd) {
  const fs::path m = scratch("known.motion.h5"), o = scratch("known.relmotion.h5"), c = scratch("known.csv");
  write_motion(m, known());
  fs::remove(o);
  fs::remove(c);
  ASSERT_EQ(run_cli({"--motion", m.string(), "--out", o.string(), "--csv", c.string()}), 0);
  gw::h5::Reader r(o, "greenwater.relmotion");
  const auto n_inc = r.read_i32("/summary/incident_count");
  ASSERT_EQ(n_inc.size(), 1u);
  EXPECT_EQ(n_inc[0], 15);
  EXPECT_EQ(r.read_i32("/summary/event_count")[0], 21);
  EXPECT_NEAR(r.read_scalar("/summary/incident_rate_per_30min"), 15 * 1800.0 / (10588 * 0.17), 1e-9);
  EXPECT_EQ(r.read_u8("/summary/selected")[0], 1);
  EXPECT_EQ(r.read_scalar("/summary/threshold_per_30min"), 10.0);
  EXPECT_EQ(r.read_i32("/points/event_count"), (std::vector<int32_t>{12, 6, 3}));
  EXPECT_NEAR(r.read_scalar("/summary/max_exceedance"), 0.4, 1e-12);
  const auto np = r.read_i32("/incidents/n_points");
  int two = 0;
  for (int v : np) two += v == 2;
  EXPECT_EQ(two, 6);
  EXPECT_EQ(r.attr_string("/", "ship"), "testship");
  EXPECT_EQ(r.attr_f64("/", "hysteresis_m"), 0.1);
  // Each event lasts the pulse's 2 s (to within the sampling: a crossing is within one step).
  const auto s = r.read_f64("/events/start_time"), e = r.read_f64("/events/end_time");
  for (size_t k = 0; k < s.size(); ++k) EXPECT_NEAR(e[k] - s[k], 2.0, 0.34);
  // The CSV has one row per point and the incident row.
  std::ifstream f(c);
  std::string line;
  int lines = 0;
  while (std::getline(f, line)) ++lines;
  EXPECT_EQ(lines, 1 + 3 + 1);

  // Below the threshold: still exit 0, the flag says no.
  ASSERT_EQ(run_cli({"--motion", m.string(), "--out", o.string(), "--threshold-per-30min", "16"}), 0);
  EXPECT_EQ(gw::h5::Reader(o, "greenwater.relmotion").read_u8("/summary/selected")[0], 0);
}

// Version 1 (before /controls/rudder_angle and the motion_model attribute): the schema says
// readers accept it, so relmotion and read_motion (deckflow's reader) must.
TEST(Relmotion, ReadsMotionVersion1) {
  const fs::path m = scratch("v1.motion.h5"), o = scratch("v1.relmotion.h5");
  write_motion(m, known());
  {
    hid_t f = H5Fopen(m.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    hid_t a = H5Aopen(f, "schema_version", H5P_DEFAULT);
    ASSERT_GE(a, 0);
    const int64_t v = 1;
    ASSERT_GE(H5Awrite(a, H5T_NATIVE_INT64, &v), 0);
    H5Aclose(a);
    H5Fclose(f);
  }
  ASSERT_EQ(gw::h5::Reader(m, "greenwater.motion", 1).version(), 1);
  fs::remove(o);
  ASSERT_EQ(run_cli({"--motion", m.string(), "--out", o.string()}), 0);
  EXPECT_EQ(gw::h5::Reader(o, "greenwater.relmotion").read_i32("/summary/incident_count")[0], 15);
  const gw::MotionRecord rec = gw::read_motion(m);
  EXPECT_EQ(rec.n_time(), 10589u);
  EXPECT_TRUE(rec.rudder.empty());
}

TEST(Relmotion, NoEventsGivesEmptyTables) {
  Spec s = known();
  s.nt = 2000;
  s.r = [](size_t, double t) { return -1.0 + 0.2 * std::sin(t); };
  const fs::path m = scratch("dry.motion.h5"), o = scratch("dry.relmotion.h5");
  write_motion(m, s);
  ASSERT_EQ(run_cli({"--motion", m.string(), "--out", o.string()}), 0);
  gw::h5::Reader r(o, "greenwater.relmotion");
  EXPECT_EQ(r.read_i32("/summary/incident_count")[0], 0);
  EXPECT_TRUE(r.read_f64("/events/start_time").empty());
  EXPECT_EQ(r.read_u8("/summary/selected")[0], 0);
  EXPECT_NEAR(r.read_scalar("/summary/max_exceedance"), -0.8, 1e-3);
}

namespace {
void set_string_attr(hid_t obj, const char* name, const std::string& v) {
  if (H5Aexists(obj, name) > 0) H5Adelete(obj, name);
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, v.size());
  hid_t space = H5Screate(H5S_SCALAR);
  hid_t a = H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  H5Awrite(a, type, v.data());
  H5Aclose(a);
  H5Sclose(space);
  H5Tclose(type);
}

// Runs relmotion on a bad file: BadFile exit code, and neither output nor its .tmp exists.
void expect_bad_file(const fs::path& m, const std::string& what) {
  const fs::path o = scratch("bad.relmotion.h5"), c = scratch("bad.csv");
  fs::remove(o);
  fs::remove(c);
  testing::internal::CaptureStderr();
  const int rc = run_cli({"--motion", m.string(), "--out", o.string(), "--csv", c.string()});
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(rc, static_cast<int>(gw::Exit::bad_file)) << what << ": " << err;
  EXPECT_NE(err.find(m.string()), std::string::npos) << err;
  EXPECT_NE(err.find(what), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(o));
  EXPECT_FALSE(fs::exists(o.string() + ".tmp"));
  EXPECT_FALSE(fs::exists(c));
  EXPECT_FALSE(fs::exists(c.string() + ".tmp"));
}
}  // namespace

TEST(Relmotion, BadFiles) {
  const fs::path good = scratch("good.motion.h5");
  Spec s = known();
  s.nt = 1000;
  write_motion(good, s);

  // Missing dataset.
  const fs::path missing = scratch("missing.motion.h5");
  fs::copy_file(good, missing, fs::copy_options::overwrite_existing);
  {
    hid_t f = H5Fopen(missing.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Ldelete(f, "/deck_edge/relative_elevation", H5P_DEFAULT);
    H5Fclose(f);
  }
  expect_bad_file(missing, "missing dataset /deck_edge/relative_elevation");

  // Wrong schema.
  const fs::path wrong = scratch("wrong.motion.h5");
  fs::copy_file(good, wrong, fs::copy_options::overwrite_existing);
  {
    hid_t f = H5Fopen(wrong.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    set_string_attr(f, "schema", "greenwater.hydro");
    H5Fclose(f);
  }
  expect_bad_file(wrong, "expected 'greenwater.motion'");

  // Truncated.
  const fs::path trunc = scratch("truncated.motion.h5");
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream out(trunc, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size() / 2));
  }
  expect_bad_file(trunc, trunc.string());

  // Not HDF5 at all, and absent.
  const fs::path text = scratch("text.motion.h5");
  std::ofstream(text) << "time,relative_elevation\n0,1\n";
  expect_bad_file(text, "not an HDF5 file");
  expect_bad_file(scratch("absent.motion.h5"), "no such file");

  // Inconsistent dims and non-finite values.
  Spec d = s;
  d.rel_rows = s.nt - 1;
  const fs::path dims = scratch("dims.motion.h5");
  write_motion(dims, d);
  expect_bad_file(dims, "/deck_edge/relative_elevation has 999 rows");
  Spec n = s;
  n.nan = true;
  const fs::path nanf = scratch("nan.motion.h5");
  write_motion(nanf, n);
  expect_bad_file(nanf, "is not finite");
}

TEST(Relmotion, UsageErrors) {
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_cli({"--out", scratch("x.h5").string()}), static_cast<int>(gw::Exit::usage));
  EXPECT_EQ(run_cli({"--motion", "a.h5", "--out", "b.h5", "--hysteresis-m", "-1"}),
            static_cast<int>(gw::Exit::bad_input));
  testing::internal::GetCapturedStderr();
}

TEST(Relmotion, CasesListing) {
  testing::internal::CaptureStdout();
  ASSERT_EQ(run_cli({"cases", "--study", (fs::path(GW_SOURCE_DIR) / "data" / "study.toml").string()}), 0);
  const std::string out = testing::internal::GetCapturedStdout();
  int lines = 0;
  for (char ch : out) lines += ch == '\n';
  EXPECT_EQ(lines, 1 + 54);
  EXPECT_NE(out.find("cg47_ss7_h150_u18\tcg47\t"), std::string::npos);
}

// `relmotion table`: our counts next to SSC-423 Table 4, per case of the study.
TEST(Relmotion, TableAgainstTable4) {
  const fs::path m = scratch("known.motion.h5");
  write_motion(m, known());
  const fs::path dir = scratch("table");
  fs::remove_all(dir);
  fs::create_directories(dir / "cg47_ss7_h150_u18");
  ASSERT_EQ(run_cli({"--motion", m.string(), "--out", (dir / "cg47_ss7_h150_u18" / "relmotion.h5").string()}), 0);
  const fs::path csv = dir / "table4.csv";
  ASSERT_EQ(run_cli({"table", "--study", (fs::path(GW_SOURCE_DIR) / "data" / "study.toml").string(), "--pattern",
                     (dir / "{case}" / "relmotion.h5").string(), "--out", csv.string()}),
            0);
  std::ifstream f(csv);
  std::string line, hit;
  int rows = 0;
  while (std::getline(f, line)) {
    ++rows;
    if (line.rfind("cg47_ss7_h150_u18,", 0) == 0) hit = line;
    if (line.rfind("cg47_ss7_h150_u10,", 0) == 0) {
      EXPECT_EQ(line, "cg47_ss7_h150_u10,cg47,7,150,10,,,,,,15,1");  // not run here; Table 4: 15
    }
  }
  EXPECT_EQ(rows, 1 + 54);
  // 15 incidents from the prescribed file; SSC-423 Table 4 has 44 for this case.
  EXPECT_EQ(hit.rfind("cg47_ss7_h150_u18,cg47,7,150,18,15,15.000", 0), 0u) << hit;
  EXPECT_NE(hit.find(",44,1"), std::string::npos) << hit;
  // A pattern without {case} is a usage error of the option value.
  testing::internal::CaptureStderr();
  EXPECT_EQ(run_cli({"table", "--study", (fs::path(GW_SOURCE_DIR) / "data" / "study.toml").string(), "--pattern",
                     "x.h5"}),
            static_cast<int>(gw::Exit::bad_input));
  testing::internal::GetCapturedStderr();
}
