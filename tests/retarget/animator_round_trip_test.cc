// Round trip of SPEC 6.2 on the fixture mannequin: every group moves by a known rigid motion
// (a kinematic tree of rotations about the joint centres, so the shared joint control points
// agree between neighbouring groups), the 24 control points per step are those motions applied
// to the neutral control points, and the animator must put every node, patches included, where
// the known motion puts it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <numbers>
#include <random>

#include "body/body_model.h"
#include "body/synth_mannequin.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "retarget/animator.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

// The animation is exact algebra on doubles of order 1 m; 1e-9 m (the bar) leaves
// room for the ~100 rounding steps of building two frames and applying them.
constexpr double kExact = 1e-9;
constexpr int kSteps = 50;

// Rotation by a random angle up to `max_angle` about a random axis through `pivot`.
RigidTransform<double> RotationAbout(const Vector3d& pivot, double max_angle, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vector3d axis = Vector3d(u(rng), u(rng), u(rng)).normalized();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(max_angle * u(rng), axis).toRotationMatrix();
  return {r, pivot - r * pivot};
}

// world_from_neutral per step and group (kGroups order): pelvis moves freely, the torso turns
// about pelvis_torso, the arms about shoulder and elbow, the legs about hip and knee.
std::vector<std::array<RigidTransform<double>, kGroupCount>> KnownMotions(
    const std::array<Vector3d, kControlPointCount>& neutral, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  auto joint = [&](std::string_view name) { return neutral[*ControlPointNumber(name) - 1]; };
  auto group = [](std::string_view name) {
    for (int g = 0; g < kGroupCount; ++g)
      if (kGroups[g].name == name) return g;
    return -1;
  };
  std::vector<std::array<RigidTransform<double>, kGroupCount>> motions(kSteps);
  for (int s = 1; s < kSteps; ++s) {
    auto& m = motions[s];
    RigidTransform<double> root = RotationAbout(joint("pelvis_torso"), 3.0, rng);
    root.translation += Vector3d(u(rng), u(rng), u(rng));
    m[group("pelvis")] = root;
    m[group("torso")] = root * RotationAbout(joint("pelvis_torso"), 0.8, rng);
    for (std::string side : {"right", "left"}) {
      const int upper_arm = group(side + "_upper_arm");
      m[upper_arm] = m[group("torso")] * RotationAbout(joint(side + "_shoulder"), 1.5, rng);
      m[group(side + "_lower_arm")] =
          m[upper_arm] * RotationAbout(joint(side + "_elbow"), 1.5, rng);
      const int upper_leg = group(side + "_upper_leg");
      m[upper_leg] = root * RotationAbout(joint(side + "_hip"), 1.2, rng);
      m[group(side + "_lower_leg")] = m[upper_leg] * RotationAbout(joint(side + "_knee"), 1.2, rng);
    }
  }
  return motions;
}

// The control points the motions imply: a point moves with the first group that uses it
// (the tree makes every other group that uses it agree).
ControlPointSeries ImpliedControlPoints(
    const std::array<Vector3d, kControlPointCount>& neutral,
    const std::vector<std::array<RigidTransform<double>, kGroupCount>>& motions) {
  std::array<int, kControlPointCount> mover{};
  mover.fill(-1);
  for (int g = 0; g < kGroupCount; ++g)
    for (int number : kGroups[g].control_points)
      if (mover[number - 1] < 0) mover[number - 1] = g;
  ControlPointSeries data;
  data.point_count = kControlPointCount;
  for (const auto& m : motions) {
    std::vector<Vector3d> step(kControlPointCount);
    for (int i = 0; i < kControlPointCount; ++i) step[i] = m[mover[i]] * neutral[i];
    data.AppendStep(step);
  }
  return data;
}

struct Part {
  std::string name;
  int group = 0;
  std::vector<Vector3d> nodes;  // neutral posture, world
};

// The 15 segments plus stand-in patches: a pair of node spheres at each elbow and knee (one per
// neighbouring group) and one at the neck, driven by their group's control points as the
// patch files are.
std::vector<Part> PartsOf(const MannequinSegments& segments,
                          const std::array<Vector3d, kControlPointCount>& neutral) {
  std::vector<Part> parts;
  for (int i = 0; i < kSegmentCount; ++i) {
    parts.push_back({std::string(kSegmentNames[i]), GroupOfSegment(kSegmentNames[i]),
                     segments[i].WorldMesh().nodes});
  }
  auto sphere = [](const Vector3d& centre, double radius) {
    std::vector<Vector3d> nodes;
    for (int a = 0; a < 8; ++a)
      for (int b = 1; b < 8; ++b) {
        const double theta = std::numbers::pi * b / 8, phi = 2 * std::numbers::pi * a / 8;
        nodes.push_back(centre + radius * Vector3d(std::sin(theta) * std::cos(phi),
                                                   std::sin(theta) * std::sin(phi),
                                                   std::cos(theta)));
      }
    return nodes;
  };
  for (int g = 0; g < kGroupCount; ++g) {
    for (int end = 0; end < 2; ++end) {
      const int number = kGroups[g].control_points[end];
      const std::string_view joint = ControlPointName(number);
      if (joint.find("elbow") == std::string_view::npos &&
          joint.find("knee") == std::string_view::npos && joint != "neck")
        continue;
      parts.push_back({std::string(joint) + "_patch_" + std::string(kGroups[g].name), g,
                       sphere(neutral[number - 1], 0.05)});
    }
  }
  return parts;
}

void ExpectRoundTrip(const MannequinSegments& segments,
                     const std::array<Vector3d, kControlPointCount>& neutral) {
  const auto motions = KnownMotions(neutral, 11);
  const ControlPointSeries data = ImpliedControlPoints(neutral, motions);
  const std::vector<Part> parts = PartsOf(segments, neutral);
  std::vector<AnimatedPart> animated;
  for (const Part& part : parts)
    animated.push_back({part.name, kGroups[part.group].control_points, part.nodes});
  ASSERT_GT(parts.size(), static_cast<std::size_t>(kSegmentCount));  // patches are in

  const RigidAnimator animator(animated, data);
  ASSERT_EQ(animator.StepCount(), kSteps);
  Eigen::Matrix3Xd positions;
  double worst = 0;
  long checked = 0;
  for (int k = 0; k < kSteps; ++k) {
    animator.Pose(k, positions);
    for (int p = 0; p < animator.PartCount(); ++p) {
      const RigidTransform<double>& truth = motions[k][parts[p].group];
      for (int i = 0; i < animator.PartNodeCount(p); ++i, ++checked) {
        const double d =
            (positions.col(animator.PartNodeBegin(p) + i) - truth * parts[p].nodes[i]).norm();
        worst = std::max(worst, d);
      }
      EXPECT_LT((animator.WorldFromRest(p, k).rotation - truth.rotation).norm(), kExact);
    }
  }
  EXPECT_GT(checked, 1000 * kSteps);
  EXPECT_LT(worst, kExact) << "worst node error over " << checked << " node positions";
}

TEST(RigidAnimatorRoundTrip, SyntheticMannequinFollowsKnownMotionsExactly) {
  const SyntheticMannequin m = GenerateSyntheticMannequin();
  ExpectRoundTrip(m.segments, m.joints.neutral_control_points);
}

TEST(RigidAnimatorRoundTrip, FixtureMannequinFollowsKnownMotionsExactly) {
  const std::string dir = testing::FixturePath("mannequin");
  if (!std::filesystem::exists(dir + "/control_points.dat"))
    GTEST_SKIP() << "fixture mannequin not in the tree yet: " << dir;
  const MannequinSegments segments = ReadMannequinDirectory(dir);
  const ControlPointSeries neutral_data =
      ReadDataFile(dir + "/control_points.dat", kControlPointCount);
  std::array<Vector3d, kControlPointCount> neutral{};
  for (int i = 0; i < kControlPointCount; ++i) neutral[i] = neutral_data.At(0, i + 1);
  ExpectRoundTrip(segments, neutral);
}

}  // namespace
}  // namespace mannequin
