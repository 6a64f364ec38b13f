// Landmarks for `mannequin segment` (SPEC 6.7): approximate centres of the 14 joints of
// SPEC 3, from one of three sources, converted to scan axes and metres.
//
//  * A landmarks YAML (the project's format; unknown keys are errors):
//      units: m            # optional: a unit of core/units.h (m, cm, mm, in, ...; any case)
//      up: z               # optional: input axis that points up   (x, y, z, -x, -y, -z)
//      front: x            # optional: input axis the subject faces
//                          # (or, instead of up and front, the `axes:` block of DH models
//                          # and joint maps: axes: {x: frontal, y: lateral, z: vertical})
//      joints:             # all 14 joints, [x, y, z] in those units and axes
//        neck: [0.03, 0, 1.5]
//        ...
//      head_top: [0, 0, 1.75]   # optional
//      planes:                  # optional per-joint cut planes, in SCAN axes (neutral
//        right_wrist: {normal: [0, -1, 0.2]}   #   posture); normals point to the distal
//        right_hip: {normal: [0, -1, -1], back_normal: [0, 0, -1], back_offset: 0.01}
//    A frame the file does not state falls back to the mesh's (the command-line flags).
//  * A MakeHuman skeleton (.mhskel, JSON): each joint is the mean of its listed vertices of
//    the base mesh (0-based indices into every `v` of base.obj); a joint map (YAML, built-in
//    default for MakeHuman's default rig, see kMakeHumanDefaultJointMap) names the skeleton
//    joint of each canonical joint. Coordinates are in the base mesh's units and axes.
//  * A rigged mesh (.glb/.gltf, or .fbx/.dae/.zae through Assimp): the first skin's joints in
//    the bind pose (world_from_joint = inverse(inverse bind matrix)); a joint map names the
//    joint of each canonical joint, by default the built-in rig map that fits the joint names
//    (io/landmarks/rig_maps.h). Coordinates are in the mesh's units and axes.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/body_model.h"
#include "body/segmentation.h"
#include "core/error.h"
#include "io/input_frame.h"

namespace mannequin {

// InputFrame, MakeInputFrame and MetresPerUnit: io/input_frame.h (the frame of any input).

// Landmarks as read, in the source's own units and axes (frame fields say what the source
// declared, if anything). Plane overrides are in scan axes already.
struct LandmarkSource {
  JointLandmarks landmarks;
  std::optional<std::string> units, up, front;  // declared by the source
  std::vector<std::string> notes;               // what the reader chose, one line each
};

LandmarkSource ReadLandmarksYaml(const std::string& path);
LandmarkSource ParseLandmarksYaml(const std::string& name, const std::string& text);

// Canonical joint -> source joint name (skeleton joint or glTF node), plus head_top.
struct JointNameMap {
  std::array<std::string, kJointCount> joints;
  std::string head_top;  // empty when not mapped
};

// The map for MakeHuman's default skeleton (default.mhskel): the built-in text of
// data/maps/rigs/makehuman_default.yaml.
extern const std::string_view kMakeHumanDefaultJointMap;

// YAML: {joints: {neck: NAME, ...all 14...}, head_top: NAME (optional), skeleton: TEXT
// (optional, free text)}. NAME is a joint of the skeleton's `joints` table, or
// `<bone>.head` / `<bone>.tail`.
JointNameMap ReadJointNameMap(const std::string& path);
JointNameMap ParseJointNameMap(const std::string& name, const std::string& text);

// `base_vertices`: every vertex of the base mesh in file order (the .mhskel's indices).
LandmarkSource ReadMakeHumanSkeleton(const std::string& path,
                                     const std::vector<Eigen::Vector3d>& base_vertices,
                                     const JointNameMap& map);
LandmarkSource ParseMakeHumanSkeleton(const std::string& name, const std::string& text,
                                      const std::vector<Eigen::Vector3d>& base_vertices,
                                      const JointNameMap& map);

// Joint positions of the first skin of a .glb/.gltf; a map value `<node>` or `<node>.head`
// is that joint node, `<node>.tail` its first child joint.
LandmarkSource ReadGltfSkinLandmarks(const std::string& path, const JointNameMap& map);

// Reads any of the three by extension (.yaml/.yml, .mhskel, rigged mesh). `mesh_path` is
// needed for .mhskel (its vertices are read without a group filter); `map` overrides the
// built-in MakeHuman map for .mhskel and the automatic rig choice for rigged meshes.
LandmarkSource ReadLandmarks(const std::string& path, const std::string& mesh_path,
                             const std::optional<JointNameMap>& map = std::nullopt);

// Converts the landmark coordinates of `source` to scan axes and metres with `frame`.
JointLandmarks ToScan(const LandmarkSource& source, const InputFrame& frame);

}  // namespace mannequin
