// Automatic segmentation of a closed whole-body mesh into the 15 segments of SPEC 3 (SPEC 6.7).
//
// Input: the mesh in scan axes and metres, and landmarks (approximate centres of the 14
// joints). Steps:
//  1. Neutral posture. Each arm is rotated about the frontal axis through its shoulder centre
//     until the shoulder-wrist line is horizontal in the coronal plane; the rotation is
//     weighted by where a node lies along the limb (full on the whole arm from the armpit
//     out, none on the torso beside it and the neck), so the mesh deforms without a cut (see
//     PoseArmToNeutral for the weights and the artefacts: stretched armpit, compressed
//     shoulder top).
//  2. Cuts with the planes of SPEC 3 through the landmarks (orientations adjustable per
//     joint): wrists, elbows on the arms; neck, ankles, knees, hips, pelvis_torso on the
//     body. A shoulder's plane is the sagittal one turned about the frontal axis to give the
//     shortest loop around the landmark (up to shoulder_tilt_max_deg). A plane may meet the mesh in
//     several loops (a wrist plane catching the thumb, a hip plane the other leg): only the
//     cross-section around the landmark is cut, the others are reported. A loop implausible for its
//     joint (not closed, longer than kMaxLoopLengthPerStature times the stature, or enclosing
//     another landmark near its plane) is refused and the cut retried (a hip's inclined plane first
//     made steeper), with the plane turned to the limb's direction and then moved distally; if no
//     attempt is plausible, SegmentBody throws (nothing written). The distal segment is the part
//     reached from the distal side of that loop without crossing it, so each joint edge is one
//     closed loop, lying in its plane, whose nodes are shared by its two segments.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/mesh.h"
#include "body/segment.h"

namespace mannequin {

// Landmarks in scan axes and metres (io/landmarks converts files into this).
struct JointLandmarks {
  std::array<std::optional<Eigen::Vector3d>, kJointCount> centres;  // by kJoints index
  std::optional<Eigen::Vector3d> head_top;                          // optional, reported only
  // Optional per-joint plane overrides in scan axes (neutral posture); normals point to the
  // distal segment and need not be unit length.
  std::array<std::optional<Eigen::Vector3d>, kJointCount> normals;
  std::array<std::optional<Eigen::Vector3d>, kJointCount> back_normals;  // hips: back part
  std::array<std::optional<double>, kJointCount> back_offsets;  // hips: back plane, m below
};

struct SegmentOptions {
  bool neutral_posture = true;   // rotate the arms to horizontal before cutting
  bool follow_limb = true;       // elbow/wrist planes across the limb (sagittal if it is straight)
  double snap_tolerance = 1e-9;  // m: nodes this close to a cut plane are moved onto it
  bool cap_holes = false;        // close holes of the input (eyes, mouth) with fans first
  double leg_tolerance_deg = 3.0;       // legs further than this from vertical are posed vertical
  double shoulder_tilt_max_deg = 60.0;  // shoulder plane: turned up to this about the frontal
                                        // axis for the shortest loop (0: sagittal)

  void Check() const;  // throws mannequin::Error
};

struct CrossSectionReport {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double length = 0.0;
};

struct JointCut {
  std::string name;
  Eigen::Vector3d landmark = Eigen::Vector3d::Zero();  // in the posture that was cut
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    // front plane normal (unit)
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // length-weighted edge centroid
  double distance = 0.0;                               // |centroid - landmark|
  double length = 0.0;
  int loop_nodes = 0;
  bool closed = false;              // one simple closed loop
  bool enclosed = false;            // the landmark lies inside the loop (seen along the normal)
  double max_plane_distance = 0.0;  // largest distance of a loop node to its plane
  int attempt = 0;                  // 0: the joint's plane; > 0: a retry (see warnings)
  double landmark_depth = 0.0;      // distance of the landmark to the skin (posture cut)
  std::vector<CrossSectionReport> others;  // other loops the plane met (not cut)
};

// A landmark off its limb's axis: a joint without an offset (SPEC 3: neck, pelvis_torso and
// hips lie off their centroids by design) whose landmark lies nearer the skin than its edge
// centroid, e.g. a rig's joint placed under the top of the shoulder. No loop around the limb
// comes near it; segment warns.
inline bool LandmarkOffLimbAxis(int joint, const JointCut& cut) {
  return OffsetSlotOfJoint(joint) < 0 && cut.distance > cut.landmark_depth;
}

struct HoleReport {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double length = 0.0;
  int nodes = 0;
  std::string segment;  // segment it ends up in
  bool capped = false;
};

struct Segmentation {
  std::array<BodySegment, kSegmentCount> segments;  // by kSegmentNames index
  std::array<JointCut, kJointCount> joints;         // by kJoints index
  std::vector<HoleReport> holes;
  std::array<double, 2> arm_rotation_rad{};  // right, left (about +x, scan axes)
  std::array<double, 2> leg_rotation_rad{};  // right, left (about +x through the hip)
  std::optional<Eigen::Vector3d> head_top;   // the landmark, if given (reported only)
  int snapped_nodes = 0;
  std::vector<std::string> warnings;
};

// Longest plausible edge loop of each joint (kJoints order) as a fraction of stature: about
// twice the mean adult girth there (ANSUR II 2012 means over stature: neck 0.22, waist 0.54,
// armscye 0.27, elbow 0.16, wrist 0.10, upper thigh 0.35, knee 0.22, ankle 0.14).
inline constexpr std::array<double, kJointCount> kMaxLoopLengthPerStature = {
    0.40, 1.00, 0.50, 0.50, 0.30, 0.30, 0.20, 0.20, 0.65, 0.65, 0.40, 0.40, 0.30, 0.30};

// The inverse of SegmentBody: segments joined into one whole-body mesh, nodes with identical
// coordinates merged (segments that share their edge loops node for node, like the synthetic
// fixture's, give a closed body). Node numbers are sequential.
Mesh WeldSegments(std::span<const BodySegment> segments);

// Cuts a whole-body mesh into the 15 segments (SPEC 6.7). Throws mannequin::Error when a
// landmark is missing, a plane misses the mesh, or a loop does not separate the mesh (an
// open or non-manifold mesh); milder problems are warnings.
Segmentation SegmentBody(const Mesh& mesh, const JointLandmarks& landmarks,
                         const SegmentOptions& options = {});

}  // namespace mannequin
