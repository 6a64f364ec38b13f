#include "retarget/retarget_feet.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "retarget/retarget_root.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

// Forward kinematics is exact algebra on doubles of order 1 m: 1e-9 m is rounding.
constexpr double kExact = 1e-9;
constexpr double kRate = 120.0;  // Hz, a capture's
constexpr double kLeg = 0.8;     // m, hip to ankle

DhModel FullBody() { return ReadDhModelFile(testing::FixturePath("dh/full_body.yaml")); }

// One ankle walking at 1.2 m/s: stance (still, 8 cm above the floor) for `stance` frames, then a
// swing (forward at 2.4 m/s, lifted by up to 6 cm) for `swing` frames, repeated.
std::vector<Vector3d> WalkingAnkle(int cycles, int stance, int swing, int offset = 0) {
  std::vector<Vector3d> track;
  double x = 0.0;
  const double step = 2.4 / kRate;
  for (int c = 0; c < cycles; ++c) {
    for (int t = 0; t < stance; ++t) track.emplace_back(x, 0.1, 0.08);
    for (int t = 0; t < swing; ++t) {
      x += step;
      const double lift = 0.06 * std::sin(std::numbers::pi * (t + 1) / (swing + 1));
      track.emplace_back(x, 0.1, 0.08 + lift);
    }
  }
  std::rotate(track.begin(), track.begin() + offset, track.end());
  return track;
}

TEST(RetargetRoot, HipAboveAnkleIsTheNeutralLegOfTheModel) {
  // The fixture's legs: thigh r_hip_3.d 0.41 m, shank r_knee_1.a 0.40 m, straight down at q = 0.
  EXPECT_NEAR(NeutralHipAboveAnkle(FullBody()), 0.81, kExact);
}

TEST(RetargetRoot, RootTranslationIsTheThreeGlobalPrismaticDofs) {
  const DhModel model = FullBody();
  const std::vector<int> dofs = RootTranslationDofs(model);
  ASSERT_EQ(dofs.size(), 3u);
  EXPECT_EQ(model.dofs[dofs[0]].name, "global_tz");
  EXPECT_EQ(model.dofs[dofs[2]].name, "global_ty");
}

TEST(RetargetRoot, ScaledHipsFollowTheSourceAboutTheFloorAndTheStart) {
  const DhModel model = FullBody();
  const JointAngleHistory walk =
      ReadJointAngleHistory(testing::FixturePath("dh/walking.angles"), model);
  const double floor_z = -0.05;
  const double scale = 0.8;
  const JointAngleHistory scaled = ScaleRootTranslation(model, model, walk, scale, floor_z);
  const auto hips = [&](const JointAngleHistory& h, int step) {
    const auto joints = JointCentresAt(model, h.Step(step));
    return Vector3d(0.5 * (joints[kRightHipJoint] + joints[kLeftHipJoint]));
  };
  const Vector3d start = hips(walk, 0);
  const Vector3d pivot(start.x(), start.y(), floor_z);
  for (int step = 0; step < walk.StepCount(); step += 7) {
    const Vector3d wanted = pivot + scale * (hips(walk, step) - pivot);
    EXPECT_LT((hips(scaled, step) - wanted).norm(), kExact) << "step " << step;
    // Only the root translation changed.
    for (int i = 3; i < model.DofCount(); ++i) EXPECT_EQ(scaled.Step(step)[i], walk.Step(step)[i]);
  }
  // Scale 1 between a model and itself changes nothing.
  const JointAngleHistory same = ScaleRootTranslation(model, model, walk, 1.0, floor_z);
  for (std::size_t i = 0; i < walk.values.size(); ++i) {
    EXPECT_NEAR(same.values[i], walk.values[i], kExact);
  }
}

TEST(RetargetRoot, HistoryOfAnotherModelIsAnError) {
  const DhModel model = FullBody();
  JointAngleHistory history;
  history.dof_count = 3;
  history.values = {0, 0, 0};
  testing::ExpectErrorContaining([&] { ScaleRootTranslation(model, model, history, 1.0, 0.0); },
                                 "values per step");
}

TEST(StanceDetection, FindsEveryStanceOfAWalkWithinTwoFrames) {
  const int stance = 72, swing = 48;  // 0.6 s stance, 0.4 s swing: a 1 s gait cycle
  const auto right = WalkingAnkle(3, stance, swing);
  const auto left = WalkingAnkle(3, stance, swing, 60);
  const FootStances found = DetectStances({right, left}, kRate, kLeg);
  EXPECT_NEAR(found.ankle_floor_z[0], 0.08, kExact);
  ASSERT_EQ(found.stances[0].size(), 3u);
  // Detection is blurred by the +-0.025 s speed window: 3 frames each side at 120 Hz.
  constexpr int kEdgeFrames = 4;
  for (int c = 0; c < 3; ++c) {
    const Stance& s = found.stances[0][c];
    const int begin = c * (stance + swing);
    EXPECT_NEAR(s.begin, begin, kEdgeFrames) << "stance " << c;
    EXPECT_NEAR(s.end, begin + stance, kEdgeFrames) << "stance " << c;
  }
  EXPECT_GE(found.stances[1].size(), 3u);
}

TEST(StanceDetection, ThresholdsFollowRateAndLegLength) {
  // The same walk at half the rate and on twice the leg (so every speed halves relative to it)
  // still has its three stances: nothing is in frames or metres.
  const auto right = WalkingAnkle(3, 36, 24);
  const FootStances found = DetectStances({right, right}, kRate / 2, 2 * kLeg);
  EXPECT_EQ(found.stances[0].size(), 3u);
  testing::ExpectErrorContaining([&] { DetectStances({right, right}, 0.0, kLeg); }, "rate");
  StanceOptions bad;
  bad.floor_quantile = 1.5;
  testing::ExpectErrorContaining(
      [&] {
        DetectStances({right, right}, kRate, kLeg, bad);
      },
      "floor_quantile");
}

TEST(FootFigures, SkatingIsTheLargestHorizontalDriftWithinAStance) {
  std::vector<Vector3d> track(20, Vector3d(1.0, 0.0, 0.1));
  for (int t = 5; t < 10; ++t) track[t].x() += 0.002 * (t - 5);  // drifts 8 mm in its stance
  track[15].z() = 0.07;                                          // 3 cm below its floor level
  FootStances stances;
  stances.stances[0] = {{5, 10}};
  const FootFigures figures = MeasureFeet({track, track}, stances, {0.1, 0.1});
  EXPECT_NEAR(figures.skating_per_foot[0], 0.008, kExact);
  EXPECT_EQ(figures.skating_per_foot[1], 0.0);
  EXPECT_NEAR(figures.skating, 0.008, kExact);
  EXPECT_NEAR(figures.floor_penetration, 0.03, kExact);
  EXPECT_EQ(figures.stance_count, 1);
}

TEST(LegChain, IsTheHipAndKneeDofsOfOneSide) {
  const DhModel model = FullBody();
  const std::vector<int> right = LegChainDofs(model, 0);
  std::vector<std::string> names;
  for (int dof : right) names.push_back(model.dofs[dof].name);
  EXPECT_EQ(names, (std::vector<std::string>{"r_hip_1", "r_hip_2", "r_hip_3", "r_knee_1"}));
  EXPECT_EQ(model.dofs[LegChainDofs(model, 1).back()].name, "l_knee_1");
}

TEST(PlantFeet, AsksTheSolverToHoldTheAnkleOverEachStanceBlendedAtItsEnds) {
  const DhModel model = FullBody();
  JointAngleHistory history =
      ReadJointAngleHistory(testing::FixturePath("dh/walking.angles"), model);
  FootStances stances;
  stances.stances[0] = {{40, 60}};
  const std::vector<Vector3d> free = JointTrack(model, history, kRightAnkleJoint);
  std::vector<LegChainGoals> asked;
  const LegChainSolver record = [&](const DhModel&, const LegChainGoals& goals,
                                    JointAngleHistory&) { asked.push_back(goals); };
  FootPlantOptions options;
  options.blend_s = 0.05;  // 5 frames at the walk's 100 Hz
  const double floor_z = 0.03;
  const FootPlantResult result =
      PlantFeet(model, stances, {floor_z, floor_z}, history, record, options);
  ASSERT_EQ(asked.size(), 1u);
  const LegChainGoals& goals = asked[0];
  EXPECT_EQ(goals.side, 0);
  EXPECT_EQ(goals.begin, 35);
  ASSERT_EQ(goals.ankle_goal.size(), 30u);
  EXPECT_EQ(result.frames_resolved, 30);
  const Vector3d anchor(free[40].x(), free[40].y(), floor_z);
  for (int t = 40; t < 60; ++t) {
    EXPECT_LT((goals.ankle_goal[t - 35] - anchor).norm(), kExact) << t;
    EXPECT_EQ(goals.weight[t - 35], 1.0);
  }
  for (int i : {0, 4, 25, 29}) {
    EXPECT_GT(goals.weight[i], 0.0);
    EXPECT_LT(goals.weight[i], 1.0);
  }
  EXPECT_LT(goals.weight[0], goals.weight[4]);  // ramping in
}

}  // namespace
}  // namespace mannequin
