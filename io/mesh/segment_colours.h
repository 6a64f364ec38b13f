// Display colours of the body model: a fixed palette per canonical segment (SPEC 3), right side
// warm and left side cool so a viewer tells them apart at a glance; patches (and any other
// mesh that follows a group) get a lighter shade of their group's first segment.
#pragma once

#include <array>
#include <string_view>

namespace mannequin {

struct Rgb {
  double r = 0, g = 0, b = 0;  // sRGB, 0..1
};

// The colour of a mesh named `name` driven by `control_points` (1-based): the palette entry of
// a canonical segment name; else the lightened colour of the SPEC 3 group with those control
// points; else a neutral grey.
Rgb SegmentColour(std::string_view name, const std::array<int, 3>& control_points);

// sRGB -> linear (for glTF base colours).
double SrgbToLinear(double c);

}  // namespace mannequin
