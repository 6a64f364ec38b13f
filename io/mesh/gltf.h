// glTF 2.0 binary (.glb) export of rigidly animated meshes, as viewers expect them (SPEC 7.1):
//
// - Axes: glTF is +Y up with the figure facing +Z and +X its left; from scan axes (x frontal,
//   y lateral to the left, z up) (X, Y, Z)_glTF = (y, z, x)_scan. This one fixed rotation
//   (gltf_from_scan below, a cyclic permutation: det +1) is applied here, once, to every
//   transform and bind-pose position; callers hand over scan axes. Units are metres.
// - Every primitive has per-vertex normals (area-weighted means of the adjacent triangles'
//   normals, in the winding the mesh has), so viewers shade smoothly.
// - One clip; keyframe k lies at times_s[k]; LINEAR interpolation (slerp for rotations).
//
// Two layouts of the same motion (GltfLayout):
//   kNodePerPart  every part is a mesh stored once in its joint's frame under its own node,
//                 which carries the joint's keyframes (the form three.js and Blender play as
//                 rigid objects).
//   kSkinned      one skinned mesh (one primitive per part, its own material) and a skeleton
//                 of one node per joint in the joints' parent hierarchy; every vertex is
//                 weighted 1 to its part's joint, exact for rigid three-point frames. This is
//                 what Blender and game engines retarget and edit as an armature.
// Polygons become triangles (quads split along their first diagonal). Quaternion signs are
// made continuous between keyframes so interpolation takes the short way. The nodes' own
// (static) transforms are the first keyframe, so viewers without animation show step one.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "body/mesh.h"

namespace mannequin {

// (X, Y, Z)_glTF = (y, z, x)_scan (SPEC 7.1).
Eigen::Matrix3d GltfFromScan();

// A joint: its world_from_joint pose per keyframe, in scan axes.
struct GltfJoint {
  std::string name;  // e.g. "right_lower_arm"
  int parent = -1;   // index of the parent joint, which comes earlier in the list; -1: a root
  std::vector<Eigen::Quaterniond> rotations;  // world_from_joint per keyframe
  std::vector<Eigen::Vector3d> translations;  // world_from_joint per keyframe (same count)
};

// A mesh that moves rigidly with one joint.
struct GltfPart {
  std::string name;            // node, mesh and material name, e.g. "right_hand"
  const Mesh* mesh = nullptr;  // geometry in its joint's frame (positions as float32)
  int joint = 0;               // index into GltfAnimation::joints
  std::array<float, 4> base_colour{0.8f, 0.8f, 0.8f, 1.0f};  // linear RGBA of its material
};

struct GltfAnimation {
  std::vector<GltfJoint> joints;
  std::vector<GltfPart> parts;
  std::vector<double> times_s;  // seconds of each keyframe, increasing, as many as keyframes
};

enum class GltfLayout { kNodePerPart, kSkinned };

// What the clip is, written as the scene's extras `{"mannequin": {"rate_hz", "first_frame",
// "last_frame", "frame_count", "stride", "floor": {"shift_m", "from"}, "units": "m"}}`, so that
// a scene script (scripts/blender/mannequin_scene.py) sets its rate and frame range to the
// motion's and knows how the figure was put on the floor. Not written when rate_hz is 0.
struct GltfMotionExtras {
  double rate_hz = 0.0;             // data frames per second
  int first_frame = 0;              // data frame of the first keyframe
  int last_frame = 0;               // data frame of the last keyframe
  int stride = 1;                   // data frames between keyframes
  double floor_shift_m = 0.0;       // added to every height (glTF y) to stand the figure on y = 0
  std::string floor_from = "kept";  // how the shift was chosen (FloorShift::from)
};

struct GltfExportOptions {
  GltfLayout layout = GltfLayout::kNodePerPart;  // see above
  std::string animation_name = "motion";         // name of the one animation clip
  GltfMotionExtras motion;                       // the scene's extras (see above)
};

// The .glb bytes. Throws Error when there are no parts, keyframe counts differ from
// times_s, times are not increasing, or an index (joint, parent) is out of range (a parent
// must precede its children).
std::string FormatAnimatedGlb(const GltfAnimation& animation,
                              const GltfExportOptions& options = {});
void WriteAnimatedGlb(const std::string& path, const GltfAnimation& animation,
                      const GltfExportOptions& options = {});

}  // namespace mannequin
