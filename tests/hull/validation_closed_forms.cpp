// Hydrostatics of analytic bodies against closed forms (shared/reference/benchmarks.md,
// "Hydrostatics and Froude-Krylov (closed form)").
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "gw/errors.h"
#include "gw/hydrostatics.h"
#include "gw/mesh_io.h"
#include "gw/units.h"
#include "test_meshes.h"

using namespace gw;
using namespace gw::testing;

// Sphere cap V = pi h^2 (3R - h) / 3 (benchmarks.md): R = 5 m, h = 2 m -> 54.454 m^3,
// h = 5 m -> 261.799 m^3. The inscribed polyhedron (256 x 512 panels) is smaller than the
// sphere by O((pi/256)^2 / 3) ~ 5e-5 relative, so the tolerance is 2e-4 relative.
TEST(HullClosedForms, SphereCapVolumes) {
  const double R = 5.0;
  for (auto [h, expect] : {std::pair{2.0, 54.454}, std::pair{5.0, 261.799}}) {
    Mesh s = sphere(R, R - h, 256, 512);
    check_mesh(s, MeshKind::closed);
    Hydrostatics hs = hydrostatics(s);
    EXPECT_NEAR(hs.volume, expect, 2e-4 * expect) << "h = " << h;
    const double exact = std::numbers::pi * h * h * (3 * R - h) / 3;
    EXPECT_NEAR(hs.volume, exact, 2e-4 * exact);
    // waterplane circle of radius sqrt(h (2R - h))
    EXPECT_NEAR(hs.waterplane_area, std::numbers::pi * h * (2 * R - h), 2e-4 * std::numbers::pi * h * (2 * R - h));
    // The cap's centroid lies 3 (2R - h)^2 / (4 (3R - h)) below the sphere centre (z = R - h).
    const double zc = (R - h) - 3 * (2 * R - h) * (2 * R - h) / (4 * (3 * R - h));
    EXPECT_NEAR(hs.cob.z(), zc, 2e-3);
  }
}

// Wall-sided box B = 20 m, T = 5 m, KG = 6 m: GM = 3.1667 m and GZ = sin(phi) (GM + BM/2 tan^2 phi)
// = 0.2782, 0.5679, 0.8815, 1.2341 m at 5, 10, 15, 20 deg (benchmarks.md; depth 10 m >= 8.64 m so
// neither deck edge immerses nor the bilge emerges). A box mesh is exact, so the tolerance is the
// rounding of the published figures (5e-5 m) plus solver tolerance.
TEST(HullClosedForms, WallSidedBoxGZ) {
  Mesh b = box(-50, 50, -10, 10, -5, 5, 4);
  check_mesh(b, MeshKind::closed);
  Hydrostatics hs = hydrostatics(b);
  EXPECT_NEAR(hs.volume, 100 * 20 * 5, 1e-8 * 1e4);
  EXPECT_NEAR(hs.bmt, 20.0 * 20.0 / (12 * 5), 1e-9);
  const Eigen::Vector3d G(0, 0, 1.0);  // KG = 6 m above the keel at z = -5
  EXPECT_NEAR(hs.cob.z() + hs.bmt - G.z(), 3.1667, 5e-5);
  const double deg[] = {5, 10, 15, 20}, gz[] = {0.2782, 0.5679, 0.8815, 1.2341};
  for (int k = 0; k < 4; ++k) {
    Righting r = righting_arm(b, G, units::deg_to_rad(deg[k]));
    EXPECT_NEAR(r.gz, gz[k], 1e-4) << deg[k] << " deg";
    // wall-sided: no sinkage while the waterplane stays within the sides
    EXPECT_NEAR(r.sinkage, 0.0, 1e-9);
    EXPECT_NEAR(r.hs.volume, 1e4, 1e-6);
  }
  // heel to port (negative) mirrors the lever
  EXPECT_NEAR(righting_arm(b, G, units::deg_to_rad(-10)).gz, -0.5679, 1e-4);
}

// Wigley hull: V = 4/9 L B T, Awp = 2/3 L B (benchmarks.md). The mesh is the wetted surface only
// (open at z = 0): the lid terms vanish, so no closing is needed. Inscribed panels of a surface
// quadratic in x and z: error O(1/n^2) ~ 1e-4 at 200 x 40; tolerance 5e-4 relative.
TEST(HullClosedForms, WigleyVolumeAndWaterplane) {
  const double L = 100, B = 10, T = 6.25;
  Mesh w = wigley(L, B, T, 200, 40);
  check_mesh(w, MeshKind::wetted);
  EXPECT_THROW(check_mesh(w, MeshKind::closed), BadFile);  // open at the waterline
  Hydrostatics hs = hydrostatics(w);
  EXPECT_NEAR(hs.volume, 4.0 / 9.0 * L * B * T, 5e-4 * (4.0 / 9.0 * L * B * T));
  EXPECT_NEAR(hs.waterplane_area, 2.0 / 3.0 * L * B, 5e-4 * (2.0 / 3.0 * L * B));
  EXPECT_NEAR(hs.lwl, L, 1e-9);
  EXPECT_NEAR(hs.bwl, B, 1e-9);
  EXPECT_NEAR(hs.draft, T, 1e-9);
  // Fore-aft symmetric: only the quads' split diagonal breaks the symmetry, O(1e-5 L).
  EXPECT_NEAR(hs.cob.x(), 0.0, 1e-4 * L);
  EXPECT_NEAR(hs.lcf, 0.0, 1e-4 * L);
  // I_T = (2/3) int b^3 dx = (2/3)(B/2)^3 * 16/35 L (b = B/2 (1 - (2x/L)^2)): closed form
  const double it = 2.0 / 3.0 * std::pow(B / 2, 3) * 16.0 / 35.0 * L;
  EXPECT_NEAR(hs.i_t, it, 1e-3 * it);
  // half mesh (y >= 0, declared symmetric) gives the same numbers
  Mesh half = wigley(L, B, T, 200, 40);
  Mesh h2;
  h2.half_y = true;
  h2.source = "wigley half";
  h2.vertices = half.vertices;
  for (auto& f : half.faces) {
    bool port = true;
    for (int k = 0; k < 4; ++k) port &= half.vertices[f[k]].y() >= -1e-12;
    if (port) h2.faces.push_back(f);
  }
  Hydrostatics hh = hydrostatics(weld(h2));
  EXPECT_NEAR(hh.volume, hs.volume, 1e-9 * hs.volume);
  EXPECT_NEAR(hh.i_t, hs.i_t, 1e-9 * hs.i_t);
}
