#include "gw/deckflow/deck.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <map>

#include <Eigen/Geometry>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "gw/deckflow/output.h"
#include "gw/errors.h"
#include "gw/motion_file.h"
#include "gw/h5.h"
#include "gw/log.h"
#include "gw/schema.h"
#include "gw/units.h"

namespace gw::deckflow {

namespace fs = std::filesystem;

namespace {

std::vector<Eigen::Vector3d> rows3(const std::vector<double>& v) {
  std::vector<Eigen::Vector3d> o(v.size() / 3);
  for (size_t k = 0; k < o.size(); ++k) o[k] = Eigen::Vector3d(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
  return o;
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

}  // namespace

// gw::read_motion validates the file (schema, dims, monotone time, finite values, deck-edge
// data); this only regroups it into per-time vectors.
MotionInput read_motion(const fs::path& path) {
  const MotionRecord r = gw::read_motion(path);
  MotionInput m;
  m.path = path;
  m.t = r.time;
  m.pos = rows3(r.position);
  m.vel = rows3(r.velocity);
  m.acc = rows3(r.acceleration);
  m.euler = rows3(r.euler);
  m.omega = rows3(r.omega);
  m.alpha = rows3(r.alpha);
  m.points = rows3(r.edge_points);
  if (m.points.size() < 2)
    throw BadFile(path.string(), "no deck-edge data: /deck_edge/points has fewer than 2 points",
                  schema::find("greenwater.motion").make_target);
  m.side = r.edge_side;
  for (size_t k = 0; k < m.points.size(); ++k) m.normal.emplace_back(r.edge_normal[2 * k], r.edge_normal[2 * k + 1]);
  m.rel_elev = r.rel_elev;
  m.water_velocity = r.water_vel;
  m.speed = r.speed_ms;
  m.g = r.g;
  m.rho = r.rho;
  m.ship = r.ship;
  return m;
}

MotionEnvironment::MotionEnvironment(const MotionInput& m) : m_(m) {
  const size_t nt = m.n_time(), np = m.n_point();
  vrel_.resize(nt * np * 2);
  for (size_t k = 0; k < nt; ++k) {
    const Eigen::Matrix3d Rt = euler_to_matrix(m.euler[k]).transpose();
    gb_.push_back(Rt * Eigen::Vector3d(0, 0, -m.g));
    ab_.push_back(Rt * m.acc[k]);
    for (size_t p = 0; p < np; ++p) {
      const double* w = &m.water_velocity[(k * np + p) * 3];
      // Water relative to the seakeeping frame (which moves at U along x), then to the deck point.
      const Eigen::Vector3d vw(w[0] - m.speed, w[1], w[2]);
      const Eigen::Vector3d rel = Rt * (vw - m.vel[k]) - m.omega[k].cross(m.points[p]);
      vrel_[(k * np + p) * 2] = rel.x();
      vrel_[(k * np + p) * 2 + 1] = rel.y();
    }
  }
}

void MotionEnvironment::locate(double t, size_t& k, double& w) const {
  const auto& T = m_.t;
  if (t <= T.front()) {
    k = 0, w = 0;
    return;
  }
  if (t >= T.back()) {
    k = T.size() - 2, w = 1;
    return;
  }
  k = size_t(std::upper_bound(T.begin(), T.end(), t) - T.begin()) - 1;
  w = (t - T[k]) / (T[k + 1] - T[k]);
}

Field MotionEnvironment::field(double t) const {
  size_t k;
  double w;
  locate(t, k, w);
  auto lerp = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) -> Eigen::Vector3d { return (1 - w) * a + w * b; };
  const Eigen::Vector3d g = lerp(gb_[k], gb_[k + 1]), a = lerp(ab_[k], ab_[k + 1]);
  const Eigen::Vector3d om = lerp(m_.omega[k], m_.omega[k + 1]), al = lerp(m_.alpha[k], m_.alpha[k + 1]);
  Field f;
  // g_eff(r) = R^T g - R^T a_O - alpha x r - omega x (omega x r)
  f.c0 = g - a;
  const Eigen::Matrix3d W = cross_matrix(om);
  f.M = -cross_matrix(al) - W * W;
  f.omega = om;
  return f;
}

void MotionEnvironment::edge(double t, double* elev, double* vx, double* vy) const {
  size_t k;
  double w;
  locate(t, k, w);
  const size_t np = m_.n_point();
  for (size_t p = 0; p < np; ++p) {
    elev[p] = (1 - w) * m_.rel_elev[k * np + p] + w * m_.rel_elev[(k + 1) * np + p];
    vx[p] = (1 - w) * vrel_[(k * np + p) * 2] + w * vrel_[((k + 1) * np + p) * 2];
    vy[p] = (1 - w) * vrel_[(k * np + p) * 2 + 1] + w * vrel_[((k + 1) * np + p) * 2 + 1];
  }
}

// Outside its stations the deck has no breadth (DeckModel's own interpolation holds the end values).
double deck_half_breadth(const DeckModel& d, double x) {
  if (x < d.x.front() || x > d.x.back()) return 0.0;
  return d.half_breadth_at(x);
}
double deck_z_side(const DeckModel& d, double x) { return d.z_side_at(x); }
double deck_z(const DeckModel& d, double x, double y) { return d.z_deck(x, y); }

Domain build_deck_domain(const DeckModel& deck, const MotionInput& motion, const DeckGridOptions& opt) {
  const std::string file = opt.ship_file.empty() ? "ship" : opt.ship_file;
  const size_t ns = deck.x.size();
  if (ns < 2 || deck.half_breadth.size() != ns || deck.z_side.size() != ns)
    throw BadInput(file, "deck",
                   fmt::format("deck outline does not close: need >= 2 stations with as many half-breadths and "
                               "deck heights (got {} x, {} half_breadth, {} z_side)",
                               ns, deck.half_breadth.size(), deck.z_side.size()));
  for (size_t k = 0; k < ns; ++k) {
    if (k && !(deck.x[k] > deck.x[k - 1]))
      throw BadInput(file, fmt::format("deck.x[{}]", k), "deck outline does not close: stations strictly increasing");
    if (!(deck.half_breadth[k] >= 0) || !std::isfinite(deck.z_side[k]))
      throw BadInput(file, fmt::format("deck.half_breadth[{}]", k), "a finite half-breadth >= 0");
  }
  const double xa = (deck.x_aft_m > deck.x.front() && deck.x_aft_m < deck.x.back()) ? deck.x_aft_m : deck.x.front();
  const double xf = deck.x.back();
  double bmax = 0, area = 0;
  for (size_t k = 0; k < ns; ++k) bmax = std::max(bmax, deck.half_breadth[k]);
  for (size_t k = 1; k < ns; ++k)
    area += (deck.x[k] - deck.x[k - 1]) * (deck.half_breadth[k] + deck.half_breadth[k - 1]);
  if (!(bmax > 0) || !(area > 0) || deck_half_breadth(deck, xa) <= 0)
    throw BadInput(file, "deck.half_breadth",
                   "deck outline does not close: the deck needs a positive breadth at its aft boundary and area");
  Domain d;
  const double h = opt.cell_size > 0 ? opt.cell_size : std::sqrt(area / std::max(1, opt.target_cells));
  d.nx = std::max(2, int(std::ceil((xf - xa) / h)));
  d.ny = std::max(2, int(std::ceil(2 * bmax / h)));
  d.dx = (xf - xa) / d.nx, d.dy = 2 * bmax / d.ny;
  d.x0 = xa, d.y0 = -bmax;
  d.rho = motion.rho;
  d.fluid.assign(size_t(d.nx) * d.ny, 0);
  d.zb.assign(d.fluid.size(), 0.0);
  for (int j = 0; j < d.ny; ++j)
    for (int i = 0; i < d.nx; ++i) {
      const double x = d.xc(i), y = d.yc(j);
      const size_t k = size_t(j) * d.nx + i;
      if (std::abs(y) < deck_half_breadth(deck, x)) d.fluid[k] = 1, d.zb[k] = deck_z(deck, x, y);
    }
  const double tol = std::max(d.dx, d.dy);
  auto inside = [&](const Eigen::Vector2d& p) {
    return p.x() >= xa - tol && p.x() <= xf + tol && std::abs(p.y()) <= deck_half_breadth(deck, std::clamp(p.x(), xa, xf)) + tol;
  };
  // Walls: check, then rasterise interior ones as one-cell-thick solid lines on their dry side.
  std::vector<int> solid_wall(d.fluid.size(), -1);
  for (size_t w = 0; w < deck.walls.size(); ++w) {
    const DeckWall& W = deck.walls[w];
    if (!inside(W.a) || !inside(W.b))
      throw BadInput(file, fmt::format("deck.walls[{}] ({})", w, W.group),
                     fmt::format("a wall inside the deck outline (x in [{:.2f}, {:.2f}], |y| <= half-breadth); "
                                 "end ({:.2f}, {:.2f}) -> ({:.2f}, {:.2f}) lies outside",
                                 xa, xf, W.a.x(), W.a.y(), W.b.x(), W.b.y()));
    const auto& names = schema::surface_group_names();
    if (std::find(names.begin(), names.end(), W.group) == names.end() || W.group == "deck")
      throw BadInput(file, fmt::format("deck.walls[{}].group", w), "a wall surface group (bulwark_port, ...)");
    if (!(W.height_m > 0)) throw BadInput(file, fmt::format("deck.walls[{}].height_m", w), "a height > 0 m");
    const Eigen::Vector2d ab = W.b - W.a;
    const double L2 = ab.squaredNorm();
    const double hn = std::abs(W.normal.x()) * d.dx + std::abs(W.normal.y()) * d.dy;
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i) {
        const size_t k = size_t(j) * d.nx + i;
        if (!d.fluid[k]) continue;
        const Eigen::Vector2d c(d.xc(i), d.yc(j));
        const double t = L2 > 0 ? (c - W.a).dot(ab) / L2 : 0.0;
        const double s = (c - W.a).dot(W.normal);
        const double along = std::sqrt(L2) * (t < 0 ? -t : (t > 1 ? t - 1 : 0));
        // A half-open band one cell deep behind the wall holds exactly one cell centre per
        // row or column wherever the wall falls between centres.
        if (s <= 0 && s > -hn && along < 0.5 * tol) d.fluid[k] = 0, solid_wall[k] = int(w), d.zb[k] = 0;
      }
  }
  // Structure footprints (the deckhouse behind its front and sides): cells whose centre lies
  // inside are solid and belong to the nearest wall, so a face against them is that wall.
  for (size_t q = 0; q < deck.solids.size(); ++q) {
    const auto& poly = deck.solids[q];
    if (poly.size() < 3) throw BadInput(file, fmt::format("deck.solids[{}]", q), "a polygon of at least 3 vertices");
    for (const auto& v : poly)
      if (!inside(v))
        throw BadInput(file, fmt::format("deck.solids[{}]", q),
                       fmt::format("a footprint inside the deck outline; vertex ({:.2f}, {:.2f}) lies outside", v.x(),
                                   v.y()));
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i) {
        const size_t k = size_t(j) * d.nx + i;
        if (!d.fluid[k]) continue;
        const Eigen::Vector2d c(d.xc(i), d.yc(j));
        bool in = false;  // even-odd rule
        for (size_t a = 0, b = poly.size() - 1; a < poly.size(); b = a++)
          if ((poly[a].y() > c.y()) != (poly[b].y() > c.y()) &&
              c.x() < poly[b].x() + (c.y() - poly[b].y()) * (poly[a].x() - poly[b].x()) / (poly[a].y() - poly[b].y()))
            in = !in;
        if (!in) continue;
        int best = -1;
        double bd = 1e300;
        for (size_t w = 0; w < deck.walls.size(); ++w) {
          const DeckWall& W = deck.walls[w];
          const Eigen::Vector2d ab = W.b - W.a;
          const double t = std::clamp(ab.squaredNorm() > 0 ? (c - W.a).dot(ab) / ab.squaredNorm() : 0.0, 0.0, 1.0);
          const double dist = (W.a + t * ab - c).norm();
          if (dist < bd) bd = dist, best = int(w);
        }
        if (best < 0) throw BadInput(file, fmt::format("deck.solids[{}]", q), "walls around the footprint");
        d.fluid[k] = 0, solid_wall[k] = best, d.zb[k] = 0;
      }
  }
  // Boundary faces.
  std::map<std::string, int> group_index{{"deck", 0}};
  auto group_of = [&](const std::string& g) {
    auto it = group_index.find(g);
    if (it != group_index.end()) return it->second;
    const int n = int(d.groups.size());
    d.groups.push_back(g);
    group_index[g] = n;
    return n;
  };
  int n_edge = 0;
  for (BoundaryFace f : d.boundary_candidates()) {
    const int ni = f.i + (f.dir == 0 ? f.side : 0), nj = f.j + (f.dir == 1 ? f.side : 0);
    const Eigen::Vector2d fc(f.dir == 0 ? d.xc(f.i) + 0.5 * f.side * d.dx : d.xc(f.i),
                             f.dir == 1 ? d.yc(f.j) + 0.5 * f.side * d.dy : d.yc(f.j));
    const Eigen::Vector2d n_in = f.dir == 0 ? Eigen::Vector2d(-f.side, 0) : Eigen::Vector2d(0, -f.side);
    const bool in_grid = ni >= 0 && nj >= 0 && ni < d.nx && nj < d.ny;
    int wall = in_grid ? solid_wall[size_t(nj) * d.nx + ni] : -1;
    if (wall < 0) {  // a wall running along this boundary face
      double best = 0.75 * tol;
      for (size_t w = 0; w < deck.walls.size(); ++w) {
        const DeckWall& W = deck.walls[w];
        if (W.normal.dot(n_in) < 0.3) continue;
        const Eigen::Vector2d ab = W.b - W.a;
        const double t = std::clamp(ab.squaredNorm() > 0 ? (fc - W.a).dot(ab) / ab.squaredNorm() : 0.0, 0.0, 1.0);
        const double dist = (W.a + t * ab - fc).norm();
        if (dist < best) best = dist, wall = int(w);
      }
    }
    const bool aft = f.dir == 0 && f.side < 0 && f.i == 0;
    if (wall >= 0) {
      const DeckWall& W = deck.walls[size_t(wall)];
      const bool bulwark = W.group.rfind("bulwark", 0) == 0 && !(in_grid && solid_wall[size_t(nj) * d.nx + ni] >= 0);
      f.kind = bulwark && !aft ? FaceKind::edge : FaceKind::wall;
      f.crest = W.height_m;
      if (f.kind == FaceKind::edge) {
        // Freeing ports of this side: the share of the face's extent along x they open (a
        // transverse face near the stem is open when its x lies inside the port).
        const int sd = fc.y() > 0 ? 1 : -1;
        const double a0 = f.dir == 1 ? fc.x() - 0.5 * d.dx : fc.x(), a1 = f.dir == 1 ? fc.x() + 0.5 * d.dx : fc.x();
        for (const auto& fp : deck.freeing_ports) {
          if (fp.side != sd) continue;
          const double open = f.dir == 1 ? std::max(0.0, std::min(a1, fp.x1) - std::max(a0, fp.x0)) / d.dx
                                         : (a0 >= fp.x0 && a0 <= fp.x1 ? 1.0 : 0.0);
          if (open > 0) f.port = std::min(1.0, f.port + open), f.port_non_return = fp.non_return;
        }
      }
      Panel P;
      P.group = group_of(W.group);
      P.length = (f.dir == 0 ? d.dy : d.dx) * (1.0 - f.port);  // the solid part of the face
      P.height = W.height_m;
      P.centre = Eigen::Vector3d(fc.x(), fc.y(), d.zb[size_t(f.j) * d.nx + f.i] + 0.5 * W.height_m);
      P.normal = Eigen::Vector3d(n_in.x(), n_in.y(), 0);
      f.panel = int(d.wall_panels.size());
      d.wall_panels.push_back(P);
    } else if (aft) {
      f.kind = FaceKind::open;  // the deck continues aft of the domain
    } else {
      f.kind = FaceKind::edge;
      f.crest = 0.0;
    }
    if (f.kind == FaceKind::edge) {
      ++n_edge;
      // The two nearest deck-edge points, inverse-distance weighted.
      int a = -1, b = -1;
      double da = 1e300, db = 1e300;
      for (size_t p = 0; p < motion.n_point(); ++p) {
        const double dd = (motion.points[p].head<2>() - fc).norm();
        if (dd < da) b = a, db = da, a = int(p), da = dd;
        else if (dd < db) b = int(p), db = dd;
      }
      f.edge_a = a, f.edge_b = b;
      f.edge_w = da <= 1e-12 ? 1.0 : (1.0 / da) / (1.0 / da + 1.0 / db);
    }
    d.faces.push_back(f);
  }
  if (n_edge == 0) spdlog::warn("deckflow: the deck has no open edge or bulwark face: no water can come on deck");
  // Steep deck breaks (a forecastle front ramped over about its height): a face whose bed
  // changes by more than half the cell size across it (a slope above 27 deg) is a bed step, with
  // the momentum step relation of the validation tests (docs/deckflow.md, "Bed steps"). Camber
  // and sheer stay far below (slopes of a few per cent): plain hydrostatic reconstruction.
  for (int j = 0; j < d.ny; ++j)
    for (int i = 0; i < d.nx; ++i)
      for (int dir = 0; dir < 2; ++dir) {
        const int i2 = i + (dir == 0), j2 = j + (dir == 1);
        if (!d.is_fluid(i, j) || !d.is_fluid(i2, j2)) continue;
        const double dz = std::abs(d.zb[size_t(j2) * d.nx + i2] - d.zb[size_t(j) * d.nx + i]);
        if (dz > 0.5 * (dir == 0 ? d.dx : d.dy)) d.step_faces.push_back({i, j, dir, -1});
      }
  if (!d.step_faces.empty()) spdlog::info("deckflow: {} bed-step faces (deck breaks steeper than 27 deg)", d.step_faces.size());
  return d;
}

// A ship run's motion.h5 must be of this ship and of its current deck edge: a motion file of
// another ship (or of an older ship file) would put its relative motion on the wrong deck.
static void check_same_ship(const DeckModel& deck, const MotionInput& mi, const DeckRunOptions& opt) {
  if (opt.ship_name.empty()) return;  // scenario-style runs on a bare deck model
  const std::string target = schema::find("greenwater.motion").make_target;
  const std::string ship_file = opt.grid.ship_file.empty() ? "the ship file" : opt.grid.ship_file;
  if (mi.ship != opt.ship_name)
    throw BadFile(mi.path.string(),
                  fmt::format("attribute /@ship is '{}'; expected '{}', the ship of {}", mi.ship, opt.ship_name, ship_file),
                  target);
  if (deck.edge_points.empty()) return;
  bool same = deck.edge_points.size() == mi.points.size();
  for (size_t p = 0; same && p < mi.points.size(); ++p) same = (deck.edge_points[p].r - mi.points[p]).norm() < 1e-6;
  if (!same)
    throw BadFile(mi.path.string(),
                  fmt::format("/deck_edge/points: {} points that are not the {} deck-edge points of {} (motion.h5 "
                              "made from another version of the ship file?)",
                              mi.points.size(), deck.edge_points.size(), ship_file),
                  target);
}

DeckRunResult run_deck(const DeckModel& deck, const fs::path& motion_file, const DeckRunOptions& opt,
                       Provenance prov) {
  MotionInput mi = read_motion(motion_file);
  prov.add_input(motion_file);
  Domain dom = build_deck_domain(deck, mi, opt.grid);  // the ship's deck first, then whether motion.h5 fits it
  check_same_ship(deck, mi, opt);
  Params p = opt.params;
  if (!(p.h_valid_max > 0) || std::isinf(p.h_valid_max)) {
    // Shallow-water validity: phase-speed error sqrt(kh / tanh kh) - 1 < 10 % (kh < 0.55) for
    // the shortest wave the scheme carries well (16 cells): h < 0.55 * 16 dx / (2 pi) = 1.4 dx.
    p.h_valid_max = 0.55 * 16.0 * std::max(dom.dx, dom.dy) / (2 * units::pi);
  }
  if (std::isinf(p.h_abort)) {
    // No water on deck stands ten times deeper than the highest sea above the deck edge or the
    // tallest wall holding it (a bore reflected on a wall reaches about three times its depth).
    double top = 1.0;
    for (double e : mi.rel_elev) top = std::max(top, e);
    for (const auto& w : deck.walls) top = std::max(top, w.height_m);
    p.h_abort = 10.0 * top;
  }
  MotionEnvironment env(mi);
  Solver s(dom, p, env);
  const int nfluid = s.n_deck_panels();
  spdlog::info("deckflow: deck grid {} x {} cells of {:.3f} x {:.3f} m, {} deck cells, {} boundary faces", dom.nx,
               dom.ny, dom.dx, dom.dy, nfluid, dom.faces.size());
  s.set_time(mi.t.front());
  std::vector<double> z(size_t(dom.nx) * dom.ny, 0.0);
  s.set_state(z, z, z);
  int every = opt.field_every;
  if (every <= 0) {
    // Fields are for viewing and spot checks, not for loads: about one per field_interval_s.
    const double dt = mi.n_time() > 1 ? (mi.t.back() - mi.t.front()) / double(mi.n_time() - 1) : 1.0;
    every = std::max(1, int(std::lround(opt.field_interval_s / dt)));
  }
  {
    const RunSize rs = estimate_run(dom, mi.n_time(), every, mi.n_point());
    spdlog::info("deckflow: estimated output {:.3g} GB before compression, peak memory {:.3g} GB", rs.output_bytes / 1e9,
                 rs.memory_bytes / 1e9);
    check_run_size(rs, opt.max_output_gb, opt.max_memory_gb,
                   fmt::format("this deck run ({})", opt.grid.ship_file.empty() ? motion_file.string() : opt.grid.ship_file));
  }
  spdlog::info("deckflow: storing h, hu, hv every {} motion time(s) ({:.3g} s)", every,
               mi.n_time() > 1 ? every * (mi.t.back() - mi.t.front()) / double(mi.n_time() - 1) : 0.0);
  Recorder rec(s, every, mi.n_time());
  s.reset_interval(true);
  rec.record();
  Progress prog("deckflow", mi.t.back());
  DeckRunResult res;
  timespec c0;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
  for (size_t k = 1; k < mi.n_time(); ++k) {
    s.reset_interval(false);
    try {
      s.advance_to(mi.t[k]);
    } catch (const NumericalFailure& e) {
      // Name the input that drives the flow: the largest body acceleration in the motion file.
      double amax = 0, tmax = 0;
      for (size_t q = 0; q < mi.n_time(); ++q)
        if (mi.acc[q].norm() > amax) amax = mi.acc[q].norm(), tmax = mi.t[q];
      throw NumericalFailure(fmt::format("{} ({}: largest body acceleration {:.3g} m/s^2 at t = {:.4g} s; between "
                                         "motion times {:.6g} and {:.6g} s)",
                                         e.what(), motion_file.string(), amax, tmax, mi.t[k - 1], mi.t[k]));
    }
    rec.record();
    res.max_volume = std::max(res.max_volume, s.volume());
    prog.update(s.time());
  }
  prog.finish();
  timespec c1;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
  res.run_cpu_s = double(c1.tv_sec - c0.tv_sec) + 1e-9 * double(c1.tv_nsec - c0.tv_nsec);
  res.timing = s.timing();
  res.mass_error = rec.mass_error();
  res.substeps = s.total_substeps();
  res.inflow = s.inflow(), res.outflow = s.outflow();
  res.deck_cells = nfluid;
  res.field_every = every;
  spdlog::info("deckflow: {} sub-steps, max volume {:.4g} m^3, inflow {:.4g} m^3, outflow {:.4g} m^3, mass error {:.2g}",
               res.substeps, res.max_volume, res.inflow, res.outflow, res.mass_error);
  {
    // Where the time went (thread CPU seconds), to find what to speed up: a sub-step is two
    // stages over the active box.
    const Timing& tm = res.timing;
    const double box = res.substeps > 0 ? tm.box_cells / double(res.substeps) : 0.0;
    const double act = res.substeps > 0 ? tm.active_cells / double(res.substeps) : 0.0;
    spdlog::info("deckflow: CPU {:.1f} s: sweep {:.1f}, boundary faces {:.1f}, loads {:.1f}, other {:.1f}; mean active box "
                 "{:.0f} cells ({:.0f} % of the {} x {} grid), {:.3g} M cell stage-updates/s in the sweep; {:.0f} cells swept "
                 "(active columns of the rows' deck spans, {:.0f} % of the box), {:.3g} M swept-cell stage-updates/s",
                 res.run_cpu_s, tm.sweep, tm.boundary, tm.loads, tm.other, box, 100.0 * box / double(dom.nx * dom.ny), dom.nx,
                 dom.ny, tm.sweep > 0 ? 2.0 * tm.box_cells / tm.sweep * 1e-6 : 0.0, act, box > 0 ? 100.0 * act / box : 0.0,
                 tm.sweep > 0 ? 2.0 * tm.active_cells / tm.sweep * 1e-6 : 0.0);
  }
  if (opt.out.empty()) return res;

  h5::Writer w(opt.out, "greenwater.deckflow", prov);
  std::vector<std::string> names;
  for (size_t n = 0; n < dom.wall_panels.size(); ++n) names.push_back(fmt::format("face{}", n));
  rec.write(w, opt.ship_name.empty() ? mi.ship : opt.ship_name, names);
  const size_t nt = mi.n_time(), np = mi.n_point();
  std::vector<double> pts, nrm;
  for (size_t q = 0; q < np; ++q) {
    for (int c = 0; c < 3; ++c) pts.push_back(mi.points[q][c]);
    nrm.push_back(mi.normal[q].x()), nrm.push_back(mi.normal[q].y());
  }
  std::vector<uint8_t> sub(nt * np);
  for (size_t k = 0; k < nt * np; ++k) sub[k] = mi.rel_elev[k] > 0 ? 1 : 0;
  // The deck-edge point accelerations and effective gravity are not written (schema version 3):
  // they follow from /body and the points (loads computes them so), and in f64 they took 8 % of
  // a ship run's file.
  w.write("/deck_edge/points", pts.data(), {np, 3});
  w.write("/deck_edge/side", mi.side);
  w.write("/deck_edge/normal", nrm.data(), {np, 2});
  w.write("/deck_edge/relative_elevation", mi.rel_elev.data(), {nt, np}, true);
  w.write("/deck_edge/submerged", sub.data(), {nt, np}, true);
  auto flat = [](const std::vector<Eigen::Vector3d>& v) {
    std::vector<double> o;
    for (auto& e : v) o.insert(o.end(), {e.x(), e.y(), e.z()});
    return o;
  };
  w.write("/body/euler", flat(mi.euler).data(), {nt, 3});
  w.write("/body/acceleration", flat(mi.acc).data(), {nt, 3});
  w.write("/body/omega", flat(mi.omega).data(), {nt, 3});
  w.write("/body/alpha", flat(mi.alpha).data(), {nt, 3});
  w.commit();
  write_xdmf(opt.out, dom, rec.field_times());
  return res;
}

}  // namespace gw::deckflow
