#include "schemas.h"

namespace gw::schema {

// Owned by `deckflow` (issue 4); read by `loads` (issue 5) through the surface groups.
FileSchema deckflow_schema() {
  FileSchema s;
  s.name = "greenwater.deckflow";
  s.version = 1;
  s.producer = "deckflow";
  s.make_target = "make -f Makefile.pipeline deckflow";
  s.description = "Shallow-water flow on deck and the loads it puts on the deck surface groups.";
  s.datasets = {
      {"/time", "f64", "[n_time]", "s", "none", "output times (the motion times)"},
      {"/surfaces/{group}/panel_area", "f64", "[n_panel]", "m^2", "body", "full area of each panel"},
      {"/surfaces/{group}/panel_center", "f64", "[n_panel, 3]", "m", "body", "panel centroid"},
      {"/surfaces/{group}/panel_normal", "f64", "[n_panel, 3]", "1", "body",
       "unit normal pointing from the structure into the water (wetted side); the load on the panel is -p A n"},
      {"/surfaces/{group}/pressure", "f64", "[n_time, n_panel]", "Pa", "none",
       "panel pressure = panel normal force / full panel area, gauge; the maximum over the sub-steps of the "
       "motion step ending at /time"},
      {"/surfaces/{group}/force", "f64", "[n_time, n_panel]", "N", "none",
       "panel normal force (>= 0 pushes on the structure), maximum over the sub-steps"},
  };
  s.notes = {"Groups under /surfaces are named from gw::schema::surface_group_names(): deck, bulwark_port, "
             "bulwark_stbd, bulkhead, bulkhead_aft, house_side_port, house_side_stbd; a ship has a subset."};
  return s;
}

}  // namespace gw::schema
