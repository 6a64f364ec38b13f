// The canonical body model of SPEC section 3: segment files, joints (edges shared by two
// segments), animated groups and the 24 control points. Every file and report uses these
// names; nothing else in the code base spells them out.
#pragma once

#include <array>
#include <optional>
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

struct JointSpec {
  std::string_view name;
  std::string_view proximal_segment;  // the segment nearer the torso/pelvis
  std::string_view distal_segment;
  EdgePlane plane;
};

// SPEC 3 table, in order (joint number = index + 1 = control point number).
inline constexpr std::array<JointSpec, kJointCount> kJoints = {{
    {"neck", "torso", "head", EdgePlane::kTransverse},
    {"pelvis_torso", "pelvis", "torso", EdgePlane::kTransverse},
    {"right_shoulder", "torso", "right_upper_arm", EdgePlane::kSagittal},
    {"left_shoulder", "torso", "left_upper_arm", EdgePlane::kSagittal},
    {"right_elbow", "right_upper_arm", "right_lower_arm", EdgePlane::kSagittal},
    {"left_elbow", "left_upper_arm", "left_lower_arm", EdgePlane::kSagittal},
    {"right_wrist", "right_lower_arm", "right_hand", EdgePlane::kSagittal},
    {"left_wrist", "left_lower_arm", "left_hand", EdgePlane::kSagittal},
    {"right_hip", "pelvis", "right_upper_leg", EdgePlane::kHip},
    {"left_hip", "pelvis", "left_upper_leg", EdgePlane::kHip},
    {"right_knee", "right_upper_leg", "right_lower_leg", EdgePlane::kTransverse},
    {"left_knee", "left_upper_leg", "left_lower_leg", EdgePlane::kTransverse},
    {"right_ankle", "right_lower_leg", "right_foot", EdgePlane::kTransverse},
    {"left_ankle", "left_lower_leg", "left_foot", EdgePlane::kTransverse},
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

}  // namespace mannequin
