#include "retarget/three_point_frame.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace mannequin {

FrameDefect CheckThreePointFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                 const Eigen::Vector3d& p3, double relative_tolerance) {
  const Eigen::Vector3d d12 = p2 - p1;
  const Eigen::Vector3d d13 = p3 - p1;
  const double l12 = d12.norm();
  const double l13 = d13.norm();
  const double size = std::max({l12, l13, (p3 - p2).norm(), p1.norm(), p2.norm(), p3.norm()});
  if (!std::isfinite(size)) return FrameDefect::kCoincidentEnds;
  if (!(l12 > relative_tolerance * size) || size == 0.0) return FrameDefect::kCoincidentEnds;
  // |d12 x d13| = l12 l13 sin(angle at P1); it also vanishes when P3 sits on P1.
  if (!(d12.cross(d13).norm() > relative_tolerance * l12 * std::max(l13, l12)))
    return FrameDefect::kCollinearOffset;
  return FrameDefect::kNone;
}

std::string DescribeFrameContext(const FrameContext& context) {
  std::string out =
      "group " + (context.group.empty() ? std::string("?") : std::string(context.group));
  if (context.step >= 0) {
    out += ", time step " + std::to_string(context.step) + " (data line " +
           std::to_string(context.step + 1) + ")";
  }
  return out;
}

ThreePointFrame MakeThreePointFrame(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                    const Eigen::Vector3d& p3, const FrameContext& context,
                                    double relative_tolerance) {
  switch (CheckThreePointFrame(p1, p2, p3, relative_tolerance)) {
    case FrameDefect::kNone:
      break;
    case FrameDefect::kCoincidentEnds:
      throw Error(DescribeFrameContext(context) +
                  ": degenerate three-point frame: the two end control points coincide (or "
                  "are not finite)");
    case FrameDefect::kCollinearOffset:
      throw Error(DescribeFrameContext(context) +
                  ": degenerate three-point frame: the offset control point lies on the line "
                  "through the two end points");
  }
  // SPEC 6.2: lambda = (P3-P1).(P2-P1) / |P2-P1|^2, O = P1 + lambda (P2-P1),
  // e1 = (P2-P1)/|P2-P1|, e2 = (P3-O)/|P3-O|, e3 = e1 x e2, E = rows (e1, e2, e3).
  const Eigen::Vector3d d12 = p2 - p1;
  const double lambda = (p3 - p1).dot(d12) / d12.squaredNorm();
  ThreePointFrame frame;
  frame.origin = p1 + lambda * d12;
  const Eigen::Vector3d e1 = d12.normalized();
  const Eigen::Vector3d e2 = (p3 - frame.origin).normalized();
  frame.frame_from_world.row(0) = e1.transpose();
  frame.frame_from_world.row(1) = e2.transpose();
  frame.frame_from_world.row(2) = e1.cross(e2).transpose();
  return frame;
}

FrameTwist ThreePointFrameTwist(const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                                const Eigen::Vector3d& p3, const Eigen::Vector3d& dp1,
                                const Eigen::Vector3d& dp2, const Eigen::Vector3d& dp3) {
  const Eigen::Vector3d d12 = p2 - p1;
  const Eigen::Vector3d dd12 = dp2 - dp1;
  const double l12_squared = d12.squaredNorm();
  const double lambda = (p3 - p1).dot(d12) / l12_squared;
  const double dlambda =
      ((dp3 - dp1).dot(d12) + (p3 - p1).dot(dd12) - 2.0 * lambda * d12.dot(dd12)) / l12_squared;
  const Eigen::Vector3d origin = p1 + lambda * d12;
  FrameTwist twist;
  twist.origin_velocity = dp1 + dlambda * d12 + lambda * dd12;
  const double l12 = std::sqrt(l12_squared);
  const Eigen::Vector3d e1 = d12 / l12;
  const Eigen::Vector3d u = p3 - origin;
  const double lu = u.norm();
  const Eigen::Vector3d e2 = u / lu;
  const Eigen::Vector3d e3 = e1.cross(e2);
  const Eigen::Vector3d de1 = (dd12 - e1 * e1.dot(dd12)) / l12;
  const Eigen::Vector3d du = dp3 - twist.origin_velocity;
  const Eigen::Vector3d de2 = (du - e2 * e2.dot(du)) / lu;
  const Eigen::Vector3d de3 = de1.cross(e2) + e1.cross(de2);
  twist.angular_velocity = 0.5 * (e1.cross(de1) + e2.cross(de2) + e3.cross(de3));
  return twist;
}

}  // namespace mannequin
