// Rigid animation of a whole mannequin (SPEC 6.2): every part (segment or patch file) follows
// the three-point frame of its control points. Local coordinates x_n = E0 (X_n - O0) are
// computed once from the rest step (the data step the nodes are posed in: by default the first
// used step); at used step k, X_n = O(k) + E(k)^T x_n.
//
// Every frame of every used step is built (and checked) when the animator is made, so a
// degenerate frame is reported before any output is written; posing a step is then one tight
// loop over contiguous node arrays, parallel over node blocks, without allocation.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "body/control_points.h"
#include "core/frame_range.h"
#include "core/rigid_transform.h"
#include "retarget/affine_blocks.h"
#include "retarget/three_point_frame.h"

namespace mannequin {

// One mesh that moves rigidly with a group's three-point frame: a segment file or a patch
// file, as the animator and the contact loads (retarget/contact_loads.h) take it.
struct AnimatedPart {
  std::string name;                                 // e.g. "right_hand" or a patch's file stem
  std::array<int, 3> control_points{};              // 1-based numbers into the data (P1, P2, P3)
  std::span<const Eigen::Vector3d> nodes_in_world;  // positions at the rest step
};

struct AnimationOptions {
  int stride = 1;     // use every stride-th time step of the data (SPEC 4.2); >= 1
  FrameRange frames;  // data steps used (SPEC 7.1)
  // Data step the parts' nodes are posed in (the frame the mannequin was aligned to), which
  // defines the local coordinates; unset: the first used step. Need not be a used step.
  std::optional<int> rest_step;

  void Check() const;  // throws Error on stride < 1 or a negative rest step
};

class RigidAnimator {
 public:
  // Copies the node positions; `parts` and `data` need not outlive the animator. Throws Error
  // when a control-point number is beyond the data's columns, the step range or the rest step
  // is outside the data, or any used (or the rest) frame is degenerate (naming the group and
  // the time step).
  RigidAnimator(const std::vector<AnimatedPart>& parts, const ControlPointSeries& data,
                const AnimationOptions& options = {});

  int StepCount() const { return static_cast<int>(data_steps_.size()); }  // used steps
  int DataStep(int k) const { return data_steps_[k]; }  // 0-based data step of used step k
  int RestStep() const { return rest_step_; }           // 0-based data step of the rest pose
  int PartCount() const { return static_cast<int>(parts_.size()); }
  int NodeCount() const { return static_cast<int>(local_.cols()); }
  const std::string& PartName(int part) const { return parts_[part].name; }
  int PartNodeBegin(int part) const { return parts_[part].node_begin; }
  int PartNodeCount(int part) const { return parts_[part].node_count; }
  // The name of the part's frame group: the SPEC 3 group when the control points are one of
  // its triples (e.g. "torso" for head and torso), otherwise "control points a b c".
  const std::string& GroupName(int part) const { return groups_[parts_[part].group].name; }
  // Frame groups (parts sharing a control-point triple share one): count, a part's group
  // index, and a group's control points (1-based P1, P2, P3).
  int GroupCount() const { return static_cast<int>(groups_.size()); }
  int PartGroup(int part) const { return parts_[part].group; }
  const std::array<int, 3>& GroupControlPoints(int group) const {
    return groups_[group].control_points;
  }

  // The frame (O, E) of the part's group at used step k.
  const ThreePointFrame& Frame(int part, int k) const;
  // world_from_frame(k) = [E(k)^T, O(k)] composed with the inverse of the rest step's: the
  // rigid motion that takes the part's nodes from the rest step to used step k.
  RigidTransform<double> WorldFromRest(int part, int k) const;

  // Local coordinates x_n of every node (3 x NodeCount, parts one after another).
  const Eigen::Matrix3Xd& LocalCoordinates() const { return local_; }
  // Node positions at used step k, parts one after another. `positions_in_world` is resized
  // only when its size differs, so reusing one matrix across steps allocates nothing.
  void Pose(int k, Eigen::Matrix3Xd& positions_in_world) const;

 private:
  struct PartInfo {
    std::string name;
    int group = 0;
    int node_begin = 0;
    int node_count = 0;
  };
  struct FrameGroup {
    std::string name;
    std::array<int, 3> control_points{};
  };

  std::vector<PartInfo> parts_;
  std::vector<FrameGroup> groups_;
  std::vector<int> data_steps_;
  int rest_step_ = 0;
  std::vector<ThreePointFrame> frames_;       // step-major: used step k, group g at k * groups + g
  std::vector<ThreePointFrame> rest_frames_;  // group g's frame at the rest step
  std::vector<AffineBlock> blocks_;           // map = the nodes' group
  Eigen::Matrix3Xd local_;
};

}  // namespace mannequin
