// Mesh I/O round trips (GDF, STL ASCII and binary) and broken-mesh detection.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "gw/errors.h"
#include "gw/hull.h"
#include "gw/hydrostatics.h"
#include "gw/mesh_io.h"
#include "gw/ship.h"
#include "test_meshes.h"

using namespace gw;
using namespace gw::testing;
namespace fs = std::filesystem;

namespace {
fs::path tmpdir() {
  fs::path d = fs::path(GW_BINARY_DIR) / "test_tmp" / "hull";
  fs::create_directories(d);
  return d;
}
void write_text(const fs::path& p, const std::string& s) {
  std::ofstream o(p, std::ios::binary);
  o << s;
}
std::string read_text(const fs::path& p) {
  std::ifstream i(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(i), {});
}
// Runs f, expects a BadFile whose message contains every needle.
template <class F>
void expect_bad_file(F&& f, std::initializer_list<const char*> needles) {
  try {
    f();
    ADD_FAILURE() << "no exception";
  } catch (const BadFile& e) {
    EXPECT_EQ(e.code(), Exit::bad_file);
    for (const char* n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << e.what();
  }
}
Mesh cg47_hull(bool half) {
  Ship s = load_ship(fs::path(GW_SOURCE_DIR) / "data/ships/cg47.toml");
  HullMeshOptions o;
  o.stations = 24;
  o.girth_below = 8;
  o.camber_m = s.deck.camber_m;
  return hull_mesh(s.hull, o, half);
}
}  // namespace

TEST(HullMeshIO, GdfRoundTripFullAndHalf) {
  for (bool half : {false, true}) {
    Mesh m = cg47_hull(half);
    check_mesh(m, MeshKind::closed);
    fs::path p = tmpdir() / (half ? "cg47_half.gdf" : "cg47.gdf");
    write_gdf(m, p, 2.0);  // ULEN = 2: file holds coordinates / 2
    Mesh r = read_gdf(p);
    EXPECT_EQ(r.half_y, half);
    ASSERT_EQ(r.faces.size(), m.faces.size());
    ASSERT_EQ(r.vertices.size(), m.vertices.size());
    double worst = 0;  // panel corners in the same order (vertex numbering may differ)
    for (size_t f = 0; f < m.faces.size(); ++f)
      for (int k = 0; k < 4; ++k)
        worst = std::max(worst, (r.vertices[r.faces[f][k]] - m.vertices[m.faces[f][k]]).norm());
    EXPECT_LT(worst, 1e-12);
    check_mesh(r, MeshKind::closed);
    Hydrostatics a = hydrostatics(m), b = hydrostatics(r);
    EXPECT_NEAR(a.volume, b.volume, 1e-9 * a.volume);
    EXPECT_NEAR(a.bmt, b.bmt, 1e-9 * a.bmt);
  }
  // half and full hull have the same hydrostatics
  EXPECT_NEAR(hydrostatics(cg47_hull(true)).volume, hydrostatics(cg47_hull(false)).volume, 1e-9 * 9000);
}

TEST(HullMeshIO, GdfIsxExpandsAndIsyDeclaresHalf) {
  // one quad on the y > 0 side, x-symmetric: ISX = 1 adds its mirror about x = 0
  fs::path p = tmpdir() / "isx.gdf";
  write_text(p, "test\n1.0 9.81\n1 1\n1\n0 1 0  1 1 0  1 1 -1  0 1 -1\n");
  Mesh m = read_gdf(p);
  EXPECT_TRUE(m.half_y);
  EXPECT_EQ(m.faces.size(), 2u);
  EXPECT_EQ(m.vertices.size(), 6u);  // the x = 0 edge is shared after welding
}

TEST(HullMeshIO, StlRoundTripAsciiAndBinary) {
  Mesh m = cg47_hull(false);
  for (bool binary : {false, true}) {
    fs::path p = tmpdir() / (binary ? "cg47_bin.stl" : "cg47_ascii.stl");
    write_stl(m, p, binary);
    Mesh r = read_stl(p);
    check_mesh(r, MeshKind::closed);  // welding restored shared edges
    EXPECT_EQ(r.vertices.size(), m.vertices.size());
    Hydrostatics a = hydrostatics(m), b = hydrostatics(r);
    // binary STL stores floats: ~1e-7 relative
    EXPECT_NEAR(a.volume, b.volume, 1e-5 * a.volume);
    EXPECT_NEAR(a.waterplane_area, b.waterplane_area, 1e-5 * a.waterplane_area);
    EXPECT_NEAR(a.cob.z(), b.cob.z(), 1e-4);
  }
  // binary file whose header begins with "solid" is still read as binary (size decides)
  fs::path p = tmpdir() / "cg47_bin.stl";
  std::string d = read_text(p);
  d.replace(0, 5, "solid");
  write_text(tmpdir() / "solid_header.stl", d);
  EXPECT_EQ(read_stl(tmpdir() / "solid_header.stl").faces.size(), read_stl(p).faces.size());
}

TEST(HullMeshIO, WettedMeshIsOpenOnlyAtWaterline) {
  Ship s = load_ship(fs::path(GW_SOURCE_DIR) / "data/ships/uscg378.toml");
  Mesh w = ship_wetted_mesh(s);
  check_mesh(w, MeshKind::wetted);
  expect_bad_file([&] { check_mesh(w, MeshKind::closed); }, {"open edge", "closed hull"});
  for (auto& v : w.vertices) EXPECT_LE(v.z(), 0.0);
  // the wetted surface has the closed hull's hydrostatics
  Hydrostatics a = hydrostatics(w), b = hydrostatics(ship_hull_mesh(s));
  EXPECT_NEAR(a.volume, b.volume, 1e-9 * a.volume);
  EXPECT_NEAR(a.wetted_area, b.wetted_area, 1e-9 * a.wetted_area);
  // half wetted mesh: symmetry plane edges are allowed
  check_mesh(ship_wetted_mesh(s, {}, true), MeshKind::wetted);
  // clipping a closed hull at z = 0 gives the same wetted surface
  Mesh c = clip_below_waterline(ship_hull_mesh(s));
  check_mesh(c, MeshKind::wetted);
  EXPECT_NEAR(hydrostatics(c).wetted_area, a.wetted_area, 1e-9 * a.wetted_area);
}

TEST(HullMeshIO, BadMeshes) {
  Mesh b = box(-5, 5, -2, 2, -1, 1, 2);
  check_mesh(b, MeshKind::closed);
  // open edges: one panel removed from a closed hull
  Mesh open = b;
  open.source = "open.gdf";
  open.faces.pop_back();
  expect_bad_file([&] { check_mesh(open, MeshKind::closed); }, {"open.gdf", "open edge", "expected a closed hull"});
  // inward normals: every panel reversed
  Mesh inward = b;
  inward.source = "inward.stl";
  for (auto& f : inward.faces) f = {f[3], f[2], f[1], f[0]};
  expect_bad_file([&] { check_mesh(inward, MeshKind::closed); }, {"inward.stl", "normals point into the body"});
  // one panel flipped: inconsistent orientation
  Mesh flipped = b;
  auto& f0 = flipped.faces[0];
  f0 = {f0[3], f0[2], f0[1], f0[0]};
  expect_bad_file([&] { check_mesh(flipped, MeshKind::closed); }, {"opposite normals"});
  // degenerate panel (zero area: all corners on a line)
  Mesh deg = b;
  int a = static_cast<int>(deg.vertices.size());
  deg.vertices.push_back({0, 0, 0});
  deg.vertices.push_back({1, 0, 0});
  deg.vertices.push_back({2, 0, 0});
  deg.faces.push_back({a, a + 1, a + 2, a + 2});
  expect_bad_file([&] { check_mesh(deg, MeshKind::closed); }, {"degenerate panel"});
  // a wetted surface must lie below the waterline
  expect_bad_file([&] { check_mesh(b, MeshKind::wetted); }, {"z <= 0"});
}

TEST(HullMeshIO, TruncatedAndForeignFiles) {
  Mesh m = box(-5, 5, -2, 2, -1, 1, 1);
  fs::path g = tmpdir() / "box.gdf";
  write_gdf(m, g);
  std::string t = read_text(g);
  write_text(tmpdir() / "trunc.gdf", t.substr(0, t.size() * 2 / 3));
  expect_bad_file([&] { read_gdf(tmpdir() / "trunc.gdf"); }, {"trunc.gdf", "truncated", "NPAN"});
  write_text(tmpdir() / "hdr.gdf", "x\nabc\n0 0\n1\n");
  expect_bad_file([&] { read_gdf(tmpdir() / "hdr.gdf"); }, {"line 2", "ULEN"});
  write_text(tmpdir() / "flags.gdf", "x\n1 9.81\n0 2\n1\n");
  expect_bad_file([&] { read_gdf(tmpdir() / "flags.gdf"); }, {"line 3", "ISX ISY"});

  fs::path sb = tmpdir() / "box_bin.stl";
  write_stl(m, sb, true);
  std::string bin = read_text(sb);
  write_text(tmpdir() / "trunc_bin.stl", bin.substr(0, bin.size() - 20));
  expect_bad_file([&] { read_stl(tmpdir() / "trunc_bin.stl"); }, {"trunc_bin.stl", "truncated"});
  fs::path sa = tmpdir() / "box_ascii.stl";
  write_stl(m, sa, false);
  std::string asc = read_text(sa);
  write_text(tmpdir() / "trunc_ascii.stl", asc.substr(0, asc.size() / 2));
  expect_bad_file([&] { read_stl(tmpdir() / "trunc_ascii.stl"); }, {"trunc_ascii.stl", "truncated"});
  expect_bad_file([&] { read_mesh(tmpdir() / "nope.obj"); }, {"expected .gdf or .stl"});
  expect_bad_file([&] { read_mesh(tmpdir() / "missing.gdf"); }, {"cannot open"});
}
