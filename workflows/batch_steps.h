// Which registrations (core/option_registry.h) each batch step's manifest block reads: the
// ones its command declares its flags from (app/<command>.cc), so that a manifest key is the
// option's registered name and becomes the command's flag (io/batch/step_option_keys.h).
#pragma once

#include "io/batch/step_option_keys.h"

namespace mannequin {

// segment (a subject's block): the mesh input fields and the cut's (cap_holes, keep_posture);
// calibrate: the calibration settings and the link-length solve (not frames: batch calibrates
// to the scan); control-points (a mocap motion's block): units, rate_hz (--fps), frames,
// frame; retarget: feet, frames, frame; align: the fit's flags (scale_segments false is
// --no-scale), frame; patches: every PatchOptions field; animate: format, layout, stride, fps,
// accelerations; render: width, height; patches, animate and render also frames, frame and
// rest_frame (workflows/frame_fields.h). Built once.
const BatchStepKeys& BatchStepOptionKeys();

}  // namespace mannequin
