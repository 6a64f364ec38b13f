// A small animated synthetic mannequin shared by the export tests: the fixture body at low
// resolution, turning about the vertical, walking forward and lifting the right arm.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/synth_mannequin.h"
#include "retarget/animator.h"
#include "workflows/animator_frames.h"

namespace mannequin::testing {

using Eigen::Vector3d;

// Neutral control points, then every step turns the whole body about a vertical axis, tilts
// the right arm at the shoulder, and walks forward.
inline ControlPointSeries MakeData(const std::array<Vector3d, kControlPointCount>& neutral,
                                   int steps) {
  ControlPointSeries data;
  data.point_count = kControlPointCount;
  const Vector3d shoulder = neutral[*ControlPointNumber("right_shoulder") - 1];
  for (int s = 0; s < steps; ++s) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(0.2 * s, Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d lift = Eigen::AngleAxisd(0.15 * s, Vector3d::UnitX()).toRotationMatrix();
    std::vector<Vector3d> points(kControlPointCount);
    for (int i = 0; i < kControlPointCount; ++i) {
      Vector3d p = neutral[i];
      const std::string_view name = ControlPointName(i + 1);
      if (name == "right_elbow" || name == "right_wrist" || name == "right_upper_arm" ||
          name == "right_lower_arm")
        p = shoulder + lift * (p - shoulder);
      points[i] = turn * p + Vector3d(0.05 * s, 0, 0);
    }
    data.AppendStep(points);
  }
  return data;
}

struct Animated {
  SyntheticMannequin mannequin;
  std::vector<BodySegment> parts;
  ControlPointSeries data;
  std::unique_ptr<RigidAnimator> animator;
  std::vector<std::vector<Vector3d>> world;  // keeps the spans alive
};

inline std::unique_ptr<Animated> MakeAnimated(int steps) {
  auto a = std::make_unique<Animated>();
  SynthOptions synth;
  synth.loop_nodes = 8;
  synth.ring_spacing = 0.08;
  a->mannequin = GenerateSyntheticMannequin(synth);
  a->data = MakeData(a->mannequin.joints.neutral_control_points, steps);
  std::vector<AnimatedPart> animated;
  for (int i = 0; i < kSegmentCount; ++i) {
    BodySegment segment = a->mannequin.segments[i];
    segment.mesh = segment.WorldMesh();
    a->world.push_back(segment.mesh.nodes);
    a->parts.push_back(segment);
  }
  for (int i = 0; i < kSegmentCount; ++i)
    animated.push_back({std::string(kSegmentNames[i]), a->parts[i].control_points, a->world[i]});
  a->animator = std::make_unique<RigidAnimator>(animated, a->data);
  return a;
}

}  // namespace mannequin::testing
