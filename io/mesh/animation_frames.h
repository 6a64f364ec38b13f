// What the animation writers (animation_export.h, node_rates_export.h) write, step by step:
// the parts of a rigid animation, their nodes one after another in one array, and for each
// written step the pose of every node (and, for glTF, each part's group frame). io/ does not
// know how poses are made: the workflows drive retarget's animator through it
// (workflows/animator_frames.h). A writer asks for one step at a time, so a 118k-node x
// 1000-step animation is never held whole.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/rigid_transform.h"

namespace mannequin {

class AnimationFrames {
 public:
  virtual ~AnimationFrames() = default;

  virtual int StepCount() const = 0;      // steps written
  virtual int DataStep(int k) const = 0;  // 0-based data frame of written step k
  virtual int PartCount() const = 0;
  virtual int NodeCount() const = 0;  // of all parts
  virtual const std::string& PartName(int part) const = 0;
  virtual int PartNodeBegin(int part) const = 0;  // index of the part's first node
  virtual int PartNodeCount(int part) const = 0;
  // The rigid group the part moves with ("torso", or "control points a b c"): parts of one
  // group share one glTF joint.
  virtual const std::string& GroupName(int part) const = 0;
  // world_from_group of the part's group at step k: X = R x + t for a node at x in
  // LocalCoordinates().
  virtual RigidTransform<double> WorldFromGroup(int part, int k) const = 0;
  // Every node in its group's coordinates (3 x NodeCount): what glTF stores once.
  virtual const Eigen::Matrix3Xd& LocalCoordinates() const = 0;
  // Every node's position at step k (3 x NodeCount, parts one after another); resized only
  // when its size differs, so one matrix reused across steps allocates nothing.
  virtual void Pose(int k, Eigen::Matrix3Xd& positions_in_world) const = 0;
};

// Node velocities (and accelerations) of an animation, in its node order, step by step.
class NodeRateFrames {
 public:
  virtual ~NodeRateFrames() = default;

  virtual double Fps() const = 0;  // the rate the velocities were taken at (Hz)
  virtual bool HasAccelerations() const = 0;
  virtual void Velocities(int k, Eigen::Matrix3Xd& velocities) const = 0;        // m/s
  virtual void Accelerations(int k, Eigen::Matrix3Xd& accelerations) const = 0;  // m/s^2
};

}  // namespace mannequin
