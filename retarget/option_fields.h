// The registrations (core/option_registry.h) of the retarget floor's options that users set
// from a flag or a file: fk's --axes and --stride, torques --fps, clearance --contact-distance
// and --stiffness, the animator's stride (animate's and render's --stride, a manifest's
// animate.stride), the node rates (animate's --accelerations; the data's rate, animate's and
// render's --fps). The feet's stance detection and plant blending (StanceOptions,
// FootPlantOptions) are not registered: SPEC 7 gives retarget --feet alone, and their
// thresholds, in leg lengths and seconds, are the detector's.
#pragma once

#include "core/option_registry.h"
#include "retarget/animator.h"
#include "retarget/contact_loads.h"
#include "retarget/dh_control_points.h"
#include "retarget/garment_clearance.h"
#include "retarget/node_rates.h"

namespace mannequin {

// fps (Hz; the flag --fps).
const OptionRegistry<ContactTorqueOptions>& ContactTorqueOptionFields();
// contact_distance (a length), stiffness (N/m).
const OptionRegistry<ClearanceOptions>& ClearanceOptionFields();
// stride (a whole number >= 1); the frames and the rest step have their own flags
// (app/conventions.h: --frames/--frame, --rest-frame).
const OptionRegistry<AnimationOptions>& AnimationOptionFields();
// fps (Hz, > 0), accelerations (yes/no).
const OptionRegistry<NodeRateOptions>& NodeRateOptionFields();
// axes (scan or model: scan_axes), stride (a whole number >= 1): fk's --axes and --stride.
const OptionRegistry<DhControlPointOptions>& DhControlPointOptionFields();

}  // namespace mannequin
