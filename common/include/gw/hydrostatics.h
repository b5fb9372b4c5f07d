// Hydrostatics of any panel mesh at a waterline (calm water, z = 0 in the frame given).
// Volume integrals use the divergence theorem on the part of the surface below the plane,
// written so that the waterplane lid contributes nothing (integrands vanish at z = 0):
//   V = ∫ z n_z dS,  V x_B = ∫ x z n_z dS,  V y_B = ∫ y z n_z dS,  V z_B = ∫ z²/2 n_z dS,
// and waterplane integrals of any f(x, y) from ∮ f n_z dS = 0:  ∫_wp f dA = -∫_wet f n_z dS.
// So a closed hull and a wetted surface open at z = 0 give the same numbers; a half mesh
// (Mesh::half_y) is doubled (the plane y = 0 has n_z = 0). Quads are split into triangles,
// triangles are clipped at the plane and integrated exactly (quadratic integrands).
#pragma once
#include <Eigen/Core>

#include "gw/mesh.h"

namespace gw {

struct Hydrostatics {
  double volume = 0;            // m^3
  double wetted_area = 0;       // m^2, below the waterline (lid excluded)
  Eigen::Vector3d cob = Eigen::Vector3d::Zero();  // centre of buoyancy
  double waterplane_area = 0;   // m^2
  double lcf = 0, tcf = 0;      // centre of flotation x, y
  double i_t = 0, i_l = 0;      // waterplane second moments about the CF (about x- and y-parallel axes)
  double bmt = 0, bml = 0;      // I_T / V, I_L / V
  double lwl = 0, bwl = 0;      // waterline extent
  double x_wl_min = 0, x_wl_max = 0;
  double draft = 0;             // deepest point below the waterline
};

// At the waterline z = 0 of the mesh frame.
Hydrostatics hydrostatics(const Mesh& m);
// With the body heeled by `heel` (rad, right-handed about +x: starboard down) about the x axis
// through the origin and raised by dz: r' = Rx(heel) r + (0, 0, dz). Results in that frame.
Hydrostatics hydrostatics(const Mesh& m, double heel, double dz);

struct Righting {
  double gz = 0;       // righting arm, m (> 0 restores)
  double sinkage = 0;  // dz that keeps the upright displaced volume (fixed trim)
  Hydrostatics hs;     // in the heeled frame
};
// Righting arm of a closed hull at heel, free sinkage, fixed trim; cog in the body frame.
Righting righting_arm(const Mesh& closed, const Eigen::Vector3d& cog, double heel);

// The panels below z = 0 (clipped at the plane), for hull meshes that cross the waterline.
Mesh clip_below_waterline(const Mesh& m);

}  // namespace gw
