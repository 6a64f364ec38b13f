// Node velocities of a rigid animation (retarget/node_rates.h) against central differences of
// the animated positions and against the exact velocity of the DH motion.
#include "retarget/node_rates.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "body/body_model.h"
#include "io/legacy/mannequin_directory.h"
#include "io/model/dh_model_file.h"
#include "retarget/dh_control_points.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

struct SmoothMotion {  // q(t) = A sin(2 pi t + phase) per DOF
  std::vector<double> amplitude, phase;
  std::vector<double> At(double t) const {
    std::vector<double> q(amplitude.size());
    for (std::size_t i = 0; i < q.size(); ++i)
      q[i] = amplitude[i] * std::sin(2 * std::numbers::pi * t + phase[i]);
    return q;
  }
};

struct WalkingFixture {
  DhModel model = ReadDhModelFile(testing::FixturePath("dh/full_body.yaml"));
  std::vector<BodySegment> segments;
  SmoothMotion motion;
  WalkingFixture() {
    const MannequinSegments read = ReadMannequinDirectory(testing::FixturePath("mannequin"));
    for (const BodySegment& s : read) {
      segments.push_back(s);
      segments.back().mesh = s.WorldMesh();
    }
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (const DhDof& dof : model.dofs) {
      motion.amplitude.push_back(dof.type == DofType::kPrismatic ? 0.05 * unit(rng)
                                                                 : 0.3 * unit(rng));
      motion.phase.push_back(std::numbers::pi * unit(rng));
    }
  }
  // Control points at the given times (one step each).
  ControlPointSeries Series(const std::vector<double>& times) const {
    JointAngleHistory history;
    history.dof_count = model.DofCount();
    for (double t : times) {
      const auto q = motion.At(t);
      history.values.insert(history.values.end(), q.begin(), q.end());
    }
    return DhControlPoints(model, history).series;
  }
  std::vector<AnimatedPart> Parts() const {
    std::vector<AnimatedPart> parts;
    for (int s = 0; s < kSegmentCount; ++s)
      parts.push_back(
          {std::string(kSegmentNames[s]), segments[s].control_points, segments[s].mesh.nodes});
    return parts;
  }
};

struct VelocityErrors {
  double to_position_differences = 0.0;  // max |v - (x(t+h) - x(t-h)) / 2h|, m/s
  double to_exact = 0.0;                 // max |v - dx/dt|, m/s
  double speed = 0.0;                    // max |v|
};

// At t = 0.1 s of the motion sampled at `fps` (0.2 s in all).
VelocityErrors ErrorsAt(const WalkingFixture& setup, double fps) {
  std::vector<double> times;
  const int steps = static_cast<int>(std::lround(0.2 * fps)) + 1;
  for (int k = 0; k < steps; ++k) times.push_back(k / fps);
  const int k = steps / 2;
  const ControlPointSeries series = setup.Series(times);
  const std::vector<AnimatedPart> parts = setup.Parts();
  const RigidAnimator animator(parts, series);
  NodeRateOptions options;
  options.fps = fps;
  const NodeRates rates(animator, series, options);
  Eigen::Matrix3Xd before, now, after, v;
  animator.Pose(k - 1, before);
  animator.Pose(k, now);
  animator.Pose(k + 1, after);
  rates.Velocities(k, v);
  VelocityErrors errors;
  errors.to_position_differences = (v - (after - before) * (0.5 * fps)).colwise().norm().maxCoeff();
  errors.speed = v.colwise().norm().maxCoeff();
  // "Exact": the same nodes (same local coordinates: the animation's first step is the rest)
  // animated at t +- delta, delta = 1e-6 s: truncation ~delta^2, rounding ~1e-16 / delta.
  const double delta = 1e-6;
  std::vector<double> around = {times[0], times[k] + delta, times[k] - delta};
  const ControlPointSeries fine_series = setup.Series(around);
  const RigidAnimator fine(parts, fine_series);
  Eigen::Matrix3Xd plus, minus;
  fine.Pose(1, plus);
  fine.Pose(2, minus);
  errors.to_exact = (v - (plus - minus) / (2 * delta)).colwise().norm().maxCoeff();
  return errors;
}

TEST(NodeRates, VelocitiesMatchCentralDifferencesOfPositionsToSecondOrder) {
  const WalkingFixture setup;
  const VelocityErrors coarse = ErrorsAt(setup, 100.0);
  const VelocityErrors fine = ErrorsAt(setup, 200.0);
  RecordProperty("to_differences_100hz", std::to_string(coarse.to_position_differences));
  RecordProperty("to_differences_200hz", std::to_string(fine.to_position_differences));
  RecordProperty("to_exact_100hz", std::to_string(coarse.to_exact));
  RecordProperty("to_exact_200hz", std::to_string(fine.to_exact));
  EXPECT_GT(coarse.speed, 0.1);  // the motion really moves the nodes (m/s)
  // Small beside the speed at 100 Hz ((2 pi f h)^2 / 6 ~ 7e-4 for one 1 Hz sine; the groups
  // combine several), and second order: halving h divides the error by ~4 (3 leaves room for
  // the next term of the expansion).
  EXPECT_LT(coarse.to_position_differences, 1e-2 * coarse.speed);
  EXPECT_GT(coarse.to_position_differences / fine.to_position_differences, 3.0);
  EXPECT_LT(coarse.to_exact, 1e-2 * coarse.speed);
  EXPECT_GT(coarse.to_exact / fine.to_exact, 3.0);
}

TEST(NodeRates, AccelerationsMatchSecondDifferencesOfPositions) {
  const WalkingFixture setup;
  const double fps = 200.0;
  std::vector<double> times;
  for (int k = 0; k <= 40; ++k) times.push_back(k / fps);
  const ControlPointSeries series = setup.Series(times);
  const std::vector<AnimatedPart> parts = setup.Parts();
  const RigidAnimator animator(parts, series);
  NodeRateOptions options;
  options.fps = fps;
  options.accelerations = true;
  const NodeRates rates(animator, series, options);
  Eigen::Matrix3Xd before, now, after, a;
  animator.Pose(19, before);
  animator.Pose(20, now);
  animator.Pose(21, after);
  rates.Accelerations(20, a);
  const Eigen::Matrix3Xd second = (after - 2 * now + before) * (fps * fps);
  const double size = a.colwise().norm().maxCoeff();
  EXPECT_GT(size, 0.1);  // m/s^2
  // Both O(h^2) approximations of the same acceleration; 2% of the largest at 200 Hz.
  EXPECT_LT((a - second).colwise().norm().maxCoeff(), 0.02 * size);
}

TEST(NodeRates, RestingMotionHasZeroVelocity) {
  const WalkingFixture setup;
  const ControlPointSeries series = setup.Series({0.1, 0.1, 0.1});
  const std::vector<AnimatedPart> parts = setup.Parts();
  const RigidAnimator animator(parts, series);
  const NodeRates rates(animator, series);
  Eigen::Matrix3Xd v;
  for (int k = 0; k < 3; ++k) {
    rates.Velocities(k, v);
    EXPECT_LT(v.cwiseAbs().maxCoeff(), 1e-12);  // rounding of the frames only
  }
  NodeRateOptions bad;
  bad.fps = 0;
  EXPECT_THROW(NodeRates(animator, series, bad), Error);
}

}  // namespace
}  // namespace mannequin
