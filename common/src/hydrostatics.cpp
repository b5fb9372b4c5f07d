#include "gw/hydrostatics.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "gw/errors.h"
#include "gw/mesh_io.h"

namespace gw {

namespace {

struct Acc {
  double S = 0, V = 0, Mx = 0, My = 0, Mz = 0;          // volume moments
  double A = 0, Ax = 0, Ay = 0, Axx = 0, Ayy = 0, Axy = 0;  // waterplane moments
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, zmin = 1e300;
  bool any_wl = false;
  void wl_point(const Eigen::Vector3d& p) {
    any_wl = true;
    xmin = std::min(xmin, p.x());
    xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y());
    ymax = std::max(ymax, p.y());
  }
  // One triangle entirely in z <= 0. Edge-midpoint rule: exact for quadratics on a triangle.
  void tri(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    Eigen::Vector3d N = 0.5 * (b - a).cross(c - a);
    double area = N.norm();
    if (area == 0) return;
    S += area;
    const Eigen::Vector3d m[3] = {0.5 * (a + b), 0.5 * (b + c), 0.5 * (c + a)};
    double fxz = 0, fyz = 0, fzz = 0, fx = 0, fy = 0, fxx = 0, fyy = 0, fxy = 0;
    for (const auto& p : m) {
      fxz += p.x() * p.z();
      fyz += p.y() * p.z();
      fzz += 0.5 * p.z() * p.z();
      fx += p.x();
      fy += p.y();
      fxx += p.x() * p.x();
      fyy += p.y() * p.y();
      fxy += p.x() * p.y();
    }
    const double nz3 = N.z() / 3.0;  // n_z dA, times the 1/3 of the rule
    V += N.z() * (a.z() + b.z() + c.z()) / 3.0;
    Mx += nz3 * fxz;
    My += nz3 * fyz;
    Mz += nz3 * fzz;
    A -= N.z();
    Ax -= nz3 * fx;
    Ay -= nz3 * fy;
    Axx -= nz3 * fxx;
    Ayy -= nz3 * fyy;
    Axy -= nz3 * fxy;
    zmin = std::min({zmin, a.z(), b.z(), c.z()});
  }
  // Clip triangle at z = 0, keep z <= 0.
  void clipped(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double ztol) {
    const Eigen::Vector3d v[3] = {a, b, c};
    Eigen::Vector3d poly[4];
    int n = 0;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& p = v[k];
      const Eigen::Vector3d& q = v[(k + 1) % 3];
      const bool pin = p.z() <= 0, qin = q.z() <= 0;
      if (pin) {
        poly[n++] = p;
        if (std::abs(p.z()) <= ztol) wl_point(p);
      }
      if (pin != qin) {
        double t = p.z() / (p.z() - q.z());
        Eigen::Vector3d r = p + t * (q - p);
        r.z() = 0.0;
        poly[n++] = r;
        wl_point(r);
      }
    }
    for (int k = 1; k + 1 < n; ++k) tri(poly[0], poly[k], poly[k + 1]);
  }
};

Hydrostatics finish(const Acc& a, bool half, const std::string& source) {
  Hydrostatics h;
  const double f = half ? 2.0 : 1.0;
  h.volume = f * a.V;
  h.wetted_area = f * a.S;
  h.waterplane_area = f * a.A;
  if (!(h.volume > 0))
    throw BadFile(source, fmt::format("mesh displaces {:.6g} m^3 at the waterline; expected a hull crossing or below "
                                      "z = 0 with outward normals",
                                      h.volume));
  h.cob = Eigen::Vector3d(a.Mx / a.V, half ? 0.0 : a.My / a.V, a.Mz / a.V);
  if (a.A > 0) {
    h.lcf = a.Ax / a.A;
    h.tcf = half ? 0.0 : a.Ay / a.A;
    // Second moments about axes through the CF (parallel-axis theorem).
    h.i_t = f * (a.Ayy - a.A * h.tcf * h.tcf);
    h.i_l = f * (a.Axx - a.A * h.lcf * h.lcf);
    h.bmt = h.i_t / h.volume;
    h.bml = h.i_l / h.volume;
  }
  if (a.any_wl) {
    h.x_wl_min = a.xmin;
    h.x_wl_max = a.xmax;
    h.lwl = a.xmax - a.xmin;
    h.bwl = half ? 2.0 * std::max(std::abs(a.ymax), std::abs(a.ymin)) : a.ymax - a.ymin;
  }
  h.draft = -a.zmin;
  return h;
}

double diag_of(const Mesh& m) {
  if (m.vertices.empty()) return 0;
  Eigen::Vector3d lo = m.vertices[0], hi = lo;
  for (auto& v : m.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  return (hi - lo).norm();
}

template <class F>
void each_triangle(const Mesh& m, F&& f) {
  for (const auto& q : m.faces) {
    const int n = corner_count(q);
    if (n < 3) continue;
    if (q[2] == q[3] || q[3] == q[0]) {
      f(q[0], q[1], q[2]);
    } else if (q[1] == q[2]) {
      f(q[0], q[1], q[3]);
    } else if (q[0] == q[1]) {
      f(q[1], q[2], q[3]);
    } else {
      f(q[0], q[1], q[2]);
      f(q[0], q[2], q[3]);
    }
  }
}

}  // namespace

Hydrostatics hydrostatics(const Mesh& m, double heel, double dz) {
  const double c = std::cos(heel), s = std::sin(heel);
  std::vector<Eigen::Vector3d> v(m.vertices.size());
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& p = m.vertices[i];
    v[i] = Eigen::Vector3d(p.x(), c * p.y() - s * p.z(), s * p.y() + c * p.z() + dz);
  }
  const double ztol = 1e-9 * std::max(1.0, diag_of(m));
  Acc a;
  each_triangle(m, [&](int i, int j, int k) { a.clipped(v[i], v[j], v[k], ztol); });
  return finish(a, m.half_y, m.source);
}

Hydrostatics hydrostatics(const Mesh& m) { return hydrostatics(m, 0.0, 0.0); }

Righting righting_arm(const Mesh& closed0, const Eigen::Vector3d& cog, double heel) {
  const Mesh full = closed0.half_y ? mirror_y(closed0) : closed0;
  const double v0 = hydrostatics(full).volume;
  double dz = 0;
  Hydrostatics h;
  // Newton on the volume: dV/d(dz) = -Awp.
  for (int it = 0; it < 60; ++it) {
    h = hydrostatics(full, heel, dz);
    const double err = h.volume - v0;
    if (std::abs(err) <= 1e-13 * v0) break;
    if (!(h.waterplane_area > 0))
      throw NumericalFailure(fmt::format("{}: no waterplane at heel {:.3g} rad (hull submerged or emerged)", full.source, heel));
    dz += err / h.waterplane_area;
  }
  const double c = std::cos(heel), s = std::sin(heel);
  const double gy = c * cog.y() - s * cog.z();
  Righting r;
  r.gz = gy - h.cob.y();
  r.sinkage = dz;
  r.hs = h;
  return r;
}

Mesh clip_below_waterline(const Mesh& m) {
  Mesh out;
  out.source = m.source;
  out.half_y = m.half_y;
  auto add = [&](const Eigen::Vector3d& p) {
    out.vertices.push_back(p);
    return static_cast<int>(out.vertices.size()) - 1;
  };
  for (const auto& q : m.faces) {
    int c[4];
    int n = 0;
    for (int k = 0; k < 4; ++k)
      if (n == 0 || (q[k] != c[n - 1] && q[k] != c[0])) c[n++] = q[k];
    if (n < 3) continue;
    bool all_in = true, any_in = false;
    for (int k = 0; k < n; ++k) {
      bool in = m.vertices[c[k]].z() <= 0;
      all_in &= in;
      any_in |= in;
    }
    if (!any_in) continue;
    if (all_in) {
      std::array<int, 4> f;
      for (int k = 0; k < 4; ++k) f[k] = add(m.vertices[c[std::min(k, n - 1)]]);
      out.faces.push_back(f);
      continue;
    }
    // Sutherland-Hodgman against z <= 0, then split into quads/triangles (fan).
    std::vector<Eigen::Vector3d> poly;
    for (int k = 0; k < n; ++k) {
      const auto& p = m.vertices[c[k]];
      const auto& r = m.vertices[c[(k + 1) % n]];
      const bool pin = p.z() <= 0, rin = r.z() <= 0;
      if (pin) poly.push_back(p);
      if (pin != rin) {
        double t = p.z() / (p.z() - r.z());
        Eigen::Vector3d x = p + t * (r - p);
        x.z() = 0;
        poly.push_back(x);
      }
    }
    const int np = static_cast<int>(poly.size());
    int k = 1;
    while (k + 1 < np) {
      if (k + 2 < np) {
        out.faces.push_back({add(poly[0]), add(poly[k]), add(poly[k + 1]), add(poly[k + 2])});
        k += 2;
      } else {
        int i2 = add(poly[k + 1]);
        out.faces.push_back({add(poly[0]), add(poly[k]), i2, i2});
        k += 1;
      }
    }
  }
  return weld(out);
}

}  // namespace gw
