// Output of `mannequin clearance` (docs/cloth.md): where a simulated garment lies against the
// moving mannequin, per frame and per segment (retarget/garment_clearance.h says how each
// figure is measured).
//
// {"units": "m", "contact_distance": d, "garment_vertices": n, "axes": "scan|blender|gltf",
//  "floor": {"shift_m", "from"},
//  "frames": [{"frame": k, "inside": n, "deepest": m,
//              "segments": {"torso": {"vertices", "min", "mean", "contact", "inside",
//                                     "deepest"}, ...}}]}
// min and mean are signed distances (negative inside the body), null for a segment without
// garment vertices; contact is the fraction of the segment's nodes within contact_distance.
#pragma once

#include <string>
#include <vector>

#include "retarget/garment_clearance.h"

namespace mannequin {

struct ClearanceReport {
  std::vector<FrameClearance> frames;
  int garment_vertices = 0;
  double contact_distance = 0.0;  // m
  std::string axes = "scan";      // the garment cache's axes
  double floor_shift_m = 0.0;     // the body's shift onto the floor (io/mesh/animation_export.h)
  std::string floor_from = "kept";
};

std::string ClearanceJson(const ClearanceReport& report);

}  // namespace mannequin
