#include "workflows/posed_scene.h"

#include "body/body_model.h"
#include "body/edge_loops.h"
#include "io/mesh/segment_colours.h"

namespace mannequin {

PosedSceneMaker::PosedSceneMaker(const AnimationParts& parts, const ControlPointSeries* data,
                                 const AnimationOptions& animation,
                                 const ControlPointSeries* targets)
    : parts_(parts), data_(data), targets_(targets) {
  if (data_ != nullptr) {
    animator_.emplace(ToAnimatedParts(parts_), *data_, animation);
    return;
  }
  // No motion: mark the edge-loop centroids of the segments (each joint's loop appears on both
  // of its segments; keep one per joint, 1 mm apart at least).
  constexpr double kSameJoint = 1e-3;
  for (std::size_t i = 0; i < parts_.segments.size() && i < kSegmentCount; ++i) {
    for (const EdgeLoop& loop : FindEdgeLoops(parts_.segments[i].mesh).loops) {
      bool seen = false;
      for (const auto& c : rest_joint_centres_)
        seen = seen || (c - loop.centroid).norm() < kSameJoint;
      if (!seen) rest_joint_centres_.push_back(loop.centroid);
    }
  }
}

std::unique_ptr<PosedScene> PosedSceneMaker::Scene(int k) const {
  auto posed = std::make_unique<PosedScene>();
  posed->meshes.reserve(parts_.segments.size());
  for (const auto& segment : parts_.segments) {
    Mesh mesh;
    mesh.nodes = segment.mesh.nodes;
    mesh.polygons = segment.mesh.polygons;
    posed->meshes.push_back(std::move(mesh));
  }
  RenderScene& scene = posed->scene;
  if (animator_) {
    Eigen::Matrix3Xd positions;
    animator_->Pose(k, positions);
    for (int p = 0; p < animator_->PartCount(); ++p) {
      auto& nodes = posed->meshes[p].nodes;
      for (int i = 0; i < animator_->PartNodeCount(p); ++i)
        nodes[i] = positions.col(animator_->PartNodeBegin(p) + i);
    }
    const int step = animator_->DataStep(k);
    for (int j = 1; j <= std::min(kJointCount, data_->point_count); ++j)
      scene.joint_centres.push_back(data_->At(step, j));
    scene.caption = "frame " + std::to_string(step);
  } else {
    scene.joint_centres = rest_joint_centres_;
    scene.caption = "mannequin";
  }
  if (targets_ != nullptr && targets_->StepCount() > 0) {
    const int step =
        targets_->StepCount() == 1 ? 0 : std::min(DataStep(k), targets_->StepCount() - 1);
    for (int j = 1; j <= std::min(kJointCount, targets_->point_count); ++j)
      scene.targets.push_back(targets_->At(step, j));
  }
  for (std::size_t p = 0; p < posed->meshes.size(); ++p) {
    scene.parts.push_back({parts_.names[p], &posed->meshes[p],
                           SegmentColour(parts_.names[p], parts_.segments[p].control_points)});
  }
  return posed;
}

}  // namespace mannequin
