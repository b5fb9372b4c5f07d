// Every wall of every shipped ship (bulwarks, deckhouse front, house sides) becomes load
// panels of its surface group on the deck grid, at the default and at other cell sizes
// (a wall falling anywhere between cell centres must still be rasterised).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "gw/deckflow/deck.h"
#include "gw/ship.h"

namespace {
// Two motion samples with the sea below every deck-edge point: enough to build the grid.
gw::deckflow::MotionInput dry_motion(const gw::Ship& ship) {
  gw::deckflow::MotionInput m;
  m.t = {0.0, 0.17};
  for (const auto& p : ship.deck.edge_points) {
    m.points.push_back(p.r);
    m.side.push_back(p.side);
    m.normal.push_back(p.normal);
  }
  m.rel_elev.assign(2 * m.points.size(), -1.0);
  m.water_velocity.assign(2 * m.points.size() * 3, 0.0);
  return m;
}
}  // namespace

TEST(ShipWalls, EveryWallGroupHasPanels) {
  for (const char* name : {"uscg378", "cg47", "container"}) {
    gw::Ship ship = gw::load_ship(std::string(GW_SOURCE_DIR) + "/data/ships/" + name + ".toml");
    const gw::deckflow::MotionInput m = dry_motion(ship);
    std::set<std::string> want;
    for (const auto& w : ship.deck.walls) want.insert(w.group);
    for (int cells : {1500, 3000, 4100}) {
      gw::deckflow::DeckGridOptions o;
      o.target_cells = cells;
      auto d = gw::deckflow::build_deck_domain(ship.deck, m, o);
      std::vector<int> count(d.groups.size(), 0);
      for (const auto& p : d.wall_panels) ++count[size_t(p.group)];
      for (const auto& g : want) {
        auto it = std::find(d.groups.begin(), d.groups.end(), g);
        ASSERT_NE(it, d.groups.end()) << name << " (" << cells << " cells): no panels for " << g;
        EXPECT_GT(count[size_t(it - d.groups.begin())], 2) << name << " " << g;
      }
    }
  }
}

// The deckhouse footprint behind its front and sides holds no water, and every face against
// it is a reflecting wall (an "edge" face there would let the sea in through the house).
TEST(ShipWalls, DeckhouseInteriorIsSolid) {
  for (const char* name : {"uscg378", "cg47"}) {
    gw::Ship ship = gw::load_ship(std::string(GW_SOURCE_DIR) + "/data/ships/" + name + ".toml");
    ASSERT_EQ(ship.deck.solids.size(), 1u) << name;
    const auto& poly = ship.deck.solids[0];
    double x0 = 1e300, x1 = -1e300, y1 = 0;
    for (const auto& v : poly) x0 = std::min(x0, v.x()), x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
    const gw::deckflow::MotionInput m = dry_motion(ship);
    for (int cells : {1500, 4100}) {
      gw::deckflow::DeckGridOptions o;
      o.target_cells = cells;
      auto d = gw::deckflow::build_deck_domain(ship.deck, m, o);
      auto in_house = [&](int i, int j) {
        return d.xc(i) > x0 && d.xc(i) < x1 && std::abs(d.yc(j)) < y1;
      };
      int solid = 0;
      for (int j = 0; j < d.ny; ++j)
        for (int i = 0; i < d.nx; ++i)
          if (in_house(i, j)) {
            EXPECT_FALSE(d.is_fluid(i, j)) << name << ": water cell inside the deckhouse at " << d.xc(i) << ", "
                                           << d.yc(j);
            ++solid;
          }
      EXPECT_GT(solid, 4) << name;
      for (const auto& f : d.faces) {
        const int ni = f.i + (f.dir == 0 ? f.side : 0), nj = f.j + (f.dir == 1 ? f.side : 0);
        if (ni >= 0 && nj >= 0 && ni < d.nx && nj < d.ny && in_house(ni, nj)) {
          EXPECT_EQ(int(f.kind), int(gw::deckflow::FaceKind::wall)) << name << " face at cell " << f.i << "," << f.j;
        }
      }
    }
  }
}
