// Control-point positions per time step (the content of an animation data file, SPEC 4.3):
// for each step, the control points in order (24 for the canonical body model).
#pragma once

#include <Eigen/Core>
#include <cassert>
#include <vector>

namespace mannequin {

struct ControlPointSeries {
  int point_count = 0;                  // control points per step
  double rate_hz = 0.0;                 // time steps per second; 0 when the source did not say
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
