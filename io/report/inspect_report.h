// Output of `mannequin inspect` (what a mocap file holds) and the gap statistics printed by
// every mocap conversion.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "retarget/mocap_control_points.h"
#include "retarget/mocap_gaps.h"
#include "retarget/mocap_recording.h"

namespace mannequin {

// {"format", "frames", "rate", "units", "labels": [...], "missing": {"label": n},
//  "frame": {"index": K, "points": {"label": [x, y, z] or null}}, "warnings": [...]} (frame
// only when given); positions in the file's own units and axes; warnings the reader's.
// `frame` must be in range (checked by caller).
std::string InspectJson(const MocapRecording& recording, std::optional<int> frame,
                        const std::vector<std::string>& warnings = {});
// The same as a readable summary.
std::string InspectText(const MocapRecording& recording, std::optional<int> frame);

// One paragraph: frames and labels examined, missing samples, gaps (count, longest, the
// worst labels), and what the policy did (filled, dropped).
std::string GapStatisticsText(const MocapRecording& recording, const GapStatistics& stats);

// One line: the vertical and heading a joint map found in the trial ("axes: up +z, facing
// (0.99, 0.02, 0) in the file's axes, from the progression over 315 frames").
std::string MocapOrientationText(const MocapOrientation& orientation);

}  // namespace mannequin
