// Clothing loads on the mannequin, resolved back through the kinematics (docs/contact.md):
// nodal forces from a contact model (cloth simulation) -> the resultant wrench on each
// animated group -> (DH motions) the generalised force on every DOF, tau = sum_n J_n(q)^T f_n,
// with its power tau_i dq_i/dt and work over the motion; (mocap motions, no DOFs) the net
// force and moment on each group about its proximal joint, in the group's frame.
//
// Every node moves rigidly with its group's three-point frame (SPEC 6.2): with local
// coordinates x_n = E0 (X_n - O0) from the motion's first frame, X_n(k) = O(k) + E(k)^T x_n.
// Under a joint-value change dq the frame's origin moves by dO = J_O dq and the frame turns by
// w = J_w dq (retarget/three_point_frame.h, ThreePointFrameTwist on the control points'
// Jacobians), so dX_n = dO + w x r_n with r_n = X_n - O, and
//   tau = sum_n J_n^T f_n = sum_groups J_O^T F + J_w^T M,
//   F = sum_n f_n, M = sum_n r_n x f_n (about O), over the group's loaded nodes.
// Reducing the nodes to one wrench per group first makes the DOF part independent of the
// node count (10 groups x DOFs per frame).
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "body/control_points.h"
#include "body/segment.h"
#include "kinematics/dh_model.h"
#include "kinematics/joint_angle_history.h"
#include "retarget/three_point_frame.h"

namespace mannequin {

// One force the clothing exerts on one mannequin node at one frame.
struct NodalForce {
  int frame = 0;    // 0-based frame of the motion
  int segment = 0;  // index into kSegmentNames
  int node = 0;     // 0-based index into that segment's nodes (the file's order)
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  // N, scan axes
};

// A net force and moment about a stated point (N, N m).
struct Wrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

// The mannequin as the loads see it: the 15 segments at the motion's first frame, each
// riding with the frame group of its control points (the SPEC 3 groups), and the group
// frames at every frame of the motion.
class ContactBody {
 public:
  // `segments`: the 15 segments in kSegmentNames order, nodes in world coordinates at the
  // motion's first frame (R = I, t = 0). `motion`: control points per frame (the frames of
  // every group are built and checked here; a degenerate one is an Error naming the group and
  // frame). Throws Error when a segment's control points are not in the motion.
  ContactBody(std::span<const BodySegment> segments, const ControlPointSeries& motion);

  int FrameCount() const { return frame_count_; }
  int GroupCount() const { return static_cast<int>(groups_.size()); }
  // The SPEC 3 group name ("torso", ...) or "control points a b c" for another triple.
  const std::string& GroupName(int group) const { return groups_[group].name; }
  const std::array<int, 3>& GroupControlPoints(int group) const {
    return groups_[group].control_points;
  }
  int SegmentGroup(int segment) const { return segment_group_[segment]; }
  int SegmentNodeCount(int segment) const { return static_cast<int>(rest_nodes_[segment].size()); }
  const ThreePointFrame& Frame(int frame, int group) const {
    return frames_[static_cast<std::size_t>(frame) * groups_.size() + group];
  }
  // The node's position at `frame` (scan axes), rigid with its group.
  Eigen::Vector3d NodePosition(int frame, int segment, int node) const;
  // The point a group's moment is reported about: its first control point (the proximal
  // joint: pelvis_torso, shoulder, elbow, hip, knee), except the pelvis group (the root,
  // whose P1 is the right hip), which uses its frame origin O (between the hips).
  Eigen::Vector3d ProximalPivot(int frame, int group) const;

  // Resultant of `forces` (those acting at frame `frame`) per group, moments about
  // each group's frame origin O(frame), scan axes. `wrenches` has GroupCount() entries and is
  // overwritten.
  void GroupWrenchesAboutOrigins(int frame, std::span<const NodalForce> forces,
                                 std::span<Wrench> wrenches) const;

 private:
  struct Group {
    std::string name;
    std::array<int, 3> control_points{};
  };
  int frame_count_ = 0;
  std::vector<Group> groups_;
  std::vector<int> segment_group_;
  std::vector<std::vector<Eigen::Vector3d>> rest_nodes_;  // X_n at frame 0, per segment
  std::vector<std::vector<double>> rest_offsets_;  // X_n(0) - O(0) of its group, xyz per node
  std::vector<ThreePointFrame> frames_;            // frame-major
  // world_from_rest(k, g) rotation E(k)^T E(0) per frame and group (frame-major), so that
  // r_n(k) = rest_rotation (X_n(0) - O(0)).
  std::vector<Eigen::Matrix3d> rest_rotations_;
  std::vector<Eigen::Vector3d> pivots_;  // P1 per frame and group (frame-major)
};

// GroupWrenchesAboutOrigins sums each run of a segment's forces four doubles at a time where
// the CPU has AVX, else two; both give the same bits. True: the portable sums everywhere (for
// the test that compares them; not thread-safe against a running reduction).
void UsePortableContactSums(bool portable);

// Forces sorted by frame with the [begin, end) index range of every frame, so frames can be
// processed independently (and in parallel).
struct ForcesByFrame {
  std::vector<NodalForce> forces;  // stable-sorted by frame
  std::vector<int> frame_begin;    // frame_count + 1 offsets into forces
  std::span<const NodalForce> Frame(int k) const {
    return std::span<const NodalForce>(forces).subspan(frame_begin[k],
                                                       frame_begin[k + 1] - frame_begin[k]);
  }
};
// Throws Error when a force's frame is outside [0, frame_count).
ForcesByFrame SortForcesByFrame(std::vector<NodalForce> forces, int frame_count);

struct ContactTorqueOptions {
  double fps = 100.0;  // frames per second of the motion (for dq/dt, power and work); > 0

  void Check() const;  // throws Error on a non-finite or non-positive rate
};

// Per frame: each group's wrench about its proximal pivot (ContactBody::ProximalPivot),
// force and moment in the group's frame axes (e1, e2, e3 of SPEC 6.2), N and N m.
struct GroupWrenchSeries {
  std::vector<std::string> group_names;
  int frame_count = 0;
  std::vector<Wrench> wrenches;  // frame-major: frame k, group g at k * groups + g
  const Wrench& At(int frame, int group) const {
    return wrenches[static_cast<std::size_t>(frame) * group_names.size() + group];
  }
};

// Work and peak power of one joint (the DOFs whose names share the joint's prefix).
struct JointWork {
  std::string name;       // DOF name without its trailing "_<number>" (r_shoulder_1 -> r_shoulder)
  std::vector<int> dofs;  // indices into the model's DOFs
  double work = 0.0;      // J, sum of the DOFs' work
  double peak_power = 0.0;  // W, largest |sum of the DOFs' power| over the frames
};

struct ContactTorques {
  std::vector<std::string> dof_names;
  std::vector<DofType> dof_types;
  int frame_count = 0;
  double fps = 100.0;
  Eigen::MatrixXd tau;          // DOFs x frames: N m (revolute) or N (prismatic)
  Eigen::MatrixXd dq_dt;        // DOFs x frames: rad/s or m/s (central differences of the history)
  Eigen::MatrixXd power;        // DOFs x frames: tau_i dq_i/dt, W
  Eigen::VectorXd work;         // per DOF: trapezoidal integral of the power over the motion, J
  Eigen::VectorXd total_power;  // per frame: sum over DOFs, W
  std::vector<JointWork> joints;
  GroupWrenchSeries groups;  // the same loads per group, as for a mocap motion
};

// DH motion: `body` must have been built from the model's control points over `history`
// (DhControlPoints, scan axes, frame k = history step k). Throws Error when a group's control
// point is not defined by the model or the sizes disagree.
ContactTorques ComputeContactTorques(const DhModel& model, const JointAngleHistory& history,
                                     const ContactBody& body, const ForcesByFrame& forces,
                                     const ContactTorqueOptions& options = {});
// The same with the forces of frame k from `forces_at(k)` (called from several threads at
// once), e.g. streamed from a contact model or, in a benchmark, one set for every frame.
using ForcesAtFrame = std::function<std::span<const NodalForce>(int frame)>;
ContactTorques ComputeContactTorques(const DhModel& model, const JointAngleHistory& history,
                                     const ContactBody& body, const ForcesAtFrame& forces_at,
                                     const ContactTorqueOptions& options = {});

// Generalised forces at one frame: tau = sum_g J_O,g^T F_g + J_w,g^T M_g (moments about each
// group's origin O at joint values q, which must be the frame `body` was built with).
// `tau` has DofCount() entries.
void GeneralisedForces(const DhModel& model, const double* q, const ContactBody& body,
                       std::span<const Wrench> wrenches_about_origins,
                       Eigen::Ref<Eigen::VectorXd> tau);

// Mocap motion (or any): the group wrenches about their proximal pivots, in group axes.
GroupWrenchSeries ComputeGroupWrenches(const ContactBody& body, const ForcesAtFrame& forces_at);
GroupWrenchSeries ComputeGroupWrenches(const ContactBody& body, const ForcesByFrame& forces);

// dq/dt of a history at `fps`: central differences (q(k+1) - q(k-1)) fps / 2 inside, the
// second-order one-sided formula (-3 q0 + 4 q1 - q2) fps / 2 at the ends (first order for a
// two-step history, zero for one step). DOFs x steps.
Eigen::MatrixXd JointRates(const JointAngleHistory& history, double fps);

}  // namespace mannequin
