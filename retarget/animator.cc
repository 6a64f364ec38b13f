#include "retarget/animator.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cassert>

#include "body/body_model.h"
#include "core/error.h"

namespace mannequin {
namespace {

// Nodes per unit of parallel work: large enough that TBB's scheduling cost (~1 us) is small
// beside the work (~16k nodes x ~2 ns), small enough to balance 2-8 cores on a 115k-node scan.
constexpr int kBlockNodes = 16384;
// Below this many nodes a step is posed on the calling thread (the work is a few us).
constexpr int kParallelThreshold = 2 * kBlockNodes;

std::string GroupNameFor(const std::array<int, 3>& points) {
  for (const auto& group : kGroups) {
    if (group.control_points == points) return std::string(group.name);
  }
  return "control points " + std::to_string(points[0]) + " " + std::to_string(points[1]) + " " +
         std::to_string(points[2]);
}

}  // namespace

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
      groups_.push_back({GroupNameFor(part.control_points), part.control_points});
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
    for (int b = 0; b < parts_[p].node_count; b += kBlockNodes) {
      blocks_.push_back({parts_[p].group, parts_[p].node_begin + b,
                         parts_[p].node_begin + std::min(parts_[p].node_count, b + kBlockNodes)});
    }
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
  if (positions_in_world.cols() != local_.cols()) positions_in_world.resize(3, local_.cols());
  const ThreePointFrame* frames = frames_.data() + static_cast<std::size_t>(k) * groups_.size();
  const double* local = local_.data();
  double* out = positions_in_world.data();
  // X_n = O + E^T x_n, written out so the compiler keeps E^T and O in registers and streams
  // the 3 x N arrays (the loop is memory bound).
  auto pose_block = [&](const Block& block) {
    const Eigen::Matrix3d& e = frames[block.group].frame_from_world;
    const Eigen::Vector3d& o = frames[block.group].origin;
    const double r00 = e(0, 0), r01 = e(1, 0), r02 = e(2, 0);
    const double r10 = e(0, 1), r11 = e(1, 1), r12 = e(2, 1);
    const double r20 = e(0, 2), r21 = e(1, 2), r22 = e(2, 2);
    const double ox = o.x(), oy = o.y(), oz = o.z();
    for (int i = block.begin; i < block.end; ++i) {
      const double x = local[3 * i], y = local[3 * i + 1], z = local[3 * i + 2];
      out[3 * i] = ox + r00 * x + r01 * y + r02 * z;
      out[3 * i + 1] = oy + r10 * x + r11 * y + r12 * z;
      out[3 * i + 2] = oz + r20 * x + r21 * y + r22 * z;
    }
  };
  if (local_.cols() < kParallelThreshold) {
    for (const Block& block : blocks_) pose_block(block);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks_.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t b = range.begin(); b != range.end(); ++b)
                        pose_block(blocks_[b]);
                    });
}

}  // namespace mannequin
