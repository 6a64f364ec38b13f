#include "retarget/animator.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "body/body_model.h"
#include "core/error.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

// The animation is exact algebra on doubles of order 1 m; 1e-9 m leaves room for the ~100
// rounding steps of building and applying two frames, and is what the issue demands.
constexpr double kExact = 1e-9;

RigidTransform<double> RandomMotion(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
  return {q.toRotationMatrix(), Vector3d(u(rng), u(rng), u(rng))};
}

std::vector<Vector3d> RandomNodes(std::mt19937& rng, int count, const Vector3d& centre) {
  std::normal_distribution<double> n(0.0, 0.1);
  std::vector<Vector3d> nodes(count);
  for (auto& p : nodes) p = centre + Vector3d(n(rng), n(rng), n(rng));
  return nodes;
}

// Ten groups, each with its own three control points (30 per step), and the 15 canonical
// segments riding with them. Every group moves by its own known rigid motion per step;
// the control points are those motions applied to the step-0 points.
struct SyntheticMannequin {
  std::vector<std::vector<Vector3d>> nodes;  // per part, at step 0
  std::vector<AnimatedPart> parts;
  std::vector<std::vector<RigidTransform<double>>> motion;  // [step][group]: world_from_step0
  ControlPointSeries data;
  std::vector<int> group_of_part;
};

SyntheticMannequin MakeSynthetic(int steps, int nodes_per_part, unsigned seed = 7) {
  std::mt19937 rng(seed);
  SyntheticMannequin m;
  std::vector<std::array<Vector3d, 3>> points0(kGroupCount);
  for (int g = 0; g < kGroupCount; ++g) {
    const Vector3d c(0.1 * g, 0.05 * g, 1.0 - 0.05 * g);
    points0[g] = {c, c + Vector3d(0.02, 0.01, -0.3), c + Vector3d(0.08, -0.03, -0.12)};
  }
  m.motion.resize(steps);
  m.data.point_count = 3 * kGroupCount;
  for (int s = 0; s < steps; ++s) {
    std::vector<Vector3d> step_points;
    for (int g = 0; g < kGroupCount; ++g) {
      m.motion[s].push_back(s == 0 ? RigidTransform<double>{} : RandomMotion(rng));
      for (const auto& p : points0[g]) step_points.push_back(m.motion[s][g] * p);
    }
    m.data.AppendStep(step_points);
  }
  for (int i = 0; i < kSegmentCount; ++i) {
    const int g = GroupOfSegment(kSegmentNames[i]);
    m.group_of_part.push_back(g);
    m.nodes.push_back(RandomNodes(rng, nodes_per_part, points0[g][0]));
  }
  for (int i = 0; i < kSegmentCount; ++i) {
    const int g = m.group_of_part[i];
    m.parts.push_back(
        {std::string(kSegmentNames[i]), {3 * g + 1, 3 * g + 2, 3 * g + 3}, m.nodes[i]});
  }
  return m;
}

TEST(RigidAnimator, ReproducesKnownRigidMotionsPerGroup) {
  const SyntheticMannequin m = MakeSynthetic(50, 40);
  const RigidAnimator animator(m.parts, m.data);
  ASSERT_EQ(animator.StepCount(), 50);
  Eigen::Matrix3Xd positions;
  double worst = 0;
  for (int k = 0; k < animator.StepCount(); ++k) {
    animator.Pose(k, positions);
    for (int p = 0; p < animator.PartCount(); ++p) {
      const RigidTransform<double>& truth = m.motion[k][m.group_of_part[p]];
      for (int i = 0; i < animator.PartNodeCount(p); ++i) {
        const Vector3d expected = truth * m.nodes[p][i];
        worst = std::max(worst, (positions.col(animator.PartNodeBegin(p) + i) - expected).norm());
      }
    }
  }
  EXPECT_LT(worst, kExact);
}

TEST(RigidAnimator, WorldFromRestIsTheKnownMotion) {
  const SyntheticMannequin m = MakeSynthetic(10, 5);
  const RigidAnimator animator(m.parts, m.data);
  for (int k = 0; k < animator.StepCount(); ++k) {
    for (int p = 0; p < animator.PartCount(); ++p) {
      const RigidTransform<double> t = animator.WorldFromRest(p, k);
      const RigidTransform<double>& truth = m.motion[k][m.group_of_part[p]];
      EXPECT_NEAR((t.rotation - truth.rotation).norm(), 0, kExact);
      EXPECT_NEAR((t.translation - truth.translation).norm(), 0, kExact);
    }
  }
}

TEST(RigidAnimator, FirstStepReproducesTheInput) {
  const SyntheticMannequin m = MakeSynthetic(3, 20);
  const RigidAnimator animator(m.parts, m.data);
  Eigen::Matrix3Xd positions;
  animator.Pose(0, positions);
  for (int p = 0; p < animator.PartCount(); ++p) {
    for (int i = 0; i < animator.PartNodeCount(p); ++i) {
      EXPECT_NEAR((positions.col(animator.PartNodeBegin(p) + i) - m.nodes[p][i]).norm(), 0, kExact);
    }
  }
}

TEST(RigidAnimator, HandsFeetAndHeadShareTheirGroupsFrame) {
  const SyntheticMannequin m = MakeSynthetic(2, 3);
  const RigidAnimator animator(m.parts, m.data);
  // Canonical triples are named by their group; these data use other numbers.
  EXPECT_EQ(animator.GroupName(*SegmentIndex("head")), animator.GroupName(*SegmentIndex("torso")));
  EXPECT_EQ(animator.GroupName(*SegmentIndex("left_foot")),
            animator.GroupName(*SegmentIndex("left_lower_leg")));
}

TEST(RigidAnimator, CanonicalControlPointsNameTheGroup) {
  ControlPointSeries data;
  data.point_count = kControlPointCount;
  std::vector<Vector3d> step(kControlPointCount);
  for (int i = 0; i < kControlPointCount; ++i)
    step[i] = Vector3d(0.01 * i, 0.1 * (i % 5), i * i * 0.003);
  data.AppendStep(step);
  const std::vector<Vector3d> nodes = {Vector3d(0, 0, 1)};
  const std::vector<AnimatedPart> parts = {{"head", kGroups[0].control_points, nodes},
                                           {"right_hand", kGroups[4].control_points, nodes}};
  const RigidAnimator animator(parts, data);
  EXPECT_EQ(animator.GroupName(0), "torso");
  EXPECT_EQ(animator.GroupName(1), "right_lower_arm");
}

TEST(RigidAnimator, StrideAndRangeSelectStepsAndTheRestFrame) {
  const SyntheticMannequin m = MakeSynthetic(12, 10);
  AnimationOptions options;
  options.frames = FrameRange{2, 10};
  options.stride = 3;
  const RigidAnimator animator(m.parts, m.data, options);
  ASSERT_EQ(animator.StepCount(), 3);
  EXPECT_EQ(animator.DataStep(0), 2);
  EXPECT_EQ(animator.DataStep(1), 5);
  EXPECT_EQ(animator.DataStep(2), 8);
  // The parts' nodes are given at the first used step (data step 2): the pose at data step
  // s is motion[s] * motion[2]^-1 applied to them.
  Eigen::Matrix3Xd positions;
  for (int k = 0; k < animator.StepCount(); ++k) {
    animator.Pose(k, positions);
    const int s = animator.DataStep(k);
    for (int p = 0; p < animator.PartCount(); ++p) {
      const int g = m.group_of_part[p];
      const RigidTransform<double> t = m.motion[s][g] * m.motion[2][g].Inverse();
      for (int i = 0; i < animator.PartNodeCount(p); ++i) {
        EXPECT_NEAR((positions.col(animator.PartNodeBegin(p) + i) - t * m.nodes[p][i]).norm(), 0,
                    kExact);
      }
    }
  }
  AnimationOptions stride_only;
  stride_only.stride = 5;
  EXPECT_EQ(RigidAnimator(m.parts, m.data, stride_only).StepCount(), 3);  // 0, 5, 10
}

TEST(RigidAnimator, RestStepOutsideTheUsedStepsDefinesTheLocalCoordinates) {
  // One used step (data step 7) of a mannequin whose nodes are posed at data step 0 (the frame
  // it was aligned to): the pose is motion[7] * motion[0]^-1, not the nodes unmoved.
  const SyntheticMannequin m = MakeSynthetic(12, 10);
  AnimationOptions options;
  options.frames = FrameRange::Single(7);
  options.rest_step = 0;
  const RigidAnimator animator(m.parts, m.data, options);
  ASSERT_EQ(animator.StepCount(), 1);
  EXPECT_EQ(animator.DataStep(0), 7);
  EXPECT_EQ(animator.RestStep(), 0);
  Eigen::Matrix3Xd positions;
  animator.Pose(0, positions);
  for (int p = 0; p < animator.PartCount(); ++p) {
    const int g = m.group_of_part[p];
    const RigidTransform<double> t = m.motion[7][g] * m.motion[0][g].Inverse();
    const RigidTransform<double> w = animator.WorldFromRest(p, 0);
    EXPECT_NEAR((w.rotation - t.rotation).norm(), 0, kExact);
    EXPECT_NEAR((w.translation - t.translation).norm(), 0, kExact);
    for (int i = 0; i < animator.PartNodeCount(p); ++i) {
      EXPECT_NEAR((positions.col(animator.PartNodeBegin(p) + i) - t * m.nodes[p][i]).norm(), 0,
                  kExact);
    }
  }
  options.rest_step = 12;  // the data has steps 0..11
  EXPECT_THROW(RigidAnimator(m.parts, m.data, options), Error);
  options.rest_step = -1;
  EXPECT_THROW(RigidAnimator(m.parts, m.data, options), Error);
}

TEST(RigidAnimator, ParallelPathMatchesTheKnownMotion) {
  // 15 parts x 5000 nodes = 75k nodes, above the parallel threshold.
  const SyntheticMannequin m = MakeSynthetic(3, 5000);
  const RigidAnimator animator(m.parts, m.data);
  Eigen::Matrix3Xd positions;
  animator.Pose(2, positions);
  double worst = 0;
  for (int p = 0; p < animator.PartCount(); ++p) {
    const RigidTransform<double>& truth = m.motion[2][m.group_of_part[p]];
    for (int i = 0; i < animator.PartNodeCount(p); ++i) {
      worst = std::max(
          worst, (positions.col(animator.PartNodeBegin(p) + i) - truth * m.nodes[p][i]).norm());
    }
  }
  EXPECT_LT(worst, kExact);
}

TEST(RigidAnimator, ControlPointBeyondTheDataIsAnError) {
  SyntheticMannequin m = MakeSynthetic(2, 3);
  m.parts[3].control_points = {1, 2, 31};
  try {
    RigidAnimator animator(m.parts, m.data);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(m.parts[3].name), std::string::npos) << what;
    EXPECT_NE(what.find("control point 31"), std::string::npos) << what;
    EXPECT_NE(what.find("30 control points"), std::string::npos) << what;
  }
  m.parts[3].control_points = {0, 2, 3};
  EXPECT_THROW(RigidAnimator(m.parts, m.data), Error);
}

TEST(RigidAnimator, DegenerateFrameNamesGroupAndStep) {
  ControlPointSeries data;
  data.point_count = kControlPointCount;
  std::vector<Vector3d> step(kControlPointCount);
  for (int i = 0; i < kControlPointCount; ++i)
    step[i] = Vector3d(0.01 * i, 0.1 * (i % 5), i * i * 0.003);
  data.AppendStep(step);
  step[19 - 1] = 0.5 * (step[5 - 1] + step[7 - 1]);  // right lower arm's offset on its line
  data.AppendStep(step);
  const std::vector<Vector3d> nodes = {Vector3d(0, 0, 1)};
  const std::vector<AnimatedPart> parts = {{"right_hand", kGroups[4].control_points, nodes}};
  try {
    RigidAnimator animator(parts, data);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("right_lower_arm"), std::string::npos) << what;
    EXPECT_NE(what.find("time step 1"), std::string::npos) << what;
  }
  // With stride 2 the bad step is not used.
  AnimationOptions options;
  options.stride = 2;
  EXPECT_NO_THROW(RigidAnimator(parts, data, options));
}

TEST(RigidAnimator, BadOptionsAndRangesAreErrors) {
  const SyntheticMannequin m = MakeSynthetic(4, 2);
  AnimationOptions options;
  options.stride = 0;
  EXPECT_THROW(RigidAnimator(m.parts, m.data, options), Error);
  options = {};
  options.frames = FrameRange{4, std::nullopt};  // the data has frames 0..3
  EXPECT_THROW(RigidAnimator(m.parts, m.data, options), Error);
  options = {};
  options.frames = FrameRange{std::nullopt, 5};
  EXPECT_THROW(RigidAnimator(m.parts, m.data, options), Error);
  ControlPointSeries empty;
  empty.point_count = 30;  // no step at all
  EXPECT_THROW(RigidAnimator(m.parts, empty), Error);
}

}  // namespace
}  // namespace mannequin
