// Planted feet of a retargeted motion (SPEC 6.9): where the motion's foot is planted (stance:
// the source ankle slow and near the floor), the target's ankle is held at its floor level and
// at its position at the stance's first frame by re-solving that leg's chain, blended in before
// and out after the stance; elsewhere the angles are the motion's. Plus the figures that say
// how well it worked: foot skating (largest horizontal drift of a planted ankle within a
// stance) and floor penetration (how far an ankle sinks below its floor level).
//
// Stance detection uses only the motion itself, so that no constant is tuned to one file:
//  - speed: the ankle's speed by central differences over +-smoothing_s (noise of a 120 Hz
//    capture would otherwise dominate), below stance_speed leg lengths per second;
//  - height: the ankle within stance_height leg lengths of its floor level, a low percentile
//    of its own height over the motion (the stance foot's ankle);
//  - frames: runs of at least min_stance_s seconds.
// The leg's chain is re-solved through a LegChainSolver the caller provides (the inverse
// kinematics of calib/, which this floor does not link): this file decides what is planted
// where, the solver how the leg reaches it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <vector>

#include "body/body_model.h"
#include "kinematics/dh_model.h"
#include "kinematics/joint_angle_history.h"

namespace mannequin {

struct StanceOptions {
  // Largest ankle speed of a planted foot, in leg lengths (hip-to-ankle) per second.
  double stance_speed = 0.25;
  // Largest height of a planted ankle above its floor level, in leg lengths.
  double stance_height = 0.06;
  // Half-width (s) of the central difference that gives the speed.
  double smoothing_s = 0.025;
  // Shortest stance (s); shorter runs of slow, low frames are noise.
  double min_stance_s = 0.08;
  // The ankle's floor level is this quantile of its height over the motion.
  double floor_quantile = 0.05;

  void Check() const;  // throws Error on a non-positive or out-of-range value
};

// Frames [begin, end) of one stance.
struct Stance {
  int begin = 0;
  int end = 0;
};

struct FootStances {
  std::array<std::vector<Stance>, kSideCount> stances;  // right, left; in frame order
  std::array<double, kSideCount> ankle_floor_z{};       // the ankle's floor level (m, scan z)
};

// Stances of both feet from the ankle tracks (scan axes, one position per frame) of a motion
// sampled at `rate_hz`, for a body whose legs are `leg_length` (m) long. Throws Error when the
// tracks differ in length, or the rate or leg length are not positive.
FootStances DetectStances(const std::array<std::vector<Eigen::Vector3d>, kSideCount>& ankles,
                          double rate_hz, double leg_length, const StanceOptions& options = {});

struct FootFigures {
  int stance_count = 0;  // stances of both feet
  // Largest horizontal distance (m) of an ankle from its position at its stance's first
  // frame, over every frame of every stance: right, left, and the larger.
  std::array<double, kSideCount> skating_per_foot{};
  double skating = 0.0;
  // Largest depth (m) of an ankle below its floor level over all frames (0: never below).
  double floor_penetration = 0.0;
};

// The figures of `ankles` with `stances` (e.g. the source's) and the ankles' floor levels
// `ankle_floor_z` (right, left).
FootFigures MeasureFeet(const std::array<std::vector<Eigen::Vector3d>, kSideCount>& ankles,
                        const FootStances& stances,
                        const std::array<double, kSideCount>& ankle_floor_z);

// One contiguous run of frames of one leg to re-solve: at frame begin + i its ankle should be
// at ankle_goal[i] (scan axes), by changing only `free_dofs` of the model.
struct LegChainGoals {
  int side = 0;                             // 0 right, 1 left
  std::vector<int> free_dofs;               // the leg's chain (LegChainDofs)
  int begin = 0;                            // first frame
  std::vector<Eigen::Vector3d> ankle_goal;  // one per frame from begin on
  // How much of the plant each frame holds (0 free .. 1 planted), for a solver that wants it.
  std::vector<double> weight;
};

// Re-solves the frames of `goals` in `history` (in place): the leg's DOFs move the ankle to
// its goals, the other DOFs are left as they are.
using LegChainSolver =
    std::function<void(const DhModel& model, const LegChainGoals& goals, JointAngleHistory&)>;

// The DOFs that move the `side` ankle but not that side's hip (hip and knee DOFs, not the
// pelvis link that places the hip): ancestors of the ankle's control point DOF, less the hip's
// DOF and its ancestors. Throws Error when the model lacks the hip or ankle or no DOF is left.
std::vector<int> LegChainDofs(const DhModel& model, int side);

struct FootPlantOptions {
  // Seconds of blending before a stance (from the free ankle to the planted one) and after it.
  double blend_s = 0.1;

  void Check() const;  // throws Error on a negative value
};

struct FootPlantResult {
  int stances = 0;          // stances planted
  int frames_resolved = 0;  // frames the solver re-solved (both legs)
};

// Holds the target's ankles: for every stance in `stances` (frames of `history`), the ankle of
// `model` at `history`'s stance start, at height ankle_floor_z[side], through `solve`. Throws
// Error when the history does not fit the model or has no rate.
FootPlantResult PlantFeet(const DhModel& model, const FootStances& stances,
                          const std::array<double, kSideCount>& ankle_floor_z,
                          JointAngleHistory& history, const LegChainSolver& solve,
                          const FootPlantOptions& options = {});

// The feet of one retargeted motion, for its report.
struct RetargetedFeet {
  FootStances stances;    // the source's stances (frames of the history)
  FootFigures source;     // the source's ankles with its stances and its ankles' floor levels
  FootFigures before;     // the target's ankles, root scaled, the motion's angles
  FootFigures after;      // the same after planting (== before when the feet are free)
  FootPlantResult plant;  // what was re-solved
  std::array<double, kSideCount> target_ankle_floor_z{};  // the target's ankle floor levels
  double floor_z = 0.0;                                   // the floor (scan z, m)
  bool floor_from_capture = false;  // the capture's floor (else the ankles less their height)
};

}  // namespace mannequin
