// Joint centres of a mannequin in the neutral posture, as the synthetic fixture knows them:
// the edge centroids `mannequin centroids` finds, the true skeletal joint centres they stand
// for, and the 24 neutral control points (SPEC 3). Scan axes, metres.
#pragma once

#include <Eigen/Core>
#include <array>

#include "body/body_model.h"

namespace mannequin {

// The offset control point of a group (15-24) lies this far frontal (+x) of the midpoint of
// the group's two end joint centres: every group's end-to-end line is lateral or vertical in
// the neutral posture, so +x is perpendicular to it and fixes the rotation about it.
inline constexpr double kNeutralOffsetPointFrontal = 0.1;

struct MannequinJoints {
  // Root of the DH spine (frame of the last global DOF); not a control point.
  Eigen::Vector3d spine_base = Eigen::Vector3d::Zero();
  // By joint number - 1 (kJoints order): length-weighted centroid of the joint's edge loop.
  std::array<Eigen::Vector3d, kJointCount> edge_centroids{};
  // By joint number - 1: the true skeletal joint centre (differs from the edge centroid for
  // neck, pelvis_torso and the hips).
  std::array<Eigen::Vector3d, kJointCount> joint_centres{};
  // By control point number - 1: the 14 true joint centres, then the 10 offset points.
  std::array<Eigen::Vector3d, kControlPointCount> neutral_control_points{};
};

// Control points 1-24 in the neutral posture from the true joint centres: 1-14 are the joint
// centres, 15-24 the group offset points (midpoint of the group's end joints + 0.1 m in +x).
inline std::array<Eigen::Vector3d, kControlPointCount> NeutralControlPoints(
    const std::array<Eigen::Vector3d, kJointCount>& joint_centres) {
  std::array<Eigen::Vector3d, kControlPointCount> points{};
  for (int j = 0; j < kJointCount; ++j) points[j] = joint_centres[j];
  for (int g = 0; g < kGroupCount; ++g) {
    const auto& cp = kGroups[g].control_points;
    points[cp[2] - 1] = 0.5 * (joint_centres[cp[0] - 1] + joint_centres[cp[1] - 1]) +
                        Eigen::Vector3d(kNeutralOffsetPointFrontal, 0.0, 0.0);
  }
  return points;
}

}  // namespace mannequin
