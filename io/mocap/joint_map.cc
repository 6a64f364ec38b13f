#include "io/mocap/joint_map.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <set>

#include "io/axis_name.h"
#include "io/text_reader.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {
namespace {

MocapPointExpression LabelExpression(const std::string& name) {
  MocapPointExpression e;
  e.name = name;
  return e;
}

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
    OnlyKeys(node, field,
             {"joint", "point", "marker", "control_point", "mean", "weights", "at", "frame",
              "offset", "chord", "distance", "davis_hip", "pelvis", "leg_length", "inter_asis",
              "asis_trochanter", "marker_radius"});
    const bool has_frame = static_cast<bool>(node["frame"]);
    const bool has_offset = static_cast<bool>(node["offset"]);
    int forms = 0;
    for (const char* key : {"joint", "point", "marker", "control_point", "mean", "weights", "at",
                            "chord", "davis_hip"}) {
      forms += node[key] ? 1 : 0;
    }
    if (forms != 1) {
      Fail(node, field,
           "expected exactly one of joint, point, marker, control_point, mean, weights, at, "
           "chord, davis_hip");
    }
    if (!node["chord"] && node["distance"]) Fail(node, field, "'distance' goes with 'chord'");
    for (const char* key :
         {"pelvis", "leg_length", "inter_asis", "asis_trochanter", "marker_radius"}) {
      if (!node["davis_hip"] && node[key]) {
        Fail(node, field, std::string("'") + key + "' goes with 'davis_hip'");
      }
    }
    if ((node["chord"] || node["davis_hip"]) && (has_frame || has_offset)) {
      Fail(node, field, "'frame'/'offset' go with joint, marker, point or at");
    }
    if (node["chord"]) {
      const YAML::Node list = node["chord"];
      if (!list.IsSequence() || list.size() != 3) {
        Fail(list, field, "chord needs three points [A, B, C] (plane point, joint, marker)");
      }
      if (!node["distance"]) Fail(node, field, "chord needs a 'distance'");
      e.kind = Kind::kChord;
      for (const auto& item : list) e.operands.push_back(Expression(item, field, depth + 1));
      e.distance = Length(node["distance"], field + " distance");
      return e;
    }
    if (node["davis_hip"]) {
      const std::string side = Scalar(node["davis_hip"], field);
      if (side != "left" && side != "right")
        Fail(node["davis_hip"], field, "expected left or right");
      e.kind = Kind::kDavisHip;
      e.side = side == "left" ? 1 : -1;
      const YAML::Node list = node["pelvis"];
      if (!list || !list.IsSequence() || list.size() != 4) {
        Fail(node, field, "davis_hip needs 'pelvis: [RASI, LASI, RPSI, LPSI]'");
      }
      for (const auto& item : list) e.operands.push_back(Expression(item, field, depth + 1));
      if (!node["leg_length"]) Fail(node, field, "davis_hip needs a 'leg_length'");
      e.distance = Length(node["leg_length"], field + " leg_length");
      if (node["inter_asis"]) e.inter_asis = Length(node["inter_asis"], field + " inter_asis");
      if (node["asis_trochanter"]) {
        e.asis_trochanter = Length(node["asis_trochanter"], field + " asis_trochanter");
      }
      if (node["marker_radius"]) {
        e.marker_radius = Length(node["marker_radius"], field + " marker_radius");
      }
      return e;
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
                        : LabelExpression(Scalar(node[key], field));
      if (!has_frame && !has_offset) {
        if (std::string(key) == "at") Fail(node, field, "'at' needs 'frame' and 'offset'");
        return base;
      }
      if (!has_offset) Fail(node, field, "'frame' needs an 'offset'");
      std::array<MocapLength, 3> offset_lengths;
      const Eigen::Vector3d offset = Offset(node["offset"], field + " offset", offset_lengths);
      if (!has_frame) {
        if (std::string(key) != "joint") {
          Fail(node, field,
               "an offset needs a 'frame' of three points (or use 'joint:' for a BVH joint's "
               "own frame)");
        }
        for (const auto& l : offset_lengths) {
          if (!l.terms.empty()) Fail(node, field, "a joint offset takes numbers only");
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
      e.offset_terms = offset_lengths;
      return e;
    }
    if (has_frame || has_offset)
      Fail(node, field, "'frame'/'offset' go with joint, marker, point or at");
    return e;
  }

  // A length: a number (metres) or "0.5*left_knee_width + marker_radius" (terms of an optional
  // factor times a parameter name, or numbers, joined by + and -).
  MocapLength Length(const YAML::Node& node, const std::string& field) const {
    MocapLength length;
    const std::string text = Scalar(node, field);
    std::size_t i = 0;
    auto skip = [&] {
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    };
    auto name_char = [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
    };
    double sign = 1.0;
    skip();
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) sign = text[i++] == '-' ? -1 : 1;
    while (true) {
      skip();
      const std::size_t start = i;
      while (i < text.size() && name_char(text[i])) ++i;
      std::string word = text.substr(start, i - start);
      if (word.empty())
        Fail(node, field, "expected a number or a parameter name in '" + text + "'");
      double factor = 1.0;
      bool number = std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '.';
      skip();
      if (number && i < text.size() && text[i] == '*') {
        factor = Number(YAML::Node(word), field);
        ++i;
        skip();
        const std::size_t s2 = i;
        while (i < text.size() && name_char(text[i])) ++i;
        word = text.substr(s2, i - s2);
        if (word.empty() || std::isdigit(static_cast<unsigned char>(word[0]))) {
          Fail(node, field, "expected a parameter name after '*' in '" + text + "'");
        }
        number = false;
      }
      if (number) {
        length.constant_m += sign * Number(YAML::Node(word), field);
      } else {
        length.terms.emplace_back(sign * factor, word);
      }
      skip();
      if (i == text.size()) break;
      if (text[i] != '+' && text[i] != '-') Fail(node, field, "expected + or - in '" + text + "'");
      sign = text[i++] == '-' ? -1.0 : 1.0;
    }
    return length;
  }

  SourceAxes Axes(const YAML::Node& axes) const {
    SourceAxes out;
    OnlyKeys(axes, "axes", {"frontal", "lateral", "up"});
    const std::array<const char*, 3> names = {"frontal", "lateral", "up"};
    for (int i = 0; i < 3; ++i) {
      if (!axes[names[i]]) Fail(axes, "axes", std::string("missing '") + names[i] + "'");
      const std::string text = Scalar(axes[names[i]], std::string("axes ") + names[i]);
      const auto axis = ParseSignedAxis(text);
      if (!axis) {
        Fail(axes[names[i]], std::string("axes ") + names[i], "expected x, y, z, -x, -y or -z");
      }
      out.axis[i] = axis->index;
      out.sign[i] = axis->sign;
    }
    try {
      out.Check();
    } catch (const Error& e) {
      Fail(axes, "axes", e.problem());
    }
    return out;
  }

  // [x, y, z]: numbers (metres) or lengths with parameters; the constants are returned, the
  // parameter terms go to `lengths`.
  Eigen::Vector3d Offset(const YAML::Node& node, const std::string& field,
                         std::array<MocapLength, 3>& lengths) const {
    if (!node.IsSequence() || node.size() != 3) Fail(node, field, "expected [x, y, z]");
    Eigen::Vector3d out;
    for (int i = 0; i < 3; ++i) {
      lengths[i] = Length(node[i], field);
      out[i] = lengths[i].constant_m;
      lengths[i].constant_m = 0.0;
    }
    return out;
  }

  MocapDirection Direction(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() != 2) Fail(node, field, "expected [FROM, TO]");
    return {Expression(node[0], field, 0), Expression(node[1], field, 0)};
  }

  void ParseOrientation(const YAML::Node& node, MocapJointMap& map) const {
    const auto keys = Keys(node, "orientation", {"up", "left", "front"});
    if (keys.count("up")) map.orientation.up = Direction(keys.at("up"), "orientation up");
    if (keys.count("left")) map.orientation.left = Direction(keys.at("left"), "orientation left");
    if (keys.count("front")) {
      map.orientation.front = Direction(keys.at("front"), "orientation front");
    }
  }

  void ParseParameters(const YAML::Node& node, MocapJointMap& map) const {
    for (const auto& [name, value] : Entries(node, "parameters", {})) {
      const std::string field = "parameters " + name;
      MocapParameter parameter;
      if (value.IsScalar()) {
        parameter.default_m = Number(value, field);
      } else {
        const auto keys = Keys(value, field, {"file", "default"});
        if (keys.count("file")) {
          const YAML::Node file = keys.at("file");
          if (file.IsSequence()) {
            for (const auto& item : file) parameter.file_names.push_back(Scalar(item, field));
          } else {
            parameter.file_names.push_back(Scalar(file, field + " file"));
          }
        }
        if (keys.count("default")) parameter.default_m = Number(keys.at("default"), field);
        if (parameter.file_names.empty() && !parameter.default_m) {
          Fail(value, field, "expected a number (metres) or {file: NAMES, default: METRES}");
        }
      }
      map.parameters.emplace_back(name, parameter);
    }
  }

  MocapJointMap Parse(const YAML::Node& root) const {
    MocapJointMap map;
    map.name = file();
    if (!root.IsMap()) Fail(root, "", "expected a joint map (a YAML mapping)");
    OnlyKeys(root, "",
             {"format", "marker_set", "units", "axes", "orientation", "parameters", "computed",
              "points", "description"});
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
    if (root["marker_set"]) map.marker_set = Scalar(root["marker_set"], "marker_set");
    if (const YAML::Node axes = root["axes"]) map.axes = Axes(axes);
    if (root["orientation"]) ParseOrientation(root["orientation"], map);
    if (root["parameters"]) ParseParameters(root["parameters"], map);
    if (const YAML::Node computed = root["computed"]) {
      // A bound keeps evaluation and the cycle search shallow on any input.
      if (computed.size() > 256) Fail(computed, "computed", "at most 256 computed points");
      for (const auto& [name, value] : Entries(computed, "computed", {})) {
        map.computed.emplace_back(name, Expression(value, "computed " + name, 0));
      }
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
