#include "gw/deckflow/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "gw/config.h"
#include "gw/deckflow/output.h"
#include "gw/errors.h"
#include "gw/log.h"
#include "gw/units.h"

namespace gw::deckflow {

namespace fs = std::filesystem;
using cfg::inf;

Field ScenarioGravity::field(double t) const {
  Field f;
  if (!table_t.empty()) {
    if (t <= table_t.front()) f.c0 = table_g.front();
    else if (t >= table_t.back()) f.c0 = table_g.back();
    else {
      size_t k = size_t(std::upper_bound(table_t.begin(), table_t.end(), t) - table_t.begin());
      const double w = (t - table_t[k - 1]) / (table_t[k] - table_t[k - 1]);
      f.c0 = (1 - w) * table_g[k - 1] + w * table_g[k];
    }
    return f;
  }
  f.c0 = g0 + amplitude * std::sin(2 * units::pi * t / period + phase);
  return f;
}

namespace {

struct Block {
  std::string name;
  double x0, x1, y0, y1;
  bool wall;
  double height;
};

const char* side_name(int dir, int side) {
  if (dir == 0) return side < 0 ? "west" : "east";
  return side < 0 ? "south" : "north";
}

}  // namespace

Scenario load_scenario(const fs::path& path) {
  auto file = cfg::CaseFile::load(path);
  auto root = file.root();
  Scenario sc;
  sc.source = path;
  sc.name = root.string_or("name", path.stem().string());
  root.string_or("description", "");
  Domain& d = sc.domain;
  d.rho = root.number_or("rho_kgm3", units::rho_sea, 500, 2000, "kg/m^3");

  auto tank = root.table("tank");
  d.x0 = tank.number_or("x0_m", 0.0, -1e5, 1e5, "m");
  d.y0 = tank.number_or("y0_m", 0.0, -1e5, 1e5, "m");
  const double L = tank.number("length_m", 1e-3, 1e5, "m");
  const double W = tank.number("width_m", 1e-3, 1e5, "m");
  d.nx = int(tank.integer("cells_x", 1, 20000));
  d.ny = int(tank.integer("cells_y", 1, 20000));
  if (double(d.nx) * d.ny > 5e7) tank.fail("cells_y", "cells_x * cells_y <= 5e7");
  d.dx = L / d.nx, d.dy = W / d.ny;
  const double bed = tank.number_or("bed_m", 0.0, -1e4, 1e4, "m");
  const double sxb = tank.number_or("bed_slope_x", 0.0, -1, 1, "1");
  const double syb = tank.number_or("bed_slope_y", 0.0, -1, 1, "1");
  const double wall_h = tank.number_or("wall_height_m", 10.0, 1e-3, 1e4, "m");
  const std::vector<std::string> kinds = {"wall", "open", "free_fall", "inflow"};
  std::map<std::string, std::string> side_kind;
  for (const char* s : {"west", "east", "south", "north"}) side_kind[s] = tank.choice(s, kinds, "wall");
  double in_h = 0, in_u = 0, in_v = 0;
  bool any_inflow = false;
  for (auto& [k, v] : side_kind) any_inflow |= v == "inflow";
  if (any_inflow) {
    auto in = tank.table("inflow");
    in_h = in.number("depth_m", 0, 1e4, "m");
    in_u = in.number_or("u_ms", 0.0, -1e3, 1e3, "m/s");
    in_v = in.number_or("v_ms", 0.0, -1e3, 1e3, "m/s");
  }

  d.fluid.assign(size_t(d.nx) * d.ny, 1);
  d.zb.assign(d.fluid.size(), 0.0);
  for (int j = 0; j < d.ny; ++j)
    for (int i = 0; i < d.nx; ++i)
      d.zb[size_t(j) * d.nx + i] = bed + sxb * (d.xc(i) - d.x0) + syb * (d.yc(j) - d.y0);

  std::vector<Block> blocks;
  std::vector<int> block_of(d.fluid.size(), -1), bed_block_of(d.fluid.size(), -1);
  auto bl = root.tables("blocks");
  for (size_t b = 0; b < bl.size(); ++b) {
    auto& t = bl[b];
    Block B;
    B.name = t.string_or("name", fmt::format("block{}", b));
    B.x0 = t.number("x_min_m", -1e5, 1e5, "m");
    B.x1 = t.number("x_max_m", B.x0, 1e5, "m");
    B.y0 = t.number("y_min_m", -1e5, 1e5, "m");
    B.y1 = t.number("y_max_m", B.y0, 1e5, "m");
    B.wall = t.choice("type", {"wall", "bed"}) == "wall";
    B.height = t.number(B.wall ? "height_m" : "height_m", 1e-6, 1e4, "m");
    int count = 0;
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i) {
        const double x = d.xc(i), y = d.yc(j);
        if (x < B.x0 || x > B.x1 || y < B.y0 || y > B.y1) continue;
        ++count;
        const size_t k = size_t(j) * d.nx + i;
        if (B.wall) d.fluid[k] = 0, block_of[k] = int(b), d.zb[k] = 0;
        else d.zb[k] += B.height, bed_block_of[k] = int(b);
      }
    if (count == 0) t.fail("x_min_m", "a block that covers at least one cell centre of the tank");
    if (!B.wall && B.height >= wall_h)
      t.fail("height_m", fmt::format("a bed block lower than the tank walls (wall_height_m = {} m)", wall_h));
    blocks.push_back(B);
  }

  // Boundary faces and wall panels (one per tank side and per block face).
  d.groups = {"deck", "bulkhead"};
  std::map<std::string, int> panel_of;
  struct Acc {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double len = 0, height = 0;
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
  };
  std::vector<Acc> acc;
  for (BoundaryFace f : d.boundary_candidates()) {
    const int ni = f.i + (f.dir == 0 ? f.side : 0), nj = f.j + (f.dir == 1 ? f.side : 0);
    const bool outside = ni < 0 || nj < 0 || ni >= d.nx || nj >= d.ny;
    std::string pname;
    double height = wall_h;
    if (outside) {
      const std::string s = side_name(f.dir, f.side);
      const std::string& kind = side_kind[s];
      if (kind == "wall") f.kind = FaceKind::wall, pname = "tank_" + s;
      else if (kind == "open") f.kind = FaceKind::open;
      else if (kind == "free_fall") f.kind = FaceKind::edge, f.crest = 0.0;
      else {
        f.kind = FaceKind::inflow;
        f.in_h = in_h;
        // outward normal velocity of the prescribed state
        f.in_un = f.side * (f.dir == 0 ? in_u : in_v);
        f.in_ut = f.dir == 0 ? in_v : in_u;
      }
    } else {
      const Block& B = blocks[size_t(block_of[size_t(nj) * d.nx + ni])];
      f.kind = FaceKind::wall;
      // The fluid cell's east face is the block's west face, and so on.
      pname = B.name + "_" + side_name(f.dir, -f.side);
      height = B.height;
    }
    if (!pname.empty()) {
      auto it = panel_of.find(pname);
      if (it == panel_of.end()) {
        it = panel_of.emplace(pname, int(acc.size())).first;
        acc.push_back({});
        sc.panel_names.push_back(pname);
      }
      f.panel = it->second;
      Acc& a = acc[size_t(f.panel)];
      const double len = f.dir == 0 ? d.dy : d.dx;
      const double fx = f.dir == 0 ? d.xc(f.i) + 0.5 * f.side * d.dx : d.xc(f.i);
      const double fy = f.dir == 1 ? d.yc(f.j) + 0.5 * f.side * d.dy : d.yc(f.j);
      a.c += len * Eigen::Vector3d(fx, fy, d.zb[size_t(f.j) * d.nx + f.i] + 0.5 * height);
      a.len += len;
      a.height = height;
      a.n = f.dir == 0 ? Eigen::Vector3d(-f.side, 0, 0) : Eigen::Vector3d(0, -f.side, 0);
    }
    d.faces.push_back(f);
  }
  // Bed blocks: each face between a block cell and a lower cell outside the block is a step face
  // of the block's panel on that side (loaded by the low side's water).
  for (int j = 0; j < d.ny; ++j)
    for (int i = 0; i < d.nx; ++i)
      for (int dir = 0; dir < 2; ++dir) {
        const int i2 = i + (dir == 0), j2 = j + (dir == 1);
        if (i2 >= d.nx || j2 >= d.ny) continue;
        const size_t ka = size_t(j) * d.nx + i, kb = size_t(j2) * d.nx + i2;
        if (!d.fluid[ka] || !d.fluid[kb] || bed_block_of[ka] == bed_block_of[kb] || d.zb[ka] == d.zb[kb]) continue;
        const bool a_high = d.zb[ka] > d.zb[kb];
        const int blk = a_high ? bed_block_of[ka] : bed_block_of[kb];
        if (blk < 0) continue;  // the higher cell is not a block cell (a lower block next to a slope)
        const Block& B = blocks[size_t(blk)];
        const std::string pname = B.name + "_" + side_name(dir, a_high ? +1 : -1);
        auto it = panel_of.find(pname);
        if (it == panel_of.end()) {
          it = panel_of.emplace(pname, int(acc.size())).first;
          acc.push_back({});
          sc.panel_names.push_back(pname);
        }
        StepFace sf;
        sf.i = i, sf.j = j, sf.dir = dir, sf.panel = it->second;
        d.step_faces.push_back(sf);
        Acc& a = acc[size_t(sf.panel)];
        const double len = dir == 0 ? d.dy : d.dx, dz = std::abs(d.zb[ka] - d.zb[kb]);
        const double fx = dir == 0 ? d.xc(i) + 0.5 * d.dx : d.xc(i), fy = dir == 1 ? d.yc(j) + 0.5 * d.dy : d.yc(j);
        a.c += len * Eigen::Vector3d(fx, fy, std::min(d.zb[ka], d.zb[kb]) + 0.5 * dz);
        a.len += len;
        a.height = dz;
        const double s = a_high ? 1.0 : -1.0;  // from the block into the water on the low side
        a.n = dir == 0 ? Eigen::Vector3d(s, 0, 0) : Eigen::Vector3d(0, s, 0);
      }
  for (auto& a : acc) {
    Panel P;
    P.group = 1;
    P.centre = a.c / a.len;
    P.normal = a.n;
    P.length = a.len;
    P.height = a.height;
    d.wall_panels.push_back(P);
  }

  // Gravity
  auto gt = root.table_opt("gravity");
  sc.gravity = std::make_shared<ScenarioGravity>();
  ScenarioGravity& G = *sc.gravity;
  if (gt) {
    const double gx = gt->number_or("x_ms2", 0.0, -100, 100, "m/s^2");
    const double gy = gt->number_or("y_ms2", 0.0, -100, 100, "m/s^2");
    const double gn = gt->number_or("normal_ms2", units::g, -100, 100, "m/s^2");
    G.g0 = Eigen::Vector3d(gx, gy, -gn);
    G.amplitude = Eigen::Vector3d(gt->number_or("amplitude_x_ms2", 0.0, -100, 100, "m/s^2"),
                                  gt->number_or("amplitude_y_ms2", 0.0, -100, 100, "m/s^2"),
                                  -gt->number_or("amplitude_normal_ms2", 0.0, -100, 100, "m/s^2"));
    G.period = gt->number_or("period_s", 1.0, 1e-3, 1e6, "s");
    G.phase = units::deg_to_rad(gt->number_or("phase_deg", 0.0, -360, 360, "deg"));
    if (gt->has("table_t_s")) {
      G.table_t = gt->numbers("table_t_s", -1e6, 1e6, "s", 2);
      auto tx = gt->numbers("table_x_ms2", -100, 100, "m/s^2", G.table_t.size(), G.table_t.size());
      auto ty = gt->numbers("table_y_ms2", -100, 100, "m/s^2", G.table_t.size(), G.table_t.size());
      auto tn = gt->numbers("table_normal_ms2", -100, 100, "m/s^2", G.table_t.size(), G.table_t.size());
      for (size_t k = 1; k < G.table_t.size(); ++k)
        if (!(G.table_t[k] > G.table_t[k - 1])) gt->fail("table_t_s", "strictly increasing times");
      for (size_t k = 0; k < G.table_t.size(); ++k) G.table_g.emplace_back(tx[k], ty[k], -tn[k]);
    }
  }

  // Numerics
  Params& p = sc.params;
  if (auto nt = root.table_opt("numerics")) {
    p.order = int(nt->integer_or("order", 2, 1, 2));
    p.cfl = nt->number_or("cfl", 0.45, 1e-3, 0.5, "1");
    p.h_min = nt->number_or("min_depth_m", 1e-5, 0.0, 1.0, "m");
    p.max_substeps = nt->integer_or("max_substeps", 200000, 1, 100000000);
    p.gn_floor = nt->number_or("gn_floor_ms2", 0.05 * units::g, 1e-6, 100, "m/s^2");
    p.h_valid_max = nt->number_or("max_depth_m", inf, 0.0, inf, "m");
    p.h_abort = nt->number_or("abort_depth_m", inf, 1e-6, inf, "m");
    p.u_abort = nt->number_or("abort_speed_ms", p.u_abort, 1e-6, inf, "m/s");
  }

  // Output times
  auto out = root.table("output");
  const double t_end = out.number("t_end_s", 1e-9, 1e7, "s");
  const double dt_out = out.number("dt_s", 1e-9, 1e7, "s");
  const double nout = std::round(t_end / dt_out);
  if (nout < 1 || std::abs(nout * dt_out - t_end) > 1e-9 * t_end || nout > 1e6)
    out.fail("dt_s", fmt::format("a divisor of t_end_s = {} s (at most 1e6 output steps)", t_end));
  for (long k = 0; k <= long(nout); ++k) sc.times.push_back(t_end * double(k) / nout);

  // Initial state
  sc.h0.assign(d.fluid.size(), 0.0), sc.hu0 = sc.h0, sc.hv0 = sc.h0;
  if (auto it = root.table_opt("initial")) {
    const bool has_level = it->has("level_m"), has_depth = it->has("depth_m");
    if (has_level && has_depth) it->fail("depth_m", "either level_m (still water at rest) or depth_m, not both");
    const double u0 = it->number_or("u_ms", 0.0, -1e3, 1e3, "m/s"), v0 = it->number_or("v_ms", 0.0, -1e3, 1e3, "m/s");
    const double amp = it->number_or("cosine_amplitude_m", 0.0, -1e3, 1e3, "m");
    const int mode = int(it->integer_or("cosine_mode", 1, 1, 1000));
    if (has_level) {
      sc.at_rest = true;
      sc.level = it->number("level_m", -1e4, 1e4, "m");
      // A still-water level below the whole bed (the bed slopes or blocks raise it everywhere)
      // would start a dry tank: surely a mistake in the file.
      double zmin = 1e300;
      for (size_t k = 0; k < d.zb.size(); ++k)
        if (d.fluid[k]) zmin = std::min(zmin, d.zb[k]);
      if (!(sc.level > zmin))
        it->fail("level_m", fmt::format("a level above the lowest bed of the tank ({:.4g} m): the tank would start dry", zmin));
      if (amp != 0 || u0 != 0 || v0 != 0) it->fail("level_m", "still water: no cosine_amplitude_m, u_ms or v_ms");
    }
    const double depth = has_depth ? it->number("depth_m", 0, 1e4, "m") : 0.0;
    for (int j = 0; j < d.ny; ++j)
      for (int i = 0; i < d.nx; ++i) {
        const size_t k = size_t(j) * d.nx + i;
        if (!d.fluid[k]) continue;
        double hh = depth;
        if (hh > 0) hh = std::max(0.0, hh + amp * std::cos(mode * units::pi * (d.xc(i) - d.x0) / L));
        sc.h0[k] = hh, sc.hu0[k] = hh * u0, sc.hv0[k] = hh * v0;
      }
    auto cols = it->tables("columns");
    for (auto& c : cols) {
      const double hd = c.number("depth_m", 0, 1e4, "m");
      const double cu = c.number_or("u_ms", 0.0, -1e3, 1e3, "m/s"), cv = c.number_or("v_ms", 0.0, -1e3, 1e3, "m/s");
      const bool round = c.has("radius_m");
      double r = 0, cx = 0, cy = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
      if (round) {
        r = c.number("radius_m", 0, 1e5, "m");
        cx = c.number("center_x_m", -1e5, 1e5, "m");
        cy = c.number("center_y_m", -1e5, 1e5, "m");
      } else {
        x0 = c.number("x_min_m", -1e5, 1e5, "m");
        x1 = c.number("x_max_m", x0, 1e5, "m");
        y0 = c.number_or("y_min_m", -1e5, -1e5, 1e5, "m");
        y1 = c.number_or("y_max_m", 1e5, y0, 1e5, "m");
      }
      for (int j = 0; j < d.ny; ++j)
        for (int i = 0; i < d.nx; ++i) {
          const size_t k = size_t(j) * d.nx + i;
          const double x = d.xc(i), y = d.yc(j);
          const bool in = round ? (x - cx) * (x - cx) + (y - cy) * (y - cy) < r * r
                                : x > x0 && x < x1 && y > y0 && y < y1;
          if (in && d.fluid[k]) sc.h0[k] = hd, sc.hu0[k] = hd * cu, sc.hv0[k] = hd * cv;
        }
    }
  }

  // A tank with no water and no way for water to come in would run to t_end_s dry, with every
  // load zero: surely a mistake in the file.
  if (!sc.at_rest && !any_inflow && std::all_of(sc.h0.begin(), sc.h0.end(), [](double h) { return h <= 0.0; }))
    root.fail("initial", "water in the tank (initial.depth_m > 0, initial.columns, initial.level_m above the bed or an "
                         "inflow side): the tank would stay dry");

  // Probes
  for (auto& t : root.tables("probes")) {
    DepthProbe pr;
    pr.name = t.string("name");
    pr.x = t.number("x_m", d.x0, d.x0 + L, "m");
    pr.y = t.number("y_m", d.y0, d.y0 + W, "m");
    pr.i = std::min(d.nx - 1, int(std::floor((pr.x - d.x0) / d.dx)));
    pr.j = std::min(d.ny - 1, int(std::floor((pr.y - d.y0) / d.dy)));
    sc.probes.push_back(pr);
  }
  for (auto& t : root.tables("force_probes")) {
    ForceProbe fp;
    fp.name = t.string("name");
    const std::string pn = t.string("panel");
    auto itp = panel_of.find(pn);
    if (itp == panel_of.end()) {
      std::string list;
      for (auto& n : sc.panel_names) list += (list.empty() ? "" : ", ") + n;
      t.fail("panel", "one of the wall panels: " + list);
    }
    fp.panel = itp->second;
    sc.force_probes.push_back(fp);
  }
  if (std::isinf(p.h_abort)) {
    // Ten times the deepest water the set-up holds or lets in, or its walls (docs/deckflow.md).
    double top = std::max({1.0, wall_h, in_h, sc.at_rest ? sc.level - *std::min_element(d.zb.begin(), d.zb.end()) : 0.0});
    for (double h : sc.h0) top = std::max(top, h);
    p.h_abort = 10.0 * top;
  }
  file.check_unknown();
  sc.resolved = file.resolved();
  return sc;
}

ScenarioResult run_scenario(const Scenario& sc, const RunOptions& opt, const Provenance* prov) {
  Params p = sc.params;
  if (opt.threads > 0) p.threads = opt.threads;
  if (!opt.out.empty())
    check_run_size(estimate_run(sc.domain, sc.times.size(), opt.field_every, 0), opt.max_output_gb, opt.max_memory_gb,
                   "scenario " + sc.source.string());
  Solver s(sc.domain, p, *sc.gravity);
  s.set_time(sc.times.front());
  if (sc.at_rest) s.set_at_rest(sc.level);
  else s.set_state(sc.h0, sc.hu0, sc.hv0);
  ScenarioResult r;
  Recorder rec(s, opt.field_every, sc.times.size());
  std::vector<double> wf, ww;
  auto sample = [&]() {
    r.t.push_back(s.time());
    std::vector<double> dv;
    for (auto& pr : sc.probes) dv.push_back(s.h_at(pr.i, pr.j));
    r.depth.push_back(dv);
    s.wall_forces_now(wf, ww);
    std::vector<double> fv;
    for (auto& fp : sc.force_probes) fv.push_back(wf[size_t(fp.panel)]);
    r.force.push_back(fv);
    r.volume.push_back(s.volume());
    r.inflow.push_back(s.inflow());
    r.outflow.push_back(s.outflow());
  };
  s.reset_interval(true);
  rec.record();
  sample();
  Progress prog("deckflow scenario " + sc.name, sc.times.back());
  for (size_t k = 1; k < sc.times.size(); ++k) {
    s.reset_interval(false);
    s.advance_to(sc.times[k]);
    rec.record();
    sample();
    prog.update(s.time());
  }
  prog.finish();
  r.h = s.h(), r.hu = s.hu(), r.hv = s.hv();
  r.mass_error = rec.mass_error();
  r.substeps = s.total_substeps();
  spdlog::info("{}: {} sub-steps, volume {:.6g} m^3, inflow {:.6g}, outflow {:.6g}, mass error {:.3g}", sc.name,
               r.substeps, s.volume(), s.inflow(), s.outflow(), r.mass_error);

  if (!opt.out.empty()) {
    Provenance pv = prov ? *prov : Provenance::make("deckflow scenario", "");
    if (pv.input_paths.empty()) pv.add_input(sc.source);
    pv.resolved_inputs = sc.resolved;
    h5::Writer w(opt.out, "greenwater.deckflow", pv);
    rec.write(w, sc.name, sc.panel_names);
    if (!sc.probes.empty()) {
      std::vector<std::string> names;
      std::vector<double> pts, dep;
      for (auto& pr : sc.probes) names.push_back(pr.name), pts.push_back(pr.x), pts.push_back(pr.y);
      for (auto& row : r.depth) dep.insert(dep.end(), row.begin(), row.end());
      w.write("/probes/depth_names", names);
      w.write("/probes/depth_points", pts.data(), {sc.probes.size(), 2});
      w.write("/probes/depth", dep.data(), {r.t.size(), sc.probes.size()});
    }
    if (!sc.force_probes.empty()) {
      std::vector<std::string> names;
      std::vector<double> fv;
      for (auto& fp : sc.force_probes) names.push_back(fp.name);
      for (auto& row : r.force) fv.insert(fv.end(), row.begin(), row.end());
      w.write("/probes/force_names", names);
      w.write("/probes/force", fv.data(), {r.t.size(), sc.force_probes.size()});
    }
    w.commit();
    write_xdmf(opt.out, sc.domain, rec.field_times());
  }
  if (!opt.probes_csv.empty()) {
    fs::path tmp = opt.probes_csv.string() + ".tmp";
    {
      std::ofstream o(tmp);
      if (!o) throw IoError(tmp.string(), "cannot write");
      o << "t";
      for (auto& pr : sc.probes) o << "," << pr.name;
      for (auto& fp : sc.force_probes) o << "," << fp.name;
      o << "\n";
      for (size_t k = 0; k < r.t.size(); ++k) {
        o << fmt::format("{:.17g}", r.t[k]);
        for (double v : r.depth[k]) o << fmt::format(",{:.17g}", v);
        for (double v : r.force[k]) o << fmt::format(",{:.17g}", v);
        o << "\n";
      }
      if (!o) throw IoError(tmp.string(), "write failed");
    }
    std::error_code ec;
    fs::rename(tmp, opt.probes_csv, ec);
    if (ec) throw IoError(opt.probes_csv.string(), "cannot rename from " + tmp.string());
  }
  return r;
}

}  // namespace gw::deckflow
