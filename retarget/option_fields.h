// The registrations (core/option_registry.h) of the retarget floor's options that users set
// from a flag or a file: fk's --axes and --stride, torques --fps, clearance --contact-distance
// and --stiffness, the animator's stride (animate's and render's --stride, a manifest's
// animate.stride), the node rates (animate's --accelerations; the data's rate, animate's and
// render's --fps), and the feet of a retargeted motion (no flag yet: registered for the file
// or flag that sets them).
#pragma once

#include "core/option_registry.h"
#include "retarget/animator.h"
#include "retarget/contact_loads.h"
#include "retarget/dh_control_points.h"
#include "retarget/garment_clearance.h"
#include "retarget/node_rates.h"
#include "retarget/retarget_feet.h"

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
// stance_speed, stance_height (leg lengths per s, leg lengths), smoothing_s, min_stance_s (s),
// floor_quantile: StanceOptions::Check's ranges.
const OptionRegistry<StanceOptions>& StanceOptionFields();
// blend_s (s, >= 0).
const OptionRegistry<FootPlantOptions>& FootPlantOptionFields();
// axes (scan or model: scan_axes), stride (a whole number >= 1): fk's --axes and --stride.
const OptionRegistry<DhControlPointOptions>& DhControlPointOptionFields();

}  // namespace mannequin
