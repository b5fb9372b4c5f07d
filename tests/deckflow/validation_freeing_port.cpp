// Freeing ports (issue 4, "freeing ports as optional openings"): an opening in a bulwark lets
// the water on deck fall out at the dam-break discharge (8/27) sqrt(g h^3) per metre of port
// (benchmarks.md, the free-fall edge of the dam-break analogy); a non-return flap keeps the sea
// out, an open port lets it in; a port outside the bulwark is refused.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "gw/deckflow/deck.h"
#include "gw/deckflow/solver.h"
#include "gw/errors.h"
#include "gw/ship.h"
#include "helpers.h"

using namespace gw::deckflow;

namespace {
std::string with_ports(const std::string& ports) {
  return dftest::read_text(std::string(GW_SOURCE_DIR) + "/data/ships/cg47.toml") + "\n" + ports;
}

// The ship at rest, the sea `rel` above every deck-edge point.
MotionInput still(const gw::Ship& ship, double rel) {
  MotionInput m;
  m.t = {0.0, 0.17};
  for (int k = 0; k < 2; ++k) {
    for (auto* v : {&m.pos, &m.vel, &m.acc, &m.euler, &m.omega, &m.alpha}) v->push_back(Eigen::Vector3d::Zero());
  }
  for (const auto& p : ship.deck.edge_points) {
    m.points.push_back(p.r);
    m.side.push_back(p.side);
    m.normal.push_back(p.normal);
  }
  m.rel_elev.assign(2 * m.points.size(), rel);
  m.water_velocity.assign(2 * m.points.size() * 3, 0.0);
  return m;
}

struct PortRun {
  double in = 0, out = 0, open_len = 0;  // volumes (m^3) over the run; sum of port share * face length (m)
};

// 0.3 m of water at rest on every deck cell, or a dry deck; the sea `rel` above the edge.
PortRun run(const std::string& toml, double depth, double rel, double t_end) {
  const auto path = dftest::write_file("cg47_ports.toml", toml);
  gw::Ship ship = gw::load_ship(path);
  const MotionInput m = still(ship, rel);
  DeckGridOptions o;
  o.target_cells = 3000;
  Domain d = build_deck_domain(ship.deck, m, o);
  PortRun r;
  for (const auto& f : d.faces) r.open_len += f.port * (f.dir == 0 ? d.dy : d.dx);
  MotionEnvironment env(m);
  Params p;
  p.threads = 1;
  Solver s(d, p, env);
  std::vector<double> h(d.fluid.size(), 0.0), z(h.size(), 0.0);
  for (size_t k = 0; k < h.size(); ++k) h[k] = d.fluid[k] ? depth : 0.0;
  s.set_state(h, z, z);
  s.advance_to(t_end);
  r.in = s.inflow(), r.out = s.outflow();
  return r;
}

const char* kPorts =
    "[[deck.freeing_port]]\nfrom_aft_of_fp_m = 16.0\nlength_m = 2.0\n"
    "[[deck.freeing_port]]\nfrom_aft_of_fp_m = 10.0\nlength_m = 1.5\nside = \"port\"\n";
}  // namespace

TEST(FreeingPort, ParsedOnBothSidesAndRefusedOutsideTheBulwark) {
  gw::Ship ship = gw::load_ship(dftest::write_file("cg47_p.toml", with_ports(kPorts)));
  ASSERT_EQ(ship.deck.freeing_ports.size(), 3u);
  EXPECT_EQ(ship.deck.freeing_ports[0].side, 1);
  EXPECT_EQ(ship.deck.freeing_ports[1].side, -1);
  EXPECT_TRUE(ship.deck.freeing_ports[2].non_return);
  EXPECT_NEAR(ship.deck.freeing_ports[0].x1 - ship.deck.freeing_ports[0].x0, 2.0, 1e-12);
  // The CG47 bulwark starts 20 m aft of the FP: a port 30 m aft of it is not in a bulwark.
  EXPECT_THROW(gw::load_ship(dftest::write_file(
                   "cg47_bad.toml", with_ports("[[deck.freeing_port]]\nfrom_aft_of_fp_m = 30.0\nlength_m = 2.0\n"))),
               gw::BadInput);
  EXPECT_THROW(gw::load_ship(dftest::write_file(
                   "cg47_bad2.toml", with_ports("[[deck.freeing_port]]\nfrom_aft_of_fp_m = 16.0\nlength_m = 2.0\nsides = \"port\"\n"))),
               gw::BadInput);
}

TEST(FreeingPort, DrainsAtTheDamBreakDischarge) {
  const double h0 = 0.3, g = 9.81, T = 0.004;
  const PortRun none = run(with_ports(""), h0, -2.0, T);
  const PortRun port = run(with_ports(kPorts), h0, -2.0, T);
  // The ports open 2 + 2 + 1.5 m of bulwark (to within a cell of the grid).
  EXPECT_NEAR(port.open_len, 5.5, 0.6);
  EXPECT_EQ(none.open_len, 0.0);
  // Extra outflow through the ports in the first instant, water at rest and 0.3 m deep:
  // (8/27) sqrt(g h0^3) per metre (benchmarks.md), within 3 %.
  const double q = 8.0 / 27.0 * std::sqrt(g * h0 * h0 * h0);
  EXPECT_NEAR((port.out - none.out) / T, q * port.open_len, 0.03 * q * port.open_len);
  EXPECT_EQ(port.in, 0.0);
}

TEST(FreeingPort, NonReturnFlapKeepsTheSeaOut) {
  // Sea 0.5 m above the deck edge, below the 1.1 m bulwark: it comes in over the open edges
  // aft of the bulwark in every case, and through the ports only where they have no flap.
  const double T = 1.0;
  const PortRun none = run(with_ports(""), 0.0, 0.5, T);
  const PortRun flap = run(with_ports(kPorts), 0.0, 0.5, T);
  const PortRun two = run(with_ports("[[deck.freeing_port]]\nfrom_aft_of_fp_m = 16.0\nlength_m = 2.0\nnon_return = false\n"),
                      0.0, 0.5, T);
  ASSERT_GT(none.in, 0.0);
  EXPECT_NEAR(flap.in, none.in, 1e-9 * none.in);
  EXPECT_GT(two.in, none.in * 1.01);
}
