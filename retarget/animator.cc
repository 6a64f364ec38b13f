#include "retarget/animator.h"

#include <algorithm>
#include <cassert>

#include "body/body_model.h"
#include "core/error.h"
#include "retarget/affine_blocks.h"

namespace mannequin {

void AnimationOptions::Check() const {
  if (stride < 1) throw Error(ErrorLocation{"", 0, "stride"}, "must be at least 1");
  if (rest_step && *rest_step < 0)
    throw Error(ErrorLocation{"", 0, "rest step"}, "frames count from 0");
}

RigidAnimator::RigidAnimator(const std::vector<AnimatedPart>& parts, const ControlPointSeries& data,
                             const AnimationOptions& options) {
  options.Check();
  const int data_steps = data.StepCount();
  if (data_steps == 0) throw Error("animation data has no time steps");
  const FrameRange::Resolved range = options.frames.Resolve(data_steps);
  for (int s = range.begin; s < range.end; s += options.stride) data_steps_.push_back(s);
  rest_step_ = options.rest_step.value_or(range.begin);
  if (rest_step_ >= data_steps) {
    throw Error(ErrorLocation{"", 0, "rest step"}, "frame " + std::to_string(rest_step_) +
                                                       " is beyond the motion: it has " +
                                                       std::to_string(data_steps) + " frames");
  }

  // Parts sharing a control-point triple share one frame per step.
  int node_total = 0;
  for (const auto& part : parts) {
    for (int number : part.control_points) {
      if (number < 1 || number > data.point_count) {
        throw Error(ErrorLocation{"", 0, "segment " + part.name},
                    "control point " + std::to_string(number) + " is not in the data (it has " +
                        std::to_string(data.point_count) + " control points per time step)");
      }
    }
    auto it = std::find_if(groups_.begin(), groups_.end(), [&](const FrameGroup& g) {
      return g.control_points == part.control_points;
    });
    if (it == groups_.end()) {
      groups_.push_back({GroupNameOf(part.control_points), part.control_points});
      it = groups_.end() - 1;
    }
    const int count = static_cast<int>(part.nodes_in_world.size());
    parts_.push_back({part.name, static_cast<int>(it - groups_.begin()), node_total, count});
    node_total += count;
  }

  const int group_count = static_cast<int>(groups_.size());
  const auto frame_at = [&](int s, int g) {
    const auto& cp = groups_[g].control_points;
    return MakeThreePointFrame(data.At(s, cp[0]), data.At(s, cp[1]), data.At(s, cp[2]),
                               FrameContext{groups_[g].name, s});
  };
  frames_.resize(data_steps_.size() * group_count);
  for (std::size_t k = 0; k < data_steps_.size(); ++k) {
    for (int g = 0; g < group_count; ++g)
      frames_[k * group_count + g] = frame_at(data_steps_[k], g);
  }
  for (int g = 0; g < group_count; ++g) rest_frames_.push_back(frame_at(rest_step_, g));

  // x_n = E0 (X_n - O0), once, from the rest step.
  local_.resize(3, node_total);
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const ThreePointFrame& frame0 = rest_frames_[parts_[p].group];
    const auto& nodes = parts[p].nodes_in_world;
    for (int i = 0; i < parts_[p].node_count; ++i) {
      local_.col(parts_[p].node_begin + i) = frame0.ToFrame(nodes[i]);
    }
    AppendAffineBlocks(parts_[p].group, parts_[p].node_begin,
                       parts_[p].node_begin + parts_[p].node_count, blocks_);
  }
}

const ThreePointFrame& RigidAnimator::Frame(int part, int k) const {
  assert(k >= 0 && k < StepCount());
  return frames_[static_cast<std::size_t>(k) * groups_.size() + parts_[part].group];
}

RigidTransform<double> RigidAnimator::WorldFromRest(int part, int k) const {
  const ThreePointFrame& now = Frame(part, k);
  const ThreePointFrame& rest = rest_frames_[parts_[part].group];
  return now.WorldFromFrame() * rest.WorldFromFrame().Inverse();
}

void RigidAnimator::Pose(int k, Eigen::Matrix3Xd& positions_in_world) const {
  assert(k >= 0 && k < StepCount());
  // X_n = O + E^T x_n per group. The maps are the call's own (not thread_local scratch: a TBB
  // thread waiting in this call's loop may run another Pose).
  const ThreePointFrame* frames = frames_.data() + static_cast<std::size_t>(k) * groups_.size();
  std::vector<Eigen::Matrix3d> linear(groups_.size());
  std::vector<Eigen::Vector3d> offset(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    linear[g] = frames[g].frame_from_world.transpose();
    offset[g] = frames[g].origin;
  }
  ApplyAffinePerBlock(blocks_, linear.data(), offset.data(), local_, positions_in_world);
}

}  // namespace mannequin
