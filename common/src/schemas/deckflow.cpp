#include "schemas.h"

namespace gw::schema {

// Owned by `deckflow` (issue 4); read by `loads` (issue 5) through the surface groups.
FileSchema deckflow_schema() {
  FileSchema s;
  s.name = "greenwater.deckflow";
  s.version = 3;
  s.producer = "deckflow";
  s.make_target = "make -f Makefile.pipeline deckflow";
  s.description = "Shallow-water flow on deck and the loads it puts on the deck surface groups.";
  s.datasets = {
      {"/time", "f64", "[n_time]", "s", "none", "output times (the motion times)"},
      {"/surfaces/{group}/panel_area", "f64", "[n_panel]", "m^2", "body", "full area of each panel"},
      {"/surfaces/{group}/panel_center", "f64", "[n_panel, 3]", "m", "body", "panel centroid"},
      {"/surfaces/{group}/panel_normal", "f64", "[n_panel, 3]", "1", "body",
       "unit normal pointing from the structure into the water (wetted side); the load on the panel is -p A n"},
      {"/surfaces/{group}/pressure", "f32", "[n_time, n_panel]", "Pa", "none",
       "panel pressure = panel normal force / full panel area, gauge (>= 0 pushes on the structure); the maximum "
       "over the sub-steps of the motion step ending at /time; single precision (see notes). The panel normal "
       "force is pressure x panel_area: readers compute it (not stored since version 3)"},
      {"/surfaces/{group}/wetted_area", "f32", "[n_time, n_panel]", "m^2", "none",
       "wall groups only: wetted part of the panel at the sub-step of the maximum force, face length x "
       "min(wall-face depth h*, wall height); single precision. The mean pressure on the wetted part is "
       "pressure x panel_area / wetted_area (0 where wetted_area = 0). On the deck a wet cell is wetted over its "
       "full area: its wetted area is panel_area where pressure > 0, else 0 (not stored since version 3)",
       true},
      {"/surfaces/{group}/panel_name", "str", "[n_panel]", "-", "none",
       "name of each panel (validation scenarios: tank side or block face)", true},
      {"/grid/x", "f64", "[nx]", "m", "deck", "cell-centre x of the grid columns"},
      {"/grid/y", "f64", "[ny]", "m", "deck", "cell-centre y of the grid rows"},
      {"/grid/mask", "u8", "[ny, nx]", "1", "none", "1 where the cell is deck (water may be there), 0 outside or solid"},
      {"/grid/z_bed", "f64", "[ny, nx]", "m", "body", "bed (deck) elevation at the cell centre"},
      {"/grid/node_xyz", "f64", "[ny + 1, nx + 1, 3]", "m", "body",
       "grid nodes (cell corners) on the deck surface, for viewers: x, y of the node, z the mean bed of the deck "
       "cells around it (a node touching none takes the z of the nearest node that does); the XDMF sidecar's "
       "geometry. Written since 17 Dec 2026 (older version-2 files lack it)",
       true},
      {"/fields/h", "f32", "[n_field, ny, nx]", "m", "deck", "water depth at /fields/time (compressed)"},
      {"/fields/hu", "f32", "[n_field, ny, nx]", "m^2/s", "deck", "x-discharge per metre, velocity relative to the deck"},
      {"/fields/hv", "f32", "[n_field, ny, nx]", "m^2/s", "deck", "y-discharge per metre, velocity relative to the deck"},
      {"/fields/velocity", "f32", "[n_field, ny, nx, 3]", "m/s", "deck",
       "velocity relative to the deck (u, v, 0) = (hu/h, hv/h, 0) from the stored f32 fields, 0 where h <= h_min "
       "(no momentum) and components below 1e-6 m/s written as 0 (round-off); for viewers (the XDMF sidecar's vector). Written since 17 Dec 2026 (older version-2 files "
       "lack it)",
       true},
      {"/fields/time", "f64", "[n_field]", "s", "none",
       "times of the stored fields: every --field-every-th output time (ship runs: default about every 0.5 s, "
       "docs/deckflow.md; scenarios: every output time)"},
      {"/budget/volume", "f64", "[n_time]", "m^3", "none", "water volume on deck"},
      {"/budget/inflow", "f64", "[n_time]", "m^3", "none", "cumulative volume that entered through the boundary since t0"},
      {"/budget/outflow", "f64", "[n_time]", "m^3", "none", "cumulative volume that left through the boundary since t0"},
      {"/budget/clipped", "f64", "[n_time]", "m^3", "none",
       "cumulative volume removed by clipping round-off negative depths (a diagnostic; ~1e-16 of the volume)"},
      {"/budget/film_drained", "f64", "[n_time]", "m^3", "none",
       "cumulative volume of residual film (every depth < h_min, no inflow possible) removed to end an event; "
       "budget: volume = V0 + inflow - outflow - film_drained"},
      {"/validity/max_depth", "f64", "[n_time]", "m", "none", "maximum depth on deck over the sub-steps of the step"},
      {"/validity/depth_exceeded", "u8", "[n_time]", "1", "none",
       "1 where max_depth exceeded the shallow-water limit (root attribute h_valid_max)"},
      {"/validity/min_gn", "f64", "[n_time]", "m/s^2", "none",
       "minimum normal effective gravity over wet cells and stages of the step (1e300 when dry)"},
      {"/validity/gn_nonpositive", "u8", "[n_time]", "1", "none",
       "1 where a wet cell had g_n <= 0: the water was held with g_n clamped to gn_floor, deck pressure 0"},
      {"/validity/substeps", "i32", "[n_time]", "1", "none", "solver sub-steps in the step ending at /time (0: dry, skipped)"},
      {"/probes/depth_names", "str", "[n_probe]", "-", "none", "names of the depth probes", true},
      {"/probes/depth_points", "f64", "[n_probe, 2]", "m", "deck", "probe positions (x, y)", true},
      {"/probes/depth", "f64", "[n_time, n_probe]", "m", "none", "depth of the cell holding each probe at /time", true},
      {"/probes/force_names", "str", "[n_fprobe]", "-", "none", "names of the force probes", true},
      {"/probes/force", "f64", "[n_time, n_fprobe]", "N", "none",
       "instantaneous normal force on the probed wall panel at /time (wall-face Riemann depth)", true},
      {"/deck_edge/points", "f64", "[n_point, 3]", "m", "body", "deck-edge points (copied from motion.h5)", true},
      {"/deck_edge/side", "i32", "[n_point]", "1", "none", "+1 port, -1 starboard, 0 stem (copied)", true},
      {"/deck_edge/normal", "f64", "[n_point, 2]", "1", "body", "outward edge normal (copied)", true},
      {"/deck_edge/relative_elevation", "f64", "[n_time, n_point]", "m", "seakeeping",
       "relative elevation above the deck edge (copied from motion.h5)", true},
      {"/deck_edge/submerged", "u8", "[n_time, n_point]", "1", "none", "1 where relative_elevation > 0", true},
      {"/body/euler", "f64", "[n_time, 3]", "rad", "seakeeping", "roll, pitch, yaw (copied from motion.h5)", true},
      {"/body/acceleration", "f64", "[n_time, 3]", "m/s^2", "seakeeping", "origin acceleration (copied)", true},
      {"/body/omega", "f64", "[n_time, 3]", "rad/s", "body", "angular velocity (copied)", true},
      {"/body/alpha", "f64", "[n_time, 3]", "rad/s^2", "body", "angular acceleration (copied)", true},
  };
  s.attributes = {
      {"/", "case", "str", "-", "scenario or ship name"},
      {"/", "rho", "f64", "kg/m^3", "water density used for pressures and forces"},
      {"/", "g", "f64", "m/s^2", "gravity"},
      {"/", "h_min", "f64", "m", "minimum depth: shallower cells carry no momentum and are first order"},
      {"/", "h_valid_max", "f64", "m", "shallow-water validity limit on the depth (docs/deckflow.md)"},
      {"/", "gn_floor", "f64", "m/s^2", "floor of the normal effective gravity in the flux"},
      {"/", "cfl", "f64", "1", "target Courant number"},
      {"/", "order", "i64", "1", "spatial order (1 or 2)"},
      {"/", "dx", "f64", "m", "cell size in x"},
      {"/", "dy", "f64", "m", "cell size in y"},
      {"/", "mass_error", "f64", "1", "|V_end - V_0 - inflow + outflow + film_drained| / max(V_0, inflow, outflow, V_end) over the run"},
  };
  s.notes = {"Groups under /surfaces are named from gw::schema::surface_group_names(): deck, bulwark_port, "
             "bulwark_stbd, bulkhead, bulkhead_aft, house_side_port, house_side_stbd; a ship has a subset.",
             "Deck panels are the deck cells (row-major over /grid/mask == 1), area dx*dy, normal +z; deck pressure "
             "rho g_n h. A cell no deeper than h_min (/validity, a film that carries no momentum) carries no load "
             "either: deck pressure 0, and no wall load from it. Wall panels are runs of grid faces along one wall with one axis-aligned normal.",
             "Validation scenarios (deckflow scenario) write the same file with the tank floor as `deck` and the "
             "tank walls and blocks as `bulkhead` panels named in panel_name.",
             "An XDMF 3 sidecar (same name, .xdmf) lets ParaView open /fields as an animation: the cells on the deck "
             "surface /grid/node_xyz (x forward, y to port, z up, body axes), cell fields h, velocity (vector), hu, "
             "hv, z_bed, mask; open it with ParaView's default Xdmf3 reader (docs/deckflow.md).",
             "The per-time panel series (/surfaces/{group}/pressure, wetted_area) are single precision: each value "
             "is the solver's double result rounded once to f32 (relative error <= 2^-24 = 6e-8, far below the "
             "model's accuracy); they are chunked along time, shuffled and deflated. Geometry, /time, /budget and "
             "/validity stay f64 (the mass budget closes to 1e-12).",
             "Nothing that is a product of stored data is stored (version 3): panel normal force = pressure x "
             "panel_area (loads computes it so), deck wetted area = panel_area where pressure > 0, wall mean wetted "
             "pressure = pressure x panel_area / wetted_area, and the deck-edge point acceleration and effective "
             "gravity follow from /body and /deck_edge/points (a = R^T a_O + alpha x r + omega x (omega x r), "
             "g_eff = R^T (0, 0, -g) - a; docs/loads.md).",
             "Version history: 2 - panel series f32 (were f64), no deck pressure_wetted (= deck pressure), and "
             "ship runs store /fields about every 0.5 s (were every motion time). 3 - no /surfaces/{group}/force "
             "(= pressure x panel_area), pressure_wetted or deck wetted_area, no /deck_edge/acceleration or "
             "effective_gravity (a ship run's file 35-44 % smaller, docs/study.md). loads reads versions 1 to 3 and "
             "takes the force as pressure x panel_area in all of them, so the same run gives the same loads.h5 "
             "from a version-2 or a version-3 file (gw::h5::Reader::read_f32_or_f64 serves the f64 of version 1)."};
  return s;
}

}  // namespace gw::schema
