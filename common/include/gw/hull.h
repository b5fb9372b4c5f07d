// Parametric hull generator: closed panel meshes (keel to deck) and wetted-surface meshes
// (z <= 0, open at the waterline) from a gw::HullForm. Formulas: docs/hulls.md.
#pragma once
#include <string>
#include <vector>

#include "gw/hydrostatics.h"
#include "gw/mesh.h"
#include "gw/ship.h"

namespace gw {

// Shape functions of the form (body frame, m).
double hull_wl_half_breadth(const HullForm& h, double x);    // b(x), 0 outside the waterline
double hull_keel_depth(const HullForm& h, double x);         // T(x) >= 0, hull only (no dome)
double hull_bottom_z(const HullForm& h, double x);           // lowest z of the section (dome included)
double hull_deck_half_breadth(const HullForm& h, double x);  // at the deck edge
double hull_deck_height(const HullForm& h, double x);        // deck at side above the calm waterline
double hull_max_deck_half_breadth(const HullForm& h);        // widest deck half-breadth (the camber's half beam)
double hull_stem_z(const HullForm& h, double x);             // stem line above the WL, x >= lwl/2
double hull_half_breadth(const HullForm& h, double x, double z);  // side of the hull at (x, z)
double hull_x_aft(const HullForm& h);                        // transom (-lwl/2)
double hull_x_head(const HullForm& h);                       // stem head (lwl/2 + bow_overhang)
double hull_max_draft(const HullForm& h);                    // deepest point (keel or dome)

struct HullMeshOptions {
  int stations = 64;       // stations along the waterline (transom to stem)
  int overhang_stations = 6;
  int girth_below = 16;    // panels from keel to waterline
  int girth_above = 6;     // panels from waterline to deck edge
  int deck_across = 3;     // panels from centreline to deck edge (1 when camber is 0)
  double camber_m = 0.0;   // deck round-up at the centreline
};

// Closed hull including transom and deck; half = true gives the y >= 0 half (Mesh::half_y).
Mesh hull_mesh(const HullForm& h, const HullMeshOptions& o = {}, bool half = false);
// The part of hull_mesh below the calm waterline: panels end exactly on z = 0.
Mesh hull_wetted_mesh(const HullForm& h, const HullMeshOptions& o = {}, bool half = false);

// The ship's hull: its user mesh (mesh_file, checked closed or wetted) or the parametric one.
Mesh ship_hull_mesh(const Ship& s, const HullMeshOptions& o = {}, bool half = false);
// Wetted surface for the panel solver: the parametric one, or the user mesh clipped at z = 0.
Mesh ship_wetted_mesh(const Ship& s, const HullMeshOptions& o = {}, bool half = false);

// Fit the waterplane and section parameters of h to Table 1 (Awp, LCF, BMT, BML, V, LCB, VCB,
// S), by Levenberg-Marquardt on the meshed hydrostatics. Returns the final weighted residual
// norm; h is updated. log receives one line per iteration when non-null.
// One row of `motion hydrostatics`: computed from the mesh vs SSC-423 Table 1. Longitudinal
// positions are converted to Table 1's origin (table1.x_origin_m). tolerance is the project's
// acceptance band in the row's unit (LCB, LCF: 1 % of LWL; GMT 0.05 m; others relative).
struct Table1Row {
  std::string symbol, unit;
  double computed = 0, table = 0, deviation = 0, tolerance = 0;
  bool relative = false;  // deviation and tolerance are fractions of the table value
  bool pass = true;
};
std::vector<Table1Row> compare_table1(const Ship& s, const Hydrostatics& hs);

double fit_hull_form(HullForm& h, const Table1& t, const HullMeshOptions& o, std::vector<std::string>* log = nullptr);

}  // namespace gw
