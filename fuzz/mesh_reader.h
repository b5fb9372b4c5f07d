// A user mesh the way gw::ship_hull_mesh and motion hydrostatics take it: read, inspect, check
// as a closed or wetted hull, and for a mesh that passes, mirror, clip at the waterline and
// integrate the hydrostatics. Shared by fuzz_gdf, fuzz_stl and the regression test.
#pragma once
#include <filesystem>

#include "gw/hydrostatics.h"
#include "gw/mesh_io.h"

namespace gw::fuzz {

inline void read_user_mesh(const std::filesystem::path& path) {
  Mesh m = read_mesh(path);
  const MeshReport r = inspect_mesh(m);
  check_mesh(m, r.open_edges_waterline > 0 ? MeshKind::wetted : MeshKind::closed);
  if (m.half_y) m = mirror_y(m);
  const Mesh wet = clip_below_waterline(m);
  if (!wet.faces.empty()) (void)hydrostatics(m);
}

}  // namespace gw::fuzz
