// The rigid three-point frame of SPEC 6.2: a group's two end control points P1, P2 and its
// offset point P3 fix an orthonormal frame that moves with the group.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <string>
#include <string_view>

#include "core/rigid_transform.h"

namespace mannequin {

// Relative tolerance for degenerate frames. Coincident ends: |P2-P1| <= tol * size, where
// size is the largest of the three pairwise distances and of the points' distances from the
// origin (so a frame far from the origin is judged against the rounding it carries).
// Collinear: the distance of P3 from the P1-P2 line <= tol * max(|P2-P1|, |P3-P1|), i.e. the
// sine of the angle at P1 is below tol (this also catches P3 on P1 or on P2). 1e-9 is far above
// double rounding (1e-16 relative) and far below any real offset point (sines of ~0.1 or
// more), so it flags only frames whose e2 would be mostly rounding noise.
inline constexpr double kThreePointFrameTolerance = 1e-9;

struct ThreePointFrame {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  // O: P3 projected on the P1-P2 line
  // E: rows e1 (P1 -> P2), e2 (O -> P3), e3 = e1 x e2. It maps world directions to frame
  // coordinates (x = E (X - O)); its transpose maps back (X = O + E^T x).
  Eigen::Matrix3d frame_from_world = Eigen::Matrix3d::Identity();

  Eigen::Vector3d ToFrame(const Eigen::Vector3d& p_in_world) const {
    return frame_from_world * (p_in_world - origin);
  }
  Eigen::Vector3d ToWorld(const Eigen::Vector3d& p_in_frame) const {
    return origin + frame_from_world.transpose() * p_in_frame;
  }
  // The frame as a rigid transform: X = O + E^T x.
  RigidTransform<double> WorldFromFrame() const { return {frame_from_world.transpose(), origin}; }
};

enum class FrameDefect {
  kNone,
  kCoincidentEnds,   // P1 and P2 (nearly) the same point: no e1
  kCollinearOffset,  // P3 on (or nearly on) the P1-P2 line, or on P1 or P2: no e2
};

// What is wrong with the three points, if anything (see kThreePointFrameTolerance).
FrameDefect CheckThreePointFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                 const Eigen::Vector3d& p3,
                                 double relative_tolerance = kThreePointFrameTolerance);

// Where a frame comes from, for the error message: the group's name and the 0-based data
// time step (shown 1-based as the data file's line too).
struct FrameContext {
  std::string_view group;  // e.g. "right_lower_arm"
  int step = -1;           // 0-based time step; -1 when not from a series
};

// SPEC 6.2. Throws mannequin::Error naming the group and the time step when the frame is
// degenerate (non-finite points count as degenerate too).
ThreePointFrame MakeThreePointFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                    const Eigen::Vector3d& p3, const FrameContext& context = {},
                                    double relative_tolerance = kThreePointFrameTolerance);

// The instantaneous rigid motion (twist) of a three-point frame whose points move with
// velocities dP1, dP2, dP3: the origin's velocity dO/dt and the angular velocity w, both in
// world axes, so that a point rigidly attached to the frame at X moves with dX/dt = dO/dt +
// w x (X - O). With d12 = P2 - P1 and lambda, O, e1, e2, e3 of SPEC 6.2 (differentiating
// each step of MakeThreePointFrame):
//   dlambda = ((dP3 - dP1).d12 + (P3 - P1).dd12 - 2 lambda d12.dd12) / |d12|^2,
//   dO = dP1 + dlambda d12 + lambda dd12,
//   de1 = (I - e1 e1^T) dd12 / |d12|,  de2 = (I - e2 e2^T) (dP3 - dO) / |P3 - O|,
//   de3 = de1 x e2 + e1 x de2,          w = (e1 x de1 + e2 x de2 + e3 x de3) / 2
// (for an orthonormal frame de_i = w x e_i, so sum e_i x de_i = 3w - sum (e_i.w) e_i = 2w).
// The same formula turns the Jacobians of the control points into the frame's (one call per
// column). The frame must not be degenerate (MakeThreePointFrame checks that).
struct FrameTwist {
  Eigen::Vector3d origin_velocity = Eigen::Vector3d::Zero();   // dO/dt
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  // w, world axes
};
FrameTwist ThreePointFrameTwist(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                const Eigen::Vector3d& p3, const Eigen::Vector3d& dp1,
                                const Eigen::Vector3d& dp2, const Eigen::Vector3d& dp3);

// "group right_lower_arm, time step 12 (data line 13)" as used in error messages.
std::string DescribeFrameContext(const FrameContext& context);

}  // namespace mannequin
