#include "io/render/render_option_fields.h"

#include <cmath>
#include <optional>
#include <string>

namespace mannequin {
namespace {

// RenderOptions::Check's range of an image side.
std::optional<std::string> ImageSide(double pixels) {
  if (pixels != std::floor(pixels) || pixels < 32 || pixels > 16384)
    return "expected 32 to 16384 pixels";
  return std::nullopt;
}

}  // namespace

const OptionRegistry<RenderOptions>& RenderOptionFields() {
  static const OptionRegistry<RenderOptions> fields = [] {
    OptionRegistry<RenderOptions> r;
    r.Integer(
         "width", "Image width, pixels", [](RenderOptions& o) -> int& { return o.width; },
         ImageSide)
        .Integer(
            "height", "Image height, pixels", [](RenderOptions& o) -> int& { return o.height; },
            ImageSide);
    return r;
  }();
  return fields;
}

}  // namespace mannequin
