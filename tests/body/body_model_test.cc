// The body vocabulary (body/body_model.h) against SPEC 3's tables, restated here from the
// SPEC's text so that a table edit in the header that drifts from the SPEC fails.
#include "body/body_model.h"

#include <gtest/gtest.h>

#include <string>

#include "body/synth_mannequin.h"

namespace mannequin {
namespace {

// SPEC 3's segment list, in its order.
const std::array<std::string, kSegmentCount> kSpecSegments = {
    "head",           "torso",           "pelvis",         "right_upper_arm",
    "left_upper_arm", "right_lower_arm", "left_lower_arm", "right_hand",
    "left_hand",      "right_upper_leg", "left_upper_leg", "right_lower_leg",
    "left_lower_leg", "right_foot",      "left_foot"};

// SPEC 3's joint table (the two segments each is between, in the SPEC's order), with the
// patch SPEC 6.6 gives each: round cross-sections (shoulders, elbows, knees; wrists and
// ankles where wanted) get spheres, elliptic ones (pelvis_torso, hips) ellipsoids.
struct SpecJoint {
  std::string name, first, second;
  JointPatchShape patch;
};
const std::array<SpecJoint, kJointCount> kSpecJoints = {{
    {"neck", "head", "torso", JointPatchShape::kNone},
    {"pelvis_torso", "torso", "pelvis", JointPatchShape::kEllipsoid},
    {"right_shoulder", "torso", "right_upper_arm", JointPatchShape::kSphere},
    {"left_shoulder", "torso", "left_upper_arm", JointPatchShape::kSphere},
    {"right_elbow", "right_upper_arm", "right_lower_arm", JointPatchShape::kSphere},
    {"left_elbow", "left_upper_arm", "left_lower_arm", JointPatchShape::kSphere},
    {"right_wrist", "right_lower_arm", "right_hand", JointPatchShape::kOptionalSphere},
    {"left_wrist", "left_lower_arm", "left_hand", JointPatchShape::kOptionalSphere},
    {"right_hip", "pelvis", "right_upper_leg", JointPatchShape::kEllipsoid},
    {"left_hip", "pelvis", "left_upper_leg", JointPatchShape::kEllipsoid},
    {"right_knee", "right_upper_leg", "right_lower_leg", JointPatchShape::kSphere},
    {"left_knee", "left_upper_leg", "left_lower_leg", JointPatchShape::kSphere},
    {"right_ankle", "right_lower_leg", "right_foot", JointPatchShape::kOptionalSphere},
    {"left_ankle", "left_lower_leg", "left_foot", JointPatchShape::kOptionalSphere},
}};

bool Between(const JointSpec& joint, const SpecJoint& spec) {
  const std::string proximal(joint.proximal_segment), distal(joint.distal_segment);
  return (proximal == spec.first && distal == spec.second) ||
         (proximal == spec.second && distal == spec.first);
}

TEST(BodyModel, SegmentsAndJointsAreSpecThreesTables) {
  for (int s = 0; s < kSegmentCount; ++s) EXPECT_EQ(kSegmentNames[s], kSpecSegments[s]);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_EQ(kJoints[j].name, kSpecJoints[j].name);
    EXPECT_TRUE(Between(kJoints[j], kSpecJoints[j])) << kSpecJoints[j].name;
    EXPECT_EQ(kJoints[j].patch, kSpecJoints[j].patch) << kSpecJoints[j].name;
  }
}

TEST(BodyModel, JointKindsFollowTheNames) {
  for (int j = 0; j < kJointCount; ++j) {
    const std::string_view part = WithoutSide(kJoints[j].name);
    const JointKind kind = part == "shoulder" || part == "hip"  ? JointKind::kBall
                           : part == "elbow" || part == "knee"  ? JointKind::kHinge
                           : part == "wrist" || part == "ankle" ? JointKind::kEnd
                                                                : JointKind::kSpine;
    EXPECT_EQ(kJoints[j].kind, kind) << kJoints[j].name;
    // Only the spine lies on the midline; a joint and its mirror are of one kind.
    EXPECT_EQ(SideOf(kJoints[j].name) < 0, kind == JointKind::kSpine) << kJoints[j].name;
    EXPECT_EQ(kJoints[MirrorJoint(j)].kind, kind);
  }
  // An end joint's distal segment is at the end of its chain: no joint beyond it.
  for (int j = 0; j < kJointCount; ++j) {
    const int distal = *SegmentIndex(kJoints[j].distal_segment);
    EXPECT_EQ(kJoints[j].kind == JointKind::kEnd || j == kNeckJoint,
              DistalJointOfSegment(distal) < 0)
        << kJoints[j].name;
  }
}

TEST(BodyModel, DistalAndProximalJointOfEachSegment) {
  const std::array<std::string_view, kSegmentCount> distal = {
      "",           "neck", "", "right_elbow", "left_elbow", "right_wrist",
      "left_wrist", "",     "", "right_knee",  "left_knee",  "right_ankle",
      "left_ankle", "",     ""};
  const std::array<std::string_view, kSegmentCount> proximal = {
      "neck",       "pelvis_torso", "",           "right_shoulder", "left_shoulder", "right_elbow",
      "left_elbow", "right_wrist",  "left_wrist", "right_hip",      "left_hip",      "right_knee",
      "left_knee",  "right_ankle",  "left_ankle"};
  for (int s = 0; s < kSegmentCount; ++s) {
    const int d = DistalJointOfSegment(s), p = ProximalJointOfSegment(s);
    EXPECT_EQ(d < 0 ? std::string_view() : kJoints[d].name, distal[s]) << kSegmentNames[s];
    EXPECT_EQ(p < 0 ? std::string_view() : kJoints[p].name, proximal[s]) << kSegmentNames[s];
    // The distal joint of a segment has it as its proximal segment, and its group's axis ends
    // there.
    if (d >= 0) {
      EXPECT_EQ(kJoints[d].proximal_segment, kSegmentNames[s]);
      EXPECT_EQ(DistalJoint(GroupOfSegment(kSegmentNames[s])), d);
    }
  }
}

TEST(BodyModel, CoreJointsAreTheTrunksSpineShouldersAndHips) {
  std::vector<std::string_view> names;
  for (int j : kCoreJoints) names.push_back(kJoints[j].name);
  EXPECT_EQ(names, (std::vector<std::string_view>{"neck", "pelvis_torso", "right_shoulder",
                                                  "left_shoulder", "right_hip", "left_hip"}));
  // Every core joint has one of the trunk's segments (torso, pelvis) on its proximal side.
  for (int j : kCoreJoints) {
    EXPECT_TRUE(kJoints[j].proximal_segment == "torso" || kJoints[j].proximal_segment == "pelvis");
  }
}

TEST(BodyModel, SidesSpellTheSameSideThreeWays) {
  for (const Side side : kSides) {
    EXPECT_EQ(SideAt(IndexOfSide(side)), side);
    EXPECT_NE(Opposite(side), side);
    EXPECT_EQ(kSidePrefixes[IndexOfSide(side)], std::string(SideWord(side)) + "_");
    EXPECT_EQ(LateralSign(side), LateralSign(IndexOfSide(side)));
  }
  EXPECT_EQ(SideWord(Side::kRight), "right");
  EXPECT_EQ(IndexOfSide(Side::kRight), 0);
  EXPECT_EQ(IndexOfSide(Side::kLeft), 1);
  // SPEC 2: +y runs from the right shoulder to the left, so the left's sign is +1. The
  // synthetic mannequin, built in scan axes, has every sided joint on its side's half.
  const std::array<Eigen::Vector3d, kJointCount> centres = SyntheticJointCentres();
  for (int j = 0; j < kJointCount; ++j) {
    const int side = SideOf(kJoints[j].name);
    if (side < 0) continue;
    EXPECT_GT(LateralSign(side) * centres[j].y(), 0.0) << kJoints[j].name;
  }
  // Every [right, left] pair of the header names the right first.
  for (int side = 0; side < kSideCount; ++side) {
    for (int j : {kShoulderJoints[side], kElbowJoints[side], kWristJoints[side], kHipJoints[side],
                  kKneeJoints[side], kAnkleJoints[side]}) {
      EXPECT_EQ(SideOf(kJoints[j].name), side);
    }
    EXPECT_EQ(SideOf(kGroups[kLowerLegGroups[side]].name), side);
    EXPECT_EQ(SideOf(kSegmentNames[kFootSegments[side]]), side);
  }
}

}  // namespace
}  // namespace mannequin
