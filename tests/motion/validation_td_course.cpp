// Course keeping in `motion run`: an oblique-sea run at speed holds its mean heading within 2 deg
// (issue 10), with the rudder inside its limits; and without the course keeper (and hull lift)
// the seakeeping-frame yaw is not held (the check can fail). Sea: SS7 (Hs 7.5 m, Tp 15 s),
// 150 deg, 18 kn, 60 components, 600 s. And the container ship at 10 kn in SS8 (Hs 11.5 m,
// Tp 17 s), 150 deg: the gains placed from its own yaw inertia and rudder hold its heading too
// (with the CG47's fixed gains it sat at 0.1 of critical damping, and its yaw oscillation grew to
// 50 deg in the study's 30-min run).
#include <cmath>

#include <gtest/gtest.h>

#include "gw/errors.h"
#include "td_fixture.h"

using namespace gw::motion;

namespace {
TdResult run(bool autopilot, const std::string& name = "cg47", double hs = 7.5, double tp = 15, double kn = 18,
             double duration = 600) {
  const auto hf = td_fixture::tmp(name + ".h5");
  const HydroDb h = td_fixture::ship_hydro(name, {150}, hf);
  std::filesystem::remove(hf);
  gw::Ship ship = gw::load_ship(td_fixture::ship_file(name));
  gw::sea::SeaParams sp;
  sp.spectrum.hs_m = hs;
  sp.spectrum.tp_s = tp;
  sp.heading_rad = 150 * M_PI / 180;
  sp.speed_ms = kn * 0.514444;
  sp.n_components = 60;
  sp.seed = 11;
  gw::sea::Sea sea(sp);
  TdInput in;
  in.hydro = &h;
  in.heading_rad = sp.heading_rad;
  in.waves = sea.components();
  TdOptions o;
  ShipModelOptions so;
  so.autopilot = autopilot;
  so.hull_lift = autopilot;
  configure_ship(ship, h, sp.speed_ms, so, in, o);
  in.edge.clear();
  o.duration_s = duration;
  return simulate(in, o);
}
}  // namespace

TEST(TimeDomainCourse, ObliqueSeaHoldsMeanHeading) {
  TdResult r = run(true);
  const auto& m = r.record;
  double mean = 0, rud = 0;
  size_t n = 0;
  for (size_t i = 0; i < m.n_time(); ++i) {
    if (m.time[i] < 100) continue;  // start-up
    mean += m.euler[3 * i + 2], ++n;
    rud = std::max(rud, std::abs(r.rudder[i]));
  }
  mean /= static_cast<double>(n);
  EXPECT_LT(std::abs(mean) * 180 / M_PI, 2.0);
  EXPECT_LE(rud, 35 * M_PI / 180 + 1e-12);
  EXPECT_GT(rud, 0.0);
}

TEST(TimeDomainCourse, WithoutCourseKeeperTheHeadingIsNotHeld) {
  try {
    TdResult r = run(false);
    double worst = 0;
    for (size_t i = 0; i < r.record.n_time(); ++i) worst = std::max(worst, std::abs(r.record.euler[3 * i + 2]));
    EXPECT_GT(worst * 180 / M_PI, 2.0);
  } catch (const gw::NumericalFailure&) {
    SUCCEED() << "yaw diverged (the potential-flow Munk moment with no rudder)";
  }
}

TEST(TimeDomainCourse, ContainerShipAt10knHoldsItsHeading) {
  TdResult r = run(true, "container", 11.5, 17, 10, 900);
  const auto& m = r.record;
  double mean = 0, worst = 0;
  size_t n = 0;
  for (size_t i = 0; i < m.n_time(); ++i) {
    if (m.time[i] < 100) continue;
    const double psi = m.euler[3 * i + 2];
    mean += psi, ++n;
    worst = std::max(worst, std::abs(psi));
  }
  mean /= static_cast<double>(n);
  EXPECT_LT(std::abs(mean) * 180 / M_PI, 2.0);
  EXPECT_LT(worst * 180 / M_PI, 8.0);  // fixed gains: 15 deg by 500 s, 50 deg by 840 s
}
