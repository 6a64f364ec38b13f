// A skinned body's own part boundaries: where, on its surface, the segment that moves it
// changes (SPEC 3's 15 segments). A skin gives each node a weight per joint (glTF JOINTS_0 /
// WEIGHTS_0); summed by the segment each joint moves (SegmentOfSkinJoints), the node belongs to
// the segment of largest weight, and a joint's boundary is the ring where its two segments
// meet: on every polygon side from a node of one to a node of the other, the point where the
// two segments' weights are equal (linear along the side).
//
// A low-polygon skin painted with weights of 1 and 0 puts that point at the middle of sides
// that may be 10 cm long (a forearm of two rings of nodes), so the ring's place along the limb
// is known only to within the band the crossing sides span: `proximal_side` and `distal_side`
// bound it, and a joint estimate anywhere between them is on the body's boundary.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

#include "body/body_model.h"
#include "body/mesh.h"

namespace mannequin {

// Per node, the weight of each segment (kSegmentNames order).
using SegmentWeights = std::array<double, kSegmentCount>;

struct PartBoundary {
  int crossings = 0;                                   // polygon sides between the two segments
  double ring_length = 0.0;                            // length of the equal-weight ring
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // the ring's, weighted by its length
  // Unit normal of the ring's best plane (least spread), from the proximal to the distal side.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  // Centroids of the crossing sides' nodes in the proximal and the distal segment: the band
  // within which the mesh puts the boundary.
  Eigen::Vector3d proximal_side = Eigen::Vector3d::Zero();
  Eigen::Vector3d distal_side = Eigen::Vector3d::Zero();
};

// Each joint's boundary (kJoints order), unset where its two segments share no polygon side.
// `weights` has one entry per mesh node. Throws mannequin::Error when it has not.
std::array<std::optional<PartBoundary>, kJointCount> PartBoundaries(
    const Mesh& mesh, const std::vector<SegmentWeights>& weights);

// The segment each skin joint moves, from the skin joints that stand for our joints: the skin
// joint at joint j (its bone's head, `skin_joint_of[j]`, -1 when none) moves j's distal segment;
// any other skin joint moves the segment of its nearest such ancestor (`parent`: nearest
// ancestor joint, -1 at a root), a clavicle the torso, a finger the hand; a joint below none of
// them (a rig's root, its pelvis bones) moves the pelvis, the root segment. This is how the rig
// maps (data/maps/rigs/*.yaml: bone heads at our joints) read as parts.
std::vector<int> SegmentOfSkinJoints(const std::vector<int>& parent,
                                     const std::array<int, kJointCount>& skin_joint_of);

}  // namespace mannequin
