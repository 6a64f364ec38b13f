// The root of a retargeted motion (SPEC 6.9): a joint-angle history recorded on one body drives
// another body's DH model with the same angles, but its global translation is scaled by the
// ratio of the bodies' hip heights, horizontally and vertically, so that stride and pelvis
// height follow leg length (a shorter body takes shorter steps and stands lower).
//
// The point scaled is the middle of the two hip joint centres (the root the legs hang from):
//   hips_target(t) = pivot + k (hips_source(t) - pivot_source),   k = H_target / H_source,
// horizontally about the source's hips at the first frame (the target starts where the source
// starts), vertically about the floor. H is the hip height of a standing body: the hip-to-ankle
// height of its model in the neutral posture (q = 0, legs straight down) plus the ankle's
// height above the sole. The target's global translation DOFs (the prismatic DOFs at the root
// of its chain) are then changed so that its hips are there; every other angle is the source's.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "body/body_model.h"
#include "kinematics/dh_model.h"
#include "kinematics/joint_angle_history.h"

namespace mannequin {

// Winter's standing ankle height over hip-to-ankle height (0.039 H / (0.530 - 0.039) H), for a
// body whose ankle height above the sole nothing measured.
inline constexpr double kWinterAnkleOverLeg = 0.039 / (0.530 - 0.039);

// The vertical distance (m) from hip to ankle joint centre of `model` in its neutral posture,
// the mean of both sides (scan axes, +z up). Throws Error when the model lacks a hip or ankle
// control point or the ankle is not below the hip.
double NeutralHipAboveAnkle(const DhModel& model);

// The control points 1-14 (joint centres, scan axes) of `model` at the DOF values `q`; a joint
// the model does not define is NaN.
std::array<Eigen::Vector3d, kJointCount> JointCentresAt(const DhModel& model, const double* q);

// The joint centre `joint` (kJoints index) of every step of `history` through `model`.
std::vector<Eigen::Vector3d> JointTrack(const DhModel& model, const JointAngleHistory& history,
                                        int joint);

struct RootScale {
  double source_hip_height = 0.0;  // m: hip-to-ankle + ankle height of the motion's subject
  double target_hip_height = 0.0;  // m: the same of the target body
  double scale = 1.0;              // target / source
};

// The prismatic DOFs at the root of `model`'s chain (every ancestor prismatic too): the
// global translation.
std::vector<int> RootTranslationDofs(const DhModel& model);

// The target's angles `target_angles` (e.g. the source's `history` as it is) with their global
// translation changed so that the target's mid-hip point follows the source's (through
// `history` on `source`) scaled by `scale` about `floor_z` vertically and about the source's
// first-frame hips horizontally. Throws Error when the models' DOF counts differ from the
// histories' or their step counts differ, or the target's root translation does not span
// three directions.
JointAngleHistory ScaleRootTranslation(const DhModel& source, const JointAngleHistory& history,
                                       const DhModel& target,
                                       const JointAngleHistory& target_angles, double scale,
                                       double floor_z);
// The same with the source's angles on the target.
inline JointAngleHistory ScaleRootTranslation(const DhModel& source, const DhModel& target,
                                              const JointAngleHistory& history, double scale,
                                              double floor_z) {
  return ScaleRootTranslation(source, history, target, history, scale, floor_z);
}

// How far (m per unit of q) a change of DOF `dof` moves the farthest joint centre (control
// points 1-14) of `model` in its neutral posture, the other DOFs held.
double NeutralJointLever(const DhModel& model, int dof);

// The DOFs that move no joint centre of the motion's subject (lever below `lever` on
// `source`) but do move the target's (lever at least `lever` on `target`): e.g. a spine bend
// about an axis through the subject's neck and shoulders, decided only by an offset point's
// twist. Their angle carries nothing the subject's joints showed, and on the target it would
// bend a rigid segment. Same DOF order in both models (DOF counts must match).
std::vector<int> DofsUnseenBySource(const DhModel& source, const DhModel& target, double lever);

}  // namespace mannequin
