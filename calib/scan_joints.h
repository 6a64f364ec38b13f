// The scan side of calibration and alignment: the 14 joint edge centroids of a segmented
// mannequin (SPEC 3), found as the boundary loop shared by a joint's two segment files.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "body/body_model.h"
#include "body/segment.h"

namespace mannequin {

// Edge centroids in the mannequin's frame (core/input_frame.h: each segment file's R and t
// applied), by joint index
// (kJoints order), plus the loop data that patch sizing and reports use, and the sole nodes
// of the two feet (what alignment puts on the capture's floor).
struct ScanJoints {
  std::array<Eigen::Vector3d, kJointCount> centroid{};
  std::array<double, kJointCount> loop_length{};  // length of the shared edge loop (m)
  // Nodes of the right_foot / left_foot segments (index 0 / 1) within sole_band of the foot's
  // lowest node along the mannequin's up axis; empty when not measured (alignment then ignores
  // the floor).
  std::array<std::vector<Eigen::Vector3d>, 2> sole{};
  // The scan's stature (m): its highest node minus its lowest sole node along the up axis
  // (a standing body: head top to sole); 0 when the feet have no nodes.
  double stature = 0.0;
};

// Options for matching a joint's edge loop on its two segments.
struct ScanJointOptions {
  // Largest distance (m) between the centroids of the two loops that form one joint edge;
  // adjacent segments share identical edge nodes, so a cut mesh gives ~0.
  double match_tolerance = 0.002;
  // The mannequin's up axis (unit) in the mannequin's frame, to find the soles.
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  // Height band (m) above a foot's lowest node whose nodes count as its sole.
  double sole_band = 0.005;

  void Check() const;
};

// `segments` in kSegmentNames order (15). Throws Error naming the segment or joint when a
// segment's boundary does not close into loops (open chains) or when a joint's two segments
// have no pair of loops with coinciding centroids (the edge is missing or not shared). A
// loop that no joint claims (a hole) is no error; `mannequin centroids` reports it.
ScanJoints FindScanJoints(const std::vector<BodySegment>& segments,
                          const ScanJointOptions& options = {});
ScanJoints FindScanJoints(const std::array<BodySegment, kSegmentCount>& segments,
                          const ScanJointOptions& options = {});

}  // namespace mannequin
