// control-points' request-level switches, registered once (core/option_registry.h): `from`
// (which input it reads: mocap or dh) and `gaps` (a mocap file's missing points: fail, drop or
// fill:N; ParseGapPolicy is its check). app/control_points.cc binds them to --from and --gaps,
// a mocap motion's `control_points:` block of a batch manifest takes `gaps` (the planner sets
// --from itself). Its --stride is the animator's (AnimationOptionFields' stride).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "core/option_registry.h"
#include "retarget/mocap_gaps.h"
#include "workflows/control_points.h"

namespace mannequin {

// The switches as given; the command turns `gaps` into its request's GapPolicy.
struct ControlPointSwitches {
  ControlPointSource from = ControlPointSource::kMocap;
  std::string gaps = "fail";  // fail, drop or fill:N
};

// "fail", "drop", "fill:N" (1 <= N <= 1000000) as a policy; an Error naming --gaps otherwise.
GapPolicy ParseGapPolicy(std::string_view text);
// What is wrong with `text` as --gaps (ParseGapPolicy's message), or nullopt.
std::optional<std::string> GapPolicyProblem(std::string_view text);

// from, gaps: built once.
const OptionRegistry<ControlPointSwitches>& ControlPointSwitchFields();

}  // namespace mannequin
