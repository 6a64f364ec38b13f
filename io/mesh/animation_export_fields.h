// The registration (core/option_registry.h) of AnimationExportOptions
// (io/mesh/animation_export.h): the fields a user sets, animate's --format and --layout (and a
// batch manifest's animate.format). The rate, the floor's shift and the progress bar are the
// workflow's.
#pragma once

#include <string>

#include "core/option_registry.h"
#include "io/mesh/animation_export.h"

namespace mannequin {

// format (seg, obj, ply or gltf; "glb" is read as gltf), layout (parts or skinned).
const OptionRegistry<AnimationExportOptions>& AnimationExportOptionFields();

// "seg", "obj", "ply", "gltf": the format's registered name.
std::string AnimationFormatName(AnimationFormat format);

}  // namespace mannequin
