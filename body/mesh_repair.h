// Repairs of a body surface that the cut and every later edge check need: polygons hanging off
// a side that two other polygons already close (a fin, a flap left by an exporter or a sculpt)
// make that side non-manifold and leave an open boundary chain, which align and calibrate refuse
// ("an edge is not one closed loop").
#pragma once

#include "body/mesh.h"

namespace mannequin {

struct DanglingRepair {
  int dropped_polygons = 0;    // polygons removed
  int first_side_node_a = -1;  // file numbers of the first non-manifold side met (-1: none)
  int first_side_node_b = -1;
  int remaining_non_manifold = 0;  // sides still used by more than two polygons
};

// Removes, for every side used by more than two polygons, those of its polygons that have a
// side of their own on the boundary (used once), as long as the side keeps at least two users;
// repeats until nothing changes (a fin of several polygons peels off one row per pass). Nodes
// stay (unreferenced ones are harmless to the cut). Linear per pass.
DanglingRepair DropDanglingPolygons(Mesh& mesh);

}  // namespace mannequin
