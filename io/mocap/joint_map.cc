#include "io/mocap/joint_map.h"

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <map>
#include <set>

#include "core/units.h"
#include "io/text_reader.h"
#include "io/yaml/axes_block.h"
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

  // One expression. The node's keys are read into a map once: yaml-cpp's node[key] is a linear
  // scan that converts every key to a string, and an expression is asked for ~40 keys.
  MocapPointExpression Expression(const YAML::Node& node, const std::string& field,
                                  int depth) const {
    if (depth > 16) Fail(node, field, "expression nested too deeply");
    if (node.IsScalar()) {
      MocapPointExpression e;
      e.kind = MocapPointExpression::Kind::kLabel;
      e.name = node.Scalar();
      if (e.name.empty()) Fail(node, field, "empty label");
      return e;
    }
    if (!node.IsMap()) Fail(node, field, "expected a label or a mapping");
    const ExpressionKeys keys{
        Keys(node, field,
             {"joint", "point", "marker", "control_point", "mean", "weights", "at", "frame",
              "offset", "chord", "distance", "davis_hip", "pelvis", "leg_length", "inter_asis",
              "asis_trochanter", "marker_radius"})};
    CheckExpressionForm(node, field, keys);
    if (keys.Has("chord")) return Chord(node, field, keys, depth);
    if (keys.Has("davis_hip")) return DavisHip(node, field, keys, depth);
    if (keys.Has("mean")) return Mean(keys.At("mean"), field, depth);
    if (keys.Has("weights")) return Weights(keys.At("weights"), field);
    if (keys.Has("control_point")) return ControlPoint(keys.At("control_point"), field);
    return PointWithOffset(node, field, keys, depth);
  }

 private:
  // The keys of one expression mapping, looked up without going back to yaml-cpp.
  struct ExpressionKeys {
    std::map<std::string, YAML::Node> entries;
    bool Has(const std::string& key) const { return entries.count(key) > 0; }
    const YAML::Node& At(const std::string& key) const { return entries.at(key); }
  };

  // Exactly one form, and the modifiers only with the forms they belong to.
  void CheckExpressionForm(const YAML::Node& node, const std::string& field,
                           const ExpressionKeys& keys) const {
    int forms = 0;
    for (const char* key : {"joint", "point", "marker", "control_point", "mean", "weights", "at",
                            "chord", "davis_hip"}) {
      forms += keys.Has(key) ? 1 : 0;
    }
    if (forms != 1) {
      Fail(node, field,
           "expected exactly one of joint, point, marker, control_point, mean, weights, at, "
           "chord, davis_hip");
    }
    if (!keys.Has("chord") && keys.Has("distance")) {
      Fail(node, field, "'distance' goes with 'chord'");
    }
    for (const char* key :
         {"pelvis", "leg_length", "inter_asis", "asis_trochanter", "marker_radius"}) {
      if (!keys.Has("davis_hip") && keys.Has(key)) {
        Fail(node, field, std::string("'") + key + "' goes with 'davis_hip'");
      }
    }
    const bool framed = keys.Has("frame") || keys.Has("offset");
    const bool point_form =
        keys.Has("joint") || keys.Has("point") || keys.Has("marker") || keys.Has("at");
    if (framed && !point_form) {
      Fail(node, field, "'frame'/'offset' go with joint, marker, point or at");
    }
  }

  MocapPointExpression Chord(const YAML::Node& node, const std::string& field,
                             const ExpressionKeys& keys, int depth) const {
    const YAML::Node& list = keys.At("chord");
    if (!list.IsSequence() || list.size() != 3) {
      Fail(list, field, "chord needs three points [A, B, C] (plane point, joint, marker)");
    }
    if (!keys.Has("distance")) Fail(node, field, "chord needs a 'distance'");
    MocapPointExpression e;
    e.kind = MocapPointExpression::Kind::kChord;
    for (const auto& item : list) e.operands.push_back(Expression(item, field, depth + 1));
    e.distance = Length(keys.At("distance"), field + " distance");
    return e;
  }

  MocapPointExpression DavisHip(const YAML::Node& node, const std::string& field,
                                const ExpressionKeys& keys, int depth) const {
    const std::string side = Scalar(keys.At("davis_hip"), field);
    if (side != "left" && side != "right") {
      Fail(keys.At("davis_hip"), field, "expected left or right");
    }
    MocapPointExpression e;
    e.kind = MocapPointExpression::Kind::kDavisHip;
    e.side = side == "left" ? Side::kLeft : Side::kRight;
    if (!keys.Has("pelvis") || !keys.At("pelvis").IsSequence() || keys.At("pelvis").size() != 4) {
      Fail(node, field, "davis_hip needs 'pelvis: [RASI, LASI, RPSI, LPSI]'");
    }
    for (const auto& item : keys.At("pelvis")) {
      e.operands.push_back(Expression(item, field, depth + 1));
    }
    if (!keys.Has("leg_length")) Fail(node, field, "davis_hip needs a 'leg_length'");
    e.distance = Length(keys.At("leg_length"), field + " leg_length");
    if (keys.Has("inter_asis")) e.inter_asis = Length(keys.At("inter_asis"), field + " inter_asis");
    if (keys.Has("asis_trochanter")) {
      e.asis_trochanter = Length(keys.At("asis_trochanter"), field + " asis_trochanter");
    }
    if (keys.Has("marker_radius")) {
      e.marker_radius = Length(keys.At("marker_radius"), field + " marker_radius");
    }
    return e;
  }

  MocapPointExpression Mean(const YAML::Node& list, const std::string& field, int depth) const {
    if (!list.IsSequence() || list.size() == 0) Fail(list, field, "mean needs a list of points");
    MocapPointExpression e;
    e.kind = MocapPointExpression::Kind::kWeighted;
    for (const auto& item : list) {
      e.operands.push_back(Expression(item, field, depth + 1));
      e.weights.push_back(1.0 / static_cast<double>(list.size()));
    }
    return e;
  }

  MocapPointExpression Weights(const YAML::Node& map, const std::string& field) const {
    if (!map.IsMap() || map.size() == 0) Fail(map, field, "weights needs {label: weight, ...}");
    MocapPointExpression e;
    e.kind = MocapPointExpression::Kind::kWeighted;
    for (const auto& item : map) {
      MocapPointExpression term;
      term.name = Scalar(item.first, field);
      e.operands.push_back(term);
      e.weights.push_back(Number(item.second, field + " weight of " + term.name));
    }
    return e;
  }

  MocapPointExpression ControlPoint(const YAML::Node& node, const std::string& field) const {
    MocapPointExpression e;
    e.kind = MocapPointExpression::Kind::kControlPoint;
    e.name = Scalar(node, field);
    if (!ControlPointNumber(e.name)) {
      Fail(node, field, "'" + e.name + "' is not a control point name");
    }
    return e;
  }

  // joint/point/marker/at, alone or moved by an offset: in a frame of three points, or (for a
  // BVH joint) in the joint's own frame.
  MocapPointExpression PointWithOffset(const YAML::Node& node, const std::string& field,
                                       const ExpressionKeys& keys, int depth) const {
    const std::string key = keys.Has("at")      ? "at"
                            : keys.Has("joint") ? "joint"
                            : keys.Has("point") ? "point"
                                                : "marker";
    const bool has_frame = keys.Has("frame");
    const bool has_offset = keys.Has("offset");
    MocapPointExpression base = key == "at" ? Expression(keys.At("at"), field, depth + 1)
                                            : LabelExpression(Scalar(keys.At(key), field));
    if (!has_frame && !has_offset) {
      if (key == "at") Fail(node, field, "'at' needs 'frame' and 'offset'");
      return base;
    }
    if (!has_offset) Fail(node, field, "'frame' needs an 'offset'");
    std::array<MocapLength, 3> offset_lengths;
    const Eigen::Vector3d offset = Offset(keys.At("offset"), field + " offset", offset_lengths);
    MocapPointExpression e;
    if (!has_frame) {
      if (key != "joint") {
        Fail(node, field,
             "an offset needs a 'frame' of three points (or use 'joint:' for a BVH joint's "
             "own frame)");
      }
      for (const auto& l : offset_lengths) {
        if (!l.terms.empty()) Fail(node, field, "a joint offset takes numbers only");
      }
      e.kind = MocapPointExpression::Kind::kOffsetInJoint;
      e.name = base.name;
      e.offset_m = offset;
      return e;
    }
    const YAML::Node& frame = keys.At("frame");
    if (!frame.IsSequence() || frame.size() != 3) {
      Fail(frame, field, "frame needs three points [P1, P2, P3]");
    }
    e.kind = MocapPointExpression::Kind::kOffsetInFrame;
    e.operands.push_back(base);
    for (const auto& item : frame) e.operands.push_back(Expression(item, field, depth + 1));
    e.offset_m = offset;
    e.offset_terms = offset_lengths;
    return e;
  }

 public:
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

  // synonyms: {LASI: [LFWT], LTIB: LSHN}: other names a marker set's labs write.
  void ParseSynonyms(const YAML::Node& node, MocapJointMap& map) const {
    for (const auto& [name, value] : Entries(node, "synonyms", {})) {
      std::vector<std::string> names;
      if (value.IsSequence()) {
        for (const auto& item : value) names.push_back(Scalar(item, "synonyms " + name));
      } else {
        names.push_back(Scalar(value, "synonyms " + name));
      }
      if (names.empty()) Fail(value, "synonyms " + name, "expected a name or a list of names");
      map.synonyms.emplace_back(name, std::move(names));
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
              "synonyms", "points", "description"});
    if (root["format"]) {
      map.format = Scalar(root["format"], "format");
      if (map.format != "bvh" && map.format != "trc" && map.format != "c3d") {
        Fail(root["format"], "format", "expected bvh, trc or c3d");
      }
    }
    if (const YAML::Node units = root["units"]) {
      if (units.IsScalar()) {
        const auto m = MetresPerLengthUnit(units.Scalar());
        if (!m)
          Fail(units, "units", "expected one of " + LengthUnitNames() + " or {metres_per_unit: S}");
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
    // The one `axes:` parser, either direction (io/yaml/axes_block.h).
    if (const YAML::Node axes = root["axes"]) map.scan_from_source = ParseAxesBlock(*this, axes);
    if (root["orientation"]) ParseOrientation(root["orientation"], map);
    if (root["parameters"]) ParseParameters(root["parameters"], map);
    if (root["synonyms"]) ParseSynonyms(root["synonyms"], map);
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
