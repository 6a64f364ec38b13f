#include "retarget/mocap_control_points.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include "core/angle_units.h"
#include "core/error.h"

namespace mannequin {

MocapOrientationSpec::MocapOrientationSpec() {
  using Kind = MocapPointExpression::Kind;
  auto cp = [](const char* name) {
    MocapPointExpression e;
    e.kind = Kind::kControlPoint;
    e.name = name;
    return e;
  };
  MocapPointExpression ankles;
  ankles.kind = Kind::kWeighted;
  ankles.operands = {cp("left_ankle"), cp("right_ankle")};
  ankles.weights = {0.5, 0.5};
  up = {ankles, cp("neck")};
  left = {cp("right_hip"), cp("left_hip")};
}

namespace {

// Control point index (0-based) -> name; -1 is the map's orientation, -2 - k computed point k.
std::string PointName(int index) { return std::string(ControlPointName(index + 1)); }

// A short description of an expression for messages: its labels and control points.
std::string Describe(const MocapPointExpression& e) {
  using Kind = MocapPointExpression::Kind;
  switch (e.kind) {
    case Kind::kLabel:
    case Kind::kControlPoint:
    case Kind::kOffsetInJoint:
      return e.name;
    case Kind::kWeighted: {
      std::string text = e.weights.size() > 1 && e.weights[0] == e.weights[1] ? "mean(" : "sum(";
      for (std::size_t i = 0; i < e.operands.size(); ++i) {
        text += (i ? ", " : "") + Describe(e.operands[i]);
      }
      return text + ")";
    }
    case Kind::kOffsetInFrame:
      return "offset from " + Describe(e.operands[0]);
    case Kind::kChord:
      return "chord(" + Describe(e.operands[0]) + ", " + Describe(e.operands[1]) + ", " +
             Describe(e.operands[2]) + ")";
    case Kind::kDavisHip:
      return std::string(SideWord(e.side)) + " Davis hip";
  }
  return "?";
}

void CollectParameters(const MocapLength& length, std::vector<std::string>& out) {
  for (const auto& term : length.terms) out.push_back(term.second);
}

void CheckExpression(const MocapPointExpression& e, const std::string& where, int depth,
                     std::vector<std::string>& parameters) {
  using Kind = MocapPointExpression::Kind;
  if (depth > 32) throw Error(ErrorLocation{"", 0, where}, "expression nested too deeply");
  auto operands = [&](std::size_t n, const char* what) {
    if (e.operands.size() != n) throw Error(ErrorLocation{"", 0, where}, what);
  };
  switch (e.kind) {
    case Kind::kLabel:
    case Kind::kOffsetInJoint:
      if (e.name.empty()) throw Error(ErrorLocation{"", 0, where}, "empty label name");
      break;
    case Kind::kControlPoint:
      if (!ControlPointNumber(e.name)) {
        throw Error(ErrorLocation{"", 0, where}, "'" + e.name + "' is not a control point name");
      }
      break;
    case Kind::kWeighted: {
      if (e.operands.empty() || e.operands.size() != e.weights.size()) {
        throw Error(ErrorLocation{"", 0, where}, "a weighted combination needs terms");
      }
      double sum = 0.0;
      for (double w : e.weights) {
        if (!std::isfinite(w)) throw Error(ErrorLocation{"", 0, where}, "weight is not finite");
        sum += w;
      }
      // Affine combination: weights summing to 1 keep the point independent of the origin.
      if (std::abs(sum - 1.0) > 1e-6) {
        throw Error(ErrorLocation{"", 0, where},
                    "weights must sum to 1 (they sum to " + std::to_string(sum) + ")");
      }
      break;
    }
    case Kind::kOffsetInFrame:
      operands(4, "an offset needs a point and three frame points");
      for (const MocapLength& l : e.offset_terms) CollectParameters(l, parameters);
      break;
    case Kind::kChord:
      operands(3, "a chord needs three points [A, B, C]");
      if (!e.distance.IsSet()) throw Error(ErrorLocation{"", 0, where}, "a chord needs a distance");
      CollectParameters(e.distance, parameters);
      break;
    case Kind::kDavisHip:
      operands(4, "a Davis hip needs the pelvis markers [RASI, LASI, RPSI, LPSI]");
      if (!e.distance.IsSet()) {
        throw Error(ErrorLocation{"", 0, where}, "a Davis hip needs a leg_length");
      }
      for (const MocapLength* l :
           {&e.distance, &e.inter_asis, &e.asis_trochanter, &e.marker_radius}) {
        CollectParameters(*l, parameters);
      }
      break;
  }
  if (!e.offset_m.allFinite()) throw Error(ErrorLocation{"", 0, where}, "offset is not finite");
  for (const MocapLength* l : {&e.distance, &e.inter_asis, &e.asis_trochanter, &e.marker_radius}) {
    if (!std::isfinite(l->constant_m))
      throw Error(ErrorLocation{"", 0, where}, "length is not finite");
    for (const auto& term : l->terms) {
      if (!std::isfinite(term.first))
        throw Error(ErrorLocation{"", 0, where}, "factor is not finite");
    }
  }
  for (const auto& op : e.operands) CheckExpression(op, where, depth + 1, parameters);
}

// References of an expression to control points (0..23) and computed points (24 + k).
void CollectRefs(const MocapPointExpression& e, const MocapJointMap& map, std::vector<int>& out) {
  if (e.kind == MocapPointExpression::Kind::kControlPoint) {
    if (auto n = ControlPointNumber(e.name)) out.push_back(*n - 1);
  }
  if (e.kind == MocapPointExpression::Kind::kLabel) {
    for (std::size_t k = 0; k < map.computed.size(); ++k) {
      if (map.computed[k].first == e.name) out.push_back(kControlPointCount + static_cast<int>(k));
    }
  }
  for (const auto& op : e.operands) CollectRefs(op, map, out);
}

// Label names of an expression (recording labels, not the map's computed points).
void CollectLabelNames(const MocapPointExpression& e, const MocapJointMap& map,
                       std::vector<std::string>& out) {
  using Kind = MocapPointExpression::Kind;
  if (e.kind == Kind::kLabel || e.kind == Kind::kOffsetInJoint) {
    bool computed = false;
    for (const auto& entry : map.computed) computed = computed || entry.first == e.name;
    if (!computed || e.kind == Kind::kOffsetInJoint) out.push_back(e.name);
  }
  for (const auto& op : e.operands) CollectLabelNames(op, map, out);
}

// The label as matching compares it: no namespace or subject prefix ("Subject:", "a|b|"),
// lower case; with `drop_number` also no number suffix ("Hips_01", "Spine.002").
std::string LabelKey(std::string_view label, bool drop_number) {
  const std::size_t cut = label.find_last_of(":|");
  if (cut != std::string_view::npos) label.remove_prefix(cut + 1);
  if (drop_number) {
    std::size_t end = label.size();
    while (end > 0 && std::isdigit(static_cast<unsigned char>(label[end - 1]))) --end;
    if (end < label.size() && end > 0 && (label[end - 1] == '_' || label[end - 1] == '.')) {
      label = label.substr(0, end - 1);
    }
  }
  std::string key;
  for (char c : label) key += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return key;
}

std::string LowerCase(std::string_view text) {
  std::string lower;
  for (char c : text) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return lower;
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

const char* LabelRuleName(LabelRule rule) {
  switch (rule) {
    case LabelRule::kExact:
      return "exact";
    case LabelRule::kCase:
      return "case-insensitive";
    case LabelRule::kPrefix:
      return "prefix/namespace ignored";
    case LabelRule::kPrefixAndNumber:
      return "prefix/namespace and number suffix ignored";
    case LabelRule::kSynonym:
      return "the map's synonym";
  }
  return "?";
}

std::optional<LabelMatch> MatchLabel(const MocapRecording& recording, std::string_view name) {
  const std::array<LabelRule, 4> rules = {LabelRule::kExact, LabelRule::kCase, LabelRule::kPrefix,
                                          LabelRule::kPrefixAndNumber};
  for (LabelRule rule : rules) {
    auto key = [&](std::string_view label) -> std::string {
      switch (rule) {
        case LabelRule::kExact:
          return std::string(label);
        case LabelRule::kCase:
          return LowerCase(label);
        case LabelRule::kPrefix:
          return LabelKey(label, false);
        case LabelRule::kPrefixAndNumber:
        case LabelRule::kSynonym:
          return LabelKey(label, true);
      }
      return std::string(label);
    };
    const std::string wanted = key(name);
    int found = -1, count = 0;
    for (int i = 0; i < recording.LabelCount(); ++i) {
      if (key(recording.labels[i]) == wanted) {
        if (count++ == 0) found = i;
      }
    }
    if (count == 1) return LabelMatch{found, rule};
    if (count > 1 && rule == LabelRule::kExact) return LabelMatch{found, rule};
    if (count > 1) return std::nullopt;  // ambiguous: a looser rule would only be more so
  }
  return std::nullopt;
}

std::optional<LabelMatch> MatchLabel(const MocapRecording& recording, const MocapJointMap& map,
                                     std::string_view name) {
  if (auto match = MatchLabel(recording, name)) return match;
  for (const auto& [label, others] : map.synonyms) {
    if (label != name) continue;
    for (const std::string& other : others) {
      if (auto match = MatchLabel(recording, other))
        return LabelMatch{match->index, LabelRule::kSynonym};
    }
  }
  return std::nullopt;
}

std::vector<std::string> NearestLabels(const MocapRecording& recording, std::string_view name,
                                       int count) {
  const std::string wanted = LabelKey(name, true);
  // Ranked by edit distance, a label holding the whole name first among equals.
  std::vector<std::pair<std::size_t, int>> ranked;
  for (int i = 0; i < recording.LabelCount(); ++i) {
    const std::string key = LabelKey(recording.labels[i], true);
    const bool holds = !wanted.empty() && key.find(wanted) != std::string::npos;
    ranked.emplace_back(2 * EditDistance(wanted, key) - (holds ? 1 : 0), i);
  }
  std::stable_sort(ranked.begin(), ranked.end());
  std::vector<std::string> out;
  // Only labels a few edits away (about a third of the name) are offered.
  const std::size_t limit = 2 * std::max<std::size_t>(2, wanted.size() / 3 + 1);
  for (const auto& [score, i] : ranked) {
    if (static_cast<int>(out.size()) >= count || score > limit) break;
    out.push_back(recording.labels[i]);
  }
  return out;
}

std::vector<std::string> MissingLabels(const MocapJointMap& map, const MocapRecording& recording) {
  std::vector<std::string> out, seen;
  auto check = [&](const MocapPointExpression& e, const std::string& where) {
    std::vector<std::string> names;
    CollectLabelNames(e, map, names);
    for (const std::string& name : names) {
      if (MatchLabel(recording, map, name) ||
          std::find(seen.begin(), seen.end(), name) != seen.end()) {
        continue;
      }
      seen.push_back(name);
      std::string line = where + " <- " + name;
      const std::vector<std::string> near = NearestLabels(recording, name);
      if (!near.empty()) {
        line += " (did you mean ";
        for (std::size_t k = 0; k < near.size(); ++k) line += (k ? ", " : "") + near[k];
        line += "?)";
      }
      out.push_back(line);
    }
  };
  for (int i = 0; i < kControlPointCount; ++i) check(map.points[i], PointName(i));
  for (const auto& [name, expression] : map.computed) check(expression, name);
  check(map.orientation.up.from, "orientation");
  check(map.orientation.up.to, "orientation");
  check(map.orientation.left.from, "orientation");
  check(map.orientation.left.to, "orientation");
  return out;
}

namespace {

// Expression with label names resolved to indices and lengths to source units.
struct Compiled {
  MocapPointExpression::Kind kind;
  int index = -1;         // label index, control point index (0-based) or computed index
  bool computed = false;  // kLabel: index is a computed point of the map
  std::vector<Compiled> operands;
  std::vector<double> weights;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // source units
  Side side = Side::kLeft;
  // Source units; NaN = unset (measured / regressed).
  double distance = 0.0, inter_asis = 0.0, asis_trochanter = 0.0, marker_radius = 0.0;
};

// One Error listing every label the map reads that the recording lacks.
[[noreturn]] void ThrowMissing(const MocapRecording& recording, const MocapJointMap& map) {
  const std::vector<std::string> missing = MissingLabels(map, recording);
  std::string list;
  for (const std::string& line : missing) list += "\n  " + line;
  throw Error(ErrorLocation{recording.source.empty() ? map.name : recording.source, 0, "labels"},
              std::to_string(missing.size()) + " label(s) the map " + map.name +
                  " reads are not in the file (" + std::to_string(recording.LabelCount()) +
                  " labels; see `mannequin inspect`):" + list);
}

struct Compiler {
  const MocapRecording& recording;
  const MocapJointMap& map;
  double metres_per_unit;
  std::vector<int>* labels;  // collects the label indices read, when not null

  // Metres of a length from the map's parameters and the recording's subject measurements.
  double Metres(const MocapLength& length, const std::string& point) const {
    double m = length.constant_m;
    for (const auto& [factor, name] : length.terms) m += factor * Parameter(name, point);
    return m;
  }

  // Metres, or NaN when neither the file nor the map gives a value.
  double Parameter(const std::string& name, const std::string& point) const {
    for (const auto& [key, parameter] : map.parameters) {
      if (key != name) continue;
      for (const std::string& file_name : parameter.file_names) {
        std::string upper;
        for (char c : file_name) {
          upper += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
        }
        const auto it = recording.subject_parameters.find(upper);
        if (it != recording.subject_parameters.end() && it->second > 0.0) {
          const double file_metres =
              recording.metres_per_unit > 0.0 ? recording.metres_per_unit : metres_per_unit;
          return it->second * file_metres;
        }
      }
      return parameter.default_m.value_or(std::numeric_limits<double>::quiet_NaN());
    }
    throw Error(ErrorLocation{map.name, 0, "control point " + point},
                "parameter '" + name + "' is not declared under 'parameters'");
  }

  // Source units; NaN when `optional` and the length or one of its parameters is unset.
  double SourceUnits(const MocapLength& length, const std::string& point, bool optional) const {
    if (optional && !length.IsSet()) return std::numeric_limits<double>::quiet_NaN();
    const double m = Metres(length, point);
    if (std::isnan(m) && !optional) {
      std::string names;
      for (const auto& term : length.terms) {
        if (std::isnan(Parameter(term.second, point)))
          names += (names.empty() ? "" : ", ") + term.second;
      }
      throw Error(ErrorLocation{map.name, 0, "control point " + point},
                  "parameter " + names + " is not in " +
                      (recording.source.empty() ? std::string("the recording") : recording.source) +
                      "'s subject parameters and the map gives no default");
    }
    return m / metres_per_unit;
  }

  Compiled Compile(const MocapPointExpression& e, const std::string& point) const {
    using Kind = MocapPointExpression::Kind;
    Compiled c;
    c.kind = e.kind;
    c.weights = e.weights;
    c.side = e.side;
    c.offset = e.offset_m / metres_per_unit;
    for (int i = 0; i < 3; ++i) {
      if (!e.offset_terms[i].terms.empty()) {
        c.offset[i] += SourceUnits(e.offset_terms[i], point, false);
      }
    }
    if (e.kind == Kind::kLabel) {
      for (std::size_t k = 0; k < map.computed.size(); ++k) {
        if (map.computed[k].first == e.name) {
          c.computed = true;
          c.index = static_cast<int>(k);
          return c;
        }
      }
    }
    if (e.kind == Kind::kLabel || e.kind == Kind::kOffsetInJoint) {
      const auto match = MatchLabel(recording, map, e.name);
      if (!match) ThrowMissing(recording, map);
      const std::optional<int> index = match->index;
      if (e.kind == Kind::kOffsetInJoint && !recording.HasOrientations()) {
        throw Error(ErrorLocation{"", 0, "control point " + point},
                    "a joint offset needs joint orientations, which only BVH provides");
      }
      c.index = *index;
      if (labels) labels->push_back(*index);
    } else if (e.kind == Kind::kControlPoint) {
      c.index = *ControlPointNumber(e.name) - 1;
    } else if (e.kind == Kind::kChord) {
      c.distance = SourceUnits(e.distance, point, false);
    } else if (e.kind == Kind::kDavisHip) {
      c.distance = SourceUnits(e.distance, point, false);
      c.inter_asis = SourceUnits(e.inter_asis, point, true);
      c.asis_trochanter = SourceUnits(e.asis_trochanter, point, true);
      c.marker_radius = SourceUnits(e.marker_radius, point, false);
    }
    for (const auto& op : e.operands) c.operands.push_back(Compile(op, point));
    return c;
  }
};

struct CompiledMap {
  std::vector<Compiled> points;    // 24 control points
  std::vector<Compiled> computed;  // the map's computed points
};

CompiledMap CompileMap(const MocapRecording& recording, const MocapJointMap& map,
                       double metres_per_unit, std::vector<int>* labels) {
  const Compiler compiler{recording, map, metres_per_unit, labels};
  CompiledMap out;
  for (int i = 0; i < kControlPointCount; ++i) {
    out.points.push_back(compiler.Compile(map.points[i], PointName(i)));
  }
  for (const auto& [name, expression] : map.computed) {
    out.computed.push_back(compiler.Compile(expression, name));
  }
  return out;
}

// Davis, Ounpuu, Tyburski & Gage (1991), "A gait analysis data collection and reduction
// technique", Hum. Mov. Sci. 10:575-587, as Plug-in Gait computes it (Vicon Plug-in Gait
// reference; pyCGM's hipJointCenter). Pelvis frame: origin O = mid-ASIS, y = unit(LASI - RASI)
// (left), x = unit(O - mid-PSIS) made orthogonal to y (forward), z = x x y (up). In mm, with
// L the leg length, AT the ASIS-trochanter distance (default 0.1288 L - 48.56), r the marker
// radius, aa half the inter-ASIS distance, theta = 0.5 rad, beta = 0.314 rad:
//   C = 0.115 L - 15.3
//   X = C cos(theta) sin(beta) - (AT + r) cos(beta)
//   Y = side (aa - C sin(theta))        (side: LateralSign, +1 left, -1 right)
//   Z = -C cos(theta) cos(beta) - (AT + r) sin(beta)
// hip = O + X x + Y y + Z z.
Eigen::Vector3d DavisHip(const std::array<Eigen::Vector3d, 4>& pelvis, const Compiled& c,
                         double metres_per_unit) {
  const Eigen::Vector3d& rasi = pelvis[0];
  const Eigen::Vector3d& lasi = pelvis[1];
  const Eigen::Vector3d origin = 0.5 * (rasi + lasi);
  const Eigen::Vector3d sacrum = 0.5 * (pelvis[2] + pelvis[3]);
  const Eigen::Vector3d y = (lasi - rasi).normalized();
  const Eigen::Vector3d forward = origin - sacrum;
  const Eigen::Vector3d x = (forward - forward.dot(y) * y).normalized();
  const Eigen::Vector3d z = x.cross(y);
  const double mm = 0.001 / metres_per_unit;  // one millimetre in source units
  const double leg = c.distance / mm;
  const double inter_asis = std::isnan(c.inter_asis) ? (lasi - rasi).norm() : c.inter_asis;
  const double at = std::isnan(c.asis_trochanter) ? 0.1288 * leg - 48.56 : c.asis_trochanter / mm;
  const double r = c.marker_radius / mm;
  const double theta = 0.500000178813934, beta = 0.314000427722931;
  const double big_c = 0.115 * leg - 15.3;
  const double hx = big_c * std::cos(theta) * std::sin(beta) - (at + r) * std::cos(beta);
  const double hy = LateralSign(c.side) * (0.5 * inter_asis / mm - big_c * std::sin(theta));
  const double hz = -big_c * std::cos(theta) * std::cos(beta) - (at + r) * std::sin(beta);
  return origin + mm * (hx * x + hy * y + hz * z);
}

struct FrameEvaluator {
  const MocapRecording& recording;
  const CompiledMap& map;
  double metres_per_unit;
  int frame = 0;
  std::array<int, kControlPointCount> state{};  // 0 not yet, 2 done
  std::array<std::optional<Eigen::Vector3d>, kControlPointCount> values;
  std::vector<int> computed_state;
  std::vector<std::optional<Eigen::Vector3d>> computed_values;
  std::vector<std::string> computed_names;

  void Reset(int f) {
    frame = f;
    state.fill(0);
    computed_state.assign(map.computed.size(), 0);
    computed_values.resize(map.computed.size());
  }

  std::optional<Eigen::Vector3d> Point(int index) {
    if (state[index] == 0) {
      values[index] = Eval(map.points[index], PointName(index));
      state[index] = 2;
    }
    return values[index];
  }

  std::optional<Eigen::Vector3d> Computed(int index) {
    if (computed_state[index] == 0) {
      computed_values[index] = Eval(map.computed[index], computed_names[index]);
      computed_state[index] = 2;
    }
    return computed_values[index];
  }

  template <std::size_t N>
  bool Operands(const Compiled& c, const std::string& point, std::array<Eigen::Vector3d, N>& p) {
    for (std::size_t i = 0; i < N; ++i) {
      const auto q = Eval(c.operands[i], point);
      if (!q) return false;
      p[i] = *q;
    }
    return true;
  }

  std::optional<Eigen::Vector3d> Eval(const Compiled& c, const std::string& point) {
    using Kind = MocapPointExpression::Kind;
    const double tiny = 1e-6 / metres_per_unit;  // 1 micrometre: points coincide
    switch (c.kind) {
      case Kind::kLabel:
        if (c.computed) return Computed(c.index);
        if (recording.IsMissing(frame, c.index)) return std::nullopt;
        return recording.At(frame, c.index);
      case Kind::kControlPoint:
        return Point(c.index);
      case Kind::kOffsetInJoint: {
        if (recording.IsMissing(frame, c.index)) return std::nullopt;
        const auto& world_from_joint = recording.orientations[recording.Index(frame, c.index)];
        return Eigen::Vector3d(recording.At(frame, c.index) + world_from_joint * c.offset);
      }
      case Kind::kWeighted: {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < c.operands.size(); ++i) {
          const auto p = Eval(c.operands[i], point);
          if (!p) return std::nullopt;
          sum += c.weights[i] * *p;
        }
        return sum;
      }
      case Kind::kOffsetInFrame: {
        std::array<Eigen::Vector3d, 4> p;
        if (!Operands(c, point, p)) return std::nullopt;
        // SPEC 6.2 frame: e1 along P1->P2, e2 towards P3 orthogonal to e1, e3 = e1 x e2.
        const Eigen::Vector3d d12 = p[2] - p[1];
        const Eigen::Vector3d d13 = p[3] - p[1];
        if (d12.norm() < tiny) Degenerate(point, "its first two frame points coincide");
        const Eigen::Vector3d e1 = d12.normalized();
        const Eigen::Vector3d perpendicular = d13 - d13.dot(e1) * e1;
        if (perpendicular.norm() < tiny) Degenerate(point, "its three frame points are collinear");
        const Eigen::Vector3d e2 = perpendicular.normalized();
        const Eigen::Vector3d e3 = e1.cross(e2);
        return Eigen::Vector3d(p[0] + c.offset.x() * e1 + c.offset.y() * e2 + c.offset.z() * e3);
      }
      case Kind::kChord: {
        // Plug-in Gait's chord function (pyCGM findJointC): the joint centre J lies in the
        // plane of A, B, C, at `distance` from C, with the angle B-J-C a right angle (J on the
        // circle of diameter BC): J = M + |BC|/2 (cos 2t u + sin 2t (n x u)), M the midpoint
        // of BC, u = unit(B - C), n = unit((A - C) x (B - C)), cos t = distance / |BC|.
        std::array<Eigen::Vector3d, 3> p;
        if (!Operands(c, point, p)) return std::nullopt;
        const Eigen::Vector3d bc = p[1] - p[2];
        const Eigen::Vector3d normal = (p[0] - p[2]).cross(bc);
        if (bc.norm() < tiny || normal.norm() < tiny * bc.norm()) {
          Degenerate(point, "its three chord points are collinear or coincide");
        }
        if (std::abs(c.distance) >= bc.norm()) {
          Degenerate(point, "the chord distance is longer than the joint-to-marker distance");
        }
        const Eigen::Vector3d u = bc.normalized();
        const Eigen::Vector3d w = normal.normalized().cross(u);
        const double t = std::acos(c.distance / bc.norm());
        return Eigen::Vector3d(0.5 * (p[1] + p[2]) +
                               0.5 * bc.norm() * (std::cos(2 * t) * u + std::sin(2 * t) * w));
      }
      case Kind::kDavisHip: {
        std::array<Eigen::Vector3d, 4> p;
        if (!Operands(c, point, p)) return std::nullopt;
        const Eigen::Vector3d across = p[1] - p[0];
        const Eigen::Vector3d forward = 0.5 * (p[0] + p[1] - p[2] - p[3]);
        if (across.norm() < tiny || across.cross(forward).norm() < tiny * across.norm()) {
          Degenerate(point, "its pelvis markers are coincident or collinear");
        }
        return DavisHip(p, c, metres_per_unit);
      }
    }
    return std::nullopt;
  }

  [[noreturn]] void Degenerate(const std::string& point, const std::string& why) const {
    throw Error(ErrorLocation{recording.source, 0, "control point " + point},
                "is degenerate at frame " + std::to_string(frame) + ": " + why);
  }
};

// Declared axes are a signed permutation without a mirror (what io/yaml/axes_block.h reads).
void CheckDeclaredAxes(const Eigen::Matrix3d& scan_from_source, const std::string& map) {
  const Eigen::Matrix3d magnitude = scan_from_source.cwiseAbs();
  const bool permutation = (magnitude.array() == 0.0 || magnitude.array() == 1.0).all() &&
                           (magnitude.rowwise().sum().array() == 1.0).all() &&
                           (magnitude.colwise().sum().array() == 1.0).all();
  if (!permutation) {
    throw Error(ErrorLocation{map, 0, "axes"},
                "frontal, lateral and up must name three different source axes");
  }
  if (scan_from_source.determinant() < 0) {
    throw Error(ErrorLocation{map, 0, "axes"},
                "frontal, lateral (to the subject's left) and up must form a right-handed "
                "frame (this mapping would mirror left and right)");
  }
}

}  // namespace

void MocapJointMap::Check() const {
  if (scan_from_source) CheckDeclaredAxes(*scan_from_source, name);
  if (metres_per_unit && !(*metres_per_unit > 0.0 && std::isfinite(*metres_per_unit))) {
    throw Error(ErrorLocation{name, 0, "units"}, "metres per unit must be positive and finite");
  }
  const int n = kControlPointCount + static_cast<int>(computed.size());
  auto node_name = [&](int i) {
    return i < kControlPointCount ? "control point " + PointName(i)
                                  : "point " + computed[i - kControlPointCount].first;
  };
  auto expression = [&](int i) -> const MocapPointExpression& {
    return i < kControlPointCount ? points[i] : computed[i - kControlPointCount].second;
  };
  std::vector<std::string> used_parameters;
  std::vector<std::vector<int>> refs(n);
  auto check = [&](const MocapPointExpression& e, const std::string& where) {
    try {
      CheckExpression(e, where, 0, used_parameters);
    } catch (const Error& error) {
      throw Error(ErrorLocation{name, 0, error.where().field}, error.problem());
    }
  };
  for (int i = 0; i < n; ++i) {
    check(expression(i), node_name(i));
    CollectRefs(expression(i), *this, refs[i]);
  }
  for (const MocapDirection* d : {&orientation.up, &orientation.left}) {
    check(d->from, "orientation");
    check(d->to, "orientation");
  }
  if (orientation.front) {
    check(orientation.front->from, "orientation front");
    check(orientation.front->to, "orientation front");
  }
  for (std::size_t k = 0; k < computed.size(); ++k) {
    if (ControlPointNumber(computed[k].first)) {
      throw Error(ErrorLocation{name, 0, "computed " + computed[k].first},
                  "a computed point may not take a control point's name");
    }
  }
  for (const std::string& p : used_parameters) {
    bool declared = false;
    for (const auto& entry : parameters) declared = declared || entry.first == p;
    if (!declared) {
      throw Error(ErrorLocation{name, 0, "parameters"},
                  "parameter '" + p + "' is used but not declared under 'parameters'");
    }
  }
  // Depth-first search for cycles among control-point and computed-point references.
  std::vector<int> state(n, 0);  // 0 new, 1 on stack, 2 done
  std::function<void(int)> visit = [&](int i) {
    state[i] = 1;
    for (int j : refs[i]) {
      if (state[j] == 1) {
        throw Error(ErrorLocation{name, 0, node_name(i)},
                    "refers back to itself through '" + node_name(j) + "'");
      }
      if (state[j] == 0) visit(j);
    }
    state[i] = 2;
  };
  for (int i = 0; i < n; ++i) {
    if (state[i] == 0) visit(i);
  }
}

int MocapControlPoints::MissingCount() const {
  int n = 0;
  for (auto m : missing) n += m ? 1 : 0;
  return n;
}

double SourceMetresPerUnit(const MocapJointMap& map, const MocapRecording& recording) {
  if (map.metres_per_unit) return *map.metres_per_unit;
  if (recording.metres_per_unit > 0.0) return recording.metres_per_unit;
  throw Error(ErrorLocation{map.name, 0, "units"},
              "the units of " + (recording.source.empty() ? recording.format : recording.source) +
                  " are not known (" + recording.format +
                  " does not declare them): declare them in the joint map, e.g. `units: cm` or "
                  "`units: {metres_per_unit: 0.05644}`");
}

std::vector<int> ReferencedLabels(const MocapJointMap& map, const MocapRecording& recording) {
  std::vector<int> labels;
  CompileMap(recording, map, SourceMetresPerUnit(map, recording), &labels);
  const Compiler compiler{recording, map, 1.0, &labels};
  for (const MocapDirection* d : {&map.orientation.up, &map.orientation.left}) {
    compiler.Compile(d->from, "orientation");
    compiler.Compile(d->to, "orientation");
  }
  std::sort(labels.begin(), labels.end());
  labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  return labels;
}

namespace {

void CheckFormat(const MocapJointMap& map, const MocapRecording& recording) {
  if (!map.format.empty() && !recording.format.empty() && map.format != recording.format) {
    throw Error(
        ErrorLocation{map.name, 0, "format"},
        "the map is for " + map.format + " files, " + recording.source + " is " + recording.format);
  }
}

std::string AxisName(const Eigen::Vector3d& v) {
  int axis = 0;
  v.cwiseAbs().maxCoeff(&axis);
  const bool on_axis = std::abs(v[axis]) > 0.999 * v.norm();
  if (!on_axis) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "(%.2f, %.2f, %.2f)", v.x(), v.y(), v.z());
    return buffer;
  }
  return std::string(v[axis] < 0 ? "-" : "+") + static_cast<char>('x' + axis);
}

double AngleDegrees(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) * kDegreesPerRadian;
}

// Per-frame samples of the orientation spec's directions, in source units.
struct OrientationSamples {
  std::vector<Eigen::Vector3d> up, left, front, hip_middle;
  int first_degenerate_frame = -1;
};

OrientationSamples SampleOrientation(const MocapRecording& recording, const MocapJointMap& map,
                                     double metres_per_unit) {
  const CompiledMap compiled = CompileMap(recording, map, metres_per_unit, nullptr);
  const Compiler compiler{recording, map, metres_per_unit, nullptr};
  const MocapOrientationSpec& spec = map.orientation;
  const std::array<Compiled, 2> up = {compiler.Compile(spec.up.from, "orientation"),
                                      compiler.Compile(spec.up.to, "orientation")};
  const std::array<Compiled, 2> left = {compiler.Compile(spec.left.from, "orientation"),
                                        compiler.Compile(spec.left.to, "orientation")};
  std::optional<std::array<Compiled, 2>> front;
  if (spec.front) {
    front = {compiler.Compile(spec.front->from, "orientation"),
             compiler.Compile(spec.front->to, "orientation")};
  }
  FrameEvaluator evaluator{recording, compiled, metres_per_unit, 0, {}, {}, {}, {}, {}};
  for (const auto& entry : map.computed) evaluator.computed_names.push_back(entry.first);
  // At most 400 frames, evenly spread: enough for a mean direction, cheap on long trials.
  const int step = std::max(1, recording.frame_count / 400);
  const double one_cm = 0.01 / metres_per_unit;
  OrientationSamples out;
  for (int f = 0; f < recording.frame_count; f += step) {
    evaluator.Reset(f);
    const auto u0 = evaluator.Eval(up[0], "orientation");
    const auto u1 = evaluator.Eval(up[1], "orientation");
    const auto l0 = evaluator.Eval(left[0], "orientation");
    const auto l1 = evaluator.Eval(left[1], "orientation");
    if (!u0 || !u1 || !l0 || !l1) continue;
    const Eigen::Vector3d u = *u1 - *u0, l = *l1 - *l0;
    // Coincident hips, or the neck at the ankles, or left along up: no heading in this frame.
    if (u.norm() < one_cm || l.norm() < one_cm || u.normalized().cross(l).norm() < one_cm) {
      if (out.first_degenerate_frame < 0) out.first_degenerate_frame = f;
      continue;
    }
    out.up.push_back(u.normalized());
    out.left.push_back(l.normalized());
    out.hip_middle.push_back(0.5 * (*l0 + *l1));
    if (front) {
      const auto a = evaluator.Eval((*front)[0], "orientation");
      const auto b = evaluator.Eval((*front)[1], "orientation");
      if (a && b && (*b - *a).norm() >= one_cm) out.front.push_back((*b - *a).normalized());
    }
  }
  return out;
}

Eigen::Vector3d Horizontal(const Eigen::Vector3d& v, const Eigen::Vector3d& up) {
  return v - v.dot(up) * up;
}

// The vertical: the mean of the per-frame up directions, snapped to the nearest signed source
// axis when within 30 degrees (labs record along an axis, and the floor stays at 0).
Eigen::Vector3d Vertical(const OrientationSamples& samples, MocapOrientation& out) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& u : samples.up) mean += u;
  mean.normalize();
  int axis = 0;
  mean.cwiseAbs().maxCoeff(&axis);
  Eigen::Vector3d snapped = Eigen::Vector3d::Zero();
  snapped[axis] = mean[axis] < 0 ? -1.0 : 1.0;
  out.up_on_axis = AngleDegrees(mean, snapped) <= 30.0;
  return out.up_on_axis ? snapped : mean;
}

// The heading (frontal direction, horizontal): left x up from the hips, averaged over the
// trial; over a straight walk (the hips travel more than 1 m) the progression instead, when it
// agrees with the hips within 45 degrees; the first frame's when the subject turns around.
Eigen::Vector3d Heading(const OrientationSamples& samples, const Eigen::Vector3d& up,
                        double metres_per_unit, MocapOrientation& out) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& l : samples.left) mean += Horizontal(l.cross(up), up).normalized();
  const Eigen::Vector3d first = Horizontal(samples.left.front().cross(up), up).normalized();
  mean /= static_cast<double>(samples.left.size());
  out.heading_from = "hip centres";
  Eigen::Vector3d heading = mean.normalized();
  if (mean.norm() < 0.7) {
    out.heading_from = "first frame";
    heading = first;
  }
  const Eigen::Vector3d travel =
      Horizontal(samples.hip_middle.back() - samples.hip_middle.front(), up);
  double path = 0.0;
  for (std::size_t i = 1; i < samples.hip_middle.size(); ++i) {
    path += Horizontal(samples.hip_middle[i] - samples.hip_middle[i - 1], up).norm();
  }
  const bool straight_walk = travel.norm() * metres_per_unit > 1.0 && travel.norm() > 0.8 * path;
  if (straight_walk && AngleDegrees(travel, heading) < 45.0) {
    out.heading_from = "progression";
    heading = travel.normalized();
  }
  return heading;
}

// "right_hip (RFEP) -> left_hip (LFEP)": control points with what the map computes them from.
std::string DescribeEnd(const MocapPointExpression& e, const MocapJointMap& map) {
  if (e.kind == MocapPointExpression::Kind::kControlPoint) {
    return e.name + " (" + Describe(map.points[*ControlPointNumber(e.name) - 1]) + ")";
  }
  if (e.kind == MocapPointExpression::Kind::kWeighted) {
    std::string text = "mean(";
    for (std::size_t i = 0; i < e.operands.size(); ++i) {
      text += (i ? ", " : "") + DescribeEnd(e.operands[i], map);
    }
    return text + ")";
  }
  return Describe(e);
}

std::string DescribeDirection(const MocapDirection& d, const MocapJointMap& map) {
  return DescribeEnd(d.from, map) + " -> " + DescribeEnd(d.to, map);
}

// Shank + thigh (mean of the sides) + hips-to-neck in metres, the median over some frames:
// pose-independent, about 0.78 of the stature. 0 when no frame has those points.
double LegAndTrunkMetres(const MocapRecording& recording, const MocapJointMap& map,
                         double metres_per_unit) {
  const CompiledMap compiled = CompileMap(recording, map, metres_per_unit, nullptr);
  FrameEvaluator evaluator{recording, compiled, metres_per_unit, 0, {}, {}, {}, {}, {}};
  for (const auto& entry : map.computed) evaluator.computed_names.push_back(entry.first);
  // Control point j + 1 is joint j.
  auto point = [&](int joint) { return evaluator.Point(joint); };
  std::vector<double> lengths;
  const int step = std::max(1, recording.frame_count / 20);
  for (int f = 0; f < recording.frame_count; f += step) {
    evaluator.Reset(f);
    const auto neck = point(kNeckJoint);
    double legs = 0.0;
    bool complete = neck.has_value();
    Eigen::Vector3d mid_hip = Eigen::Vector3d::Zero();
    for (int side = 0; side < kSideCount; ++side) {
      const auto hip = point(kHipJoints[side]);
      const auto knee = point(kKneeJoints[side]);
      const auto ankle = point(kAnkleJoints[side]);
      if (!hip || !knee || !ankle) {
        complete = false;
        break;
      }
      legs += 0.5 * ((*hip - *knee).norm() + (*knee - *ankle).norm());
      mid_hip += 0.5 * *hip;
    }
    if (complete) lengths.push_back(metres_per_unit * (legs + (*neck - mid_hip).norm()));
  }
  if (lengths.empty()) return 0.0;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  return lengths[lengths.size() / 2];
}

// A warning when the subject's stature (from LegAndTrunkMetres) is not an adult's: wrong
// units, or a file read with its offsets twice.
std::optional<std::string> StatureWarning(const MocapRecording& recording, const MocapJointMap& map,
                                          double metres_per_unit) {
  const double leg_and_trunk = LegAndTrunkMetres(recording, map, metres_per_unit);
  const double stature = leg_and_trunk / kLegAndTrunkPerStature;
  if (leg_and_trunk == 0.0 ||
      (stature >= kPlausibleStatureM[0] && stature <= kPlausibleStatureM[1])) {
    return std::nullopt;
  }
  char text[256];
  std::snprintf(text, sizeof text,
                "the subject is about %.2f m tall (shank, thigh and hips-to-neck %.2f m), "
                "outside %.1f-%.1f m: are the units (%.6g m per unit) right?",
                stature, leg_and_trunk, kPlausibleStatureM[0], kPlausibleStatureM[1],
                metres_per_unit);
  return std::string(text);
}

}  // namespace

MocapOrientation EstimateMocapOrientation(const MocapRecording& recording,
                                          const MocapJointMap& map) {
  map.Check();
  CheckFormat(map, recording);
  const double metres_per_unit = SourceMetresPerUnit(map, recording);
  const OrientationSamples samples = SampleOrientation(recording, map, metres_per_unit);
  const MocapOrientationSpec& spec = map.orientation;
  if (samples.up.empty()) {
    const std::string where = recording.source.empty() ? map.name : recording.source;
    if (samples.first_degenerate_frame >= 0) {
      throw Error(ErrorLocation{where, 0, "orientation"},
                  "the heading is degenerate (first at frame " +
                      std::to_string(samples.first_degenerate_frame) + "): the points " +
                      DescribeDirection(spec.left, map) + " (left) and " +
                      DescribeDirection(spec.up, map) +
                      " (up) must be at least 1 cm long and not parallel in some frame");
    }
    throw Error(ErrorLocation{where, 0, "orientation"},
                "no frame has all of " + DescribeDirection(spec.left, map) + " and " +
                    DescribeDirection(spec.up, map) + ": the vertical and heading cannot be found");
  }
  MocapOrientation out;
  out.frames_used = static_cast<int>(samples.up.size());
  const Eigen::Vector3d up = Vertical(samples, out);
  if (!out.up_on_axis) {
    out.warnings.push_back("the vertical " + DescribeDirection(spec.up, map) + " is " +
                           AxisName(up) +
                           " in the file's axes, more than 30 degrees from every axis (is the "
                           "subject standing?)");
  }
  const Eigen::Vector3d front = Heading(samples, up, metres_per_unit, out);
  out.up_in_source = up;
  out.front_in_source = front;
  out.scan_from_source.row(0) = front.transpose();
  out.scan_from_source.row(1) = up.cross(front).transpose();
  out.scan_from_source.row(2) = up.transpose();
  if (!samples.front.empty()) {
    Eigen::Vector3d check = Eigen::Vector3d::Zero();
    for (const auto& f : samples.front) check += f;
    if (Horizontal(check, up).dot(front) < 0.0) {
      out.warnings.push_back("the front check " + DescribeDirection(*spec.front, map) +
                             " points backwards from the heading of " +
                             DescribeDirection(spec.left, map) +
                             " x up: are left and right swapped, or the file mirrored?");
    }
  }
  if (map.scan_from_source) {
    const Eigen::Matrix3d& declared = *map.scan_from_source;
    const Eigen::Vector3d declared_up = declared.row(2).transpose();
    const Eigen::Vector3d declared_front = declared.row(0).transpose();
    if (AngleDegrees(declared_up, up) > 30.0) {
      out.warnings.push_back("the map declares up " + AxisName(declared_up) + ", the data give " +
                             AxisName(up) + " (" + DescribeDirection(spec.up, map) + "); using " +
                             AxisName(up));
    } else if (AngleDegrees(Horizontal(declared_front, up), front) > 45.0) {
      out.warnings.push_back("the map declares frontal " + AxisName(declared_front) +
                             ", the data face " + AxisName(front) + " (" + out.heading_from +
                             "); using " + AxisName(front));
    }
  }
  if (auto warning = StatureWarning(recording, map, metres_per_unit)) {
    out.warnings.push_back(*warning);
  }
  return out;
}

MocapControlPoints ComputeMocapControlPoints(const MocapRecording& recording,
                                             const MocapJointMap& map,
                                             const std::vector<int>& frames) {
  return ComputeMocapControlPoints(recording, map, frames,
                                   EstimateMocapOrientation(recording, map));
}

MocapControlPoints ComputeMocapControlPoints(const MocapRecording& recording,
                                             const MocapJointMap& map,
                                             const std::vector<int>& frames,
                                             const MocapOrientation& orientation) {
  map.Check();
  CheckFormat(map, recording);
  const double metres_per_unit = SourceMetresPerUnit(map, recording);
  const CompiledMap compiled = CompileMap(recording, map, metres_per_unit, nullptr);
  const Eigen::Matrix3d scan_from_source = orientation.scan_from_source * metres_per_unit;

  MocapControlPoints out;
  out.orientation = orientation;
  out.series.point_count = kControlPointCount;
  out.series.source = MotionSource::kMocap;
  out.series.points.reserve(frames.size() * kControlPointCount);
  out.missing.reserve(frames.size() * kControlPointCount);
  out.source_frames = frames;
  FrameEvaluator evaluator{recording, compiled, metres_per_unit, 0, {}, {}, {}, {}, {}};
  for (const auto& entry : map.computed) evaluator.computed_names.push_back(entry.first);
  for (int frame : frames) {
    assert(frame >= 0 && frame < recording.frame_count);
    evaluator.Reset(frame);
    for (int i = 0; i < kControlPointCount; ++i) {
      const auto p = evaluator.Point(i);
      out.series.points.push_back(p ? Eigen::Vector3d(scan_from_source * *p)
                                    : Eigen::Vector3d::Zero());
      out.missing.push_back(p ? 0 : 1);
    }
  }
  return out;
}

void MocapConversionOptions::Check() const {
  gaps.Check();
  if (first_frame < 0 || (last_frame >= 0 && last_frame <= first_frame)) {
    throw Error(ErrorLocation{"", 0, "frames"}, "frame range must be A:B with 0 <= A < B");
  }
  if (stride < 1) throw Error(ErrorLocation{"", 0, "stride"}, "stride must be at least 1");
}

MocapConversion ConvertMocap(const MocapRecording& recording, const MocapJointMap& map,
                             const MocapConversionOptions& options) {
  options.Check();
  map.Check();
  const int last = options.last_frame < 0 ? recording.frame_count : options.last_frame;
  if (options.first_frame >= recording.frame_count || last > recording.frame_count) {
    throw Error(ErrorLocation{recording.source, 0, "frames"},
                "frame range " + std::to_string(options.first_frame) + ":" + std::to_string(last) +
                    " is outside the recording's " + std::to_string(recording.frame_count) +
                    " frames (0-based, end exclusive)");
  }
  // One orientation per trial, from all its frames: the same axes for any frame range.
  const MocapOrientation orientation = EstimateMocapOrientation(recording, map);
  const MocapRecording slice = SliceFrames(recording, options.first_frame, last);
  const std::vector<int> labels = ReferencedLabels(map, slice);
  GapResult gaps = ApplyGapPolicy(slice, labels, options.gaps);
  std::vector<int> frames;
  for (int f = 0; f < gaps.recording.frame_count; f += options.stride) frames.push_back(f);
  MocapConversion out;
  out.points = ComputeMocapControlPoints(gaps.recording, map, frames, orientation);
  for (int& f : out.points.source_frames) f = gaps.kept_frames[f] + options.first_frame;
  // Dropped frames break the even spacing; the nominal rate is still the best there is.
  out.points.series.rate_hz = recording.rate_hz / options.stride;
  out.gaps = std::move(gaps.statistics);
  return out;
}

}  // namespace mannequin
