// `--map auto` for BVH: the joint map of a humanoid skeleton recognised by its joint names and
// hierarchy, whatever tool wrote it (Mixamo `mixamorig:*`, CMU, VRM/Bandai-like
// `Hips/Spine/Chest/UpperArm_L`, Perception Neuron and MotionBuilder/HumanIK
// `LeftUpLeg/LeftLeg/LeftArm/LeftForeArm`, `Collar/Shoulder/Elbow/Wrist/Hip/Knee/Ankle`,
// Unreal `thigh_l/calf_l/upperarm_l`, 3ds Max Biped `Bip01 L Calf`).
//
// Only the knees, elbows and head are found by name (with their side); the rest follows the
// hierarchy: the hip is the knee's parent and the ankle its child, the shoulder the elbow's
// parent and the wrist its child, the pelvis the joint both hips hang from, the upper torso
// the one both shoulders hang from, the neck the head's parent when it is a neck. The offset
// points (control points 15-24) are derived from the first frame as data/maps/cmu_bvh.yaml
// defines them by hand: the middle of the group's two end joints plus 0.10 m frontal (across
// the group's line), fixed in the BVH joint that rotates the group.
#pragma once

#include <string>
#include <vector>

#include "retarget/mocap_control_points.h"
#include "retarget/mocap_recording.h"

namespace mannequin {

// The `--map` value that selects the recognised skeleton instead of a map file.
inline constexpr const char* kAutoMapName = "auto";

// Metres per unit of a BVH file that states none, guessed from the skeleton: the unit (m, cm,
// mm, in, or CMU's 1/0.45 in) that puts its shank + thigh + hips-to-head-joint length nearest
// an adult's 1.45 m (a 1.2-2.3 m subject is told apart from every other unit).
struct GuessedUnits {
  std::string name;              // e.g. "cm"
  double metres_per_unit = 0.0;  // e.g. 0.01
};
GuessedUnits GuessBvhUnits(double leg_and_trunk_length_in_units);

// The joint map of `recording` (a BVH recording: labels with parents and orientations).
// The recording's units when it has them (--units), else guessed: the guess is appended to
// `warnings`. Throws Error listing what was recognised and what is missing when the skeleton
// is not a humanoid one (no knees, elbows or head), or when its limbs have no length.
MocapJointMap AutoJointMap(const MocapRecording& recording,
                           std::vector<std::string>* warnings = nullptr);

}  // namespace mannequin
