#include "io/mesh/segment_colours.h"

#include <cmath>

#include "body/body_model.h"

namespace mannequin {
namespace {

// Indexed like kSegmentNames.
constexpr std::array<Rgb, kSegmentCount> kPalette = {{
    {0.93, 0.78, 0.62},  // head
    {0.33, 0.52, 0.78},  // torso
    {0.42, 0.38, 0.66},  // pelvis
    {0.84, 0.30, 0.26},  // right_upper_arm
    {0.22, 0.62, 0.36},  // left_upper_arm
    {0.95, 0.56, 0.26},  // right_lower_arm
    {0.36, 0.78, 0.62},  // left_lower_arm
    {0.98, 0.80, 0.40},  // right_hand
    {0.62, 0.88, 0.48},  // left_hand
    {0.72, 0.22, 0.46},  // right_upper_leg
    {0.20, 0.50, 0.66},  // left_upper_leg
    {0.92, 0.46, 0.62},  // right_lower_leg
    {0.34, 0.72, 0.88},  // left_lower_leg
    {0.58, 0.18, 0.24},  // right_foot
    {0.18, 0.34, 0.54},  // left_foot
}};

Rgb Lighten(const Rgb& c, double amount) {
  return {c.r + (1 - c.r) * amount, c.g + (1 - c.g) * amount, c.b + (1 - c.b) * amount};
}

}  // namespace

Rgb SegmentColour(std::string_view name, const std::array<int, 3>& control_points) {
  if (const auto index = SegmentIndex(name)) return kPalette[*index];
  for (const auto& group : kGroups) {
    if (group.control_points == control_points)
      return Lighten(kPalette[*SegmentIndex(group.segments[0])], 0.45);
  }
  return {0.75, 0.75, 0.75};
}

double SrgbToLinear(double c) {
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

}  // namespace mannequin
