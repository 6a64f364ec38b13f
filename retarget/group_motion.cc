#include "retarget/group_motion.h"

#include <vector>

namespace mannequin {

GroupMotion GroupMotionOf(const ControlPointSeries& data, const AnimationOptions& options) {
  // One single-node part per group: the animator builds (and checks) every group's frames.
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::vector<AnimatedPart> parts;
  for (const GroupSpec& g : kGroups)
    parts.push_back({std::string(g.name), g.control_points, {&origin, 1}});
  const RigidAnimator animator(parts, data, options);
  GroupMotion motion;
  motion.world_from_rest.resize(animator.StepCount());
  for (int k = 0; k < animator.StepCount(); ++k) {
    for (int g = 0; g < kGroupCount; ++g)
      motion.world_from_rest[k][g] = animator.WorldFromRest(g, k);
  }
  return motion;
}

}  // namespace mannequin
