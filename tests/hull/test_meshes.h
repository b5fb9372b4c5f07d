// Analytic test bodies as panel meshes (outward normals), shared by the hull tests.
#pragma once
#include <cmath>
#include <numbers>

#include "gw/mesh.h"
#include "gw/mesh_io.h"

namespace gw::testing {

// Sphere of radius R centred at (0, 0, zc): nt latitude bands, np longitudes.
inline Mesh sphere(double R, double zc, int nt, int np) {
  Mesh m;
  m.source = "sphere";
  for (int i = 0; i <= nt; ++i)
    for (int j = 0; j < np; ++j) {
      double th = std::numbers::pi * i / nt, ph = 2 * std::numbers::pi * j / np;
      m.vertices.emplace_back(R * std::sin(th) * std::cos(ph), R * std::sin(th) * std::sin(ph), zc + R * std::cos(th));
    }
  auto id = [&](int i, int j) { return i * np + (j % np); };
  for (int i = 0; i < nt; ++i)
    for (int j = 0; j < np; ++j) m.faces.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
  return weld(m);
}

// Box [x0,x1] x [y0,y1] x [z0,z1], n panels per unit length along each edge (at least 1).
inline Mesh box(double x0, double x1, double y0, double y1, double z0, double z1, int n = 2) {
  Mesh m;
  m.source = "box";
  auto face = [&](Eigen::Vector3d o, Eigen::Vector3d u, Eigen::Vector3d v, int nu, int nv) {
    int base = static_cast<int>(m.vertices.size());
    for (int i = 0; i <= nu; ++i)
      for (int j = 0; j <= nv; ++j) m.vertices.push_back(o + u * (double(i) / nu) + v * (double(j) / nv));
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j) {
        int a = base + i * (nv + 1) + j;
        m.faces.push_back({a, a + nv + 1, a + nv + 2, a + 1});  // u x v is the outward normal
      }
  };
  const Eigen::Vector3d X(x1 - x0, 0, 0), Y(0, y1 - y0, 0), Z(0, 0, z1 - z0);
  face({x0, y0, z0}, Y, X, n, n);      // bottom, -z
  face({x0, y0, z1}, X, Y, n, n);      // top, +z
  face({x0, y0, z0}, X, Z, n, n);      // y = y0, -y
  face({x0, y1, z0}, Z, X, n, n);      // y = y1, +y
  face({x0, y0, z0}, Z, Y, n, n);      // x = x0, -x
  face({x1, y0, z0}, Y, Z, n, n);      // x = x1, +x
  return weld(m);
}

// Wigley hull y = +-(B/2)(1 - (2x/L)^2)(1 - (z/T)^2), z in [-T, 0]: the wetted surface, open at z = 0.
inline Mesh wigley(double L, double B, double T, int nx, int nz) {
  Mesh m;
  m.source = "wigley";
  auto idx = [&](int side, int i, int k) { return (side * (nx + 1) + i) * (nz + 1) + k; };
  for (int side = 0; side < 2; ++side)
    for (int i = 0; i <= nx; ++i)
      for (int k = 0; k <= nz; ++k) {
        double x = -L / 2 + L * i / nx, z = -T + T * k / nz;
        double y = 0.5 * B * (1 - std::pow(2 * x / L, 2)) * (1 - std::pow(z / T, 2));
        m.vertices.emplace_back(x, side == 0 ? y : -y, z);
      }
  for (int i = 0; i < nx; ++i)
    for (int k = 0; k < nz; ++k) {
      // port: along z then x gives +y; starboard reversed
      m.faces.push_back({idx(0, i, k), idx(0, i, k + 1), idx(0, i + 1, k + 1), idx(0, i + 1, k)});
      m.faces.push_back({idx(1, i, k), idx(1, i + 1, k), idx(1, i + 1, k + 1), idx(1, i, k + 1)});
    }
  return weld(m);
}

}  // namespace gw::testing
