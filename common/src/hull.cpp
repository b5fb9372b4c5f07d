#include "gw/hull.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "gw/errors.h"
#include "gw/hydrostatics.h"
#include "gw/mesh_io.h"

namespace gw {

namespace {
double clamp01(double u) { return std::clamp(u, 0.0, 1.0); }
double smoothstep(double u) {
  u = clamp01(u);
  return u * u * (3 - 2 * u);
}
// Section exponent m(x): m_mid at the maximum beam, blending quadratically to the end values.
double section_m(const HullForm& h, double x) {
  const double L2 = 0.5 * h.lwl;
  if (x >= h.wp_x_max) {
    double u = clamp01((x - h.wp_x_max) / (L2 - h.wp_x_max));
    return h.sec_m_fwd + (h.sec_m_mid - h.sec_m_fwd) * (1 - std::pow(u, h.sec_blend));
  }
  double u = clamp01((h.wp_x_max - x) / (h.wp_x_max + L2));
  return h.sec_m_aft + (h.sec_m_mid - h.sec_m_aft) * (1 - std::pow(u, h.sec_blend));
}
// Dome: ellipsoid centred on the keel line (dome_x, 0, -draft), semi-axes (length/2, width/2,
// dome_depth): its lower half hangs below the keel to -(draft + dome_depth), its upper half
// lies (mostly) inside the hull, and the section is the union of the two.
double dome_c(const HullForm& h) { return h.dome_depth; }
double dome_half_breadth(const HullForm& h, double x, double z) {
  if (!h.dome) return 0.0;
  const double a = 0.5 * h.dome_length, c = dome_c(h);
  const double zc = -h.draft;
  double r = 1 - std::pow((x - h.dome_x) / a, 2) - std::pow((z - zc) / c, 2);
  return r > 0 ? 0.5 * h.dome_width * std::sqrt(r) : 0.0;
}
double dome_bottom(const HullForm& h, double x) {
  if (!h.dome) return 0.0;
  const double a = 0.5 * h.dome_length;
  double r = 1 - std::pow((x - h.dome_x) / a, 2);
  return r > 0 ? -h.draft - dome_c(h) * std::sqrt(r) : 0.0;
}
}  // namespace

double hull_x_aft(const HullForm& h) { return -0.5 * h.lwl; }
double hull_x_head(const HullForm& h) { return 0.5 * h.lwl + h.bow_overhang; }
double hull_max_draft(const HullForm& h) { return h.draft + (h.dome ? h.dome_depth : 0.0); }

double hull_wl_half_breadth(const HullForm& h, double x) {
  const double L2 = 0.5 * h.lwl, xm = h.wp_x_max;
  if (x < -L2 - 1e-12 || x > L2 + 1e-12) return 0.0;
  const double half = 0.5 * h.bwl;
  if (x >= xm) {
    const double lf = L2 - xm, flat = h.wp_parallel * lf;
    double u = clamp01((x - xm - flat) / (lf - flat));
    return half * (1 - std::pow(u, h.wp_exp_fwd));
  }
  const double la = xm + L2, flat = h.wp_parallel * la;
  double u = clamp01((xm - flat - x) / (la - flat));
  return half * (h.transom_beam + (1 - h.transom_beam) * (1 - std::pow(u, h.wp_exp_aft)));
}

double hull_keel_depth(const HullForm& h, double x) {
  const double L2 = 0.5 * h.lwl;
  if (x < -L2 - 1e-12 || x > L2 + 1e-12) return 0.0;
  const double lff = h.forefoot * h.lwl, lrun = h.run * h.lwl;
  if (x > L2 - lff) {
    double u = clamp01((x - (L2 - lff)) / lff);
    return h.draft * std::sqrt(std::max(0.0, 1 - u * u));
  }
  if (x < -L2 + lrun) {
    double u = clamp01((-L2 + lrun - x) / lrun);
    const double ttr = h.transom_draft * h.draft;
    return ttr + (h.draft - ttr) * (1 - u * u);
  }
  return h.draft;
}

double hull_bottom_z(const HullForm& h, double x) {
  double zk = -hull_keel_depth(h, x);
  if (x > 0.5 * h.lwl) zk = hull_stem_z(h, x);
  return std::min(zk, dome_bottom(h, x));
}

double hull_deck_height(const HullForm& h, double x) {
  // Straight-line sheer from sheer_start_x to the FP (continued over the overhang), plus a
  // forecastle of forecastle_height whose break is ramped over a length equal to its height.
  const double L2 = 0.5 * h.lwl;
  const double base_bow = h.bow_height - h.forecastle_height;
  double z = h.freeboard_mid;
  if (x > h.sheer_start_x) z += (base_bow - h.freeboard_mid) * (x - h.sheer_start_x) / (L2 - h.sheer_start_x);
  if (h.forecastle_length > 0 && h.forecastle_height > 0) {
    const double xb = L2 - h.forecastle_length;
    z += h.forecastle_height * smoothstep((x - (xb - h.forecastle_height)) / h.forecastle_height);
  }
  return z;
}

double hull_deck_half_breadth(const HullForm& h, double x) {
  const double half = 0.5 * h.beam_max, xm = h.deck_x_max, xh = hull_x_head(h), L2 = 0.5 * h.lwl;
  double bd;
  if (x >= xm) {
    double u = clamp01((x - xm) / (xh - xm));
    bd = half * (1 - std::pow(u, h.deck_exp_fwd));
  } else {
    double u = clamp01((xm - x) / (xm + L2));
    bd = half * (1 - (1 - h.deck_transom) * u * u);
  }
  return std::max(bd, hull_wl_half_breadth(h, x));  // no tumblehome
}

double hull_max_deck_half_breadth(const HullForm& h) {
  const double xa = -0.5 * h.lwl, xh = hull_x_head(h);
  double b = 0;
  for (int i = 0; i <= 1000; ++i) b = std::max(b, hull_deck_half_breadth(h, xa + (xh - xa) * i / 1000));
  return b;
}

double hull_stem_z(const HullForm& h, double x) {
  const double L2 = 0.5 * h.lwl;
  if (x <= L2) return 0.0;
  const double xh = hull_x_head(h);
  return hull_deck_height(h, xh) * clamp01((x - L2) / (xh - L2));
}

double hull_half_breadth(const HullForm& h, double x, double z) {
  const double L2 = 0.5 * h.lwl;
  if (z <= 0) {
    double y = 0;
    const double T = hull_keel_depth(h, x);
    if (T > 0 && -z < T) {
      const double zeta = -z / T;
      y = hull_wl_half_breadth(h, x) * std::pow(std::max(0.0, 1 - std::pow(zeta, section_m(h, x))), 1.0 / h.sec_q);
      if (h.wl_flare > 0) {
        const double u = std::min(1.0, zeta / h.wl_flare_depth);
        y *= 1 - h.wl_flare * (1 - (1 - u) * (1 - u));
      }
    }
    return std::max(y, dome_half_breadth(h, x, z));
  }
  const double z0 = x > L2 ? hull_stem_z(h, x) : 0.0;
  const double zd = hull_deck_height(h, x);
  if (z < z0) return 0.0;
  const double b = hull_wl_half_breadth(h, x), bd = hull_deck_half_breadth(h, x);
  if (zd - z0 <= 1e-12) return bd;  // stem head
  const double eta = clamp01((z - z0) / (zd - z0));
  return b + (bd - b) * std::pow(eta, h.flare_exp);
}

namespace {

void validate(const HullForm& h) {
  auto bad = [](const std::string& what) { throw BadInput("hull form", what, "a consistent hull form"); };
  if (!(h.lwl > 0 && h.bwl > 0 && h.draft > 0)) bad("lwl, bwl, draft must be > 0");
  if (!(h.beam_max >= h.bwl)) bad("beam_max must be >= bwl");
  if (!(std::abs(h.wp_x_max) < 0.4 * h.lwl)) bad("wp_x_max must lie within 0.4 lwl of midships");
  if (!(h.freeboard_mid > 0 && h.bow_height > 0)) bad("freeboard and bow height must be > 0");
  if (!(h.sheer_start_x < 0.5 * h.lwl)) bad("sheer_start_x must lie aft of the FP");
}

// Girth points of the section at x below the waterline: n+1 points from the bottom (y = 0) to
// z = 0, equally spaced in arc length of the curve scaled by (b, T) so that the bilge is
// resolved as finely as the sides.
std::vector<Eigen::Vector2d> girth_below(const HullForm& h, double x, int n) {
  const double zb = hull_bottom_z(h, x);
  std::vector<Eigen::Vector2d> out;
  if (zb >= 0) {
    out.assign(n + 1, Eigen::Vector2d(0, 0));
    return out;
  }
  const int fine = 400;
  std::vector<Eigen::Vector2d> c(fine + 1);
  std::vector<double> s(fine + 1, 0.0);
  const double ys = std::max(1e-9, std::max(hull_wl_half_breadth(h, x), 0.5 * h.dome_width * h.dome));
  for (int k = 0; k <= fine; ++k) {
    // cosine spacing in z concentrates the fine samples at the bottom and the waterline
    double t = 0.5 * (1 - std::cos(M_PI * k / fine));
    double z = zb * (1 - t);
    c[k] = Eigen::Vector2d(k == 0 ? 0.0 : hull_half_breadth(h, x, z), z);
    if (k > 0) {
      double dy = (c[k].x() - c[k - 1].x()) / ys, dz = (c[k].y() - c[k - 1].y()) / (-zb);
      s[k] = s[k - 1] + std::hypot(dy, dz);
    }
  }
  c[fine].y() = 0.0;
  out.reserve(n + 1);
  int seg = 0;
  for (int j = 0; j <= n; ++j) {
    double target = s[fine] * j / n;
    while (seg < fine - 1 && s[seg + 1] < target) ++seg;
    double w = s[seg + 1] > s[seg] ? (target - s[seg]) / (s[seg + 1] - s[seg]) : 0.0;
    w = clamp01(w);
    Eigen::Vector2d p = c[seg] + w * (c[seg + 1] - c[seg]);
    // put the point back on the curve at its z (the chord sits inside it)
    if (j > 0 && j < n) p.x() = hull_half_breadth(h, x, p.y());
    if (j == 0) p = Eigen::Vector2d(0, zb);
    if (j == n) p = Eigen::Vector2d(hull_wl_half_breadth(h, x), 0.0);
    out.push_back(p);
  }
  return out;
}

std::vector<Eigen::Vector2d> girth_above(const HullForm& h, double x, int n) {
  const double L2 = 0.5 * h.lwl;
  const double z0 = x > L2 ? hull_stem_z(h, x) : 0.0;
  const double zd = hull_deck_height(h, x);
  std::vector<Eigen::Vector2d> out;
  for (int k = 0; k <= n; ++k) {
    double z = z0 + (zd - z0) * k / n;
    out.emplace_back(hull_half_breadth(h, x, z), z);
  }
  out.front() = Eigen::Vector2d(x > L2 ? 0.0 : hull_wl_half_breadth(h, x), z0);
  out.back() = Eigen::Vector2d(hull_deck_half_breadth(h, x), zd);
  return out;
}

}  // namespace

Mesh hull_mesh(const HullForm& h, const HullMeshOptions& o, bool half) {
  validate(h);
  const double L2 = 0.5 * h.lwl, xh = hull_x_head(h);
  const int nb = std::max(4, o.stations), no = h.bow_overhang > 0 ? std::max(1, o.overhang_stations) : 0;
  const int gb = std::max(2, o.girth_below), ga = std::max(1, o.girth_above);
  const int nd = o.camber_m > 0 ? std::max(1, o.deck_across) : 1;
  // Stations: half linear, half cosine spacing (finer at the ends), then the overhang.
  std::vector<double> xs;
  for (int i = 0; i <= nb; ++i) {
    double t = static_cast<double>(i) / nb;
    xs.push_back(-L2 + h.lwl * (0.5 * t + 0.25 * (1 - std::cos(M_PI * t))));
  }
  xs.front() = -L2;
  xs.back() = L2;
  if (h.dome) {
    // a station through the deepest point of the dome, so the mesh reaches the full draught
    auto it = std::min_element(xs.begin() + 1, xs.end() - 1,
                               [&](double a, double b) { return std::abs(a - h.dome_x) < std::abs(b - h.dome_x); });
    *it = h.dome_x;
  }
  for (int i = 1; i <= no; ++i) xs.push_back(L2 + (xh - L2) * i / no);

  Mesh m;
  m.source = "parametric hull";
  auto add = [&](double x, double y, double z) {
    m.vertices.emplace_back(x, y, z);
    return static_cast<int>(m.vertices.size()) - 1;
  };
  const int ns = static_cast<int>(xs.size());
  // Port-side grid: column j from the bottom (0) through the waterline (gb) to the deck edge
  // (gb + ga); stations beyond the FP have no underwater part (their bottom is the stem).
  std::vector<std::vector<int>> side(ns);
  for (int i = 0; i < ns; ++i) {
    const double x = xs[i];
    std::vector<Eigen::Vector2d> col;
    if (x <= L2 + 1e-12) col = girth_below(h, x, gb);
    auto up = girth_above(h, x, ga);
    if (!col.empty()) col.insert(col.end(), up.begin() + 1, up.end());
    else col = up;
    for (auto& p : col) side[i].push_back(add(x, p.x(), p.y()));
  }
  auto quad = [&](int a, int b, int c, int d) { m.faces.push_back({a, b, c, d}); };
  for (int i = 0; i + 1 < ns; ++i) {
    const auto& A = side[i];
    const auto& B = side[i + 1];
    const int na = static_cast<int>(A.size()), nbb = static_cast<int>(B.size());
    if (na == nbb) {
      for (int j = 0; j + 1 < na; ++j) quad(A[j], A[j + 1], B[j + 1], B[j]);
    } else {
      // FP station (with underwater rows, all on the stem point) to the first overhang station.
      const int off = na - nbb;  // A's rows below the waterline collapse onto the stem point
      for (int j = 0; j + 1 < nbb; ++j) quad(A[j + off], A[j + off + 1], B[j + 1], B[j]);
    }
  }
  // Deck (port half): rows from the centreline (k = 0) to the deck edge (k = nd). One round of
  // beam (rise camber_m over the widest half-breadth b0) at every station, as DeckModel::z_deck.
  std::vector<std::vector<int>> deck(ns);
  const double b0 = hull_max_deck_half_breadth(h);
  for (int i = 0; i < ns; ++i) {
    const double x = xs[i], bd = hull_deck_half_breadth(h, x), zd = hull_deck_height(h, x);
    // The stem head is a point: no camber there (a vertical cap on y = 0 would be a fin).
    const double camber = i + 1 == ns || !(b0 > 0) ? 0.0 : o.camber_m * (bd / b0) * (bd / b0);
    for (int k = 0; k < nd; ++k) {
      double s = static_cast<double>(k) / nd;
      deck[i].push_back(add(x, bd * s, zd + camber * (1 - s * s)));
    }
    deck[i].push_back(side[i].back());
  }
  for (int i = 0; i + 1 < ns; ++i)
    for (int k = 0; k < nd; ++k) quad(deck[i][k], deck[i + 1][k], deck[i + 1][k + 1], deck[i][k + 1]);
  // Transom (x = -L/2): strips between the outer chain (side girth, then the deck line inward)
  // and its projection on the centreline.
  {
    const double x = xs[0];
    std::vector<int> outer = side[0];
    for (int k = nd - 1; k >= 0; --k) outer.push_back(deck[0][k]);
    std::vector<int> cl;
    for (int id : outer) cl.push_back(add(x, 0.0, m.vertices[id].z()));
    for (size_t k = 0; k + 1 < outer.size(); ++k) quad(outer[k], cl[k], cl[k + 1], outer[k + 1]);
  }
  {
    // the same tolerance mirror_y and the readers use, so the half mesh is what they rebuild
    const double tol = 1e-6 * std::hypot(xh + L2, h.beam_max, hull_max_draft(h) + hull_deck_height(h, xh));
    for (auto& v : m.vertices)
      if (std::abs(v.y()) <= tol) v.y() = 0.0;
    m = weld(m, tol);
  }
  m.half_y = true;
  m.source = "parametric hull";
  if (!half) {
    m = mirror_y(m);
    m.source = "parametric hull";
  }
  return m;
}

Mesh hull_wetted_mesh(const HullForm& h, const HullMeshOptions& o, bool half) {
  Mesh c = hull_mesh(h, o, half);
  Mesh w;
  w.source = "parametric hull (wetted surface)";
  w.half_y = c.half_y;
  const double tol = 1e-9 * h.lwl;
  std::vector<int> remap(c.vertices.size(), -1);
  for (const auto& f : c.faces) {
    bool below = true;
    for (int k = 0; k < 4; ++k) below &= c.vertices[f[k]].z() <= tol;
    if (!below) continue;
    std::array<int, 4> g;
    for (int k = 0; k < 4; ++k) {
      int& r = remap[f[k]];
      if (r < 0) {
        r = static_cast<int>(w.vertices.size());
        Eigen::Vector3d v = c.vertices[f[k]];
        v.z() = std::min(v.z(), 0.0);
        w.vertices.push_back(v);
      }
      g[k] = r;
    }
    w.faces.push_back(g);
  }
  return w;
}

// A mesh exported in another length unit (mm, cm, inches, feet) reads as a ship of absurd
// size; its length against Table 1's waterline length says so before any result does.
static void check_mesh_scale(const Mesh& m, const Ship& s) {
  double lo = m.vertices.front().x(), hi = lo;
  for (const auto& v : m.vertices) lo = std::min(lo, v.x()), hi = std::max(hi, v.x());
  const double len = hi - lo, lwl = s.table1.LWL, r = len / lwl;
  if (r >= 0.5 && r <= 2.0) return;
  std::string unit;
  for (auto [name, f] : {std::pair<const char*, double>{"millimetres", 1000.0}, {"centimetres", 100.0},
                         {"inches", 1.0 / 0.0254}, {"feet", 1.0 / 0.3048}})
    if (std::abs(r / f - 1) < 0.3) unit = fmt::format(" (a mesh in {}?)", name);
  throw BadFile(m.source, fmt::format("the mesh is {:.6g} m long, {:.4g} x table1.lwl_m = {:.6g} m of {}{}; expected "
                                      "a hull mesh in metres (GDF: ULEN scales it)",
                                      len, r, lwl, s.source.string(), unit));
}

Mesh ship_hull_mesh(const Ship& s, const HullMeshOptions& o, bool half) {
  if (s.mesh_file) {
    Mesh m = read_mesh(*s.mesh_file);
    check_hull_mesh(m);
    check_mesh_scale(m, s);
    if (!half && m.half_y) m = mirror_y(m);
    return m;
  }
  return hull_mesh(s.hull, o, half);
}

Mesh ship_wetted_mesh(const Ship& s, const HullMeshOptions& o, bool half) {
  if (s.mesh_file) {
    Mesh m = ship_hull_mesh(s, o, true);
    Mesh w = clip_below_waterline(m);
    if (!half && w.half_y) w = mirror_y(w);
    return w;
  }
  return hull_wetted_mesh(s.hull, o, half);
}

std::vector<Table1Row> compare_table1(const Ship& s, const Hydrostatics& hs) {
  const Table1& t = s.table1;
  const double xo = t.x_origin_m;
  const double gml = hs.cob.z() + hs.bml - t.VCG, gmt = hs.cob.z() + hs.bmt - t.VCG;
  std::vector<Table1Row> rows;
  auto rel = [&](const char* sym, const char* unit, double c, double v, double tol) {
    Table1Row r{sym, unit, c, v, (c - v) / v, tol, true, true};
    r.pass = tol <= 0 || std::abs(r.deviation) <= tol;
    rows.push_back(r);
  };
  auto abs_ = [&](const char* sym, const char* unit, double c, double v, double tol) {
    Table1Row r{sym, unit, c, v, c - v, tol, false, true};
    r.pass = tol <= 0 || std::abs(r.deviation) <= tol;
    rows.push_back(r);
  };
  rel("S", "m^2", hs.wetted_area, t.S, 0.05);
  rel("V", "m^3", hs.volume, t.V, 0.02);
  abs_("LCB", "m", hs.cob.x() - xo, t.LCB, 0.01 * t.LWL);
  rel("VCB", "m", hs.cob.z(), t.VCB, 0.05);
  rel("Awp", "m^2", hs.waterplane_area, t.Awp, 0.02);
  abs_("LCF", "m", hs.lcf - xo, t.LCF, 0.01 * t.LWL);
  rel("BML", "m", hs.bml, t.BML, 0.05);
  abs_("BMT", "m", hs.bmt, t.BMT, 0.0);
  abs_("VCG", "m", t.VCG, t.VCG, 0.0);
  rel("GML", "m", gml, t.GML, 0.0);
  abs_("GMT", "m", gmt, t.GMT, 0.05);
  rel("LWL", "m", hs.lwl, t.LWL, 0.02);
  rel("BWL", "m", hs.bwl, t.BWL, 0.02);
  abs_("T", "m", hs.draft, t.T, 0.0);
  return rows;
}

// ------------------------------------------------------------------------------- fitting

namespace {

struct Param {
  double HullForm::*field;
  double lo, hi;
  const char* name;
};

}  // namespace

namespace {
double lm_fit(HullForm& h, const Table1& t, const HullMeshOptions& o, std::vector<std::string>* log) {
  const double L = h.lwl;
  std::vector<Param> ps = {
      {&HullForm::wp_x_max, -0.15 * L, 0.15 * L, "wp_x_max"},
      {&HullForm::wp_exp_fwd, 0.6, 12.0, "wp_exp_fwd"},
      {&HullForm::wp_exp_aft, 0.6, 12.0, "wp_exp_aft"},
      {&HullForm::wp_parallel, 0.0, 0.7, "wp_parallel"},
      {&HullForm::transom_beam, 0.0, 0.95, "transom_beam"},
      {&HullForm::sec_m_mid, 1.2, 30.0, "sec_m_mid"},
      {&HullForm::sec_m_fwd, 0.8, 10.0, "sec_m_fwd"},
      {&HullForm::sec_m_aft, 0.8, 20.0, "sec_m_aft"},
      {&HullForm::sec_q, 0.8, 12.0, "sec_q"},
      {&HullForm::transom_draft, 0.02, 0.6, "transom_draft"},
      {&HullForm::sec_blend, 0.3, 8.0, "sec_blend"},
      {&HullForm::wl_flare, 0.0, 0.4, "wl_flare"},
      {&HullForm::wl_flare_depth, 0.6, 1.0, "wl_flare_depth"},
      {&HullForm::run, 0.05, 0.5, "run"},
      {&HullForm::forefoot, 0.01, 0.2, "forefoot"},
  };
  // A dome needs the full keel depth over its length (load_ship checks it): keep the forefoot
  // forward of the dome.
  if (h.dome)
    ps.back().hi = std::max(ps.back().lo, std::min(ps.back().hi, 0.95 * (0.5 * L - (h.dome_x + 0.5 * h.dome_length)) / L));
  // Residuals scaled by their tolerance (a residual of 1 = at the acceptance limit / 4).
  const double xo = t.x_origin_m;
  auto residuals = [&](const HullForm& hf) {
    Hydrostatics hs = hydrostatics(hull_mesh(hf, o, true));
    std::vector<double> r;
    r.push_back((hs.volume - t.V) / (0.005 * t.V));
    r.push_back((hs.waterplane_area - t.Awp) / (0.005 * t.Awp));
    r.push_back((hs.cob.x() - (t.LCB + xo)) / (0.0025 * L));
    r.push_back((hs.lcf - (t.LCF + xo)) / (0.0025 * L));
    r.push_back((hs.cob.z() - t.VCB) / (0.0125 * std::abs(t.VCB)));
    r.push_back((hs.bml - t.BML) / (0.0125 * t.BML));
    r.push_back((hs.bmt - t.BMT) / (0.01));
    r.push_back((hs.cob.z() + hs.bmt - t.VCB - t.BMT) / 0.0125);  // GMT error (VCG is given)
    r.push_back((hs.wetted_area - t.S) / (0.0125 * t.S));
    return r;
  };
  auto get = [&](const HullForm& hf) {
    std::vector<double> p;
    for (auto& q : ps) p.push_back(hf.*(q.field));
    return p;
  };
  auto set = [&](HullForm& hf, const std::vector<double>& p) {
    for (size_t k = 0; k < ps.size(); ++k) hf.*(ps[k].field) = std::clamp(p[k], ps[k].lo, ps[k].hi);
  };
  auto norm2 = [](const std::vector<double>& r) {
    double s = 0;
    for (double v : r) s += v * v;
    return s;
  };
  std::vector<double> p = get(h);
  set(h, p);
  p = get(h);
  std::vector<double> r = residuals(h);
  double f = norm2(r), lambda = 1e-2;
  const int np = static_cast<int>(p.size()), nr = static_cast<int>(r.size());
  for (int it = 0; it < 80 && f > 1e-6; ++it) {
    std::vector<std::vector<double>> J(nr, std::vector<double>(np));
    for (int k = 0; k < np; ++k) {
      HullForm hk = h;
      std::vector<double> pk = p;
      double step = 1e-4 * std::max(1.0, std::abs(p[k]));
      if (pk[k] + step > ps[k].hi) step = -step;
      pk[k] += step;
      set(hk, pk);
      std::vector<double> rk = residuals(hk);
      for (int i = 0; i < nr; ++i) J[i][k] = (rk[i] - r[i]) / step;
    }
    // Normal equations, solved by Gaussian elimination with partial pivoting (small system).
    std::vector<std::vector<double>> JtJ(np, std::vector<double>(np, 0.0));
    std::vector<double> Jtr(np, 0.0);
    for (int a = 0; a < np; ++a) {
      for (int i = 0; i < nr; ++i) Jtr[a] += J[i][a] * r[i];
      for (int b = 0; b < np; ++b)
        for (int i = 0; i < nr; ++i) JtJ[a][b] += J[i][a] * J[i][b];
    }
    bool improved = false;
    for (int tries = 0; tries < 12 && !improved; ++tries) {
      std::vector<std::vector<double>> A = JtJ;
      std::vector<double> rhs(np);
      for (int k = 0; k < np; ++k) {
        A[k][k] += lambda * (A[k][k] + 1e-9);
        rhs[k] = -Jtr[k];
      }
      for (int c = 0; c < np; ++c) {
        int piv = c;
        for (int i = c + 1; i < np; ++i)
          if (std::abs(A[i][c]) > std::abs(A[piv][c])) piv = i;
        std::swap(A[c], A[piv]);
        std::swap(rhs[c], rhs[piv]);
        for (int i = c + 1; i < np; ++i) {
          double f2 = A[i][c] / A[c][c];
          for (int k = c; k < np; ++k) A[i][k] -= f2 * A[c][k];
          rhs[i] -= f2 * rhs[c];
        }
      }
      std::vector<double> dp(np);
      for (int c = np - 1; c >= 0; --c) {
        double v = rhs[c];
        for (int k = c + 1; k < np; ++k) v -= A[c][k] * dp[k];
        dp[c] = v / A[c][c];
      }
      std::vector<double> pn = p;
      for (int k = 0; k < np; ++k) pn[k] += dp[k];
      HullForm hn = h;
      set(hn, pn);
      std::vector<double> rn = residuals(hn);
      double fn = norm2(rn);
      if (fn < f) {
        h = hn;
        p = get(h);
        r = rn;
        f = fn;
        lambda = std::max(1e-7, lambda * 0.3);
        improved = true;
      } else {
        lambda *= 10;
      }
    }
    if (log) log->push_back(fmt::format("iteration {}: weighted residual {:.4g}, lambda {:.2g}", it, std::sqrt(f), lambda));
    if (!improved) break;
  }
  return std::sqrt(f);
}
}  // namespace

double fit_hull_form(HullForm& h, const Table1& t, const HullMeshOptions& o, std::vector<std::string>* log) {
  // Multi-start: the given form and two generic ones (moderate and full), best result kept.
  std::vector<HullForm> starts(3, h);
  starts[1].wp_x_max = 0;
  starts[1].wp_exp_fwd = 1.8, starts[1].wp_exp_aft = 2.5, starts[1].wp_parallel = 0.1, starts[1].transom_beam = 0.6;
  starts[1].sec_m_mid = 3, starts[1].sec_m_fwd = 1, starts[1].sec_m_aft = 1.5, starts[1].sec_q = 1.5;
  starts[1].sec_blend = 2, starts[1].transom_draft = 0.15, starts[1].run = 0.3, starts[1].forefoot = 0.04;
  starts[2] = starts[1];
  starts[2].wp_exp_fwd = 1.2, starts[2].wp_exp_aft = 4, starts[2].wp_parallel = 0.3, starts[2].transom_beam = 0.8;
  starts[2].sec_m_mid = 10, starts[2].sec_m_fwd = 0.8, starts[2].sec_m_aft = 1.2, starts[2].sec_q = 1.2;
  starts[2].sec_blend = 1, starts[2].transom_draft = 0.3, starts[2].run = 0.2, starts[2].forefoot = 0.04;
  double best = 1e300;
  HullForm best_h = h;
  for (size_t k = 0; k < starts.size(); ++k) {
    HullForm hk = starts[k];
    if (hk.dome) hk.forefoot = std::min(hk.forefoot, h.forefoot);
    double r = 1e300;
    try {
      r = lm_fit(hk, t, o, log);
    } catch (const Error&) {
      continue;  // a start that produced an invalid form
    }
    if (log) log->push_back(fmt::format("start {}: weighted residual {:.4g}", k, r));
    if (r < best) {
      best = r;
      best_h = hk;
    }
  }
  h = best_h;
  return best;
}

}  // namespace gw
