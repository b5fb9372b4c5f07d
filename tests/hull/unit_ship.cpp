// gw::load_ship: schema, range checks, unknown keys, derived mass and deck model.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include "gw/errors.h"
#include "gw/hull.h"
#include "gw/hydrostatics.h"
#include "gw/mesh_io.h"
#include "gw/schema.h"
#include "gw/ship.h"

using namespace gw;
namespace fs = std::filesystem;

namespace {
const char* kShips[] = {"uscg378", "cg47", "container"};
fs::path ship_path(const std::string& n) { return fs::path(GW_SOURCE_DIR) / "data/ships" / (n + ".toml"); }
fs::path tmpdir() {
  fs::path d = fs::path(GW_BINARY_DIR) / "test_tmp" / "hull";
  fs::create_directories(d);
  return d;
}
std::string read_text(const fs::path& p) {
  std::ifstream i(p);
  return std::string(std::istreambuf_iterator<char>(i), {});
}
// A copy of a ship file with one regex replacement; the replacement must happen.
fs::path edited(const std::string& ship, const std::string& pattern, const std::string& repl, const std::string& name) {
  std::string t = read_text(ship_path(ship));
  std::string u = std::regex_replace(t, std::regex(pattern), repl, std::regex_constants::format_first_only);
  EXPECT_NE(t, u) << pattern;
  fs::path p = tmpdir() / name;
  std::ofstream(p) << u;
  return p;
}
template <class F>
std::string bad_input_message(F&& f) {
  try {
    f();
  } catch (const BadInput& e) {
    EXPECT_EQ(e.code(), Exit::bad_input);
    return e.what();
  }
  ADD_FAILURE() << "no BadInput";
  return "";
}
double polygon_area(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const auto& u = p[i];
    const auto& v = p[(i + 1) % p.size()];
    a += 0.5 * (u.x() * v.y() - v.x() * u.y());
  }
  return a;
}
}  // namespace

TEST(HullShip, LoadsAllShips) {
  for (const char* n : kShips) {
    Ship s = load_ship(ship_path(n));
    SCOPED_TRACE(n);
    EXPECT_FALSE(s.name.empty());
    EXPECT_DOUBLE_EQ(s.rho, 1025.0);
    // mass = rho V of the meshed hull, within 2 % of rho x Table 1 V
    Hydrostatics hs = hydrostatics(ship_hull_mesh(s));
    EXPECT_NEAR(s.mass.mass_kg, s.rho * hs.volume, 1e-6 * s.mass.mass_kg);
    EXPECT_NEAR(s.mass.mass_kg, s.rho * s.table1.V, 0.02 * s.mass.mass_kg);
    EXPECT_DOUBLE_EQ(s.mass.cog.z(), s.table1.VCG);
    EXPECT_NEAR(s.mass.cog.x(), hs.cob.x(), 1e-9);  // no static trim
    EXPECT_NEAR(s.mass.gyration.x(), 0.38 * s.table1.B, 1e-12);
    EXPECT_NEAR(s.mass.gyration.y(), 0.25 * s.table1.LWL, 1e-12);
    EXPECT_NEAR(s.mass.gyration.z(), 0.25 * s.table1.LWL, 1e-12);
    EXPECT_NE(s.resolved.find("hull.bow_height_m"), std::string::npos);
    // the closed hull and the half mesh both pass the checks; STL round trip stays closed
    check_mesh(ship_hull_mesh(s), MeshKind::closed);
    check_mesh(ship_hull_mesh(s, {}, true), MeshKind::closed);
    fs::path stl = tmpdir() / (std::string(n) + ".stl");
    write_stl(ship_hull_mesh(s), stl, true);
    check_mesh(read_stl(stl), MeshKind::closed);
  }
}

TEST(HullShip, DeckModel) {
  for (const char* n : kShips) {
    SCOPED_TRACE(n);
    Ship s = load_ship(ship_path(n));
    const DeckModel& d = s.deck;
    ASSERT_GE(d.x.size(), 3u);
    EXPECT_TRUE(std::is_sorted(d.x.begin(), d.x.end()));
    EXPECT_NEAR(d.x.front(), d.x_aft_m, 1e-12);
    EXPECT_NEAR(d.x.back(), hull_x_head(s.hull), 1e-9);
    EXPECT_DOUBLE_EQ(d.half_breadth.back(), 0.0);  // pointed stem
    // bow height at the FP is the ship input
    EXPECT_NEAR(d.z_side_at(0.5 * s.table1.LWL), s.hull.bow_height, 1e-9);
    // interpolation between stations is linear, and z_deck adds the camber at the centreline
    const double xm = 0.5 * (d.x[1] + d.x[2]);
    EXPECT_NEAR(d.half_breadth_at(xm), 0.5 * (d.half_breadth[1] + d.half_breadth[2]), 1e-12);
    // One round of beam: the rise at the centreline is camber (hb/b0)^2, the full camber only
    // at the widest station, so the deck near the stem is nearly flat across.
    const double hb = d.half_breadth_at(xm), b0 = hull_max_deck_half_breadth(s.hull);
    EXPECT_NEAR(d.camber_half_beam_m, b0, 1e-12);
    EXPECT_NEAR(d.z_deck(xm, 0.0), d.z_side_at(xm) + d.camber_m * hb * hb / (b0 * b0), 1e-12);
    EXPECT_NEAR(d.z_deck(xm, 0.5 * hb), d.z_side_at(xm) + d.camber_m * 0.75 * hb * hb / (b0 * b0), 1e-12);
    EXPECT_GT(b0, 0.45 * s.table1.B);
    EXPECT_LT(b0, 0.6 * s.table1.B);
    EXPECT_NEAR(d.z_deck(xm, d.half_breadth_at(xm)), d.z_side_at(xm), 1e-12);
    // outline counter-clockwise from above, area = 2 int hb dx (trapezoids)
    auto o = d.outline();
    double a = 0;
    for (size_t i = 0; i + 1 < d.x.size(); ++i) a += (d.x[i + 1] - d.x[i]) * (d.half_breadth[i] + d.half_breadth[i + 1]);
    EXPECT_GT(polygon_area(o), 0.0);
    EXPECT_NEAR(polygon_area(o), a, 1e-9 * a);
    // walls: known groups, unit normals in the deck plane
    const auto& names = schema::surface_group_names();
    bool has_bulkhead = false;
    for (const auto& w : d.walls) {
      EXPECT_NE(std::find(names.begin(), names.end(), w.group), names.end()) << w.group;
      EXPECT_NEAR(w.normal.norm(), 1.0, 1e-12);
      EXPECT_GT(w.height_m, 0.0);
      has_bulkhead |= w.group == "bulkhead";
      if (w.group == "bulwark_port") {
        EXPECT_LT(w.normal.y(), 0.0);  // faces inboard, so the load pushes outboard
      }
      if (w.group == "bulwark_stbd") {
        EXPECT_GT(w.normal.y(), 0.0);
      }
      if (w.group == "bulkhead") {
        EXPECT_GT(w.normal.x(), 0.99);  // faces forward
      }
    }
    EXPECT_TRUE(has_bulkhead);
    // deck-edge points on the edge, outward normals, both sides and the stem
    int port = 0, stbd = 0, stem = 0;
    for (const auto& p : d.edge_points) {
      EXPECT_NEAR(std::abs(p.r.y()), d.half_breadth_at(p.r.x()), 1e-9);
      EXPECT_NEAR(p.r.z(), d.z_side_at(p.r.x()), 1e-9);
      EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
      if (p.side > 0) {
        ++port;
        EXPECT_GT(p.normal.y(), 0.0);
      } else if (p.side < 0) {
        ++stbd;
        EXPECT_LT(p.normal.y(), 0.0);
      } else {
        ++stem;
      }
    }
    EXPECT_EQ(port, stbd);
    EXPECT_GT(port, 5);
    EXPECT_EQ(stem, 1);
  }
  // SSC-423 §3.1: the 378 was modelled without bulwarks; the CG47 has bow bulwarks
  auto bulwarks = [](const Ship& s) {
    return std::count_if(s.deck.walls.begin(), s.deck.walls.end(),
                         [](const DeckWall& w) { return w.group.rfind("bulwark", 0) == 0; });
  };
  EXPECT_EQ(bulwarks(load_ship(ship_path("uscg378"))), 0);
  EXPECT_GT(bulwarks(load_ship(ship_path("cg47"))), 0);
}

TEST(HullShip, BadInput) {
  // misspelt optional key: unknown key, with file:line
  std::string m = bad_input_message(
      [&] { load_ship(edited("uscg378", "sheer_start_x_m = 0.0", "sheer_start_x_m = 0.0\nforcastle_length_m = 3.0", "misspelt.toml")); });
  EXPECT_NE(m.find("misspelt.toml:"), std::string::npos) << m;
  EXPECT_NE(m.find("forcastle_length_m"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key"), std::string::npos) << m;
  // misspelt required key: the required one is reported missing
  m = bad_input_message([&] { load_ship(edited("uscg378", "bow_height_m", "bow_heigth_m", "misspelt2.toml")); });
  EXPECT_NE(m.find("hull.bow_height_m"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
  // negative draft
  m = bad_input_message([&] { load_ship(edited("uscg378", "draft_m = 4.61", "draft_m = -4.61", "negdraft.toml")); });
  EXPECT_NE(m.find("table1.draft_m"), std::string::npos) << m;
  EXPECT_NE(m.find("out of range"), std::string::npos) << m;
  EXPECT_NE(m.find(" m"), std::string::npos) << m;
  // hull draught deeper than Table 1's maximum
  m = bad_input_message([&] { load_ship(edited("cg47", "hull_draft_m = 6.7", "hull_draft_m = 12.0", "deep.toml")); });
  EXPECT_NE(m.find("hull.hull_draft_m"), std::string::npos) << m;
  // a forefoot cut away under the sonar dome
  m = bad_input_message([&] { load_ship(edited("cg47", "forefoot = [0-9.]+", "forefoot = 0.2", "forefoot.toml")); });
  EXPECT_NE(m.find("hull.form.forefoot"), std::string::npos) << m;
  // bow lower than midships freeboard
  m = bad_input_message([&] { load_ship(edited("uscg378", "bow_height_m = 7.3", "bow_height_m = 2.0", "lowbow.toml")); });
  EXPECT_NE(m.find("bow_height_m"), std::string::npos) << m;
  // unknown surface group
  m = bad_input_message([&] {
    load_ship(edited("uscg378", "house_side_length_m = 6.0", "house_side_length_m = 6.0\ngroup = \"front\"", "group.toml"));
  });
  EXPECT_NE(m.find("unknown surface group"), std::string::npos) << m;
}

TEST(HullShip, UserMeshReplacesParametricHull) {
  // A ship whose hull is a GDF file: same hydrostatics as the parametric hull it came from.
  Ship s = load_ship(ship_path("cg47"));
  Mesh half = ship_hull_mesh(s, {}, true);
  write_gdf(half, tmpdir() / "cg47_user.gdf");
  fs::path p = edited("cg47", "sheer_start_x_m = 0.0", "sheer_start_x_m = 0.0\nmesh_file = \"cg47_user.gdf\"", "user.toml");
  Ship u = load_ship(p);
  ASSERT_TRUE(u.mesh_file.has_value());
  Hydrostatics a = hydrostatics(ship_hull_mesh(u)), b = hydrostatics(half);
  EXPECT_NEAR(a.volume, b.volume, 1e-9 * b.volume);
  EXPECT_NEAR(u.mass.mass_kg, s.mass.mass_kg, 1e-9 * s.mass.mass_kg);
  // the wetted surface of a user mesh is the closed mesh clipped at z = 0
  Mesh w = ship_wetted_mesh(u);
  check_mesh(w, MeshKind::wetted);
  EXPECT_NEAR(hydrostatics(w).volume, b.volume, 1e-9 * b.volume);
  // a broken user mesh is a BadFile naming the mesh file
  Mesh broken = half;
  broken.faces.resize(broken.faces.size() / 2);
  write_gdf(broken, tmpdir() / "cg47_user.gdf");
  try {
    load_ship(p);
    ADD_FAILURE() << "no BadFile";
  } catch (const BadFile& e) {
    EXPECT_NE(std::string(e.what()).find("cg47_user.gdf"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("open edge"), std::string::npos) << e.what();
  }
}
