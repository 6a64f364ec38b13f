// A RigidAnimator (and its NodeRates) as the frames the animation writers of io/mesh read
// (io/mesh/animation_frames.h): each step posed when the writer asks for it.
#pragma once

#include "io/mesh/animation_frames.h"
#include "retarget/animator.h"
#include "retarget/node_rates.h"

namespace mannequin {

class AnimatorFrames final : public AnimationFrames {
 public:
  explicit AnimatorFrames(const RigidAnimator& animator) : animator_(animator) {}

  int StepCount() const override { return animator_.StepCount(); }
  int DataStep(int k) const override { return animator_.DataStep(k); }
  int PartCount() const override { return animator_.PartCount(); }
  int NodeCount() const override { return animator_.NodeCount(); }
  const std::string& PartName(int part) const override { return animator_.PartName(part); }
  int PartNodeBegin(int part) const override { return animator_.PartNodeBegin(part); }
  int PartNodeCount(int part) const override { return animator_.PartNodeCount(part); }
  const std::string& GroupName(int part) const override { return animator_.GroupName(part); }
  RigidTransform<double> WorldFromGroup(int part, int k) const override {
    return animator_.Frame(part, k).WorldFromFrame();
  }
  const Eigen::Matrix3Xd& LocalCoordinates() const override { return animator_.LocalCoordinates(); }
  void Pose(int k, Eigen::Matrix3Xd& positions_in_world) const override {
    animator_.Pose(k, positions_in_world);
  }

 private:
  const RigidAnimator& animator_;
};

class NodeRatesFrames final : public NodeRateFrames {
 public:
  explicit NodeRatesFrames(const NodeRates& rates) : rates_(rates) {}

  double Fps() const override { return rates_.fps(); }
  bool HasAccelerations() const override { return rates_.HasAccelerations(); }
  void Velocities(int k, Eigen::Matrix3Xd& velocities) const override {
    rates_.Velocities(k, velocities);
  }
  void Accelerations(int k, Eigen::Matrix3Xd& accelerations) const override {
    rates_.Accelerations(k, accelerations);
  }

 private:
  const NodeRates& rates_;
};

}  // namespace mannequin
