#include "io/mocap/map_table.h"

#include <cstdio>

namespace mannequin {
namespace {

// A label as the recording has it: "Subject:C7 (prefix/namespace ignored)" when not exact.
std::string Matched(const MocapRecording& recording, const MocapJointMap& map,
                    const std::string& name) {
  const auto match = MatchLabel(recording, map, name);
  if (!match) return name + " (MISSING)";
  const std::string& label = recording.labels[match->index];
  if (match->rule == LabelRule::kExact) return label;
  return label + " (" + LabelRuleName(match->rule) + ")";
}

std::string Vector(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.3f, %.3f, %.3f)", v.x(), v.y(), v.z());
  return text;
}

std::string Describe(const MocapPointExpression& e, const MocapJointMap& map,
                     const MocapRecording& recording) {
  using Kind = MocapPointExpression::Kind;
  auto list = [&](const char* head) {
    std::string text = head;
    for (std::size_t i = 0; i < e.operands.size(); ++i) {
      text += (i ? ", " : "") + Describe(e.operands[i], map, recording);
    }
    return text + ")";
  };
  switch (e.kind) {
    case Kind::kLabel:
      for (const auto& entry : map.computed) {
        if (entry.first == e.name) return e.name;  // the map's own computed point
      }
      return Matched(recording, map, e.name);
    case Kind::kControlPoint:
      return "control point " + e.name;
    case Kind::kOffsetInJoint:
      return Matched(recording, map, e.name) + " + " + Vector(e.offset_m) + " m in its axes";
    case Kind::kWeighted:
      return list("weighted(");
    case Kind::kOffsetInFrame:
      return list("offset in frame(");
    case Kind::kChord:
      return list("chord(");
    case Kind::kDavisHip:
      return list((std::string(SideWord(e.side)) + " Davis hip(").c_str());
  }
  return "?";
}

}  // namespace

std::string MapTableText(const MocapJointMap& map, const MocapRecording& recording) {
  std::string out = "joint map " + map.name;
  if (!map.marker_set.empty()) out += " (" + map.marker_set + ")";
  out +=
      " on " + (recording.source.empty() ? std::string("the recording") : recording.source) + ":\n";
  for (const auto& [name, expression] : map.computed) {
    out += "      " + name + " = " + Describe(expression, map, recording) + "\n";
  }
  for (int n = 1; n <= kControlPointCount; ++n) {
    char head[48];
    std::snprintf(head, sizeof head, "  %2d %-16s <- ", n,
                  std::string(ControlPointName(n)).c_str());
    out += head + Describe(map.points[n - 1], map, recording) + "\n";
  }
  const std::vector<std::string> missing = MissingLabels(map, recording);
  if (missing.empty()) return out + "missing: none\n";
  out += "missing: " + std::to_string(missing.size()) + " label(s)\n";
  for (const std::string& line : missing) out += "  " + line + "\n";
  return out;
}

}  // namespace mannequin
