// The registration (core/option_registry.h) of PatchOptions (body/patches.h), kept out of
// patches.h/.cc: the names are `patches`' flags (--resolution, ..., --no-skin-fit), for
// app/patches.cc to bind from here (AddOptionFlag) instead of by hand.
#pragma once

#include "body/patches.h"
#include "core/option_registry.h"

namespace mannequin {

// resolution, pelvis_torso_vertical_ratio, hip_vertical_ratio, hip_medial_shift,
// skin_tolerance (m), no_skin_fit (!keep_under_skin), no_placement (!place_through_motion),
// wrists_and_ankles.
const OptionRegistry<PatchOptions>& PatchOptionFields();

}  // namespace mannequin
