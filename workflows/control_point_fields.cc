#include "workflows/control_point_fields.h"

#include "core/error.h"
#include "io/text_reader.h"

namespace mannequin {

GapPolicy ParseGapPolicy(std::string_view text) {
  const ErrorLocation where{"", 0, "--gaps"};
  GapPolicy policy;
  if (text == "fail") return policy;
  if (text == "drop") {
    policy.kind = GapPolicyKind::kDrop;
    return policy;
  }
  if (text.rfind("fill:", 0) == 0) {
    policy.kind = GapPolicyKind::kFill;
    const long long n = ParseInteger(std::string(text.substr(5)), where);
    if (n < 1 || n > 1000000) throw Error(where, "fill length must be 1 or more frames");
    policy.max_fill_frames = static_cast<int>(n);
    return policy;
  }
  throw Error(where, "expected fail, drop or fill:N, found '" + std::string(text) + "'");
}

std::optional<std::string> GapPolicyProblem(std::string_view text) {
  try {
    ParseGapPolicy(text);
  } catch (const Error& e) {
    return e.problem();
  }
  return std::nullopt;
}

const OptionRegistry<ControlPointSwitches>& ControlPointSwitchFields() {
  static const OptionRegistry<ControlPointSwitches> fields = [] {
    OptionRegistry<ControlPointSwitches> r;
    r.NamedChoice<ControlPointSource>(
         "from", "Source", {{"mocap", ControlPointSource::kMocap}, {"dh", ControlPointSource::kDh}},
         [](ControlPointSwitches& s) -> ControlPointSource& { return s.from; })
        .Text("gaps",
              "mocap: missing points: fail (name them), fill:N (cubic, gaps <= N frames) or drop "
              "(skip frames)",
              [](ControlPointSwitches& s) -> std::string& { return s.gaps; })
        .TextCheck(GapPolicyProblem);
    return r;
  }();
  return fields;
}

}  // namespace mannequin
