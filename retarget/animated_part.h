// One mesh that moves rigidly with a group's three-point frame: a segment file or a patch
// file, as the animator (retarget/animator.h) and the contact loads (retarget/contact_loads.h)
// take it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <span>
#include <string>

namespace mannequin {

struct AnimatedPart {
  std::string name;                                 // e.g. "right_hand" or a patch's file stem
  std::array<int, 3> control_points{};              // 1-based numbers into the data (P1, P2, P3)
  std::span<const Eigen::Vector3d> nodes_in_world;  // positions at the first used step
};

}  // namespace mannequin
