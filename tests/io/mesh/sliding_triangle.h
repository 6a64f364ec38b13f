// Frame sources for the io/mesh writers that are no animator (io/mesh/animation_frames.h):
// one triangle sliding along x by 1 m per written step (data frames 10, 12, 14), counting the
// poses it is asked for, and its velocities, constant along x.
#pragma once

#include <Eigen/Core>
#include <string>

#include "body/segment.h"
#include "io/mesh/animation_frames.h"

namespace mannequin::testing {

class SlidingTriangle final : public AnimationFrames {
 public:
  int StepCount() const override { return 3; }
  int DataStep(int k) const override { return 10 + 2 * k; }
  int PartCount() const override { return 1; }
  int NodeCount() const override { return 3; }
  const std::string& PartName(int) const override { return name_; }
  int PartNodeBegin(int) const override { return 0; }
  int PartNodeCount(int) const override { return 3; }
  const std::string& GroupName(int) const override { return name_; }
  RigidTransform<double> WorldFromGroup(int, int k) const override {
    return {Eigen::Matrix3d::Identity(), Eigen::Vector3d(k, 0, 0)};
  }
  const Eigen::Matrix3Xd& LocalCoordinates() const override { return local_; }
  void Pose(int k, Eigen::Matrix3Xd& positions) const override {
    ++poses;
    positions = local_.colwise() + Eigen::Vector3d(k, 0, 0);
  }

  mutable int poses = 0;

 private:
  std::string name_ = "torso";
  Eigen::Matrix3Xd local_ = (Eigen::Matrix3Xd(3, 3) << 0, 1, 0, 0, 0, 1, 0, 0, 0).finished();
};

// The part the sliding triangle moves: its rest nodes, one triangle, control points 1 2 3.
inline BodySegment SlidingTrianglePart() {
  BodySegment part;
  part.control_points = {1, 2, 3};
  part.mesh.nodes = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  part.mesh.polygons = {Polygon::Triangle(0, 1, 2)};
  return part;
}

// Every node moving at `speed` m/s along x, without accelerations; counts the steps asked for.
class ConstantVelocity final : public NodeRateFrames {
 public:
  explicit ConstantVelocity(double speed) : speed_(speed) {}

  double Fps() const override { return 50.0; }
  bool HasAccelerations() const override { return false; }
  void Velocities(int, Eigen::Matrix3Xd& velocities) const override {
    ++steps;
    velocities = Eigen::Matrix3Xd::Zero(3, 3);
    velocities.row(0).setConstant(speed_);
  }
  void Accelerations(int, Eigen::Matrix3Xd& accelerations) const override {
    accelerations = Eigen::Matrix3Xd::Zero(3, 3);
  }

  mutable int steps = 0;

 private:
  double speed_;
};

}  // namespace mannequin::testing
