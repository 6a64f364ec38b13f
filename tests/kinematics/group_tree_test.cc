// The group-tree forward model (kinematics/group_tree.h) on the body's tree against the code
// paths it replaced: align's own recursion and world rotations (calib/alignment.cc before
// the model moved here) and the affine composition of the alignment tests.
#include "kinematics/group_tree.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "body/body_model.h"

namespace mannequin {
namespace {

constexpr double kTolerance = 1e-12;  // m (points of a ~1 m body) or rotation entries
constexpr int kPostures = 50;
constexpr GroupTree<kGroupCount> kBodyTree = MakeGroupTree(kGroupParents);

Eigen::Matrix3d RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n;
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

// A random posture: rotations anywhere, scales 0.7-1.3 along random axes, pivots and
// translation within a metre.
GroupTreePosture<kGroupCount> RandomPosture(std::mt19937& rng) {
  std::uniform_real_distribution<double> scale(0.7, 1.3), place(-1.0, 1.0);
  GroupTreePosture<kGroupCount> p;
  for (int g = 0; g < kGroupCount; ++g) {
    p.rotation[g] = RandomRotation(rng);
    p.scale_axes[g] = RandomRotation(rng);
    p.scale[g] = {scale(rng), scale(rng), scale(rng)};
    p.pivot[g] = {place(rng), place(rng), place(rng)};
  }
  p.translation = {place(rng), place(rng), place(rng)};
  return p;
}

Eigen::Matrix3d ScaleMatrix(const GroupTreePosture<kGroupCount>& p, int g) {
  return p.scale_axes[g] * p.scale[g].asDiagonal() * p.scale_axes[g].transpose();
}

// calib/alignment.cc's PoseInWorld before the move (rotation by matrix instead of Ceres'
// quaternion, the same recursion over ParentGroup).
Eigen::Vector3d OldAlignPoint(const GroupTreePosture<kGroupCount>& p, int group,
                              const Eigen::Vector3d& x) {
  Eigen::Vector3d anchor = x;
  Eigen::Vector3d arm = Eigen::Vector3d::Zero();
  for (int g = group; g != -1; g = ParentGroup(g)) {
    const Eigen::Vector3d pivot = p.pivot[g];
    Eigen::Vector3d d = anchor - pivot;
    Eigen::Vector3d stretched = d;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d e = p.scale_axes[g].col(k);
      stretched += (p.scale[g][k] - 1.0) * e * e.dot(d);
    }
    arm = p.rotation[g] * (stretched + arm);
    anchor = pivot;
  }
  return p.translation + arm;
}

// The alignment tests' composition: world_g(x) = a_g x + b_g with a_root = R S,
// b_root = t - a_root pivot_root, and a_g = W_parent R_g S_g,
// b_g = a_parent pivot_g + b_parent - a_g pivot_g (parents first).
std::array<std::pair<Eigen::Matrix3d, Eigen::Vector3d>, kGroupCount> OldAffinePlacements(
    const GroupTreePosture<kGroupCount>& p) {
  std::array<Eigen::Matrix3d, kGroupCount> w, a;
  std::array<Eigen::Vector3d, kGroupCount> b;
  w[kRootGroup] = p.rotation[kRootGroup];
  a[kRootGroup] = p.rotation[kRootGroup] * ScaleMatrix(p, kRootGroup);
  b[kRootGroup] = p.translation - a[kRootGroup] * p.pivot[kRootGroup];
  auto place = [&](int g) {
    const int parent = ParentGroup(g);
    w[g] = w[parent] * p.rotation[g];
    a[g] = w[g] * ScaleMatrix(p, g);
    b[g] = a[parent] * p.pivot[g] + b[parent] - a[g] * p.pivot[g];
  };
  place(kTorsoGroup);
  for (int g = kFirstLimbGroup; g < kGroupCount; ++g) place(g);
  std::array<std::pair<Eigen::Matrix3d, Eigen::Vector3d>, kGroupCount> out;
  for (int g = 0; g < kGroupCount; ++g) out[g] = {a[g], b[g]};
  return out;
}

// calib/alignment.cc's WorldRotations before the move: the pelvis, the torso, then the limbs.
std::array<Eigen::Matrix3d, kGroupCount> OldWorldRotations(const GroupTreePosture<kGroupCount>& p) {
  std::array<Eigen::Matrix3d, kGroupCount> world;
  world[kPelvisGroup] = p.rotation[kPelvisGroup];
  world[kTorsoGroup] = world[kPelvisGroup] * p.rotation[kTorsoGroup];
  for (int g = kFirstLimbGroup; g < kGroupCount; ++g)
    world[g] = world[ParentGroup(g)] * p.rotation[g];
  return world;
}

TEST(GroupTree, BodyTreeOrdersParentsFirstAndCountsDepth) {
  std::array<bool, kGroupCount> seen{};
  for (const int g : kBodyTree.order) {
    EXPECT_FALSE(seen[g]);
    if (kBodyTree.parent[g] >= 0) {
      EXPECT_TRUE(seen[kBodyTree.parent[g]]) << kGroups[g].name;
    }
    seen[g] = true;
  }
  EXPECT_EQ(kBodyTree.order[0], kRootGroup);
  EXPECT_EQ(kBodyTree.Depth(kRootGroup), 0);
  EXPECT_EQ(kBodyTree.Depth(kTorsoGroup), 1);
  EXPECT_EQ(kBodyTree.Depth(kRightLowerArmGroup), 3);  // torso, upper arm, lower arm
  EXPECT_EQ(kBodyTree.Depth(kLeftLowerLegGroup), 2);
}

TEST(GroupTree, PointsMatchTheOldCodePathsOnRandomPostures) {
  std::mt19937 rng(26);
  std::uniform_real_distribution<double> place(-1.0, 1.0);
  for (int trial = 0; trial < kPostures; ++trial) {
    const GroupTreePosture<kGroupCount> p = RandomPosture(rng);
    const auto affine = OldAffinePlacements(p);
    for (int g = 0; g < kGroupCount; ++g) {
      const Eigen::Vector3d x(place(rng), place(rng), place(rng));
      const Eigen::Vector3d posed = PointInWorld<double>(kBodyTree, p, g, x);
      EXPECT_LT((posed - OldAlignPoint(p, g, x)).norm(), kTolerance) << kGroups[g].name;
      EXPECT_LT((posed - (affine[g].first * x + affine[g].second)).norm(), kTolerance)
          << kGroups[g].name;
    }
  }
}

TEST(GroupTree, WorldRotationsMatchTheOldCompositionOnRandomPostures) {
  std::mt19937 rng(27);
  for (int trial = 0; trial < kPostures; ++trial) {
    const GroupTreePosture<kGroupCount> p = RandomPosture(rng);
    const auto world = GroupWorldRotations(kBodyTree, p.rotation);
    const auto old = OldWorldRotations(p);
    for (int g = 0; g < kGroupCount; ++g) {
      EXPECT_LT((world[g] - old[g]).cwiseAbs().maxCoeff(), kTolerance) << kGroups[g].name;
    }
  }
}

TEST(GroupTree, StretchScalesOnlyAlongItsAxes) {
  std::mt19937 rng(28);
  const Eigen::Matrix3d axes = RandomRotation(rng);
  const Eigen::Vector3d scale(1.2, 0.9, 1.0);
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d e = axes.col(k);
    EXPECT_LT((StretchAlong<double>(axes, scale.data(), e) - scale[k] * e).norm(), kTolerance);
  }
}

}  // namespace
}  // namespace mannequin
