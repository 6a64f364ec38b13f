// Output of `mannequin patches`: the patch sizes as JSON and as a readable table.
#pragma once

#include <string>
#include <vector>

#include "body/patches.h"

namespace mannequin {

struct PatchesReportInput {
  std::string mannequin;  // input mannequin directory
  std::string out;        // output directory of the patch files
  PatchOptions options;
  std::vector<JointPatch> patches;
  std::string data;     // the animation data file the patches were fitted against, "" when none
  int data_frames = 0;  // how many of its frames (every used one)
};

// {"units": "m", "mannequin", "out", "options": {...}, "counts": {"spheres", "ellipsoids"},
// "shrunk" (patches shrunk), "fitted_to": {"data", "frames"} (the motion the patches stay under
// the skin through; null when fitted for any posture),
//  "patches": [{"name", "file", "joint", "group", "shape", "centre": [x, y, z],
//   "axes": [a, b, c] (full lengths along the patch frame),
//   "sized_axes" (SPEC 6.6's sizes before fitting under the skin), "shrink" (smallest
//   axes / sized_axes ratio, 1 = not shrunk; above 1 where a patch placed through the motion
//   grew), "rule_centre" (SPEC 6.6's centre), "gap_fill" (fraction of its joint's gap the
//   joint's patches fill through the motion, MeasureGapFill; null without one or no gap),
//   "frame": [[3x3 rows]],
//   "control_points": [3], "nodes", "polygons"}]}
std::string PatchesJson(const PatchesReportInput& input);
std::string PatchesTable(const PatchesReportInput& input);

}  // namespace mannequin
