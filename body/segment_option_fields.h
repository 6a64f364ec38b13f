// The registration (core/option_registry.h) of the SegmentOptions (body/segmentation.h) a user
// sets: segment's --cap-holes and --keep-posture (the negation of neutral_posture). The cut's
// tolerances are the segmenter's own.
#pragma once

#include "body/segmentation.h"
#include "core/option_registry.h"

namespace mannequin {

// cap_holes, keep_posture (yes/no).
const OptionRegistry<SegmentOptions>& SegmentCutOptionFields();

}  // namespace mannequin
