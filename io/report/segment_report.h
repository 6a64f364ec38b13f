// Report of `mannequin segment` (SPEC 6.7): JSON and a short readable summary.
#pragma once

#include <string>

#include "body/segmentation.h"

namespace mannequin {

// What the command read, for the report's header.
struct SegmentInputs {
  std::string mesh_path;
  std::string group;
  std::string units, up, front;  // of the mesh, as used
  int input_nodes = 0, input_polygons = 0;
  std::string landmarks_path;
  std::vector<std::string> notes;  // reader notes (triangulated n-gons, landmark source)
};

// {"units": "m", "mesh": {...}, "landmarks": {...}, "arm_rotation_deg": {"right", "left"},
//  "segments": [{"name", "nodes", "polygons", "loops": [{"nodes", "length", "centroid"}]}],
//  "joints": [{"name", "landmark", "centroid", "distance", "landmark_depth", "length",
//              "loop_nodes", "closed", "enclosed", "normal", "max_plane_distance",
//              "other_loops": [...]}],
//  "holes": [{"centroid", "length", "nodes", "segment", "capped"}], "snapped_nodes",
//  "warnings": [...]}
std::string SegmentReportJson(const SegmentInputs& inputs, const Segmentation& result);
std::string SegmentSummary(const Segmentation& result);

// The quality gate of `segment` (exit 1): every joint edge must be one closed loop. The names
// of the joints whose edge is not, in kJoints order; empty when the gate passes.
std::vector<std::string> OpenJointEdges(const Segmentation& result);

}  // namespace mannequin
