// A forward deck of a frigate-like ship and a motion.h5 that drives it (heave and pitch in a
// regular head wave), shared by the deckflow stage tests.
#pragma once
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "gw/deckflow/deck.h"
#include "gw/h5.h"
#include "gw/ship.h"
#include "gw/stage.h"
#include "gw/units.h"
#include "helpers.h"

namespace dftest {

namespace fs = std::filesystem;
using gw::deckflow::deck_half_breadth;
using gw::deckflow::deck_z_side;

// Forward deck of a 140 m frigate-like ship (body frame, midships origin).
inline gw::DeckModel test_deck() {
  gw::DeckModel d;
  d.x = {20, 35, 50, 62, 70};
  d.half_breadth = {9.0, 8.5, 7.0, 4.0, 0.3};
  d.z_side = {5.0, 5.3, 6.0, 6.8, 7.5};
  d.camber_m = 0.2;
  d.x_aft_m = 20;
  gw::DeckWall bh{"bulkhead", {20.0, -5.0}, {20.0, 5.0}, 3.0, {1.0, 0.0}};
  d.walls.push_back(bh);
  const Eigen::Vector2d t(12, -3);
  const Eigen::Vector2d n = Eigen::Vector2d(-3, -12).normalized();
  d.walls.push_back({"bulwark_port", {50.0, 7.0}, {62.0, 4.0}, 1.0, n});
  d.walls.push_back({"bulwark_stbd", {50.0, -7.0}, {62.0, -4.0}, 1.0, Eigen::Vector2d(n.x(), -n.y())});
  (void)t;
  return d;
}

struct Wave {
  double a = 4.0, lambda = 140.0, U = 5.0;
  double k() const { return 2 * gw::units::pi / lambda; }
  double w() const { return std::sqrt(9.81 * k()); }
  double we() const { return w() + k() * U; }  // head seas: encounter frequency
};

// Writes motion.h5 for heave z = -z_a cos(we t + k 40), pitch theta = th_a cos(we t + k 60): the
// bow pitches down and the fore body heaves down as a crest passes (relative motion ~8.5 m at
// the stem against 7.5 m freeboard).
// accel_scale multiplies the recorded heave acceleration only (a motion file no ship could
// produce, as from a diverged motion run).
inline fs::path write_motion(const std::string& name, const gw::DeckModel& deck, double t_end, bool with_edge = true,
                             double accel_scale = 1.0) {
  const Wave W;
  const double za = 1.5, tha = 0.05, we = W.we(), ph = W.k() * 40.0, pp = W.k() * 60.0;
  std::vector<double> t;
  for (int k = 0; k * 0.1 <= t_end + 1e-9; ++k) t.push_back(k * 0.1);
  const size_t nt = t.size();
  std::vector<Eigen::Vector3d> pts;
  std::vector<int32_t> side;
  std::vector<Eigen::Vector2d> nrm;
  for (int s : {+1, -1})
    for (double x = 20.0; x < 69.9; x += 2.5) {
      const double hb = deck_half_breadth(deck, x);
      pts.emplace_back(x, s * hb, deck_z_side(deck, x));
      side.push_back(s);
      const double dh = (deck_half_breadth(deck, x + 0.01) - deck_half_breadth(deck, x - 0.01)) / 0.02;
      nrm.push_back(Eigen::Vector2d(-dh, s).normalized());
    }
  pts.emplace_back(70.0, 0.0, deck_z_side(deck, 70.0));
  side.push_back(0);
  nrm.emplace_back(1.0, 0.0);
  const size_t np = pts.size();
  std::vector<double> pos(nt * 3, 0), vel(nt * 3, 0), acc(nt * 3, 0), eul(nt * 3, 0), eur(nt * 3, 0), eua(nt * 3, 0);
  std::vector<double> rel(nt * np), wv(nt * np * 3, 0);
  for (size_t k = 0; k < nt; ++k) {
    const double z = -za * std::cos(we * t[k] + ph), zd = za * we * std::sin(we * t[k] + ph), zdd = -we * we * z;
    const double th = tha * std::cos(we * t[k] + pp), thd = -tha * we * std::sin(we * t[k] + pp),
                 thdd = -we * we * th;
    pos[3 * k + 2] = z, vel[3 * k + 2] = zd, acc[3 * k + 2] = accel_scale * zdd;
    eul[3 * k + 1] = th, eur[3 * k + 1] = thd, eua[3 * k + 1] = thdd;
    for (size_t p = 0; p < np; ++p) {
      const Eigen::Vector3d& r = pts[p];
      // Point position in the seakeeping frame: pure pitch R = Ry(theta), then heave.
      const double xs = r.x() * std::cos(th) + r.z() * std::sin(th);
      const double zs = z - r.x() * std::sin(th) + r.z() * std::cos(th);
      const double phase = W.k() * xs + we * t[k];  // wave travelling towards -x
      rel[k * np + p] = W.a * std::cos(phase) - zs;
      wv[(k * np + p) * 3 + 0] = -W.a * W.w() * std::cos(phase);
      wv[(k * np + p) * 3 + 2] = -W.a * W.w() * std::sin(phase);
    }
  }
  fs::path path = tmp_dir() / name;
  gw::Provenance prov = gw::Provenance::make("test", "stage_motion");
  gw::h5::Writer w(path, "greenwater.motion", prov);
  w.write("/time", t);
  w.write("/body/position", pos.data(), {nt, 3});
  w.write("/body/velocity", vel.data(), {nt, 3});
  w.write("/body/acceleration", acc.data(), {nt, 3});
  w.write("/body/euler", eul.data(), {nt, 3});
  w.write("/body/euler_rate", eur.data(), {nt, 3});
  w.write("/body/euler_accel", eua.data(), {nt, 3});
  w.write("/body/omega", eur.data(), {nt, 3});  // pure pitch: omega = (0, theta', 0)
  w.write("/body/alpha", eua.data(), {nt, 3});
  if (with_edge) {
    std::vector<double> pf, nf;
    for (auto& p : pts) pf.insert(pf.end(), {p.x(), p.y(), p.z()});
    for (auto& n : nrm) nf.insert(nf.end(), {n.x(), n.y()});
    w.write("/deck_edge/points", pf.data(), {np, 3});
    w.write("/deck_edge/side", side);
    w.write("/deck_edge/normal", nf.data(), {np, 2});
    w.write("/deck_edge/relative_elevation", rel.data(), {nt, np});
    w.write("/deck_edge/water_velocity", wv.data(), {nt, np, 3});
  }
  w.attr("/", "ship", std::string("testship"));
  w.attr("/", "speed_ms", W.U);
  w.attr("/", "heading_rad", gw::units::pi);
  w.attr("/", "g", 9.81);
  w.attr("/", "rho", 1025.0);
  if (with_edge) w.commit();
  else {
    // The Writer refuses to commit a motion file without the deck-edge datasets; copy its
    // flushed .tmp to stand for what a foreign or older producer would leave.
    H5Fflush(w.file(), H5F_SCOPE_GLOBAL);
    fs::copy_file(path.string() + ".tmp", path, fs::copy_options::overwrite_existing);
  }
  return path;
}

}  // namespace dftest
