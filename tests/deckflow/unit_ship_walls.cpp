// Every wall of every shipped ship (bulwarks, deckhouse front, house sides) becomes load
// panels of its surface group on the deck grid, at the default and at other cell sizes
// (a wall falling anywhere between cell centres must still be rasterised).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "gw/deckflow/deck.h"
#include "gw/ship.h"

TEST(ShipWalls, EveryWallGroupHasPanels) {
  for (const char* name : {"uscg378", "cg47", "container"}) {
    gw::Ship ship = gw::load_ship(std::string(GW_SOURCE_DIR) + "/data/ships/" + name + ".toml");
    gw::deckflow::MotionInput m;
    m.t = {0.0, 0.17};
    for (const auto& p : ship.deck.edge_points) {
      m.points.push_back(p.r);
      m.side.push_back(p.side);
      m.normal.push_back(p.normal);
    }
    m.rel_elev.assign(2 * m.points.size(), -1.0);
    m.water_velocity.assign(2 * m.points.size() * 3, 0.0);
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
