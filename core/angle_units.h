// The one degree <-> radian factor: angles are radians inside (CONTRIBUTING.md); reports,
// messages and some file formats (BVH, joint limits) state degrees.
#pragma once

#include <numbers>

namespace mannequin {

inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

}  // namespace mannequin
