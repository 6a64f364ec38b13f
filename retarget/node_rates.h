// Node velocities (and accelerations) of a rigid three-point-frame animation, for a contact
// model (cloth simulation) that needs the surface's motion, not only its positions.
//
// Exact for the rigid motion of each group (docs/contact.md): every node of a group moves with
// the group's frame, so v_n = v_O + w x r_n and a_n = a_O + alpha x r_n + w x (w x r_n), with
// r_n = X_n - O the node's offset from the frame origin. The frame's twist (v_O, w) at data step
// s comes from ThreePointFrameTwist (retarget/three_point_frame.h) applied to the control
// points' velocities, and those from the animation data by central differences over the data's
// own time steps, (P(s+1) - P(s-1)) fps / 2 (second-order one-sided at the data's ends) —
// independent of the animation's stride. a_O and alpha are the central differences of v_O and w
// (the same way). An animation data file carries positions only, so this is the exact motion
// of the frames the data describe, to O(h^2) in the step h = 1/fps; nodes never enter a
// finite difference (they are not differenced between frames at all).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "body/control_points.h"
#include "retarget/animator.h"
#include "retarget/three_point_frame.h"

namespace mannequin {

struct NodeRateOptions {
  double fps = 100.0;          // time steps per second of the animation data; > 0
  bool accelerations = false;  // also compute frame accelerations (a_O, alpha)

  void Check() const;  // throws Error on a non-finite or non-positive rate
};

class NodeRates {
 public:
  // `data` must be the series `animator` was built from. Throws Error on a bad rate.
  NodeRates(const RigidAnimator& animator, const ControlPointSeries& data,
            const NodeRateOptions& options = {});

  // The twist of group `group` (RigidAnimator::PartGroup) at used step k, world axes.
  const FrameTwist& Twist(int k, int group) const {
    return twists_[static_cast<std::size_t>(k) * groups_ + group];
  }
  // d(v_O)/dt and d(w)/dt at used step k (zero unless options.accelerations).
  const FrameTwist& TwistRate(int k, int group) const {
    return twist_rates_[static_cast<std::size_t>(k) * groups_ + group];
  }
  bool HasAccelerations() const { return !twist_rates_.empty(); }
  double fps() const { return fps_; }

  // Node velocities (m/s) / accelerations (m/s^2) at used step k, in the animator's node order,
  // 3 x NodeCount (resized only when the size differs).
  void Velocities(int k, Eigen::Matrix3Xd& velocities) const;
  void Accelerations(int k, Eigen::Matrix3Xd& accelerations) const;

 private:
  // out_n = offset[p] + linear[p] x_n for every node n of every part p (x_n the animator's
  // local coordinates), TBB over node blocks as RigidAnimator::Pose.
  void AffineOfNodes(const std::vector<Eigen::Matrix3d>& linear,
                     const std::vector<Eigen::Vector3d>& offset, Eigen::Matrix3Xd& out) const;

  const RigidAnimator& animator_;
  std::size_t groups_ = 0;
  double fps_ = 100.0;
  std::vector<FrameTwist> twists_;       // used-step-major
  std::vector<FrameTwist> twist_rates_;  // used-step-major, empty without accelerations
};

}  // namespace mannequin
