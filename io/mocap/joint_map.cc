#include "io/mocap/joint_map.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <set>

#include "io/text_reader.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {
namespace {

class MapParser : public YamlReader {
 public:
  using YamlReader::YamlReader;

  MocapPointExpression Expression(const YAML::Node& node, const std::string& field,
                                  int depth) const {
    using Kind = MocapPointExpression::Kind;
    if (depth > 16) Fail(node, field, "expression nested too deeply");
    MocapPointExpression e;
    if (node.IsScalar()) {
      e.kind = Kind::kLabel;
      e.name = node.Scalar();
      if (e.name.empty()) Fail(node, field, "empty label");
      return e;
    }
    if (!node.IsMap()) Fail(node, field, "expected a label or a mapping");
    OnlyKeys(
        node, field,
        {"joint", "point", "marker", "control_point", "mean", "weights", "at", "frame", "offset"});
    const bool has_frame = static_cast<bool>(node["frame"]);
    const bool has_offset = static_cast<bool>(node["offset"]);
    int forms = 0;
    for (const char* key : {"joint", "point", "marker", "control_point", "mean", "weights", "at"}) {
      forms += node[key] ? 1 : 0;
    }
    if (forms != 1) {
      Fail(node, field,
           "expected exactly one of joint, point, marker, control_point, mean, weights, at");
    }
    if (node["mean"]) {
      const YAML::Node list = node["mean"];
      if (!list.IsSequence() || list.size() == 0) Fail(list, field, "mean needs a list of points");
      e.kind = Kind::kWeighted;
      for (const auto& item : list) {
        e.operands.push_back(Expression(item, field, depth + 1));
        e.weights.push_back(1.0 / static_cast<double>(list.size()));
      }
    } else if (node["weights"]) {
      const YAML::Node map = node["weights"];
      if (!map.IsMap() || map.size() == 0) Fail(map, field, "weights needs {label: weight, ...}");
      e.kind = Kind::kWeighted;
      for (const auto& item : map) {
        MocapPointExpression term;
        term.name = Scalar(item.first, field);
        e.operands.push_back(term);
        e.weights.push_back(Number(item.second, field + " weight of " + term.name));
      }
    } else if (node["control_point"]) {
      e.kind = Kind::kControlPoint;
      e.name = Scalar(node["control_point"], field);
      if (!ControlPointNumber(e.name)) {
        Fail(node["control_point"], field, "'" + e.name + "' is not a control point name");
      }
    } else {
      MocapPointExpression base;
      const char* key = node["at"]      ? "at"
                        : node["joint"] ? "joint"
                        : node["point"] ? "point"
                                        : "marker";
      base = node["at"] ? Expression(node["at"], field, depth + 1)
                        : MocapPointExpression{Kind::kLabel, Scalar(node[key], field), {}, {}, {}};
      if (!has_frame && !has_offset) {
        if (std::string(key) == "at") Fail(node, field, "'at' needs 'frame' and 'offset'");
        return base;
      }
      if (!has_offset) Fail(node, field, "'frame' needs an 'offset'");
      const Eigen::Vector3d offset = Vector3(node["offset"], field + " offset");
      if (!has_frame) {
        if (std::string(key) != "joint") {
          Fail(node, field,
               "an offset needs a 'frame' of three points (or use 'joint:' for a BVH joint's "
               "own frame)");
        }
        e.kind = Kind::kOffsetInJoint;
        e.name = base.name;
        e.offset_m = offset;
        return e;
      }
      const YAML::Node frame = node["frame"];
      if (!frame.IsSequence() || frame.size() != 3) {
        Fail(frame, field, "frame needs three points [P1, P2, P3]");
      }
      e.kind = Kind::kOffsetInFrame;
      e.operands.push_back(base);
      for (const auto& item : frame) e.operands.push_back(Expression(item, field, depth + 1));
      e.offset_m = offset;
      return e;
    }
    if (has_frame || has_offset)
      Fail(node, field, "'frame'/'offset' go with joint, marker, point or at");
    return e;
  }

  MocapJointMap Parse(const YAML::Node& root) const {
    MocapJointMap map;
    map.name = file();
    if (!root.IsMap()) Fail(root, "", "expected a joint map (a YAML mapping)");
    OnlyKeys(root, "", {"format", "units", "axes", "points", "description"});
    if (root["format"]) {
      map.format = Scalar(root["format"], "format");
      if (map.format != "bvh" && map.format != "trc" && map.format != "c3d") {
        Fail(root["format"], "format", "expected bvh, trc or c3d");
      }
    }
    if (const YAML::Node units = root["units"]) {
      if (units.IsScalar()) {
        const auto m = MetresPerUnitNamed(units.Scalar());
        if (!m) Fail(units, "units", "expected m, dm, cm, mm, in or {metres_per_unit: S}");
        map.metres_per_unit = *m;
      } else {
        OnlyKeys(units, "units", {"metres_per_unit"});
        if (!units["metres_per_unit"]) Fail(units, "units", "expected metres_per_unit");
        const double m = Number(units["metres_per_unit"], "units metres_per_unit");
        if (!(m > 0.0)) Fail(units, "units", "metres_per_unit must be positive");
        map.metres_per_unit = m;
      }
    }
    const YAML::Node axes = root["axes"];
    if (!axes) Fail(root, "axes", "missing 'axes: {frontal: ..., lateral: ..., up: ...}'");
    OnlyKeys(axes, "axes", {"frontal", "lateral", "up"});
    const std::array<const char*, 3> names = {"frontal", "lateral", "up"};
    for (int i = 0; i < 3; ++i) {
      if (!axes[names[i]]) Fail(axes, "axes", std::string("missing '") + names[i] + "'");
      const std::string text = Scalar(axes[names[i]], std::string("axes ") + names[i]);
      if (!ParseSignedAxis(text, map.axes.axis[i], map.axes.sign[i])) {
        Fail(axes[names[i]], std::string("axes ") + names[i], "expected x, y, z, -x, -y or -z");
      }
    }
    try {
      map.axes.Check();
    } catch (const Error& e) {
      Fail(axes, "axes", e.problem());
    }
    const YAML::Node points = root["points"];
    if (!points || !points.IsMap()) Fail(root, "points", "missing 'points:' mapping");
    std::array<bool, kControlPointCount> seen{};
    for (const auto& item : points) {
      const std::string key = Scalar(item.first, "points");
      const auto number = ControlPointNumber(key);
      if (!number) Fail(item.first, "points", "'" + key + "' is not one of the 24 control points");
      if (seen[*number - 1]) Fail(item.first, "points", "'" + key + "' given twice");
      seen[*number - 1] = true;
      map.points[*number - 1] = Expression(item.second, "points " + key, 0);
    }
    for (int i = 0; i < kControlPointCount; ++i) {
      if (!seen[i]) {
        Fail(points, "points",
             "control point '" + std::string(ControlPointName(i + 1)) + "' is not mapped");
      }
    }
    map.Check();
    return map;
  }
};

}  // namespace

bool ParseSignedAxis(const std::string& text, int& axis, int& sign) {
  std::string t;
  for (char c : text) {
    if (!std::isspace(static_cast<unsigned char>(c)))
      t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  sign = 1;
  if (!t.empty() && (t[0] == '-' || t[0] == '+')) {
    sign = t[0] == '-' ? -1 : 1;
    t = t.substr(1);
  }
  if (t.size() != 1 || t[0] < 'x' || t[0] > 'z') return false;
  axis = t[0] - 'x';
  return true;
}

MocapJointMap ParseJointMap(const std::string& name, const std::string& yaml_text) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorLocation{name, e.mark.is_null() ? 0 : e.mark.line + 1, "yaml"}, e.msg);
  }
  try {
    return MapParser(name).Parse(root);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorLocation{name, e.mark.is_null() ? 0 : e.mark.line + 1, "yaml"}, e.msg);
  }
}

MocapJointMap ReadJointMap(const std::string& path) {
  return ParseJointMap(path, ReadTextFile(path));
}

}  // namespace mannequin
