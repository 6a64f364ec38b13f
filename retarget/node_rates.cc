#include "retarget/node_rates.h"

#include <cmath>

#include "core/error.h"

namespace mannequin {
namespace {

// d/dt of a sampled quantity at sample s of [0, count): central inside, second-order one-sided
// at the ends (first order with two samples, zero with one). `at(i)` gives sample i.
template <typename At>
auto Derivative(int s, int count, double fps, const At& at) -> decltype(at(0)) {
  if (count < 2) return 0.0 * at(s);
  if (count == 2) return (at(1) - at(0)) * fps;
  if (s == 0) return (-3.0 * at(0) + 4.0 * at(1) - at(2)) * (0.5 * fps);
  if (s == count - 1) return (3.0 * at(s) - 4.0 * at(s - 1) + at(s - 2)) * (0.5 * fps);
  return (at(s + 1) - at(s - 1)) * (0.5 * fps);
}

FrameTwist TwistAt(const ControlPointSeries& data, const std::array<int, 3>& cp, int s,
                   double fps) {
  const int count = data.StepCount();
  std::array<Eigen::Vector3d, 3> p, dp;
  for (int c = 0; c < 3; ++c) {
    p[c] = data.At(s, cp[c]);
    dp[c] = Derivative(s, count, fps, [&](int i) -> Eigen::Vector3d { return data.At(i, cp[c]); });
  }
  return ThreePointFrameTwist(p[0], p[1], p[2], dp[0], dp[1], dp[2]);
}

}  // namespace

void NodeRateOptions::Check() const {
  if (!(std::isfinite(fps) && fps > 0))
    throw Error(ErrorLocation{"", 0, "fps"}, "must be a finite number above 0");
}

NodeRates::NodeRates(const RigidAnimator& animator, const ControlPointSeries& data,
                     const NodeRateOptions& options)
    : animator_(animator), groups_(animator.GroupCount()), fps_(options.fps) {
  options.Check();
  const int steps = animator.StepCount();
  const int count = data.StepCount();
  twists_.resize(steps * groups_);
  if (options.accelerations) twist_rates_.resize(steps * groups_);
  for (int k = 0; k < steps; ++k) {
    const int s = animator.DataStep(k);
    for (std::size_t g = 0; g < groups_; ++g) {
      const auto& cp = animator.GroupControlPoints(static_cast<int>(g));
      twists_[k * groups_ + g] = TwistAt(data, cp, s, fps_);
      if (!options.accelerations) continue;
      FrameTwist& rate = twist_rates_[k * groups_ + g];
      rate.origin_velocity = Derivative(s, count, fps_, [&](int i) -> Eigen::Vector3d {
        return TwistAt(data, cp, i, fps_).origin_velocity;
      });
      rate.angular_velocity = Derivative(s, count, fps_, [&](int i) -> Eigen::Vector3d {
        return TwistAt(data, cp, i, fps_).angular_velocity;
      });
    }
  }
}

void NodeRates::Velocities(int k, Eigen::Matrix3Xd& velocities) const {
  const Eigen::Matrix3Xd& local = animator_.LocalCoordinates();
  if (velocities.cols() != local.cols()) velocities.resize(3, local.cols());
  for (int p = 0; p < animator_.PartCount(); ++p) {
    const int g = animator_.PartGroup(p);
    const ThreePointFrame& frame = animator_.Frame(p, k);
    const FrameTwist& t = Twist(k, g);
    const Eigen::Matrix3d world_from_frame = frame.frame_from_world.transpose();
    const int begin = animator_.PartNodeBegin(p);
    for (int i = begin; i < begin + animator_.PartNodeCount(p); ++i) {
      const Eigen::Vector3d r = world_from_frame * local.col(i);  // X_n - O
      velocities.col(i) = t.origin_velocity + t.angular_velocity.cross(r);
    }
  }
}

void NodeRates::Accelerations(int k, Eigen::Matrix3Xd& accelerations) const {
  const Eigen::Matrix3Xd& local = animator_.LocalCoordinates();
  if (accelerations.cols() != local.cols()) accelerations.resize(3, local.cols());
  if (!HasAccelerations()) {
    accelerations.setZero();
    return;
  }
  for (int p = 0; p < animator_.PartCount(); ++p) {
    const int g = animator_.PartGroup(p);
    const ThreePointFrame& frame = animator_.Frame(p, k);
    const FrameTwist& t = Twist(k, g);
    const FrameTwist& dt = TwistRate(k, g);
    const Eigen::Matrix3d world_from_frame = frame.frame_from_world.transpose();
    const Eigen::Vector3d& w = t.angular_velocity;
    const int begin = animator_.PartNodeBegin(p);
    for (int i = begin; i < begin + animator_.PartNodeCount(p); ++i) {
      const Eigen::Vector3d r = world_from_frame * local.col(i);
      accelerations.col(i) =
          dt.origin_velocity + dt.angular_velocity.cross(r) + w.cross(w.cross(r));
    }
  }
}

}  // namespace mannequin
