#include "body/patch_option_fields.h"

namespace mannequin {

// The values' ranges are PatchOptions::Check's (run by GeneratePatches).
const OptionRegistry<PatchOptions>& PatchOptionFields() {
  static const OptionRegistry<PatchOptions> fields = [] {
    OptionRegistry<PatchOptions> r;
    r.Integer("resolution", "Nodes around each patch's equator (even, >= 4)",
              [](PatchOptions& o) -> int& { return o.resolution; })
        .Number("pelvis_torso_vertical_ratio", "",
                "pelvis_torso vertical axis / its minor axis (0.5-1)",
                [](PatchOptions& o) -> double& { return o.pelvis_torso_vertical_ratio; })
        .Number("hip_vertical_ratio", "", "Hip vertical axis / pelvis vertical span (1.5-2)",
                [](PatchOptions& o) -> double& { return o.hip_vertical_ratio; })
        .Number("hip_medial_shift", "",
                "Hip patch move towards the median plane, fraction of its lateral semi-axis",
                [](PatchOptions& o) -> double& { return o.hip_medial_shift; })
        .Number("skin_tolerance", "m",
                "How far a patch node may stand out of its two segments; patches shrink until "
                "none does, in any posture of the joint",
                [](PatchOptions& o) -> double& { return o.skin_tolerance; })
        .NegatedBool("no_skin_fit",
                     "Keep SPEC 6.6's sizes even where a patch stands out of the skin",
                     [](PatchOptions& o) -> bool& { return o.keep_under_skin; })
        .NegatedBool("no_placement",
                     "With --data, keep SPEC 6.6's patch centres (only shrink the patches) "
                     "instead of placing each where it fills most of its joint's gap",
                     [](PatchOptions& o) -> bool& { return o.place_through_motion; })
        .Bool("wrists_and_ankles", "Also a sphere at each wrist and ankle",
              [](PatchOptions& o) -> bool& { return o.wrists_and_ankles; });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
