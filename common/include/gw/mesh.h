// Panel meshes of hull surfaces, body frame (x fwd, y port, z up; z = 0 the calm waterline).
// Faces are quads; a triangle is a quad with two coincident corners (any pair, as WAMIT,
// NEMOH and HAMS files write them). Vertex order gives the normal by the right-hand rule,
// pointing out of the body into the water.
#pragma once
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace gw {

struct Mesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 4>> faces;  // vertex indices
  std::string source;                     // file it came from, or the generator's name
  // Symmetry declared by the file (GDF ISX/ISY): the mesh holds only the y >= 0 half.
  bool half_y = false;
};

}  // namespace gw
