#include "io/model/dh_model_file.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "body/body_model.h"
#include "io/atomic_file.h"
#include "io/text_reader.h"
#include "io/yaml/axes_block.h"
#include "io/yaml/option_yaml.h"
#include "io/yaml/yaml_reader.h"
#include "kinematics/calibration_settings_fields.h"

namespace mannequin {
namespace {

// Reads one YAML document and reports every problem with the file and 1-based line.
class ModelParser : public YamlReader {
 public:
  using YamlReader::YamlReader;

  DhModel Parse(const std::string& text) {
    const YAML::Node root = Load(text);
    if (!root.IsMap()) Fail(root, "", "expected a YAML map with 'dofs:' (a DH model, SPEC 5)");
    const auto keys = Keys(root, "model",
                           {"name", "convention", "axes", "dofs", "control_points", "calibration"});
    DhModel model;
    if (auto it = keys.find("name"); it != keys.end()) model.name = Scalar(it->second, "name");
    if (auto it = keys.find("convention"); it != keys.end()) {
      const std::string c = Scalar(it->second, "convention");
      if (c == "standard") {
        model.convention = DhConvention::kStandard;
      } else if (c == "modified") {
        model.convention = DhConvention::kModified;
      } else {
        Fail(it->second, "convention", "expected 'standard' or 'modified', got '" + c + "'");
      }
    }
    if (auto it = keys.find("axes"); it != keys.end()) {
      model.scan_from_model = ParseAxesBlock(*this, it->second);
    }
    const auto dofs = keys.find("dofs");
    if (dofs == keys.end()) Fail(root, "dofs", "missing 'dofs:' (the list of DH rows)");
    ParseDofs(dofs->second, model);
    if (auto it = keys.find("control_points"); it != keys.end()) {
      model.control_points_location = Where(it->second, "control_points");
      ParseControlPoints(it->second, model);
    } else {
      model.control_points_location = ErrorLocation{file(), 1, "control_points"};
    }
    if (auto it = keys.find("calibration"); it != keys.end()) {
      model.calibration = ParseCalibration(it->second, model);
    }
    try {
      model.Finalize();
    } catch (const Error& e) {
      throw Error(ErrorLocation{file(), 0, ""}, e.problem());
    }
    return model;
  }

 private:
  static bool ValidName(const std::string& s) {
    if (s.empty()) return false;
    for (char c : s) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) return false;
    }
    return true;
  }

  // `min: L, max: U` (or the older `limits: [L, U]`) of q: L < U and the neutral q = 0 inside,
  // so that the template's own posture is a valid start.
  template <typename KeyMap>
  std::optional<DofLimits> ParseLimits(const YAML::Node& entry, const KeyMap& keys,
                                       const std::string& field) {
    const auto min = keys.find("min"), max = keys.find("max"), pair = keys.find("limits");
    if (pair != keys.end() && (min != keys.end() || max != keys.end())) {
      Fail(pair->second, field + " limits",
           "give either limits: [min, max] or min:/max:, not both");
    }
    if ((min == keys.end()) != (max == keys.end())) {
      Fail(entry, field + (min == keys.end() ? " min" : " max"),
           "min and max go together (use a large value for a side without a limit)");
    }
    DofLimits limits;
    YAML::Node where;
    if (pair != keys.end()) {
      const YAML::Node& l = pair->second;
      if (!l.IsSequence() || l.size() != 2) Fail(l, field + " limits", "expected [min, max]");
      limits = {Number(l[0], field + " limits"), Number(l[1], field + " limits")};
      where = l;
    } else if (min != keys.end()) {
      limits = {Number(min->second, field + " min"), Number(max->second, field + " max")};
      where = min->second;
    } else {
      return std::nullopt;
    }
    if (!(limits.lower < limits.upper)) {
      Fail(where, field + " min", "lower limit is above upper limit (min must be < max)");
    }
    if (limits.lower > 0.0 || limits.upper < 0.0) {
      Fail(where, field + " min",
           "the limits exclude the neutral posture q = 0 (min <= 0 <= max is required)");
    }
    return limits;
  }

  // A DOF's parent as written (resolved once every DOF is known) and its line.
  struct Pending {
    bool has_parent = false;
    YAML::Node parent;
    int line = 0;
  };

  void ParseDofs(const YAML::Node& node, DhModel& model) {
    if (!node.IsSequence() || node.size() == 0) {
      Fail(node, "dofs", "expected a non-empty list of DOFs");
    }
    std::vector<Pending> pending;
    std::map<std::string, int> index;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const YAML::Node entry = node[i];
      const std::string where = "dof " + std::to_string(i + 1);
      const auto keys =
          Keys(entry, where,
               {"name", "parent", "type", "d", "a", "alpha", "theta", "limits", "min", "max"});
      auto require = [&](const char* key) -> const YAML::Node& {
        const auto it = keys.find(key);
        if (it == keys.end()) Fail(entry, where, "missing '" + std::string(key) + "'");
        return it->second;
      };
      DhDof dof;
      dof.name = Scalar(require("name"), where + " name");
      if (!ValidName(dof.name) || dof.name == "base") {
        Fail(require("name"), where + " name",
             "DOF names use letters, digits, '_' and '-' ('base' is reserved), got '" + dof.name +
                 "'");
      }
      const std::string field = "dof '" + dof.name + "'";
      if (const auto [it, fresh] = index.emplace(dof.name, static_cast<int>(i)); !fresh) {
        Fail(require("name"), field,
             "duplicate DOF name (first defined at line " +
                 std::to_string(pending[it->second].line) + ")");
      }
      const std::string type = Scalar(require("type"), field + " type");
      if (type == "revolute") {
        dof.type = DofType::kRevolute;
      } else if (type == "prismatic") {
        dof.type = DofType::kPrismatic;
      } else {
        Fail(require("type"), field + " type",
             "expected 'revolute' or 'prismatic', got '" + type + "'");
      }
      dof.d = Number(require("d"), field + " d");
      dof.a = Number(require("a"), field + " a");
      dof.alpha = Number(require("alpha"), field + " alpha");
      dof.theta = Number(require("theta"), field + " theta");
      dof.limits = ParseLimits(entry, keys, field);
      Pending p;
      p.line = entry.Mark().line + 1;
      if (auto it = keys.find("parent"); it != keys.end()) {
        p.has_parent = true;
        p.parent = it->second;
      }
      pending.push_back(p);
      model.dofs.push_back(std::move(dof));
    }
    ResolveParents(pending, index, model);
    CheckParentCycles(pending, model);
  }

  // Parents may name a DOF later in the file; columns keep the file order.
  void ResolveParents(const std::vector<Pending>& pending, const std::map<std::string, int>& index,
                      DhModel& model) const {
    for (std::size_t i = 0; i < pending.size(); ++i) {
      DhDof& dof = model.dofs[i];
      if (!pending[i].has_parent) {
        dof.parent = static_cast<int>(i) - 1;  // previous DOF, or base for the first
        continue;
      }
      const std::string field = "dof '" + dof.name + "' parent";
      const std::string parent = Scalar(pending[i].parent, field);
      if (parent == "base") {
        dof.parent = -1;
        continue;
      }
      const auto it = index.find(parent);
      if (it == index.end()) {
        Fail(pending[i].parent, field, "unknown parent DOF '" + parent + "'");
      }
      if (it->second == static_cast<int>(i))
        Fail(pending[i].parent, field, "a DOF cannot be its own parent");
      dof.parent = it->second;
    }
  }

  // A chain of parents longer than the DOF count revisits a DOF: a cycle.
  void CheckParentCycles(const std::vector<Pending>& pending, const DhModel& model) const {
    const int n = static_cast<int>(model.dofs.size());
    for (int i = 0; i < n; ++i) {
      int steps = 0;
      for (int j = model.dofs[i].parent; j != -1; j = model.dofs[j].parent) {
        if (++steps > n) {
          throw Error(
              ErrorLocation{file(), pending[i].line, "dof '" + model.dofs[i].name + "' parent"},
              "parent cycle: following parents from this DOF never reaches 'base'");
        }
      }
    }
  }

  void ParseControlPoints(const YAML::Node& node, DhModel& model) const {
    if (node.IsNull()) return;
    if (!node.IsMap()) Fail(node, "control_points", "expected a map name: {dof, offset}");
    std::set<std::string> seen;
    for (auto it = node.begin(); it != node.end(); ++it) {
      const std::string name = Scalar(it->first, "control_points");
      const std::string field = "control point '" + name + "'";
      if (!ControlPointNumber(name)) {
        Fail(it->first, field,
             "not a control point name of SPEC 3 (e.g. right_wrist, pelvis, left_lower_leg)");
      }
      if (!seen.insert(name).second) Fail(it->first, field, "duplicate control point");
      const auto keys = Keys(it->second, field, {"dof", "offset"});
      const auto dof = keys.find("dof");
      if (dof == keys.end()) Fail(it->second, field, "missing 'dof'");
      const std::string dof_name = Scalar(dof->second, field + " dof");
      DhControlPoint point;
      point.name = name;
      point.dof = model.DofIndex(dof_name);
      if (point.dof < 0) Fail(dof->second, field + " dof", "unknown DOF '" + dof_name + "'");
      if (auto o = keys.find("offset"); o != keys.end()) {
        point.offset_in_dof = Vector3(o->second, field + " offset");
      }
      model.control_points.push_back(point);
    }
  }

  DhLengthRef LengthRef(const YAML::Node& node, const DhModel& model,
                        const std::string& field) const {
    const std::string s = Scalar(node, field);
    const auto dot = s.rfind('.');
    if (dot == std::string::npos || dot + 2 != s.size() || (s.back() != 'd' && s.back() != 'a')) {
      Fail(node, field, "expected '<dof>.d' or '<dof>.a', got '" + s + "'");
    }
    DhLengthRef ref;
    ref.dof = model.DofIndex(s.substr(0, dot));
    ref.parameter = s.back();
    if (ref.dof < 0) Fail(node, field, "unknown DOF '" + s.substr(0, dot) + "'");
    return ref;
  }

  double PositiveNumber(const YAML::Node& node, const std::string& field) const {
    const double v = Number(node, field);
    if (!(v > 0)) Fail(node, field, "expected a positive number");
    return v;
  }

  // The list `node` (`field`: "expected a list" otherwise), each item read by
  // read(item, items so far).
  template <typename Item, typename ReadItem>
  std::vector<Item> ListOf(const YAML::Node& node, const std::string& field,
                           const ReadItem& read) const {
    if (!node.IsSequence()) Fail(node, field, "expected a list");
    std::vector<Item> items;
    for (const auto& item : node) items.push_back(read(item, items));
    return items;
  }

  // calibration.free: each `<dof>.d` or `<dof>.a` once.
  DhLengthRef FreeLength(const YAML::Node& item, const DhModel& model,
                         const std::vector<DhLengthRef>& listed) const {
    const DhLengthRef ref = LengthRef(item, model, "calibration free");
    if (std::find(listed.begin(), listed.end(), ref) != listed.end()) {
      Fail(item, "calibration free", "listed twice");
    }
    return ref;
  }

  // calibration.ratio_priors item: {lengths, ratios, weight}, lengths and ratios of one size.
  DhRatioPrior RatioPrior(const YAML::Node& item, const DhModel& model) const {
    const std::string field = "calibration ratio_priors";
    const auto k = Keys(item, field, {"lengths", "ratios", "weight"});
    DhRatioPrior prior;
    const auto lengths = k.find("lengths");
    const auto ratios = k.find("ratios");
    if (lengths == k.end() || ratios == k.end()) Fail(item, field, "needs 'lengths' and 'ratios'");
    if (!lengths->second.IsSequence() || !ratios->second.IsSequence() ||
        lengths->second.size() != ratios->second.size() || lengths->second.size() < 2) {
      Fail(item, field, "'lengths' and 'ratios' must be lists of the same size (at least 2)");
    }
    for (const auto& l : lengths->second) prior.lengths.push_back(LengthRef(l, model, field));
    for (const auto& r : ratios->second) prior.ratios.push_back(PositiveNumber(r, field));
    if (auto w = k.find("weight"); w != k.end()) {
      prior.weight = PositiveNumber(w->second, field + " weight");
    }
    return prior;
  }

  // calibration.symmetry item: [right DOF, left DOF].
  DhSymmetryPair SymmetryPair(const YAML::Node& item, const DhModel& model) const {
    const std::string field = "calibration symmetry";
    if (!item.IsSequence() || item.size() != 2) Fail(item, field, "expected [right, left]");
    DhSymmetryPair pair{model.DofIndex(Scalar(item[0], field)),
                        model.DofIndex(Scalar(item[1], field))};
    if (pair.right_dof < 0) Fail(item[0], field, "unknown DOF '" + item[0].Scalar() + "'");
    if (pair.left_dof < 0) Fail(item[1], field, "unknown DOF '" + item[1].Scalar() + "'");
    return pair;
  }

  // The keys are the registration's (kinematics/calibration_settings_fields.h): the numbers
  // read and checked from it, the three lists here.
  DhCalibrationSettings ParseCalibration(const YAML::Node& node, const DhModel& model) const {
    DhCalibrationSettings out;
    ReadOptionKeys(
        *this, node, "calibration", CalibrationSettingFields(), out,
        [&](const std::string& key, const YAML::Node& value) {
          if (key == "free") {
            out.free = ListOf<DhLengthRef>(
                value, "calibration free",
                [&](auto& item, auto& listed) { return FreeLength(item, model, listed); });
          } else if (key == "ratio_priors") {
            out.ratio_priors =
                ListOf<DhRatioPrior>(value, "calibration ratio_priors",
                                     [&](auto& item, auto&) { return RatioPrior(item, model); });
          } else if (key == "symmetry") {
            out.symmetry = ListOf<DhSymmetryPair>(
                value, "calibration symmetry",
                [&](auto& item, auto&) { return SymmetryPair(item, model); });
          }
        },
        "calibration ");
    return out;
  }
};

std::string Num(double v) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
  (void)ec;
  return std::string(buffer, end);
}

// A YAML double-quoted string.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 32) out += c;
  }
  return out + "\"";
}

// The registered numbers of a calibration: section (symmetry_weight, stature when set,
// stature_weight), one "  key: value" line each, in registration order.
std::string CalibrationNumbersText(DhCalibrationSettings settings) {
  std::string out;
  for (const auto& field : CalibrationSettingFields().fields()) {
    if (field.kind == OptionKind::kStructured) continue;
    std::optional<double> value;
    if (field.optional_number) {
      value = field.optional_number(settings);
    } else {
      value = field.number(settings);
    }
    if (value) out += "  " + field.name + ": " + Num(*value) + "\n";
  }
  return out;
}

std::string LengthName(const DhModel& model, const DhLengthRef& ref) {
  return model.dofs.at(ref.dof).name + "." + ref.parameter;
}

}  // namespace

DhModel ParseDhModel(const std::string& name, const std::string& text) {
  return ModelParser(name).Parse(text);
}

DhModel ReadDhModelFile(const std::string& path) { return ParseDhModel(path, ReadTextFile(path)); }

std::string FormatDhModel(const DhModel& model) {
  std::string out = "# DH model (SPEC 5), written by mannequin\n";
  if (!model.name.empty()) out += "name: " + Quoted(model.name) + "\n";
  out += std::string("convention: ") +
         (model.convention == DhConvention::kStandard ? "standard" : "modified") + "\n";
  out += "axes: " + AxesBlockText(model.scan_from_model) + "\n";
  out += "dofs:\n";
  for (int i = 0; i < model.DofCount(); ++i) {
    const DhDof& dof = model.dofs[i];
    out += "  - {name: " + dof.name;
    if (dof.parent != i - 1) {
      out += ", parent: " + (dof.parent < 0 ? std::string("base") : model.dofs[dof.parent].name);
    }
    out += std::string(", type: ") + (dof.type == DofType::kRevolute ? "revolute" : "prismatic");
    out += ", d: " + Num(dof.d) + ", a: " + Num(dof.a) + ", alpha: " + Num(dof.alpha) +
           ", theta: " + Num(dof.theta);
    if (dof.limits) {
      out += ", min: " + Num(dof.limits->lower) + ", max: " + Num(dof.limits->upper);
    }
    out += "}\n";
  }
  if (!model.control_points.empty()) {
    out += "control_points:\n";
    for (const auto& p : model.control_points) {
      out += "  " + p.name + ": {dof: " + model.dofs.at(p.dof).name + ", offset: [" +
             Num(p.offset_in_dof.x()) + ", " + Num(p.offset_in_dof.y()) + ", " +
             Num(p.offset_in_dof.z()) + "]}\n";
    }
  }
  if (model.calibration) {
    const DhCalibrationSettings& c = *model.calibration;
    out += "calibration:\n";
    if (!c.free.empty()) {
      out += "  free: [";
      for (std::size_t i = 0; i < c.free.size(); ++i) {
        out += (i ? ", " : "") + LengthName(model, c.free[i]);
      }
      out += "]\n";
    }
    if (!c.ratio_priors.empty()) {
      out += "  ratio_priors:\n";
      for (const auto& prior : c.ratio_priors) {
        out += "    - {lengths: [";
        for (std::size_t i = 0; i < prior.lengths.size(); ++i) {
          out += (i ? ", " : "") + LengthName(model, prior.lengths[i]);
        }
        out += "], ratios: [";
        for (std::size_t i = 0; i < prior.ratios.size(); ++i) {
          out += (i ? ", " : "") + Num(prior.ratios[i]);
        }
        out += "], weight: " + Num(prior.weight) + "}\n";
      }
    }
    if (!c.symmetry.empty()) {
      out += "  symmetry:\n";
      for (const auto& pair : c.symmetry) {
        out += "    - [" + model.dofs.at(pair.right_dof).name + ", " +
               model.dofs.at(pair.left_dof).name + "]\n";
      }
    }
    out += CalibrationNumbersText(c);
  }
  return out;
}

void WriteDhModelFile(const std::string& path, const DhModel& model) {
  WriteStringAtomically(path, FormatDhModel(model));
}

}  // namespace mannequin
