// Reading, writing and checking panel meshes (gw::Mesh).
//
// Formats:
//   GDF (WAMIT, v6 manual §6.1): header line; "ULEN GRAV"; "ISX ISY"; NPAN; then 4 vertices
//   (x y z) per panel, any whitespace/line layout. ISY = 1 declares symmetry about y = 0
//   (the file holds the y >= 0 half) -> Mesh::half_y. ISX = 1 (symmetry about x = 0) is
//   expanded on reading into explicit panels. Coordinates are scaled by ULEN to metres.
//   STL, ASCII ("solid ... facet normal ... outer loop ... vertex ...") and binary (80-byte
//   header, uint32 count, 50 bytes per facet). STL vertices are welded (distance below
//   weld_tol) so that edges are shared and the mesh can be checked for closure.
// Every failure throws gw::BadFile naming the file, what was wrong and what was expected.
#pragma once
#include <filesystem>
#include <string>

#include "gw/mesh.h"

namespace gw {

Mesh read_gdf(const std::filesystem::path& path);
void write_gdf(const Mesh& m, const std::filesystem::path& path, double ulen = 1.0, double grav = 9.81);
// weld_tol < 0: 1e-6 of the bounding-box diagonal.
Mesh read_stl(const std::filesystem::path& path, double weld_tol = -1.0);
// STL has triangles only: quads are split along their 0-2 diagonal. Half meshes are mirrored.
void write_stl(const Mesh& m, const std::filesystem::path& path, bool binary);
// By extension (.gdf, .stl; case-insensitive); anything else is a BadFile.
Mesh read_mesh(const std::filesystem::path& path);

// Merge vertices closer than tol (< 0: 1e-6 of the bounding-box diagonal); faces whose
// corners collapse to fewer than 3 distinct vertices are dropped; triangles are stored with
// their last corner repeated (a b c c).
Mesh weld(const Mesh& m, double tol = -1.0);
// The y >= 0 half plus its mirror image (orientation kept outward), welded on y = 0.
Mesh mirror_y(const Mesh& m);
// Number of distinct corners of a face (3 or 4 for a valid face).
int corner_count(const std::array<int, 4>& f);
Eigen::Vector3d face_normal_area(const Mesh& m, int f);  // area-weighted normal (|n| = area)

struct MeshReport {
  int faces = 0;
  int degenerate = 0;            // faces with area below the tolerance or < 3 distinct corners
  int self_intersecting = 0;     // twisted quadrilaterals (bow ties): edges cross
  int open_edges = 0;            // edges used by one face only (not on an allowed boundary)
  int open_edges_waterline = 0;  // open edges lying on z = 0 (allowed for a wetted surface)
  int open_edges_symmetry = 0;   // open edges on y = 0 of a half mesh (always allowed)
  int nonmanifold_edges = 0;     // edges used by more than two faces
  int misoriented_edges = 0;     // edges traversed in the same direction by both faces
  double signed_volume = 0;      // sum z n_z dA: > 0 for outward normals (lid at z = 0 adds 0)
  int first_open_edge_vertex = -1;
  int first_degenerate_face = -1;
  int first_self_intersecting_face = -1;
};
MeshReport inspect_mesh(const Mesh& m);

enum class MeshKind {
  closed,   // a closed hull: no open edges (except y = 0 of a half mesh)
  wetted,   // a wetted surface: may be open along the waterline z = 0, must lie in z <= 0
};
// Throws BadFile(m.source, ...) for self-intersecting or degenerate panels, open edges (where not allowed),
// non-manifold or inconsistently oriented edges, inward normals (negative volume).
void check_mesh(const Mesh& m, MeshKind kind);
// check_mesh for a hull mesh from a file: a wetted surface if it is open along z = 0, else closed.
void check_hull_mesh(const Mesh& m);

}  // namespace gw
