// The canonical body model of SPEC section 3: segment files, joints (edges shared by two
// segments), animated groups and the 24 control points. Every file and report uses these
// names; nothing else in the code base spells them out. Below the tables, named indices,
// left/right pairs, the body tree (parents, pivots) and the offset joints are derived from
// them, so a new segment group changes this file alone in body/.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace mannequin {

inline constexpr int kSegmentCount = 15;
inline constexpr int kJointCount = 14;
inline constexpr int kGroupCount = 10;
inline constexpr int kControlPointCount = 24;

inline constexpr std::array<std::string_view, kSegmentCount> kSegmentNames = {
    "head",           "torso",           "pelvis",         "right_upper_arm",
    "left_upper_arm", "right_lower_arm", "left_lower_arm", "right_hand",
    "left_hand",      "right_upper_leg", "left_upper_leg", "right_lower_leg",
    "left_lower_leg", "right_foot",      "left_foot"};

enum class EdgePlane {
  kSagittal,    // normal (0, 1, 0) in scan axes
  kTransverse,  // normal (0, 0, 1)
  kHip,         // front part with normal (0, -+1, -1), back part transverse
};

// What a joint is, for the code that treats joints alike by their kind.
enum class JointKind {
  kSpine,  // neck, pelvis_torso: on the midline; centre off the edge loop's (SPEC 3)
  kBall,   // shoulders, hips: where a limb turns freely about the trunk
  kHinge,  // elbows, knees: between a limb's two long bones, bending about one axis
  kEnd,    // wrists, ankles: between a long bone and the hand or foot beyond it
};

// The patch SPEC 6.6 puts at a joint's edge.
enum class JointPatchShape {
  kNone,            // neck
  kSphere,          // round cross-section: shoulders, elbows, knees
  kOptionalSphere,  // round, where wanted: wrists, ankles
  kEllipsoid,       // elliptic cross-section: pelvis_torso, hips
};

struct JointSpec {
  std::string_view name;
  std::string_view proximal_segment;  // the segment nearer the torso/pelvis
  std::string_view distal_segment;
  EdgePlane plane;
  JointKind kind;
  JointPatchShape patch;
};

// SPEC 3 table, in order (joint number = index + 1 = control point number).
inline constexpr std::array<JointSpec, kJointCount> kJoints = {{
    {"neck", "torso", "head", EdgePlane::kTransverse, JointKind::kSpine, JointPatchShape::kNone},
    {"pelvis_torso", "pelvis", "torso", EdgePlane::kTransverse, JointKind::kSpine,
     JointPatchShape::kEllipsoid},
    {"right_shoulder", "torso", "right_upper_arm", EdgePlane::kSagittal, JointKind::kBall,
     JointPatchShape::kSphere},
    {"left_shoulder", "torso", "left_upper_arm", EdgePlane::kSagittal, JointKind::kBall,
     JointPatchShape::kSphere},
    {"right_elbow", "right_upper_arm", "right_lower_arm", EdgePlane::kSagittal, JointKind::kHinge,
     JointPatchShape::kSphere},
    {"left_elbow", "left_upper_arm", "left_lower_arm", EdgePlane::kSagittal, JointKind::kHinge,
     JointPatchShape::kSphere},
    {"right_wrist", "right_lower_arm", "right_hand", EdgePlane::kSagittal, JointKind::kEnd,
     JointPatchShape::kOptionalSphere},
    {"left_wrist", "left_lower_arm", "left_hand", EdgePlane::kSagittal, JointKind::kEnd,
     JointPatchShape::kOptionalSphere},
    {"right_hip", "pelvis", "right_upper_leg", EdgePlane::kHip, JointKind::kBall,
     JointPatchShape::kEllipsoid},
    {"left_hip", "pelvis", "left_upper_leg", EdgePlane::kHip, JointKind::kBall,
     JointPatchShape::kEllipsoid},
    {"right_knee", "right_upper_leg", "right_lower_leg", EdgePlane::kTransverse, JointKind::kHinge,
     JointPatchShape::kSphere},
    {"left_knee", "left_upper_leg", "left_lower_leg", EdgePlane::kTransverse, JointKind::kHinge,
     JointPatchShape::kSphere},
    {"right_ankle", "right_lower_leg", "right_foot", EdgePlane::kTransverse, JointKind::kEnd,
     JointPatchShape::kOptionalSphere},
    {"left_ankle", "left_lower_leg", "left_foot", EdgePlane::kTransverse, JointKind::kEnd,
     JointPatchShape::kOptionalSphere},
}};

struct GroupSpec {
  std::string_view name;                     // also the name of its offset control point
  std::array<std::string_view, 2> segments;  // second is empty when the group has one segment
  std::array<int, 3> control_points;         // 1-based: first end, second end, offset point
};

// SPEC 3 animated groups; group g's offset point is control point 15 + g.
inline constexpr std::array<GroupSpec, kGroupCount> kGroups = {{
    {"torso", {"torso", "head"}, {2, 1, 15}},
    {"pelvis", {"pelvis", ""}, {9, 10, 16}},
    {"right_upper_arm", {"right_upper_arm", ""}, {3, 5, 17}},
    {"left_upper_arm", {"left_upper_arm", ""}, {4, 6, 18}},
    {"right_lower_arm", {"right_lower_arm", "right_hand"}, {5, 7, 19}},
    {"left_lower_arm", {"left_lower_arm", "left_hand"}, {6, 8, 20}},
    {"right_upper_leg", {"right_upper_leg", ""}, {9, 11, 21}},
    {"left_upper_leg", {"left_upper_leg", ""}, {10, 12, 22}},
    {"right_lower_leg", {"right_lower_leg", "right_foot"}, {11, 13, 23}},
    {"left_lower_leg", {"left_lower_leg", "left_foot"}, {12, 14, 24}},
}};

// Name of the group these three control points drive (first end, second end, offset point),
// or the numbers themselves for points that are no group's (a part animated by its own).
inline std::string GroupNameOf(const std::array<int, 3>& points) {
  for (const GroupSpec& group : kGroups) {
    if (group.control_points == points) return std::string(group.name);
  }
  return "control points " + std::to_string(points[0]) + " " + std::to_string(points[1]) + " " +
         std::to_string(points[2]);
}

// Name of control point `number` (1-based): joints 1-14, then the group offset points.
constexpr std::string_view ControlPointName(int number) {
  return number <= kJointCount ? kJoints[number - 1].name : kGroups[number - kJointCount - 1].name;
}

// 1-based control point number of a name, or nullopt.
constexpr std::optional<int> ControlPointNumber(std::string_view name) {
  for (int i = 1; i <= kControlPointCount; ++i) {
    if (ControlPointName(i) == name) return i;
  }
  return std::nullopt;
}

// Index into kSegmentNames, or nullopt.
constexpr std::optional<int> SegmentIndex(std::string_view name) {
  for (int i = 0; i < kSegmentCount; ++i) {
    if (kSegmentNames[i] == name) return i;
  }
  return std::nullopt;
}

// Index into kGroups of the group a segment rides with.
constexpr int GroupOfSegment(std::string_view segment) {
  for (int g = 0; g < kGroupCount; ++g) {
    if (kGroups[g].segments[0] == segment || kGroups[g].segments[1] == segment) return g;
  }
  return -1;
}

// Index into kJoints of a joint name, or -1.
constexpr int JointIndex(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (kJoints[j].name == name) return j;
  }
  return -1;
}

// Index into kGroups of a group name, or -1.
constexpr int GroupIndex(std::string_view name) {
  for (int g = 0; g < kGroupCount; ++g) {
    if (kGroups[g].name == name) return g;
  }
  return -1;
}

// Joints (indices into kJoints; joint number = index + 1), named from the table above.
inline constexpr int kNeckJoint = JointIndex("neck");
inline constexpr int kPelvisTorsoJoint = JointIndex("pelvis_torso");
inline constexpr int kRightShoulderJoint = JointIndex("right_shoulder");
inline constexpr int kLeftShoulderJoint = JointIndex("left_shoulder");
inline constexpr int kRightElbowJoint = JointIndex("right_elbow");
inline constexpr int kLeftElbowJoint = JointIndex("left_elbow");
inline constexpr int kRightWristJoint = JointIndex("right_wrist");
inline constexpr int kLeftWristJoint = JointIndex("left_wrist");
inline constexpr int kRightHipJoint = JointIndex("right_hip");
inline constexpr int kLeftHipJoint = JointIndex("left_hip");
inline constexpr int kRightKneeJoint = JointIndex("right_knee");
inline constexpr int kLeftKneeJoint = JointIndex("left_knee");
inline constexpr int kRightAnkleJoint = JointIndex("right_ankle");
inline constexpr int kLeftAnkleJoint = JointIndex("left_ankle");

// Groups (indices into kGroups).
inline constexpr int kTorsoGroup = GroupIndex("torso");
inline constexpr int kPelvisGroup = GroupIndex("pelvis");
inline constexpr int kRightUpperArmGroup = GroupIndex("right_upper_arm");
inline constexpr int kLeftUpperArmGroup = GroupIndex("left_upper_arm");
inline constexpr int kRightLowerArmGroup = GroupIndex("right_lower_arm");
inline constexpr int kLeftLowerArmGroup = GroupIndex("left_lower_arm");
inline constexpr int kRightUpperLegGroup = GroupIndex("right_upper_leg");
inline constexpr int kLeftUpperLegGroup = GroupIndex("left_upper_leg");
inline constexpr int kRightLowerLegGroup = GroupIndex("right_lower_leg");
inline constexpr int kLeftLowerLegGroup = GroupIndex("left_lower_leg");

// Left/right pairs. A side is a Side, or as an index into [right, left] arrays 0 the right and
// 1 the left (the order of every table above); across the body, its sign on the lateral axis
// (+y, right to left, SPEC 2): -1 the right, +1 the left. These three spellings are the only
// ones; convert with the functions below.
enum class Side { kRight = 0, kLeft = 1 };
inline constexpr int kSideCount = 2;
inline constexpr std::array<Side, kSideCount> kSides = {Side::kRight, Side::kLeft};
inline constexpr std::array<std::string_view, kSideCount> kSidePrefixes = {"right_", "left_"};
// The index of a side into [right, left] arrays, and back.
constexpr int IndexOfSide(Side side) { return static_cast<int>(side); }
constexpr Side SideAt(int index) { return index == 0 ? Side::kRight : Side::kLeft; }
// "right" or "left".
constexpr std::string_view SideWord(Side side) {
  const std::string_view prefix = kSidePrefixes[IndexOfSide(side)];
  return prefix.substr(0, prefix.size() - 1);
}
// The side's sign on the lateral axis: -1 right, +1 left (of a side index too).
constexpr double LateralSign(Side side) { return side == Side::kRight ? -1.0 : 1.0; }
constexpr double LateralSign(int side_index) { return LateralSign(SideAt(side_index)); }
constexpr Side Opposite(Side side) { return side == Side::kRight ? Side::kLeft : Side::kRight; }

// The side of a name ("right_..." 0, "left_..." 1), or -1 on the midline ("neck", "torso").
constexpr int SideOf(std::string_view name) {
  for (int side = 0; side < kSideCount; ++side) {
    if (name.starts_with(kSidePrefixes[side])) return side;
  }
  return -1;
}
// The name without its side prefix: "right_hip" -> "hip", "neck" -> "neck".
constexpr std::string_view WithoutSide(std::string_view name) {
  const int side = SideOf(name);
  return side < 0 ? name : name.substr(kSidePrefixes[side].size());
}
// Whether `name` is `part` on `side` ("left_hip" is "hip" on side 1).
constexpr bool IsOnSide(std::string_view name, std::string_view part, int side) {
  return SideOf(name) == side && WithoutSide(name) == part;
}
// The joint, segment or group `part` on `side`: SidedJoint("hip", 1) = kLeftHipJoint; -1 if
// there is none.
constexpr int SidedJoint(std::string_view part, int side) {
  for (int j = 0; j < kJointCount; ++j) {
    if (IsOnSide(kJoints[j].name, part, side)) return j;
  }
  return -1;
}
constexpr int SidedSegment(std::string_view part, int side) {
  for (int s = 0; s < kSegmentCount; ++s) {
    if (IsOnSide(kSegmentNames[s], part, side)) return s;
  }
  return -1;
}
constexpr int SidedGroup(std::string_view part, int side) {
  for (int g = 0; g < kGroupCount; ++g) {
    if (IsOnSide(kGroups[g].name, part, side)) return g;
  }
  return -1;
}
// The same joint on the other side (right_knee <-> left_knee); a midline joint is its own.
constexpr int MirrorJoint(int joint) {
  const int side = SideOf(kJoints[joint].name);
  return side < 0 ? joint : SidedJoint(WithoutSide(kJoints[joint].name), 1 - side);
}
// Pairs, [right, left].
inline constexpr std::array<int, kSideCount> kShoulderJoints = {kRightShoulderJoint,
                                                                kLeftShoulderJoint};
inline constexpr std::array<int, kSideCount> kElbowJoints = {kRightElbowJoint, kLeftElbowJoint};
inline constexpr std::array<int, kSideCount> kWristJoints = {kRightWristJoint, kLeftWristJoint};
inline constexpr std::array<int, kSideCount> kHipJoints = {kRightHipJoint, kLeftHipJoint};
inline constexpr std::array<int, kSideCount> kKneeJoints = {kRightKneeJoint, kLeftKneeJoint};
inline constexpr std::array<int, kSideCount> kAnkleJoints = {kRightAnkleJoint, kLeftAnkleJoint};
inline constexpr std::array<int, kSideCount> kLowerLegGroups = {kRightLowerLegGroup,
                                                                kLeftLowerLegGroup};
inline constexpr std::array<int, kSideCount> kFootSegments = {SidedSegment("foot", 0),
                                                              SidedSegment("foot", 1)};

// The body tree over kGroups (SPEC 6.5), rooted at the pelvis. A group's long axis runs
// between its two end control points, which are joints: from the joint it pivots about to
// the joint at its far end (the pelvis: right hip to left hip). Its parent is the group
// that carries its pivot joint.
inline constexpr int kRootGroup = kPelvisGroup;
// kGroups lists the trunk (torso, pelvis) first, then the limbs, each after its parent, so
// one pass from kFirstLimbGroup on meets every parent before its children.
inline constexpr int kFirstLimbGroup = kRightUpperArmGroup;
// [proximal, distal] joints of group g's long axis (its first and second control points).
constexpr std::array<int, 2> AxisJoints(int group) {
  return {kGroups[group].control_points[0] - 1, kGroups[group].control_points[1] - 1};
}
// The group whose transform places a joint's centre: the group of its proximal segment.
constexpr int CarrierGroup(int joint) { return GroupOfSegment(kJoints[joint].proximal_segment); }
// The joint group g turns about (-1 for the root, which turns about a reference point).
constexpr int PivotJoint(int group) { return group == kRootGroup ? -1 : AxisJoints(group)[0]; }
// The joint at the far end of group g's long axis (-1 for the root).
constexpr int DistalJoint(int group) { return group == kRootGroup ? -1 : AxisJoints(group)[1]; }
// The parent of group g in the tree (-1 for the root).
constexpr int ParentGroup(int group) {
  return group == kRootGroup ? -1 : CarrierGroup(PivotJoint(group));
}

// The parent table of the tree (-1 for the root), for its forward model in
// kinematics/group_tree.h.
inline constexpr std::array<int, kGroupCount> kGroupParents = [] {
  std::array<int, kGroupCount> parents{};
  for (int g = 0; g < kGroupCount; ++g) parents[g] = ParentGroup(g);
  return parents;
}();

// The joint at the far end of a segment's long axis: the joint the segment is proximal to on
// its group's long axis (upper arm: elbow, lower arm: wrist, torso: neck); -1 for a segment
// at the end of a chain (head, hands, feet) and for the pelvis, whose axis runs hip to hip.
constexpr int DistalJointOfSegment(int segment) {
  const int joint = DistalJoint(GroupOfSegment(kSegmentNames[segment]));
  return joint >= 0 && kJoints[joint].proximal_segment == kSegmentNames[segment] ? joint : -1;
}
// The joint at the near end of a segment (the joint it is distal to); -1 for the pelvis.
constexpr int ProximalJointOfSegment(int segment) {
  for (int j = 0; j < kJointCount; ++j) {
    if (kJoints[j].distal_segment == kSegmentNames[segment]) return j;
  }
  return -1;
}

// The core joints: the trunk's (spine, shoulders, hips), whose targets fix a body's placement
// best because they move least with the posture (kJoints order).
inline constexpr int kCoreJointCount = 6;
inline constexpr std::array<int, kCoreJointCount> kCoreJoints = [] {
  std::array<int, kCoreJointCount> core{};
  int n = 0;
  for (int j = 0; j < kJointCount; ++j) {
    if (kJoints[j].kind == JointKind::kSpine || kJoints[j].kind == JointKind::kBall) core[n++] = j;
  }
  return core;
}();

// The joints whose centre is not at their edge loop's centroid (SPEC 6.5): the spine's
// (neck, pelvis_torso) and the hips, modelled as the centroid plus a fitted offset.
inline constexpr int kOffsetJointCount = 4;
inline constexpr std::array<int, kOffsetJointCount> kOffsetJoints = {kNeckJoint, kPelvisTorsoJoint,
                                                                     kRightHipJoint, kLeftHipJoint};
// Index into kOffsetJoints of joint j, or -1 when the joint is modelled by its centroid.
constexpr int OffsetSlotOfJoint(int joint) {
  for (int k = 0; k < kOffsetJointCount; ++k) {
    if (kOffsetJoints[k] == joint) return k;
  }
  return -1;
}

// Checks of the tables' shape, so that a table edit that breaks the tree fails to compile.
static_assert(kNeckJoint >= 0 && kLeftAnkleJoint >= 0 && kLeftLowerLegGroup >= 0);
static_assert(ParentGroup(kTorsoGroup) == kPelvisGroup);
static_assert(ParentGroup(kRightLowerArmGroup) == kRightUpperArmGroup);
static_assert(ParentGroup(kLeftUpperLegGroup) == kPelvisGroup);
static_assert([] {
  for (int g = kFirstLimbGroup; g < kGroupCount; ++g) {
    if (ParentGroup(g) >= g) return false;
  }
  return ParentGroup(kTorsoGroup) == kRootGroup && kFirstLimbGroup == 2;
}());
static_assert(kCoreJoints ==
              std::array<int, kCoreJointCount>{kNeckJoint, kPelvisTorsoJoint, kRightShoulderJoint,
                                               kLeftShoulderJoint, kRightHipJoint, kLeftHipJoint});
static_assert(MirrorJoint(kRightKneeJoint) == kLeftKneeJoint &&
              MirrorJoint(kNeckJoint) == kNeckJoint);

}  // namespace mannequin
