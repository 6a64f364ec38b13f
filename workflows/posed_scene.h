// Scenes for the renderer from a mannequin (and its patches) posed at the time steps of an
// animation data file by the rigid animator, with joint centres and optional targets.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "body/control_points.h"
#include "io/render/mannequin_render.h"
#include "retarget/animator.h"
#include "workflows/animation_parts.h"

namespace mannequin {

// A scene with the posed meshes it points into.
struct PosedScene {
  std::vector<Mesh> meshes;
  RenderScene scene;
};

class PosedSceneMaker {
 public:
  // Without `data`, one step: the mannequin as it is, joint centres = its edge-loop centroids.
  // With `data`, the animator's used steps; joint centres = control points 1-14 of the step.
  // `targets` (optional): points drawn as alignment targets, from the same data step (or from
  // its only step when it has one). Throws what RigidAnimator throws.
  PosedSceneMaker(const AnimationParts& parts, const ControlPointSeries* data,
                  const AnimationOptions& animation = {},
                  const ControlPointSeries* targets = nullptr);

  int StepCount() const { return animator_ ? animator_->StepCount() : 1; }
  int DataStep(int k) const { return animator_ ? animator_->DataStep(k) : 0; }
  // The scene of used step k, captioned "frame <data frame>" (or "mannequin").
  std::unique_ptr<PosedScene> Scene(int k) const;

 private:
  const AnimationParts& parts_;
  const ControlPointSeries* data_ = nullptr;
  const ControlPointSeries* targets_ = nullptr;
  std::optional<RigidAnimator> animator_;
  std::vector<Eigen::Vector3d> rest_joint_centres_;
};

}  // namespace mannequin
