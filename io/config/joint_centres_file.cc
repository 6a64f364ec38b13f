#include "io/config/joint_centres_file.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <initializer_list>
#include <map>
#include <set>

#include "body/body_model.h"
#include "io/atomic_file.h"
#include "io/text_reader.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {
namespace {

class JointCentresParser : public YamlReader {
 public:
  using YamlReader::YamlReader;

  MannequinJoints Parse(const std::string& text) {
    const YAML::Node root = Load(text);
    if (!root.IsMap()) {
      Fail(root, "", "expected a YAML map with 'units', 'spine_base' and 'joints'");
    }
    const auto keys = Keys(root, "joint centres", {"units", "spine_base", "joints"});
    MannequinJoints out;
    const YAML::Node& units = Require(keys, root, "units");
    if (!units.IsScalar() || units.Scalar() != "m") Fail(units, "units", "expected 'm' (metres)");
    out.spine_base = Vector3(Require(keys, root, "spine_base"), "spine_base");
    const YAML::Node& joints = Require(keys, root, "joints");
    if (!joints.IsMap()) Fail(joints, "joints", "expected a map from joint name to its points");
    std::set<int> seen;
    for (auto it = joints.begin(); it != joints.end(); ++it) {
      if (!it->first.IsScalar()) Fail(it->first, "joints", "expected a joint name");
      const std::string name = it->first.Scalar();
      const auto number = ControlPointNumber(name);
      if (!number || *number > kJointCount) {
        Fail(it->first, "joints",
             "unknown joint '" + name + "' (expected the 14 joints of SPEC 3)");
      }
      if (!seen.insert(*number).second) Fail(it->first, "joints", "duplicate joint '" + name + "'");
      const auto fields = Keys(it->second, "joint " + name, {"centre", "edge_centroid"});
      out.joint_centres[*number - 1] =
          Vector3(Require(fields, it->second, "centre"), name + " centre");
      out.edge_centroids[*number - 1] =
          Vector3(Require(fields, it->second, "edge_centroid"), name + " edge_centroid");
    }
    std::string missing;
    for (int j = 1; j <= kJointCount; ++j) {
      if (!seen.contains(j))
        missing += (missing.empty() ? "" : ", ") + std::string(kJoints[j - 1].name);
    }
    if (!missing.empty()) Fail(joints, "joints", "missing joints: " + missing);
    out.neutral_control_points = NeutralControlPoints(out.joint_centres);
    return out;
  }

 private:
  const YAML::Node& Require(const std::map<std::string, YAML::Node>& keys, const YAML::Node& parent,
                            const std::string& key) const {
    const auto it = keys.find(key);
    if (it == keys.end()) Fail(parent, key, "missing '" + key + "'");
    return it->second;
  }
};

std::string Shortest(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, end);
}

std::string Point(const Eigen::Vector3d& p) {
  return "[" + Shortest(p.x()) + ", " + Shortest(p.y()) + ", " + Shortest(p.z()) + "]";
}

}  // namespace

MannequinJoints ParseJointCentresFile(const std::string& name, const std::string& text) {
  return JointCentresParser(name).Parse(text);
}

MannequinJoints ReadJointCentresFile(const std::string& path) {
  return ParseJointCentresFile(path, ReadTextFile(path));
}

std::string FormatJointCentresFile(const MannequinJoints& joints) {
  std::string out =
      "# True joint centres and edge centroids of a mannequin in the neutral posture.\n"
      "# Scan axes (x front, y left, z up), metres. centre = skeletal joint centre;\n"
      "# edge_centroid = length-weighted centroid of the joint's segment edge (SPEC 6.1).\n"
      "units: m\n"
      "spine_base: " +
      Point(joints.spine_base) + "\njoints:\n";
  for (int j = 0; j < kJointCount; ++j) {
    out += "  " + std::string(kJoints[j].name) + ": {centre: " + Point(joints.joint_centres[j]) +
           ", edge_centroid: " + Point(joints.edge_centroids[j]) + "}\n";
  }
  return out;
}

void WriteJointCentresFile(const std::string& path, const MannequinJoints& joints) {
  WriteStringAtomically(path, FormatJointCentresFile(joints));
}

}  // namespace mannequin
