// Output of `mannequin fk --json` (SPEC 7): the control points of every used time step.
#pragma once

#include <string>

#include "retarget/dh_control_points.h"

namespace mannequin {

// {"units": "m", "axes": "scan"|"model", "rate_hz": R (when the history states it),
//   "steps": [{"frame": history frame (from 0, SPEC 7.1), "control_points": {"right_wrist": [x, y,
//   z], ...}}]}, points in SPEC 3 order.
std::string FkJson(const DhControlPointResult& result, bool scan_axes);

}  // namespace mannequin
