// Inverse kinematics of a DH model over a whole motion (SPEC 6.8): a motion's control points
// (14 joint centres + the 10 groups' offset points, scan axes) become a joint-angle history of
// the model, every DOF (the global chain included) fitted per frame.
//
// Per frame f, with q the model's DofCount() values and FK_p(q) control point p in scan axes
// (kinematics/forward_kinematics.h):
//   joint j (present):   w_j * (FK_j(q) - c_fj)                                       (3, robust)
//   twist of group g (its three points present in the targets; SPEC 6.2's frame):
//     e1 = unit(FK_end - FK_start), e2(q) = unit part of FK_offset - FK_start normal to e1,
//     e2'(q) = cos(phi_g) e2 + sin(phi_g) e1 x e2   (the model's e2 turned by the group's
//                                                   constant twist offset phi_g about e1),
//     t_g = the same e2 of the targets' three points,
//     w_twist * (e2'(q) - t_g)                                                       (3, robust)
//   prior:  w_i * (q_i - q_prev,i) for every free DOF i (q_prev: the previous frame's
//           solution; for the first frame the start posture)                        (1 each)
// with q bounded by the model's limits (DhDof::limits) when IkOptions::use_limits. Frames are
// solved in order, each started from the previous solution, so angles stay continuous: an
// unlimited revolute DOF is never wrapped to (-pi, pi] and may run past it (unwrapped).
//
// The first frame's start (when no start_q is given). A limb (shoulder-elbow-wrist,
// hip-knee-ankle) reaches the same far joint bent either way with its upper segment turned
// half a turn: a solve from the straight T-pose takes whichever side its first step leans to,
// and with limits it then stays at the bound (an elbow at -15 deg for a whole motion). So:
// the global chain by a rigid fit to the trunk joints from several headings; then each limb's
// DOFs alone (those that move its middle or far joint, not its root) from every pair of start
// values of its two branch DOFs, found from the model's Jacobians: the upper segment's turn
// about its own axis (a quarter-turn grid, or within its limits) and the middle joint's bend
// (+-0.5 rad, within its limits); the lowest cost kept. A straight limb's branch is then picked
// by its twist target, whose offset is not known before the fit below: the offsets are first
// seeded, per limb from its most bent frame solved from the joints alone (the bend fixes the
// upper segment's turn whatever the marker set), the pelvis's from the trunk's rigid fit (its
// turn about the hip axis is its pitch, which the spine's DOFs would otherwise take from
// the legs); the first frame's start is redone with the fitted offsets.
//
// Twist offsets. A marker set's offset points are not the model's: the angle between the two
// e2 directions about a group's long axis is a property of the subject and the marker set,
// constant over the motion, not an error. IkOptions::twist_offset gives it; when it is not
// given, SolveInverseKinematics fits it once first, over an evenly spread subset of the
// frames: solve them with the current offsets (the seeds at first), take per group the circular
// mean of the twist left, weighted by how well the joints alone fix the group's turn about its axis
// (a bent elbow fixes the upper arm's), add it to the offset; four passes (the first at the full
// twist weight, the rest at a fifth; started from the seeds above). Where only the twist target
// fixes a turn (a forearm's own twist DOF) the DOF follows it and the offset stays near 0. The
// fitted (or given) offsets are in IkResult::twist_offset, so that a caller (retarget) can reuse
// them for another solve of the same motion.
//
// Near a singular pose (a limb straight with its twist target missing, a DOF no present
// target sees) the prior holds the DOF at its previous value; the result names the frames and
// DOFs. DOFs that move no control point at all (e.g. the ankles of the full-body template,
// whose feet carry no control point) are held at their start value and listed once.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/control_points.h"
#include "calib/loss_and_priors.h"
#include "calib/solver.h"
#include "kinematics/dh_model.h"
#include "kinematics/joint_angle_history.h"

namespace mannequin {

// N flags, all true.
template <int N>
constexpr std::array<bool, N> AllTrue() {
  std::array<bool, N> p{};
  for (bool& x : p) x = true;
  return p;
}

// The targets of one frame: control points 1-24 of SPEC 3 in scan axes (m).
struct IkFrameTargets {
  int source_frame = 0;   // frame number in the source (reports, history rows)
  JointTargets joints{};  // control points 1-14, kJoints order
  std::array<bool, kJointCount> joint_present = AllTrue<kJointCount>();
  std::array<Eigen::Vector3d, kGroupCount> offset_points{};  // control points 15-24, kGroups
  std::array<bool, kGroupCount> offset_present = AllTrue<kGroupCount>();

  // True when all 14 joint centres are present.
  bool AllJointsPresent() const;
};

// Every step of a control-point series as ik targets, step k labelled source_frames[k]
// (empty: k). `missing` (series layout, 1 = missing; empty: none) leaves a point out of its
// frame. A series of 14 points has no offset points (every offset_present false). Throws
// Error (field: the control point name) when the series has fewer than 14 points per step or
// a present point is not finite.
std::vector<IkFrameTargets> IkTargetsOfSeries(const ControlPointSeries& series,
                                              const std::vector<int>& source_frames = {},
                                              const std::vector<std::uint8_t>& missing = {});

struct IkOptions {
  // Weight of each joint centre's residual (kJoints order); 0 leaves a joint out.
  JointWeights joint_weight = AllJointsWeighted();
  // Weight (m) of each group's twist residual (a unit-vector difference): a lever arm, so
  // that 1 deg of twist weighs as 0.05 m * 0.0175 = 0.9 mm of joint residual. 0: no twist.
  double twist_weight = 0.05;
  // Weight (m/rad) of the prior toward the previous frame on a revolute DOF: small beside the
  // joints (a 0.3 m limb moves its far joint 0.3 m/rad: the solution lags a steady motion by
  // (w / 0.3)^2 of a frame's step), enough that noise n does not swing what the joints hardly
  // see (at most n / 2w per frame: 0.6 deg for 2 mm).
  double prior_weight = 0.1;
  // Weight (1, m/m) of the same prior on a prismatic DOF (the global translation).
  double prismatic_prior_weight = 0.1;
  // Robust loss on the joint and twist residuals (kNone: plain squares; kCauchy/kHuber for
  // motions with marker swaps or gaps filled badly).
  LossOptions loss;
  // Bound every DOF that has limits in the model file by them.
  bool use_limits = true;
  // DOFs the solve may change (model DOF order); empty = all. The others keep their start
  // value (start_q, else 0) in every frame: retarget re-solves one leg chain this way.
  std::vector<bool> free_dofs;
  // Constant twist per group (radians, kGroups order): the angle from the model's offset
  // direction e2 to the targets' about the group's long axis. nullopt: fitted first (above).
  std::optional<std::array<double, kGroupCount>> twist_offset;
  // Frames (evenly spread over the motion) the twist-offset fit solves; all when fewer.
  int twist_fit_frames = 60;
  // A DOF is "held by the prior" in a frame when, after the DOFs the pivoted LDL^T of the
  // data's J^T J takes first, a unit of it changes the fit by less than this (m/rad, or m/m):
  // one DOF is named per direction the targets do not see (which one, among equivalent DOFs
  // such as the spine's, is the factorisation's choice).
  double singular_stiffness = 0.001;
  // Solver limits of every frame after the first (the warm start is good: few iterations).
  SolverOptions solver = {.max_iterations = 20,
                          .function_tolerance = 1e-8,
                          .parameter_tolerance = 1e-8,
                          .gradient_tolerance = 1e-12,
                          .normal_equations = true};
  // Solver limits of the first frame and of the twist-offset fit's frames (started far from
  // the solution).
  SolverOptions first_frame_solver = {.max_iterations = 300,
                                      .function_tolerance = 1e-10,
                                      .parameter_tolerance = 1e-10,
                                      .normal_equations = true};
  // Called after each solved frame with (frames done, frames in all); may be empty.
  std::function<void(int, int)> progress;

  // Throws Error ("ik options: ...") on a negative or non-finite weight, bad limits.
  void Check() const;
};

// One joint's residual statistics over the motion.
struct IkJointError {
  std::string name;   // joint name (SPEC 3)
  double rms = 0.0;   // m, over the frames where it is present
  double max = 0.0;   // m
  int max_frame = 0;  // source frame of the max
  int frames = 0;     // frames where it was present
};

// One group's twist error (angle between e2'(q) and the targets' e2 about the long axis).
struct IkTwistError {
  std::string name;         // group name
  double offset_deg = 0.0;  // the constant twist offset used (degrees)
  double rms_deg = 0.0;     // after the offset, over the frames where it was measured
  double max_deg = 0.0;
  int frames = 0;  // frames with its three target points present
};

// One frame of the solve.
struct IkFrameFit {
  int source_frame = 0;
  double rms = 0.0, max = 0.0;                        // m, over its present joints
  std::array<double, kJointCount> joint_error{};      // m; NaN when the joint is missing
  std::array<double, kGroupCount> twist_error_deg{};  // degrees; NaN when not measured
  int iterations = 0;
  std::string termination;         // Ceres' termination type
  std::vector<int> held_by_prior;  // DOF indices the targets did not pin (singular pose)
};

// Per DOF over the motion.
struct IkDofSummary {
  std::string name;
  double max_step = 0.0;         // largest |q_f - q_f-1| (rad or m)
  int max_step_frame = 0;        // source frame where it happened (the later of the two)
  int frames_at_limit = 0;       // frames with q within 1e-4 of a bound
  int frames_held_by_prior = 0;  // frames where the targets did not pin it
  bool moves_nothing = false;    // moves no control point: held at its start value
};

struct IkResult {
  JointAngleHistory history;         // one row per target frame, the model's dofs, rate set
                                     // by the caller (SolveInverseKinematics leaves 0)
  std::vector<int> source_frames;    // per history row
  std::vector<IkFrameFit> frames;    // per history row
  std::vector<IkJointError> joints;  // kJoints order
  std::vector<IkTwistError> twist;   // kGroups order
  std::array<double, kGroupCount> twist_offset{};  // radians, used (given or fitted)
  bool twist_offset_fitted = false;                // true: fitted by this call
  std::vector<IkDofSummary> dofs;                  // model DOF order
  double rms = 0.0;            // m, joint residuals over all frames and present joints
  double max = 0.0;            // m
  double twist_rms_deg = 0.0;  // over all groups and frames
  // Totals over the frames: iterations, initial and final costs summed, the first frame's
  // termination unless a later one did not converge; time_s is the whole call (wall clock).
  SolveSummary solver;
  int frames_not_converged = 0;  // frames whose solve stopped at the iteration limit
};

// Solves every frame of `frames` in order (see above). `model` finalized, with the 14 joint
// control points (offset points optional: no twist residual for a group without one).
// start_q (DofCount() values) starts the first frame and gives the value of held DOFs;
// nullptr: q = 0 and the first frame's global chain from the rigid fit. Throws Error when the
// options are invalid, free_dofs or start_q has the wrong size, a start value is outside its
// limits, the model lacks a joint control point, a limit excludes q = 0 (field: the DOF), or
// no frame holds all 14 joints (field "joints").
IkResult SolveInverseKinematics(const DhModel& model, const std::vector<IkFrameTargets>& frames,
                                const IkOptions& options = {},
                                const std::vector<double>* start_q = nullptr);

// The twist angle (radians, (-pi, pi]) from direction `from` to `to` about `axis` (unit), both
// taken normal to the axis: the measure of IkTwistError.
double TwistAngleAbout(const Eigen::Vector3d& axis, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& to);

}  // namespace mannequin
