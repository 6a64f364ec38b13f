#include "body/part_boundaries.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace mannequin {
namespace {

constexpr double kTolerance = 1e-9;
constexpr int kAround = 8;  // nodes per ring of the tube

const int kUpperArm = *SegmentIndex("right_upper_arm");
const int kLowerArm = *SegmentIndex("right_lower_arm");

// A tube of radius 1 along +z, rings of nodes at z = 0, 0.2, ..., 1 joined by quads.
Mesh Tube() {
  Mesh mesh;
  for (int ring = 0; ring <= 5; ++ring) {
    for (int k = 0; k < kAround; ++k) {
      const double a = 2.0 * std::numbers::pi * k / kAround;
      mesh.nodes.emplace_back(std::cos(a), std::sin(a), 0.2 * ring);
    }
  }
  for (int ring = 0; ring < 5; ++ring) {
    for (int k = 0; k < kAround; ++k) {
      const int a = ring * kAround + k, b = ring * kAround + (k + 1) % kAround;
      mesh.polygons.push_back(Polygon::Quad(a, b, b + kAround, a + kAround));
    }
  }
  mesh.NumberNodesSequentially();
  return mesh;
}

// Upper arm up to z = 0.4 (its last ring `last_upper` of it), the forearm from z = 0.6.
std::vector<SegmentWeights> ArmWeights(const Mesh& mesh, double last_upper) {
  std::vector<SegmentWeights> w(mesh.nodes.size(), SegmentWeights{});
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const double z = mesh.nodes[i].z();
    if (z < 0.3) w[i][kUpperArm] = 1.0;
    if (z > 0.3 && z < 0.5) {
      w[i][kUpperArm] = last_upper;
      w[i][kLowerArm] = 1.0 - last_upper;
    }
    if (z > 0.5) w[i][kLowerArm] = 1.0;
  }
  return w;
}

TEST(PartBoundaries, RingOfWeightsOneAndZeroIsMidwayWithinItsBand) {
  const Mesh tube = Tube();
  const auto b = PartBoundaries(tube, ArmWeights(tube, 1.0));
  ASSERT_TRUE(b[kRightElbowJoint]);
  const PartBoundary& elbow = *b[kRightElbowJoint];
  EXPECT_EQ(elbow.crossings, kAround);
  EXPECT_NEAR(elbow.centroid.z(), 0.5, kTolerance);
  EXPECT_NEAR(elbow.centroid.head<2>().norm(), 0.0, kTolerance);
  EXPECT_NEAR(elbow.proximal_side.z(), 0.4, kTolerance);
  EXPECT_NEAR(elbow.distal_side.z(), 0.6, kTolerance);
  EXPECT_NEAR(elbow.normal.z(), 1.0, kTolerance);  // upper arm to forearm
  EXPECT_NEAR(elbow.ring_length, 2.0 * kAround * std::sin(std::numbers::pi / kAround), kTolerance);
  for (int j = 0; j < kJointCount; ++j) {
    if (j != kRightElbowJoint) {
      EXPECT_FALSE(b[j]) << kJoints[j].name;
    }
  }
}

TEST(PartBoundaries, BlendedWeightsMoveTheRingToWhereTheyAreEqual) {
  const Mesh tube = Tube();
  // At z = 0.4: 0.75 upper arm, 0.25 forearm (difference +0.5); z = 0.6: -1. Equal at 1/3.
  const auto b = PartBoundaries(tube, ArmWeights(tube, 0.75));
  ASSERT_TRUE(b[kRightElbowJoint]);
  EXPECT_NEAR(b[kRightElbowJoint]->centroid.z(), 0.4 + 0.2 / 3.0, kTolerance);
}

TEST(PartBoundaries, WeightsOfAnotherCountAreRefused) {
  const Mesh tube = Tube();
  EXPECT_THROW(PartBoundaries(tube, std::vector<SegmentWeights>(3)), Error);
}

// spine (root) - spine.001 (at pelvis_torso) - shoulder - upper_arm (at right_shoulder) -
// finger; pelvis.L under the root.
TEST(PartBoundaries, SkinJointsMoveTheSegmentOfTheirNearestMappedAncestor) {
  const std::vector<int> parent = {-1, 0, 1, 2, 3, 0};
  std::array<int, kJointCount> at{};
  at.fill(-1);
  at[kPelvisTorsoJoint] = 1;
  at[kRightShoulderJoint] = 3;
  const std::vector<int> segment = SegmentOfSkinJoints(parent, at);
  const int pelvis = *SegmentIndex("pelvis"), torso = *SegmentIndex("torso");
  EXPECT_EQ(segment, (std::vector<int>{pelvis, torso, torso, kUpperArm, kUpperArm, pelvis}));
}

}  // namespace
}  // namespace mannequin
