// The registration (core/option_registry.h) of RenderOptions (io/render/mannequin_render.h):
// the fields a user sets, render's --width and --height. The look (views, light, margins) is
// the renderer's own.
#pragma once

#include "core/option_registry.h"
#include "io/render/mannequin_render.h"

namespace mannequin {

// width, height (whole pixels, 32 to 16384: RenderOptions::Check's range).
const OptionRegistry<RenderOptions>& RenderOptionFields();

}  // namespace mannequin
