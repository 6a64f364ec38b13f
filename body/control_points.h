// Control-point positions per time step (the content of an animation data file, SPEC 4.3):
// for each step, the control points in order (24 for the canonical body model).
#pragma once

#include <Eigen/Core>
#include <cassert>
#include <optional>
#include <vector>

namespace mannequin {

// Where a motion's control points came from: tells a fit whether the subject is the scan
// (DH forward kinematics of the scan's own model keeps its proportions) or another person
// (motion capture: scale the segments, stand on the capture's floor).
enum class MotionSource {
  kUnknown,  // not stated (a data file without a sidecar, or one written before sources)
  kDh,       // forward kinematics of a DH model
  kMocap,    // motion capture through a joint map
};

struct ControlPointSeries {
  int point_count = 0;   // control points per step
  double rate_hz = 0.0;  // time steps per second; 0 when the source did not say
  MotionSource source = MotionSource::kUnknown;  // what produced the points
  std::optional<double> floor_z;        // the capture's floor height (scan z, m); mocap only
  std::vector<Eigen::Vector3d> points;  // step-major: step s, point p at s * point_count + p

  int StepCount() const {
    return point_count == 0 ? 0 : static_cast<int>(points.size()) / point_count;
  }
  // 1-based control point number, 0-based step, as the formats count them.
  const Eigen::Vector3d& At(int step, int number) const {
    assert(number >= 1 && number <= point_count);
    return points[static_cast<std::size_t>(step) * point_count + (number - 1)];
  }
  Eigen::Vector3d& At(int step, int number) {
    assert(number >= 1 && number <= point_count);
    return points[static_cast<std::size_t>(step) * point_count + (number - 1)];
  }
  void AppendStep(const std::vector<Eigen::Vector3d>& step_points) {
    assert(static_cast<int>(step_points.size()) == point_count);
    points.insert(points.end(), step_points.begin(), step_points.end());
  }
};

}  // namespace mannequin
