// Alignment of a segmented scan to the first frame of a motion (SPEC 6.5) as one Ceres
// problem.
//
// Model. The ten animated groups form a tree rooted at the pelvis:
//   pelvis (root: the global rigid transform)
//     torso (+head) about pelvis_torso
//       right / left upper arm about the shoulder
//         right / left lower arm (+hand) about the elbow
//     right / left upper leg about the hip
//       right / left lower leg (+foot) about the knee
// A point x of group g (the mannequin's frame, core/input_frame.h; neutral posture) is posed as
//   x_world = T_parent(pivot_g) + W_parent R_g S_g (x - pivot_g),   W_g = W_parent R_g,
// and for the root x_world = t + R_0 S_0 (x - c_ref), where
// R_g is the group's rotation relative to its parent (a unit quaternion on
// ceres::QuaternionManifold), pivot_g its proximal joint and c_ref the pelvis_torso centroid.
// S_g = sum_k s_gk e_gk e_gk^T is the group's optional per-axis scaling (OpenSim's three-axis
// body scaling) in its neutral frame e_g1 = the long axis a_g, e_g2 = the body's frontal axis
// made orthogonal to a_g, e_g3 = e_g1 x e_g2: torso length / depth / width, pelvis width (hip
// to hip) / depth / height, limbs length / girth (girth is seen by no joint centre and stays
// 1). It stretches the group's own points only; descendants move with its far joint.
//
// Feet. The foot rides on the lower leg, but below the ankle it has its own height scale f
// (one for both feet, prior 1) along the shank's long axis: a foot point x is posed through
// the lower leg with S_g (x - knee) replaced by S_g (ankle - knee) + F (x - ankle),
// F = I + (f - 1) a_g a_g^T. When the capture's floor height is given (and scaling is on), a
// contact residual puts the lowest posed sole node of the stance foot (the one whose ankle
// target is lower) on it, w_floor (min_i z_i - z_floor): the ankle height above the sole is
// the subject's, which no joint target sees. With no ankle joint the other foot follows its
// shank; its sole height is reported.
//
// Joints and offsets. Ten joints are modelled by their edge centroid (shoulders, elbows,
// wrists, knees, ankles: round edges whose centroid is the joint centre). Four are not: the
// spine runs along the back of the torso, so the neck and pelvis_torso centroids lie in front
// of the spinal joints, and the hip edge's centroid lies nearer the median plane than the hip
// centre. Those are modelled as centroid + offset, the offset a free 3-vector in the group's
// own (neutral) frame with a Gaussian prior. The torso pivots about the modelled
// pelvis_torso joint and the upper legs about the modelled hips.
//
// Observability (why the priors and penalties exist):
//  - A rotation of a limb about its own long axis moves neither of its joints: the next
//    group's rotation absorbs it. That twist is pinned by a penalty (twist_weight); without it
//    the normal equations are singular.
//  - Pitching the pelvis about pelvis_torso while shifting both hip offsets frontally leaves
//    every joint where it was (the legs re-rotate); likewise pitching the torso about the
//    shoulder line while shifting the pelvis_torso and neck offsets frontally. The frontal
//    components of those offsets are decided by their priors, not by the data.
//  - The lateral hip offsets are seen through the hip width and the pelvis_torso target; the
//    vertical ones through the thigh lengths; the neck offset through the torso's pose.
// Scale factors trade against nothing when the limb has a distal target, but a group whose
// far end has no target (weight 0) keeps s = 1 through its prior.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/body_model.h"
#include "body/control_points.h"
#include "body/segment.h"
#include "calib/loss_and_priors.h"
#include "calib/scan_joints.h"
#include "calib/solver.h"
#include "core/rigid_transform.h"

namespace mannequin {

// Bounds of the fitted scale factors: each group's per-axis scales, and the feet's height.
inline constexpr std::array<double, 2> kScaleBounds = {0.5, 2.0};
inline constexpr std::array<double, 2> kFootHeightBounds = {0.2, 3.0};

struct AlignOptions {
  // Weight of each joint's residual (kJoints order); 0 leaves a joint out of the fit.
  JointWeights joint_weight = AllJointsWeighted();
  // Expected accuracy of the targets (m); priors enter as sigma_target / sigma_prior.
  double target_sigma = 0.003;
  // Offset priors for neck, pelvis_torso, right_hip, left_hip (kOffsetJoints order; see
  // DefaultOffsetPriors), in body axes (frontal, lateral, vertical): the align YAML's
  // offset_priors, turned into the mannequin's axes by body_from_mannequin where the fit uses
  // them.
  std::array<OffsetPrior, kOffsetJointCount> offset_prior_in_body = DefaultOffsetPriors();
  // Shoulder centre minus shoulder edge centroid (right, left; body axes), fitted only with
  // scale_segments: raised arms lift the shoulder girdle, and another person's shoulder
  // centre (a marker-set regression) sits where a one-piece torso cannot put it.
  // The girdle moves up and forward, hardly sideways: a tight lateral sigma leaves the
  // shoulder width to the torso's width scale.
  std::array<OffsetPrior, 2> shoulder_offset_prior_in_body = {{
      {{0.0, 0.0, 0.0}, {0.01, 0.003, 0.01}},
      {{0.0, 0.0, 0.0}, {0.01, 0.003, 0.01}},
  }};
  // Penalty (m per rad) on each limb's twist about its own long axis (unobservable, see above).
  double twist_weight = 0.05;
  // Same for the torso about the pelvis_torso-neck line; the shoulders observe that twist,
  // so the default only regularises.
  double torso_twist_weight = 0.005;
  // Fit per-axis scale factors per group (another person than the scan: retargeting to other
  // proportions). The CLI turns it on for mocap targets.
  bool scale_segments = false;
  // Standard deviation of the long-axis scale factors' prior at 1 (dimensionless): adult
  // segment lengths vary by some 10-15 % from a scan's, so the data decide, not the prior.
  double scale_sigma = 0.15;
  // Same for the scale factors across the long axis (torso and pelvis width, depth, height).
  double across_scale_sigma = 0.15;
  // Height of the capture's floor in the targets' frame (scan axes: +z up), metres; unset: no
  // floor contact residual and the feet keep the scan's height (f = 1).
  std::optional<double> floor_height;
  // Weight of the floor contact residual (like a joint's: residual in metres).
  double floor_weight = 1.0;
  // Standard deviation of the foot height scale's prior at 1: loose, the floor decides it.
  double foot_height_sigma = 0.5;
  // Robust loss on the joint residuals and its scale (m).
  LossOptions loss;
  // The mannequin's body axes in the mannequin's frame (core/input_frame.h): row k is body axis
  // k (frontal, lateral, vertical) in the mannequin's axes, the direction every `axes:` block
  // reads (io/yaml/axes_block.h, whose "file" is here the mannequin's). A signed permutation (the
  // align options' `axes:`); offset priors are given and offsets reported in these axes (the
  // group's own, neutral frame).
  Eigen::Matrix3d body_from_mannequin = Eigen::Matrix3d::Identity();
  // Singular values of the column-scaled Jacobian below rank_tolerance * largest mean that
  // the targets, penalties and priors do not determine some parameter (an error).
  double rank_tolerance = 1e-9;
  // Start from SPEC 6.5's closed-form sequence; false starts from the neutral posture
  // translated onto the targets (the benchmark's baseline).
  bool closed_form_start = true;
  // Solver limits.
  SolverOptions solver;

  void Check() const;
};

// The first `step` of a control-point series as joint targets (control points 1-14).
// Throws Error when the series has fewer than 14 points per step, no such step, or a
// non-finite coordinate (naming the joint).
JointTargets JointTargetsFromSeries(const ControlPointSeries& series, int step = 0);

struct JointFit {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d fitted = Eigen::Vector3d::Zero();    // modelled joint (centroid + offset)
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();  // fitted - target
  double error = 0.0;                                  // |residual|
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // posed edge centroid
  double centroid_error = 0.0;                         // |centroid - target|
  bool offset_joint = false;  // neck, pelvis_torso, hips; shoulders when scaling
  double weight = 1.0;
};

// A group's fitted placement.
struct GroupFit {
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();  // angle-axis relative to parent (deg)
  double angle_deg = 0.0;                                  // |rotation_deg|
  double twist_deg = 0.0;  // twist about the group's own long axis (deg)
  double scale = 1.0;      // length scale factor (= scale_axes[0])
  // Scale factor along each of the group's neutral axes (see the model above): long axis,
  // then the two across it; names in scale_axis_names (limbs: girth twice, one factor).
  Eigen::Vector3d scale_axes = Eigen::Vector3d::Ones();
  std::array<std::string_view, 3> scale_axis_names{};
  // Which of scale_axes were fitted (the rest are held at 1).
  std::array<bool, 3> scale_fitted{};
  // world_from_mannequin of the group's points: p_world = linear * p_mannequin + translation
  // (linear
  // is a rotation times the scale matrices of the group and its ancestors).
  ScaledTransform<double> world_from_mannequin;
  Eigen::Matrix3d world_rotation = Eigen::Matrix3d::Identity();  // rotation part only
};

// The feet against the capture's floor (right, left).
struct FloorFit {
  bool used = false;               // a floor height was given (contact residual in the fit)
  double floor_height = 0.0;       // m, targets' frame (+z)
  double foot_height_scale = 1.0;  // f of the model above
  bool foot_height_fitted = false;
  // Lowest posed sole node per foot: its height (z, m) and, with a floor, above the floor.
  std::array<double, 2> lowest_sole_z{};
  std::array<double, 2> sole_height{};  // lowest_sole_z - floor_height (0 without a floor)
  bool measured = false;                // the scan had sole nodes
  int stance_foot = 0;                  // the foot put on the floor: 0 right, 1 left
};

struct JointResidualSummary {
  std::array<JointFit, kJointCount> joints{};
  double rms = 0.0;  // over the weighted-in joints, modelled joint error
  double max = 0.0;
  double rms_non_offset = 0.0;  // over the ten centroid-modelled joints
  double max_non_offset = 0.0;
};

struct AlignmentResult {
  JointResidualSummary initial;  // at the closed-form start
  JointResidualSummary final;    // after the solve
  std::array<GroupFit, kGroupCount> groups{};
  // Joint centre minus edge centroid, in the group's own (neutral, body-axes) frame.
  std::array<Eigen::Vector3d, kOffsetJointCount> offsets{};
  // Same for the right and left shoulder (zero unless fitted, see shoulder_offset_prior_in_body).
  std::array<Eigen::Vector3d, 2> shoulder_offsets{};
  FloorFit floor;
  // A fitted parameter that stopped at its bound (kScaleBounds, kFootHeightBounds), each
  // naming the parameter, its value and the bound: the targets ask for what the model cannot.
  std::vector<std::string> warnings;
  std::array<ScaledTransform<double>, 2>
      feet{};  // world_from_mannequin of the right / left foot segments
  SolveSummary solver;
};

// Fits `scan` to `targets`. Throws Error when options are invalid, a target is not finite,
// two targets a group needs are coincident, Ceres' solution is not usable, or the problem is
// rank-deficient (the message names the parameter the data do not determine).
AlignmentResult Align(const ScanJoints& scan, const JointTargets& targets,
                      const AlignOptions& options = {});

// The segments (kSegmentNames order) with their file R and t composed with their group's
// fitted transform, so that R * x + t of the unchanged node coordinates is the aligned mesh.
std::vector<BodySegment> ApplyAlignment(const std::vector<BodySegment>& segments,
                                        const AlignmentResult& result);
std::array<BodySegment, kSegmentCount> ApplyAlignment(
    const std::array<BodySegment, kSegmentCount>& segments, const AlignmentResult& result);

}  // namespace mannequin
