#include "calib/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "core/error.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "kinematics/forward_kinematics.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
// The bars for the synthetic walk (2 mm noise on every control point).
constexpr double kNoise = 0.002;
constexpr double kJointRmsBar = 0.0025;
constexpr double kJointMaxBar = 0.006;
constexpr double kAxisRmsBarDeg = 2.0;
constexpr double kTwistRmsBarDeg = 3.0;
constexpr double kKneeRmsBarDeg = 2.0;
constexpr double kExtraStepBarDeg = 3.0;
// Noise-free targets: what the prior toward the previous frame lags a steady motion by.
constexpr double kNoiseFreeRmsBar = 0.0005;

DhModel FixtureModel() { return ReadDhModelFile(testing::FixturePath("dh/full_body.yaml")); }

// Control points 1-24 (scan axes) of every step of a history.
ControlPointSeries PointsOf(const DhModel& model, const JointAngleHistory& history) {
  ControlPointSeries series;
  series.point_count = kControlPointCount;
  std::vector<RigidTransform<double>> frames(model.dofs.size());
  for (int s = 0; s < history.StepCount(); ++s) {
    ComputeDofFrames<double>(model, history.Step(s), nullptr, nullptr, frames.data());
    for (int n = 1; n <= kControlPointCount; ++n) {
      const DhControlPoint* p = model.FindControlPoint(ControlPointName(n));
      series.points.push_back(ControlPointInScan(model, frames.data(), *p));
    }
  }
  return series;
}

ControlPointSeries WithNoise(ControlPointSeries series, double sigma, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma / std::sqrt(3.0));  // sigma = 3-D RMS
  for (Eigen::Vector3d& p : series.points) p += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  return series;
}

double Rms(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v * v;
  return x.empty() ? 0.0 : std::sqrt(sum / x.size());
}

struct Walk {
  DhModel model = FixtureModel();
  JointAngleHistory truth = ReadJointAngleHistory(testing::FixturePath("dh/walking.angles"), model);
  ControlPointSeries clean = PointsOf(model, truth);
};

TEST(InverseKinematics, RecoversTheNoisyFixtureWalk) {
  const Walk walk;
  const std::vector<IkFrameTargets> targets = IkTargetsOfSeries(WithNoise(walk.clean, kNoise, 7));
  const IkResult result = SolveInverseKinematics(walk.model, targets);
  ASSERT_EQ(result.history.StepCount(), walk.truth.StepCount());
  const ControlPointSeries fitted = PointsOf(walk.model, result.history);

  std::vector<double> joint, axis, twist;
  double joint_max = 0.0;
  for (int s = 0; s < walk.truth.StepCount(); ++s) {
    for (int j = 1; j <= kJointCount; ++j) {
      const double e = (fitted.At(s, j) - walk.clean.At(s, j)).norm();
      joint.push_back(e);
      joint_max = std::max(joint_max, e);
    }
    for (const GroupSpec& g : kGroups) {
      const auto [a, b, o] = g.control_points;
      const Eigen::Vector3d t1 = (walk.clean.At(s, b) - walk.clean.At(s, a)).normalized();
      const Eigen::Vector3d f1 = (fitted.At(s, b) - fitted.At(s, a)).normalized();
      axis.push_back(std::acos(std::clamp(t1.dot(f1), -1.0, 1.0)) / kDeg);
      twist.push_back(TwistAngleAbout(t1, fitted.At(s, o) - fitted.At(s, a),
                                      walk.clean.At(s, o) - walk.clean.At(s, a)) /
                      kDeg);
    }
  }
  EXPECT_LT(Rms(joint), kJointRmsBar);
  EXPECT_LT(joint_max, kJointMaxBar);
  EXPECT_LT(Rms(axis), kAxisRmsBarDeg);
  EXPECT_LT(Rms(twist), kTwistRmsBarDeg);
  for (const char* knee : {"r_knee_1", "l_knee_1"}) {
    const int i = walk.model.DofIndex(knee);
    std::vector<double> error;
    for (int s = 0; s < walk.truth.StepCount(); ++s) {
      error.push_back((result.history.Step(s)[i] - walk.truth.Step(s)[i]) / kDeg);
    }
    EXPECT_LT(Rms(error), kKneeRmsBarDeg) << knee;
  }
  // No DOF steps more between frames than the truth does plus 3 deg (DOFs that move nothing
  // are held, so they never step).
  for (int i = 0; i < walk.model.DofCount(); ++i) {
    if (walk.model.dofs[i].type != DofType::kRevolute) continue;
    double truth_step = 0.0, fitted_step = 0.0;
    for (int s = 1; s < walk.truth.StepCount(); ++s) {
      truth_step =
          std::max(truth_step, std::abs(walk.truth.Step(s)[i] - walk.truth.Step(s - 1)[i]));
      fitted_step = std::max(fitted_step,
                             std::abs(result.history.Step(s)[i] - result.history.Step(s - 1)[i]));
    }
    EXPECT_LT(fitted_step, truth_step + kExtraStepBarDeg * kDeg) << walk.model.dofs[i].name;
  }
  EXPECT_EQ(result.frames_not_converged, 0);
}

TEST(InverseKinematics, NoiseFreeTargetsAreMatchedAndOffsetsAreZero) {
  const Walk walk;
  std::vector<IkFrameTargets> targets = IkTargetsOfSeries(walk.clean);
  targets.resize(20);
  const IkResult result = SolveInverseKinematics(walk.model, targets);
  EXPECT_LT(result.rms, kNoiseFreeRmsBar);
  for (int g = 0; g < kGroupCount; ++g)
    EXPECT_NEAR(result.twist_offset[g], 0.0, 0.5 * kDeg) << kGroups[g].name;
  EXPECT_TRUE(result.dofs[walk.model.DofIndex("r_ankle_1")].moves_nothing);
  EXPECT_FALSE(result.dofs[walk.model.DofIndex("r_knee_1")].moves_nothing);
}

TEST(InverseKinematics, ATwistedMarkerSetIsFittedAsAConstantOffset) {
  const Walk walk;
  ControlPointSeries turned = walk.clean;
  // The right upper leg's offset point turned 30 deg about the leg's axis in every frame.
  const int g = kRightUpperLegGroup;
  const auto [a, b, o] = kGroups[g].control_points;
  for (int s = 0; s < turned.StepCount(); ++s) {
    const Eigen::Vector3d axis = (turned.At(s, b) - turned.At(s, a)).normalized();
    turned.At(s, o) =
        turned.At(s, a) + Eigen::AngleAxisd(30 * kDeg, axis) * (turned.At(s, o) - turned.At(s, a));
  }
  // Frames 115-174: the right knee's swing (the joints fix the thigh's turn only when it bends).
  std::vector<IkFrameTargets> targets = IkTargetsOfSeries(turned);
  targets = std::vector<IkFrameTargets>(targets.begin() + 115, targets.begin() + 175);
  const IkResult result = SolveInverseKinematics(walk.model, targets);
  EXPECT_NEAR(result.twist_offset[g] / kDeg, 30.0, 1.0);
  EXPECT_LT(result.twist[g].rms_deg, 1.0);
  EXPECT_LT(result.rms, kNoiseFreeRmsBar);
}

TEST(InverseKinematics, AHalfTurnedUpperArmMarkerSetKeepsTheElbowBendingForwards) {
  const Walk walk;
  ControlPointSeries turned = walk.clean;
  // The right upper arm's offset point behind the arm instead of in front (turned 180 deg about
  // its axis) in every frame: started from the T-pose with a zero offset, the twist target
  // would turn the arm half a turn and the elbow would bend backwards, at its limit.
  const int g = kRightUpperArmGroup;
  const auto [a, b, o] = kGroups[g].control_points;
  for (int s = 0; s < turned.StepCount(); ++s) {
    const Eigen::Vector3d axis = (turned.At(s, b) - turned.At(s, a)).normalized();
    turned.At(s, o) =
        turned.At(s, a) + Eigen::AngleAxisd(180 * kDeg, axis) * (turned.At(s, o) - turned.At(s, a));
  }
  std::vector<IkFrameTargets> targets = IkTargetsOfSeries(turned);
  targets.resize(60);
  const IkResult result = SolveInverseKinematics(walk.model, targets);
  EXPECT_NEAR(std::abs(result.twist_offset[g]) / kDeg, 180.0, 1.0);
  const int elbow = walk.model.DofIndex("r_wrist_1");  // the elbow's flexion
  ASSERT_TRUE(walk.model.dofs[elbow].limits.has_value());
  for (int s = 0; s < result.history.StepCount(); ++s) {
    EXPECT_NEAR(result.history.Step(s)[elbow], walk.truth.Step(s)[elbow], 1.0 * kDeg) << s;
  }
  EXPECT_LT(result.rms, kNoiseFreeRmsBar);
}

TEST(InverseKinematics, MissingPointsDropOutOfTheirFrame) {
  const Walk walk;
  std::vector<std::uint8_t> missing(walk.clean.points.size(), 0);
  for (int s = 5; s < 15; ++s) missing[s * kControlPointCount + kRightElbowJoint] = 1;
  std::vector<IkFrameTargets> targets = IkTargetsOfSeries(walk.clean, {}, missing);
  targets.resize(20);
  const IkResult result = SolveInverseKinematics(walk.model, targets);
  EXPECT_EQ(result.joints[kRightElbowJoint].frames, 10);
  EXPECT_LT(result.rms, 1e-3);
  EXPECT_TRUE(std::isnan(result.frames[7].joint_error[kRightElbowJoint]));
}

TEST(InverseKinematics, NoFrameWithAllJointsIsAnError) {
  const Walk walk;
  std::vector<std::uint8_t> missing(walk.clean.points.size(), 0);
  for (int s = 0; s < walk.clean.StepCount(); ++s) missing[s * kControlPointCount + 3] = 1;
  const std::vector<IkFrameTargets> targets = IkTargetsOfSeries(walk.clean, {}, missing);
  testing::ExpectErrorContaining([&] { SolveInverseKinematics(walk.model, targets); },
                                 "no frame holds all 14");
}

TEST(InverseKinematics, FreeDofsHoldTheOthersAtTheirStart) {
  const Walk walk;
  // Frame 0's targets, five times; the start is the truth with the knee straightened.
  const std::vector<IkFrameTargets> targets(5, IkTargetsOfSeries(walk.clean).front());
  IkOptions options;
  options.free_dofs.assign(walk.model.dofs.size(), false);
  const int knee = walk.model.DofIndex("r_knee_1");
  options.free_dofs[knee] = true;
  std::vector<double> start(walk.truth.Step(0), walk.truth.Step(0) + walk.truth.dof_count);
  start[knee] = 0.0;
  const IkResult result = SolveInverseKinematics(walk.model, targets, options, &start);
  for (int s = 0; s < 5; ++s) {
    for (int i = 0; i < walk.model.DofCount(); ++i) {
      if (i != knee) {
        EXPECT_EQ(result.history.Step(s)[i], start[i]) << walk.model.dofs[i].name;
      }
    }
  }
  EXPECT_NEAR(result.history.Step(4)[knee], walk.truth.Step(0)[knee], 1e-3);
}

TEST(InverseKinematics, BadOptionsAreRefused) {
  IkOptions options;
  options.prior_weight = -1.0;
  testing::ExpectErrorContaining([&] { options.Check(); }, "ik options");
  const Walk walk;
  std::vector<IkFrameTargets> targets = IkTargetsOfSeries(walk.clean);
  targets.resize(1);
  IkOptions wrong_size;
  wrong_size.free_dofs.assign(3, true);
  testing::ExpectErrorContaining([&] { SolveInverseKinematics(walk.model, targets, wrong_size); },
                                 "free_dofs");
}

}  // namespace
}  // namespace mannequin
