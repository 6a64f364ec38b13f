// The registration (core/option_registry.h) of SynthOptions (body/synth_mannequin.h): synth's
// --loop-nodes, --ring-spacing and --annulus-rings, with SynthOptions::Check's ranges.
#pragma once

#include "body/synth_mannequin.h"
#include "core/option_registry.h"

namespace mannequin {

// loop_nodes (a multiple of 8, 8 to 4096), ring_spacing (a length, 2 mm to 0.2 m),
// annulus_rings (1 to 64).
const OptionRegistry<SynthOptions>& SynthOptionFields();

}  // namespace mannequin
