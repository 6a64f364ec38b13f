#include "io/landmarks/rig_maps.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"
#include "io/mesh/load_mesh.h"

namespace mannequin {
namespace {

// Lower case, namespace dropped (up to the last ':' or '|'), '.', '-' and ' ' as '_'.
std::string Normalised(std::string_view name) {
  const std::size_t ns = name.find_last_of(":|");
  if (ns != std::string_view::npos) name.remove_prefix(ns + 1);
  std::string out;
  for (char c : name) {
    if (c == '.' || c == '-' || c == ' ') c = '_';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

int FindJointByName(const std::vector<SkinJoint>& skin, const std::string& name) {
  for (std::size_t i = 0; i < skin.size(); ++i) {
    if (skin[i].name == name) return static_cast<int>(i);
  }
  const std::string key = Normalised(name);
  int found = -1;
  for (std::size_t i = 0; i < skin.size(); ++i) {
    if (Normalised(skin[i].name) != key) continue;
    if (found >= 0) return -1;  // ambiguous
    found = static_cast<int>(i);
  }
  return found;
}

int FirstChild(const std::vector<SkinJoint>& skin, int joint) {
  for (std::size_t i = 0; i < skin.size(); ++i) {
    if (skin[i].parent == joint) return static_cast<int>(i);
  }
  return -1;
}

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

int FindSkinJoint(const std::vector<SkinJoint>& skin, const std::string& value) {
  if (const int j = FindJointByName(skin, value); j >= 0) return j;
  for (const std::string end : {".head", ".tail"}) {
    if (!EndsWith(value, end)) continue;
    const int bone = FindJointByName(skin, value.substr(0, value.size() - end.size()));
    if (bone < 0) return -1;
    return end == ".head" ? bone : FirstChild(skin, bone);
  }
  return -1;
}

ChosenRig ChooseRigMap(const std::vector<SkinJoint>& skin, const std::string& source) {
  std::string tried;
  for (const RigMapText& text : BuiltInRigMapTexts()) {
    ChosenRig rig{std::string(text.name),
                  ParseJointNameMap(std::string(text.file), std::string(text.text))};
    int found = 0;
    for (const std::string& value : rig.map.joints) found += FindSkinJoint(skin, value) >= 0;
    if (found == kJointCount) return rig;
    tried += (tried.empty() ? "" : ", ") + rig.name + " " + std::to_string(found) + "/" +
             std::to_string(kJointCount);
  }
  std::string names;
  for (const SkinJoint& j : skin) names += (names.empty() ? "" : ", ") + j.name;
  throw Error(ErrorLocation{source, 0, "skin"},
              "no built-in rig map fits this skeleton (joints found per map: " + tried +
                  "); give --joint-map with a map of its joints (data/maps/rigs/ shows the "
                  "format), or --landmarks auto to estimate them from the mesh's shape. Its " +
                  std::to_string(skin.size()) + " joints: " + names);
}

LandmarkSource LandmarksFromSkin(const std::vector<SkinJoint>& skin, const ChosenRig& rig,
                                 const std::string& source) {
  LandmarkSource out;
  for (int j = 0; j < kJointCount; ++j) {
    const int s = FindSkinJoint(skin, rig.map.joints[j]);
    if (s < 0) {
      throw Error(ErrorLocation{source, 0, std::string(kJoints[j].name)},
                  "no joint node '" + rig.map.joints[j] + "' in the skin (map " + rig.name + ")");
    }
    out.landmarks.centres[j] = skin[static_cast<std::size_t>(s)].p_in_mesh;
  }
  if (!rig.map.head_top.empty()) {
    const int s = FindSkinJoint(skin, rig.map.head_top);
    if (s >= 0) {
      out.landmarks.head_top = skin[static_cast<std::size_t>(s)].p_in_mesh;
    } else {
      out.notes.push_back("landmarks: head_top '" + rig.map.head_top +
                          "' is not in the skin (it is only reported)");
    }
  }
  out.notes.push_back("landmarks: " + std::to_string(kJointCount) + " joints from the skin of " +
                      source + " (bind pose), rig map " + rig.name);
  return out;
}

}  // namespace mannequin

namespace mannequin {

std::optional<LandmarkSource> LandmarksForMesh(const std::string& landmarks_path,
                                               const std::string& mesh_path, const LoadedMesh& mesh,
                                               const std::optional<JointNameMap>& map) {
  if (!landmarks_path.empty()) return ReadLandmarks(landmarks_path, mesh_path, map);
  if (mesh.skin.empty()) return std::nullopt;
  return LandmarksFromSkin(
      mesh.skin, map ? ChosenRig{"--joint-map", *map} : ChooseRigMap(mesh.skin, mesh_path),
      mesh_path);
}

}  // namespace mannequin
