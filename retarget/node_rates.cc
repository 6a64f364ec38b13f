#include "retarget/node_rates.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "retarget/affine_blocks.h"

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

namespace {

// [w]x, the matrix of w x (.).
Eigen::Matrix3d Cross(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return m;
}

}  // namespace

// Every rate here is affine in the node's local coordinates x_n (r_n = E^T x_n): out_n = b + A
// x_n with one A, b per part, so the nodes stream through one 3x3 product as Pose streams them.
void NodeRates::AffineOfNodes(const std::vector<Eigen::Matrix3d>& linear,
                              const std::vector<Eigen::Vector3d>& offset,
                              Eigen::Matrix3Xd& out) const {
  // The call's own (not thread_local scratch: a TBB thread waiting in this call's loop may run
  // another call).
  std::vector<AffineBlock> blocks;
  for (int p = 0; p < animator_.PartCount(); ++p) {
    const int begin = animator_.PartNodeBegin(p);
    AppendAffineBlocks(p, begin, begin + animator_.PartNodeCount(p), blocks);
  }
  ApplyAffinePerBlock(blocks, linear.data(), offset.data(), animator_.LocalCoordinates(), out);
}

void NodeRates::Velocities(int k, Eigen::Matrix3Xd& velocities) const {
  // v_n = v_O + w x (E^T x_n) = v_O + ([w]x E^T) x_n.
  std::vector<Eigen::Matrix3d> linear(animator_.PartCount());
  std::vector<Eigen::Vector3d> offset(animator_.PartCount());
  for (int p = 0; p < animator_.PartCount(); ++p) {
    const FrameTwist& t = Twist(k, animator_.PartGroup(p));
    linear[p] = Cross(t.angular_velocity) * animator_.Frame(p, k).frame_from_world.transpose();
    offset[p] = t.origin_velocity;
  }
  AffineOfNodes(linear, offset, velocities);
}

void NodeRates::Accelerations(int k, Eigen::Matrix3Xd& accelerations) const {
  if (!HasAccelerations()) {
    const Eigen::Index n = animator_.LocalCoordinates().cols();
    if (accelerations.cols() != n) accelerations.resize(3, n);
    accelerations.setZero();
    return;
  }
  // a_n = a_O + alpha x r + w x (w x r) = a_O + ([alpha]x + [w]x [w]x) E^T x_n.
  std::vector<Eigen::Matrix3d> linear(animator_.PartCount());
  std::vector<Eigen::Vector3d> offset(animator_.PartCount());
  for (int p = 0; p < animator_.PartCount(); ++p) {
    const int g = animator_.PartGroup(p);
    const Eigen::Matrix3d w = Cross(Twist(k, g).angular_velocity);
    const FrameTwist& dt = TwistRate(k, g);
    linear[p] =
        (Cross(dt.angular_velocity) + w * w) * animator_.Frame(p, k).frame_from_world.transpose();
    offset[p] = dt.origin_velocity;
  }
  AffineOfNodes(linear, offset, accelerations);
}

}  // namespace mannequin
