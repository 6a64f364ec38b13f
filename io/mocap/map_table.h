// What a joint map takes from one recording, for `mannequin inspect FILE --map M`: every
// control point with the labels or joints it reads (and the matching rule when it was not the
// exact name), then every label the recording lacks, with the nearest ones it has.
#pragma once

#include <string>

#include "retarget/mocap_control_points.h"
#include "retarget/mocap_recording.h"

namespace mannequin {

// Lines "  15 torso           <- Spine2 + (0.000, 0.013, 0.100) m in its axes", then
// "missing: ..." lines or "missing: none".
std::string MapTableText(const MocapJointMap& map, const MocapRecording& recording);

}  // namespace mannequin
