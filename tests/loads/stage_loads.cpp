// loads on small synthetic deckflow.h5 / motion.h5 files: integrals against hand sums, the
// §4.1 split end to end, CSV, determinism, and every bad-input case (one error line, exit
// code, no output).
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "gw/h5.h"
#include "gw/loads/loads.h"
#include "gw/motion_file.h"
#include "gw/schema.h"
#include "gw/units.h"
#include "deckflow_fixture.h"

namespace fs = std::filesystem;
using namespace gw;

namespace {
const std::string exe = std::string(GW_BINARY_DIR) + "/bin/loads";

fs::path tmpdir(const std::string& name) {
  fs::path d = fs::path(GW_BINARY_DIR) / "test_tmp" / "loads" / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

struct Run {
  int code;
  std::string out, err;
};
std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
Run run(const std::string& args, const fs::path& dir) {
  const fs::path o = dir / "stdout.txt", e = dir / "stderr.txt";
  int st = std::system((exe + " " + args + " >" + o.string() + " 2>" + e.string()).c_str());
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, slurp(o), slurp(e)};
}
int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

constexpr size_t NT = 2000;    // 0.5 s steps over 1000 s
constexpr double DT = 0.5;
constexpr double P_PEAK = 15.603 * units::atm_ssc423;  // SSC-423 §4.1, at t = T_PEAK
constexpr size_t I_PEAK = 1234;

// Bulwark (starboard, normal -y, 2 panels) and deck (normal +z, 3 panels). 25 wetting
// events; panel 1 of the bulwark carries P_PEAK once.
std::vector<std::string> written(const std::map<std::string, std::map<std::string, hsize_t>>& gs) {
  std::vector<std::string> v = {"/time"};
  for (const auto& [g, m] : gs)
    for (const char* d : {"panel_area", "panel_center", "panel_normal", "pressure"})
      v.push_back("/surfaces/" + g + "/" + d);
  return v;
}

// Schema version 3 stores the panel pressure (f32) and no force (= pressure x area). Older
// versions as deckflow wrote them: version 2 adds the force in f32 (rounded once from the same
// double as the pressure), version 1 both in f64 (the exact doubles); the file is stamped with
// that version. force_offset is added to the stored force of versions 1-2 (a reader that used
// it would see it).
void write_deckflow(const fs::path& p, bool with_deck = true,
                    const std::function<void(h5::Writer&)>& extra = nullptr, int version = 3,
                    double force_offset = 0) {
  std::map<std::string, std::vector<double>> exact;
  h5::Writer w(p, "greenwater.deckflow", Provenance::make("test", "test"));
  std::vector<double> t(NT);
  for (size_t i = 0; i < NT; ++i) t[i] = DT * double(i);
  w.write("/time", t);
  auto group = [&](const std::string& g, std::vector<double> area, std::vector<double> normal, double scale,
                   bool spike) {
    const size_t np = area.size();
    std::vector<double> center(3 * np), pr(NT * np), fo(NT * np);
    for (size_t i = 0; i < np; ++i) {
      center[3 * i] = 60.0 + double(i);
      center[3 * i + 1] = -7.0;
      center[3 * i + 2] = 6.0;
    }
    for (size_t k = 0; k < NT; ++k) {
      // An event every 80 steps, 10 steps long, heights varying 1..3.
      const size_t ph = k % 80;
      const double h = 1.0 + double((k / 80) % 5) * 0.5;
      const double s = ph < 10 ? std::sin(units::pi * double(ph) / 10.0) : 0.0;
      for (size_t i = 0; i < np; ++i) {
        double pv = scale * h * s * s * (1.0 + 0.1 * double(i));
        if (spike && k == I_PEAK && i == 1) pv = P_PEAK;
        pr[k * np + i] = pv;
        fo[k * np + i] = pv * area[i];
      }
    }
    const std::string b = "/surfaces/" + g;
    w.write(b + "/panel_area", area);
    w.write(b + "/panel_center", center.data(), {np, 3});
    w.write(b + "/panel_normal", normal.data(), {np, 3});
    const std::vector<float> pr32(pr.begin(), pr.end());
    w.write(b + "/pressure", pr32.data(), {NT, np}, true);
    exact[b + "/pressure"] = pr;
    for (double& f : fo) f += force_offset;
    exact[b + "/force"] = fo;
  };
  group("bulwark_stbd", {0.5, 0.7}, {0, -1, 0, 0, -1, 0}, 1e5, true);
  if (with_deck) group("deck", {1.0, 2.0, 3.0}, {0, 0, 1, 0, 0, 1, 0, 0, 1}, 1e4, false);
  std::map<std::string, std::map<std::string, hsize_t>> gs = {{"bulwark_stbd", {{"n_panel", 2}}}};
  if (with_deck) gs["deck"] = {{"n_panel", 3}};
  if (extra) extra(w);
  gw::testing::fill_required(w, written(gs), {{"n_time", NT}}, gs);
  w.commit();
  if (version == 3) return;
  hid_t f = H5Fopen(p.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
  ASSERT_GE(f, 0);
  for (const auto& [ds, v] : exact) {
    const bool is_force = ds.size() > 6 && ds.compare(ds.size() - 6, 6, "/force") == 0;
    if (version == 2 && !is_force) continue;  // the f32 pressure as written
    if (!is_force) H5Ldelete(f, ds.c_str(), H5P_DEFAULT);
    const hsize_t dims[2] = {NT, v.size() / NT};
    hid_t sp = H5Screate_simple(2, dims, nullptr);
    hid_t d = H5Dcreate2(f, ds.c_str(), version == 1 ? H5T_IEEE_F64LE : H5T_IEEE_F32LE, sp, H5P_DEFAULT,
                         H5P_DEFAULT, H5P_DEFAULT);
    H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());  // HDF5 rounds to f32
    H5Dclose(d);
    H5Sclose(sp);
  }
  const int64_t ver = version;
  hid_t a = H5Aopen(f, "schema_version", H5P_DEFAULT);
  H5Awrite(a, H5T_NATIVE_INT64, &ver);
  H5Aclose(a);
  H5Fclose(f);
}

// Constant accelerations a_y = 1.25 g, a_z = 0.98 g, no rotation, and a submergence of 4.5 m
// at the deck-edge point nearest the bulwark panels (SSC-423 §4.1's inputs), 18 kn.
void write_motion(const fs::path& p) {
  MotionRecord m;
  m.resize(NT, 2);
  for (size_t i = 0; i < NT; ++i) {
    m.time[i] = DT * double(i);
    m.acceleration[3 * i + 1] = 1.25 * units::g;
    m.acceleration[3 * i + 2] = 0.98 * units::g;
    m.rel_elev[2 * i] = 4.5;   // point 0 near the bulwark
    m.rel_elev[2 * i + 1] = -1.0;
  }
  m.edge_points = {61.0, -7.5, 6.0, 0.0, 8.0, 6.0};
  m.edge_side = {-1, 1};
  m.edge_normal = {0, -1, 0, 1};
  m.speed_ms = units::kn_to_ms(18);
  m.ship = "test";
  m.fill_body_rates();
  gw::write_motion(p, m, Provenance::make("test", "test"));
}
}  // namespace

TEST(LoadsStage, IntegralsStatisticsAndSplit) {
  auto d = tmpdir("ok");
  write_deckflow(d / "deckflow.h5");
  write_motion(d / "motion.h5");
  auto r = run("--deckflow " + (d / "deckflow.h5").string() + " --motion " + (d / "motion.h5").string() +
                   " --out " + (d / "loads.h5").string() + " --csv " + (d / "loads.csv").string() +
                   " --report-units -q",
               d);
  ASSERT_EQ(r.code, 0) << r.err;
  h5::Reader in(d / "loads.h5", "greenwater.loads");
  h5::Reader df(d / "deckflow.h5", "greenwater.deckflow");
  for (const std::string g : {"bulwark_stbd", "deck"}) {
    const std::string b = "/surfaces/" + g;
    auto pr = df.read_f32_or_f64(b + "/pressure"), n = df.read_f64(b + "/panel_normal"),
         area = df.read_f64(b + "/panel_area");
    EXPECT_FALSE(df.has(b + "/force"));  // version 3: the force is pressure x area
    const size_t np = df.dims(b + "/panel_area")[0];
    auto fn = in.read_f64(b + "/normal_force"), fv = in.read_f64(b + "/force_vector"),
         pm = in.read_f64(b + "/max_pressure");
    for (size_t k = 0; k < NT; k += 7) {
      double s = 0, sz = 0, sy = 0, mx = 0;
      for (size_t i = 0; i < np; ++i) {
        const double f = pr[k * np + i] * area[i];
        s += f;
        sy -= f * n[3 * i + 1];
        sz -= f * n[3 * i + 2];
        mx = std::max(mx, pr[k * np + i]);
      }
      EXPECT_NEAR(fn[k], s, 1e-9 * std::abs(s) + 1e-12);
      EXPECT_NEAR(fv[3 * k + 1], sy, 1e-9 * std::abs(s) + 1e-12);
      EXPECT_NEAR(fv[3 * k + 2], sz, 1e-9 * std::abs(s) + 1e-12);
      EXPECT_EQ(pm[k], mx);
    }
    // 25 events (+ the isolated spike on the bulwark); >= 20 peaks, so fitted.
    EXPECT_EQ(in.read_i32(b + "/stats/normal_force/count")[0], g == "deck" ? 25 : 26);
    EXPECT_EQ(in.read_i32(b + "/stats/max_pressure/count")[0], g == "deck" ? 25 : 26);
    EXPECT_TRUE(in.has(b + "/stats/max_pressure/mpm_3h"));
    if (g == "deck") {
      // The deck force vector points down (Table 5 prints deck forces negative).
      EXPECT_LT(*std::min_element(fv.begin(), fv.end()), 0.0);
    }
  }
  const std::string a = "/surfaces/bulwark_stbd/at_max_pressure/";
  EXPECT_EQ(in.read_scalar(a + "time"), DT * double(I_PEAK));
  EXPECT_EQ(in.read_i32(a + "panel")[0], 1);
  EXPECT_EQ(in.read_scalar(a + "submergence"), 4.5);
  const double atm = units::atm_ssc423;
  // SSC-423 §4.1 from the files: 0.45 + 0.71 + 14.443 atm, 53.35 m/s, 5.76.
  EXPECT_NEAR(in.read_scalar(a + "hydrostatic") / atm, 0.45, 0.005);
  EXPECT_NEAR(in.read_scalar(a + "inertial") / atm, 0.71, 0.005);
  EXPECT_NEAR(in.read_scalar(a + "hydrodynamic") / atm, 14.443, 0.0005);
  EXPECT_NEAR(in.read_scalar(a + "v_dyn"), 53.35, 0.005);
  EXPECT_NEAR(in.read_scalar(a + "v_dyn_over_v_ship"), 5.76, 0.005);
  // Report-units table and CSV.
  EXPECT_NE(r.out.find("15.603"), std::string::npos) << r.out;
  std::ifstream csv(d / "loads.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,deck_normal_force_N,deck_max_pressure_Pa,bulwark_stbd_normal_force_N,"
                    "bulwark_stbd_max_pressure_Pa");
  EXPECT_EQ(lines(slurp(d / "loads.csv")), int(NT) + 1);

  // Same inputs: identical statistics (fixed bootstrap seed).
  auto r2 = run("--deckflow " + (d / "deckflow.h5").string() + " --out " + (d / "loads2.h5").string() + " -q", d);
  ASSERT_EQ(r2.code, 0) << r2.err;
  h5::Reader in2(d / "loads2.h5", "greenwater.loads");
  const std::string ci = "/surfaces/bulwark_stbd/stats/max_pressure/mpm_3h_ci";
  EXPECT_EQ(in.read_f64(ci), in2.read_f64(ci));
  EXPECT_FALSE(in2.has(a + "hydrostatic"));  // no motion file: no split
}

TEST(LoadsStage, BadInput) {
  auto d = tmpdir("bad");
  std::ofstream(d / "corrupt.h5") << "not hdf5 at all";
  write_motion(d / "motion.h5");  // a valid file of the wrong schema
  {
    // Pressure with the wrong number of panels.
    h5::Writer w(d / "dims.h5", "greenwater.deckflow", Provenance::make("test", "test"));
    std::vector<double> t = {0, 1}, a = {1, 1}, c(6, 0.0);
    std::vector<float> p(6, 0.0f);
    w.write("/time", t);
    w.write("/surfaces/deck/panel_area", a);
    w.write("/surfaces/deck/panel_center", c.data(), {2, 3});
    w.write("/surfaces/deck/panel_normal", c.data(), {2, 3});
    w.write("/surfaces/deck/pressure", p.data(), {2, 3});
    gw::testing::fill_required(w, written({{"deck", {}}}), {{"n_time", 2}}, {{"deck", {{"n_panel", 2}}}});
    w.commit();
  }
  {
    h5::Writer w(d / "nan.h5", "greenwater.deckflow", Provenance::make("test", "test"));
    std::vector<double> t = {0, 1}, a = {1}, c = {0, 0, 1};
    std::vector<float> p = {0, NAN};
    w.write("/time", t);
    w.write("/surfaces/deck/panel_area", a);
    w.write("/surfaces/deck/panel_center", c.data(), {1, 3});
    w.write("/surfaces/deck/panel_normal", c.data(), {1, 3});
    w.write("/surfaces/deck/pressure", p.data(), {2, 1});
    gw::testing::fill_required(w, written({{"deck", {}}}), {{"n_time", 2}}, {{"deck", {{"n_panel", 1}}}});
    w.commit();
  }
  write_deckflow(d / "good.h5", false);
  write_deckflow(d / "future.h5", false, nullptr, 4);  // a version this build does not know
  {
    auto n = fs::file_size(d / "good.h5");
    std::ifstream in(d / "good.h5", std::ios::binary);
    std::string buf(n / 3, '\0');
    in.read(buf.data(), std::streamsize(buf.size()));
    std::ofstream(d / "truncated.h5", std::ios::binary) << buf;
  }
  struct {
    std::string args;
    int code;
    const char* message;
  } cases[] = {
      {"--deckflow " + (d / "corrupt.h5").string(), 4, "not an HDF5 file"},
      {"--deckflow " + (d / "motion.h5").string(), 4, "greenwater.motion"},
      {"--deckflow " + (d / "dims.h5").string(), 4, "/surfaces/deck/pressure"},
      {"--deckflow " + (d / "nan.h5").string(), 4, "non-finite"},
      {"--deckflow " + (d / "truncated.h5").string(), 4, "truncated.h5"},
      {"--deckflow " + (d / "missing.h5").string(), 4, "no such file"},
      {"--deckflow " + (d / "future.h5").string(), 4, "version 4, this build reads version 1..3"},
      {"--deckflow " + (d / "good.h5").string() + " --motion " + (d / "corrupt.h5").string(), 4, "corrupt.h5"},
      {"--deckflow " + (d / "good.h5").string() + " --atm imperial", 3, "--atm"},
  };
  for (const auto& c : cases) {
    auto r = run(c.args + " --out " + (d / "loads.h5").string() + " --csv " + (d / "l.csv").string(), d);
    EXPECT_EQ(r.code, c.code) << c.args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find("loads: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    for (const char* f : {"loads.h5", "loads.h5.tmp", "l.csv", "l.csv.tmp"}) EXPECT_FALSE(fs::exists(d / f)) << f;
  }
}

TEST(LoadsStage, ReadsSchemaVersions1To3) {
  // deckflow.h5 of the same run in versions 1 (panel series f64, with force), 2 (f32, with
  // force) and 3 (f32 pressure, no force). loads takes the force as pressure x area in all of
  // them: versions 2 and 3 give identical loads.h5 datasets, version 1 differs only by the f32
  // rounding of the pressure (2^-24 relative each). The stored force of versions 1-2 is offset
  // by 1 kN per panel here, so a reader that summed it instead would fail.
  auto d = tmpdir("versions");
  write_deckflow(d / "v1.h5", true, nullptr, 1, 1e3);
  write_deckflow(d / "v2.h5", true, nullptr, 2, 1e3);
  write_deckflow(d / "v3.h5", true, nullptr, 3);
  {
    h5::Reader v1(d / "v1.h5", "greenwater.deckflow", 1);
    EXPECT_EQ(v1.version(), 1);
    gw::h5::Handle h(H5Dopen2(v1.file(), "/surfaces/deck/force", H5P_DEFAULT), H5Dclose);
    gw::h5::Handle ty(H5Dget_type(h.get()), H5Tclose);
    EXPECT_EQ(H5Tget_size(ty.get()), 8u);  // the fixture really wrote an f64 series
    h5::Reader v2(d / "v2.h5", "greenwater.deckflow", 1);
    EXPECT_EQ(v2.version(), 2);
    EXPECT_TRUE(v2.has("/surfaces/bulwark_stbd/force"));
  }
  for (const char* v : {"v1", "v2", "v3"}) {
    auto r = run(std::string("--deckflow ") + (d / (std::string(v) + ".h5")).string() + " -q --out " +
                     (d / (std::string("loads_") + v + ".h5")).string(),
                 d);
    ASSERT_EQ(r.code, 0) << v << ": " << r.err;
  }
  h5::Reader a(d / "loads_v1.h5", "greenwater.loads"), b(d / "loads_v2.h5", "greenwater.loads"),
      c(d / "loads_v3.h5", "greenwater.loads");
  for (const std::string g : {"bulwark_stbd", "deck"}) {
    const std::string s = "/surfaces/" + g;
    for (const char* ds : {"/normal_force", "/force_vector", "/max_pressure", "/stats/normal_force/peaks",
                           "/stats/normal_force/mpm_3h_ci", "/stats/max_pressure/peaks", "/stats/max_pressure/mpm_3h_ci"})
      EXPECT_EQ(b.read_f64(s + ds), c.read_f64(s + ds)) << s + ds;
    EXPECT_EQ(b.read_i32(s + "/max_pressure_panel"), c.read_i32(s + "/max_pressure_panel")) << s;
    const auto fa = a.read_f64(s + "/normal_force"), fc = c.read_f64(s + "/normal_force");
    const auto pa = a.read_f64(s + "/max_pressure"), pc = c.read_f64(s + "/max_pressure");
    ASSERT_EQ(fa.size(), NT);
    ASSERT_EQ(fc.size(), NT);
    double fmax = 0;
    for (size_t k = 0; k < NT; ++k) {
      fmax = std::max(fmax, fa[k]);
      // A sum of non-negative terms each rounded to f32: relative error <= 2^-24 (+ sum round-off).
      EXPECT_NEAR(fc[k], fa[k], 1e-7 * fa[k] + 1e-12) << g << " " << k;
      EXPECT_NEAR(pc[k], pa[k], 0x1p-24 * pa[k]) << g << " " << k;
    }
    EXPECT_GT(fmax, 0.0);
    EXPECT_EQ(a.read_i32(s + "/stats/max_pressure/count"), c.read_i32(s + "/stats/max_pressure/count"));
  }
  // The spike, an integer number of Pa below 2^24, is exact in f32.
  EXPECT_EQ(a.read_f64("/surfaces/bulwark_stbd/max_pressure")[I_PEAK], P_PEAK);
  EXPECT_EQ(c.read_f64("/surfaces/bulwark_stbd/max_pressure")[I_PEAK], P_PEAK);
}

TEST(LoadsStage, SplitFromDeckflowCopies) {
  // deckflow copies the deck-edge relative elevation and the body kinematics from motion.h5;
  // loads uses them when no --motion is given.
  const auto& sch = schema::find("greenwater.deckflow");
  for (const char* ds : {"/deck_edge/points", "/deck_edge/relative_elevation", "/body/euler", "/body/acceleration",
                         "/body/omega", "/body/alpha"})
    if (!schema::match(sch, ds)) GTEST_SKIP() << "deckflow schema has no " << ds << " yet";
  auto d = tmpdir("copies");
  write_deckflow(d / "deckflow.h5", true, [](h5::Writer& w) {
    std::vector<double> pts = {61.0, -7.5, 6.0, 0.0, 8.0, 6.0}, rel(2 * NT), z(3 * NT, 0.0), acc(3 * NT, 0.0);
    for (size_t i = 0; i < NT; ++i) {
      rel[2 * i] = 4.5;
      rel[2 * i + 1] = -1.0;
      acc[3 * i + 1] = 1.25 * units::g;
      acc[3 * i + 2] = 0.98 * units::g;
    }
    w.write("/deck_edge/points", pts.data(), {2, 3});
    w.write("/deck_edge/relative_elevation", rel.data(), {NT, 2});
    w.write("/body/euler", z.data(), {NT, 3});
    w.write("/body/acceleration", acc.data(), {NT, 3});
    w.write("/body/omega", z.data(), {NT, 3});
    w.write("/body/alpha", z.data(), {NT, 3});
  });
  auto r = run("--deckflow " + (d / "deckflow.h5").string() + " --speed-kn 18 -q --out " + (d / "loads.h5").string(),
               d);
  ASSERT_EQ(r.code, 0) << r.err;
  h5::Reader in(d / "loads.h5", "greenwater.loads");
  const std::string a = "/surfaces/bulwark_stbd/at_max_pressure/";
  const double atm = units::atm_ssc423;
  // SSC-423 §4.1: 14.443 atm hydrodynamic, 53.35 m/s, 5.76.
  EXPECT_NEAR(in.read_scalar(a + "hydrodynamic") / atm, 14.443, 0.0005);
  EXPECT_NEAR(in.read_scalar(a + "v_dyn"), 53.35, 0.005);
  EXPECT_NEAR(in.read_scalar(a + "v_dyn_over_v_ship"), 5.76, 0.005);
}
