// Landmarks from a mesh file's own skin (SPEC 6.7): the built-in joint maps of the common rigs
// (data/maps/rigs/*.yaml: MakeHuman default, Blender Rigify metarig and deform bones, Mixamo,
// Unreal mannequin), the choice of map by the joint names a skin has, and the 14 joint
// centres (plus head_top) a map names in the skin's bind pose.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/landmarks/landmarks_file.h"
#include "io/mesh/skinned_mesh.h"

namespace mannequin {

struct RigMapText {
  std::string_view name;  // file stem, e.g. "mixamo"
  std::string_view file;  // where it lives in the source tree, e.g. "data/maps/rigs/mixamo.yaml"
  std::string_view text;  // the YAML (ParseJointNameMap)
};
// Every built-in rig map, by name (generated from data/maps/rigs/ at build time).
const std::vector<RigMapText>& BuiltInRigMapTexts();

// A map value resolved in a skin: `<joint>` or `<joint>.head` is that joint, `<joint>.tail`
// its first child joint. Names match exactly, else after ignoring case, a namespace prefix
// (`mixamorig1:`, `Armature|`) and the separators . - _ (Collada and FBX exporters rewrite
// them), provided that match is unique. -1 when the name is not in the skin.
int FindSkinJoint(const std::vector<SkinJoint>& skin, const std::string& value);

struct ChosenRig {
  std::string name;  // built-in map name, or the --joint-map path
  JointNameMap map;
};

// The built-in map whose 14 joints all resolve in `skin` (head_top may be missing). Throws
// Error naming `source`, how many joints each map found, and the skin's joint names when none
// fits (give --joint-map).
ChosenRig ChooseRigMap(const std::vector<SkinJoint>& skin, const std::string& source);

// The 14 joint centres `map` names in `skin`, in the mesh's frame (no frame is declared);
// head_top when its name resolves (a note says when it does not).
LandmarkSource LandmarksFromSkin(const std::vector<SkinJoint>& skin, const ChosenRig& rig,
                                 const std::string& source);

}  // namespace mannequin

namespace mannequin {

struct LoadedMesh;

// Landmarks for `segment`: the landmarks file when `landmarks_path` is given (ReadLandmarks),
// else the mesh's own skin (`map`, or the built-in rig map that fits); unset when there are
// neither.
std::optional<LandmarkSource> LandmarksForMesh(const std::string& landmarks_path,
                                               const std::string& mesh_path, const LoadedMesh& mesh,
                                               const std::optional<JointNameMap>& map);

}  // namespace mannequin
