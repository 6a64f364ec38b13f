// The registrations (core/option_registry.h) of the retarget floor's options that users set
// from a flag: torques --fps, clearance --contact-distance and --stiffness.
#pragma once

#include "core/option_registry.h"
#include "retarget/contact_loads.h"
#include "retarget/garment_clearance.h"

namespace mannequin {

// fps (Hz; the flag --fps).
const OptionRegistry<ContactTorqueOptions>& ContactTorqueOptionFields();
// contact_distance (a length), stiffness (N/m).
const OptionRegistry<ClearanceOptions>& ClearanceOptionFields();

}  // namespace mannequin
