#include "io/landmarks/landmarks_file.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "body/body_model.h"
#include "io/landmarks/rig_maps.h"
#include "io/mesh/gltf_reader.h"
#include "io/mesh/load_mesh.h"
#include "io/mesh/obj.h"
#include "io/text_reader.h"
#include "io/yaml/axes_block.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {

// MakeHuman default rig (data/maps/rigs/makehuman_default.yaml). Glenohumeral joint = head of
// upperarm01 (shoulder01 is the clavicle's end); pelvis_torso = head of spine03, the lumbar
// joint about 14 cm above the hip centres (the fixture's torso/pelvis edge sits 15.5 cm
// above them); neck = head of neck01 (the base of the neck); hip = head of upperleg01.
const std::string_view kMakeHumanDefaultJointMap = [] {
  for (const RigMapText& t : BuiltInRigMapTexts()) {
    if (t.name == "makehuman_default") return t.text;
  }
  return std::string_view();
}();

namespace {

std::string JointNames() {
  std::string out;
  for (const auto& j : kJoints) out += (out.empty() ? "" : ", ") + std::string(j.name);
  return out;
}

// The shared YAML reader plus the landmark files' own conversions.
class LandmarksReader : public YamlReader {
 public:
  using YamlReader::YamlReader;

  Eigen::Vector3d Direction(const YAML::Node& node, const std::string& field) const {
    const Eigen::Vector3d v = Vector3(node, field);
    if (!(v.norm() > 1e-12)) Fail(node, field, "expected a non-zero direction");
    return v;
  }
  int Joint(const YAML::Node& key_node, const std::string& key, const std::string& field) const {
    const int j = JointIndex(key);
    if (j < 0) {
      Fail(key_node, field, "unknown joint '" + key + "' (expected one of " + JointNames() + ")");
    }
    return j;
  }
};

void CheckFrameFields(const LandmarkSource& source, const ErrorLocation& where) {
  if (source.units) MetresPerUnit(*source.units, where);
  if (source.up && source.front) {
    MakeInputFrame(source.units.value_or("m"), *source.up, *source.front, where);
  } else if (source.up || source.front) {
    throw Error(where, "'up' and 'front' must be given together");
  }
}

void RequireAllJoints(const JointLandmarks& l, const ErrorLocation& where) {
  std::string missing;
  for (int j = 0; j < kJointCount; ++j) {
    if (!l.centres[j]) missing += (missing.empty() ? "" : ", ") + std::string(kJoints[j].name);
  }
  if (!missing.empty()) throw Error(where, "missing joints: " + missing);
}

// "upperarm01.R.head" -> ("upperarm01.R", "head"); otherwise end is empty.
std::pair<std::string, std::string> SplitBoneEnd(const std::string& value) {
  for (const char* end : {"head", "tail"}) {
    const std::string suffix = std::string(".") + end;
    if (value.size() > suffix.size() &&
        value.compare(value.size() - suffix.size(), suffix.size(), suffix) == 0) {
      return {value.substr(0, value.size() - suffix.size()), end};
    }
  }
  return {value, ""};
}

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

LandmarkSource ReadLandmarksYaml(const std::string& path) {
  return ParseLandmarksYaml(path, ReadTextFile(path));
}

LandmarkSource ParseLandmarksYaml(const std::string& name, const std::string& text) {
  const LandmarksReader r(name);
  const YAML::Node root = r.Load(text);
  if (!root.IsMap()) r.Fail(root, "", "expected a landmarks map with 'joints:'");
  LandmarkSource out;
  bool have_joints = false;
  for (const auto& [key, node] : r.Entries(
           root, "landmarks", {"units", "up", "front", "axes", "joints", "head_top", "planes"})) {
    if (key == "axes") {
      if (root["up"] || root["front"]) {
        r.Fail(node, "axes", "give either axes: or up: and front:, not both");
      }
      const InputFrame frame{1.0, ParseAxesBlock(r, node)};
      out.up = InputAxisAlong(frame, 2);
      out.front = InputAxisAlong(frame, 0);
    } else if (key == "units") {
      ParseUnitsName(r, node);  // the one `units:` reader (io/yaml/axes_block.h)
      out.units = r.Scalar(node, "units");
    } else if (key == "up") {
      out.up = r.Scalar(node, "up");
    } else if (key == "front") {
      out.front = r.Scalar(node, "front");
    } else if (key == "head_top") {
      out.landmarks.head_top = r.Vector3(node, "head_top");
    } else if (key == "joints") {
      have_joints = true;
      for (const auto& [joint, value] : r.Entries(node, "joints", {})) {
        const int j = r.Joint(value, joint, "joints");
        out.landmarks.centres[j] = r.Vector3(value, "joints." + joint);
      }
      RequireAllJoints(out.landmarks, r.Where(node, "joints"));
    } else if (key == "planes") {
      for (const auto& [joint, value] : r.Entries(node, "planes", {})) {
        const int j = r.Joint(value, joint, "planes");
        const std::string field = "planes." + joint;
        const bool hip = kJoints[j].plane == EdgePlane::kHip;
        std::vector<std::string_view> allowed = {"normal"};
        if (hip) allowed = {"normal", "back_normal", "back_offset"};
        for (const auto& [k, v] : r.Entries(value, field, allowed)) {
          if (k == "normal") out.landmarks.normals[j] = r.Direction(v, field + ".normal");
          if (k == "back_normal") {
            out.landmarks.back_normals[j] = r.Direction(v, field + ".back_normal");
          }
          if (k == "back_offset")
            out.landmarks.back_offsets[j] = r.Number(v, field + ".back_offset");
        }
      }
    }
  }
  if (!have_joints) r.Fail(root, "joints", "missing 'joints:' (the 14 joint landmarks)");
  CheckFrameFields(out, ErrorLocation{name, 0, "landmarks"});
  return out;
}

JointNameMap ReadJointNameMap(const std::string& path) {
  return ParseJointNameMap(path, ReadTextFile(path));
}

JointNameMap ParseJointNameMap(const std::string& name, const std::string& text) {
  const LandmarksReader r(name);
  const YAML::Node root = r.Load(text);
  if (!root.IsMap()) r.Fail(root, "", "expected a joint map with 'joints:'");
  JointNameMap out;
  bool have_joints = false;
  for (const auto& [key, node] : r.Entries(root, "joint map", {"skeleton", "joints", "head_top"})) {
    if (key == "skeleton") r.Scalar(node, "skeleton");
    if (key == "head_top") out.head_top = r.Scalar(node, "head_top");
    if (key == "joints") {
      have_joints = true;
      for (const auto& [joint, value] : r.Entries(node, "joints", {})) {
        const int j = r.Joint(value, joint, "joints");
        out.joints[j] = r.Scalar(value, "joints." + joint);
        if (out.joints[j].empty()) r.Fail(value, "joints." + joint, "expected a joint name");
      }
      std::string missing;
      for (int j = 0; j < kJointCount; ++j) {
        if (out.joints[j].empty())
          missing += (missing.empty() ? "" : ", ") + std::string(kJoints[j].name);
      }
      if (!missing.empty()) r.Fail(node, "joints", "missing joints: " + missing);
    }
  }
  if (!have_joints) r.Fail(root, "joints", "missing 'joints:' (canonical joint -> name)");
  return out;
}

LandmarkSource ReadMakeHumanSkeleton(const std::string& path,
                                     const std::vector<Eigen::Vector3d>& base_vertices,
                                     const JointNameMap& map) {
  return ParseMakeHumanSkeleton(path, ReadTextFile(path), base_vertices, map);
}

LandmarkSource ParseMakeHumanSkeleton(const std::string& name, const std::string& text,
                                      const std::vector<Eigen::Vector3d>& base_vertices,
                                      const JointNameMap& map) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw Error(ErrorLocation{name, 0, ""}, std::string("JSON syntax error: ") + e.what());
  }
  if (!root.is_object() || !root.contains("joints") || !root["joints"].is_object()) {
    throw Error(ErrorLocation{name, 0, "joints"},
                "expected a MakeHuman skeleton (JSON object with a 'joints' table)");
  }
  const nlohmann::json& joints = root["joints"];
  const nlohmann::json* bones =
      root.contains("bones") && root["bones"].is_object() ? &root["bones"] : nullptr;
  // The skeleton joint a map value names: a key of "joints", or <bone>.head / <bone>.tail.
  auto resolve = [&](const std::string& value, const std::string& field) -> std::string {
    if (joints.contains(value)) return value;
    const auto [bone, end] = SplitBoneEnd(value);
    if (!end.empty() && bones && bones->contains(bone) && (*bones)[bone].is_object() &&
        (*bones)[bone].contains(end) && (*bones)[bone][end].is_string()) {
      const std::string joint = (*bones)[bone][end].get<std::string>();
      if (joints.contains(joint)) return joint;
      throw Error(ErrorLocation{name, 0, field}, "bone '" + bone + "' " + end + " names joint '" +
                                                     joint +
                                                     "', which is not in the 'joints' table");
    }
    throw Error(ErrorLocation{name, 0, field},
                "no joint or bone end '" + value + "' in the skeleton");
  };
  auto position = [&](const std::string& value, const std::string& field) {
    const std::string joint = resolve(value, field);
    const nlohmann::json& list = joints[joint];
    if (!list.is_array() || list.empty()) {
      throw Error(ErrorLocation{name, 0, "joints." + joint},
                  "expected a non-empty list of vertex indices");
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& v : list) {
      if (!v.is_number_integer()) {
        throw Error(ErrorLocation{name, 0, "joints." + joint}, "expected integer vertex indices");
      }
      const long long i = v.get<long long>();
      if (i < 0 || i >= static_cast<long long>(base_vertices.size())) {
        throw Error(ErrorLocation{name, 0, "joints." + joint},
                    "vertex index " + std::to_string(i) + " is outside the base mesh (" +
                        std::to_string(base_vertices.size()) + " vertices)");
      }
      sum += base_vertices[static_cast<std::size_t>(i)];
    }
    return Eigen::Vector3d(sum / static_cast<double>(list.size()));
  };
  LandmarkSource out;
  for (int j = 0; j < kJointCount; ++j) {
    out.landmarks.centres[j] = position(map.joints[j], std::string(kJoints[j].name));
  }
  if (!map.head_top.empty()) out.landmarks.head_top = position(map.head_top, "head_top");
  out.notes.push_back("landmarks: " + std::to_string(kJointCount) +
                      " joints from MakeHuman skeleton " + name +
                      " (mean of listed base-mesh vertices)");
  return out;
}

LandmarkSource ReadGltfSkinLandmarks(const std::string& path, const JointNameMap& map) {
  const LoadedMesh loaded = ReadGltfMesh(path);
  if (loaded.skin.empty()) {
    throw Error(ErrorLocation{path, 0, "skins"}, "expected a rigged glTF (no skin found)");
  }
  return LandmarksFromSkin(loaded.skin, ChosenRig{"given", map}, path);
}

LandmarkSource ReadLandmarks(const std::string& path, const std::string& mesh_path,
                             const std::optional<JointNameMap>& map) {
  const std::string ext = Lower(std::filesystem::path(path).extension().string());
  if (ext == ".yaml" || ext == ".yml") return ReadLandmarksYaml(path);
  if (ext == ".mhskel") {
    const JointNameMap joint_map = map ? *map
                                       : ParseJointNameMap("built-in MakeHuman joint map",
                                                           std::string(kMakeHumanDefaultJointMap));
    const Mesh base = ReadObjFile(mesh_path);
    return ReadMakeHumanSkeleton(path, base.nodes, joint_map);
  }
  if (ext == ".glb" || ext == ".gltf" || IsAssimpMeshFile(path)) {
    const LoadedMesh rigged = LoadMeshFileWithNotes(path);
    if (rigged.skin.empty()) {
      throw Error(ErrorLocation{path, 0, "skins"}, "expected a rigged mesh (no skin found)");
    }
    return LandmarksFromSkin(
        rigged.skin, map ? ChosenRig{"--joint-map", *map} : ChooseRigMap(rigged.skin, path), path);
  }
  throw Error(ErrorLocation{path, 0, ""},
              "expected landmarks as .yaml/.yml, MakeHuman .mhskel or a rigged .glb/.gltf/.fbx/"
              ".dae/.zae");
}

JointLandmarks ToScan(const LandmarkSource& source, const InputFrame& frame) {
  JointLandmarks out = source.landmarks;
  for (auto& c : out.centres) {
    if (c) c = frame.ToScan(*c);
  }
  if (out.head_top) out.head_top = frame.ToScan(*out.head_top);
  return out;
}

}  // namespace mannequin
