// Cost functions of the inverse kinematics (calib/inverse_kinematics.h gives the residuals).
// Internal to calib/. Every residual block of a frame's problem reads the same forward
// kinematics: a KinematicsCache computes it once per parameter vector (Ceres evaluates all
// blocks at one point before it moves), and each point's analytic Jacobian
// (kinematics/dof_jacobian.h) only when a block asks for it.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <array>
#include <vector>

#include "body/body_model.h"
#include "core/rigid_transform.h"
#include "kinematics/dh_model.h"

namespace mannequin::ik_detail {

using Vec3 = Eigen::Vector3d;
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// Forward kinematics of the model at q = base with q[free[k]] = x[k], for the control points
// the problem reads.
class KinematicsCache {
 public:
  // `base`: the value of every DOF (the fixed ones keep theirs). `free`: DOF indices varied.
  KinematicsCache(const DhModel& model, std::vector<int> free, std::vector<double> base);

  // Recomputes the frames when x differs from the last x.
  void Update(const double* x);
  // Control point `index` (into model.control_points) in scan axes.
  const Vec3& Point(int index);
  // Its 3 x free.size() Jacobian in scan axes.
  const PointJacobian& Jacobian(int index);

  int FreeCount() const { return static_cast<int>(free_.size()); }
  const std::vector<int>& free() const { return free_; }
  std::vector<double>& base() { return base_; }
  // The full q at the last x.
  const std::vector<double>& q() const { return q_; }

 private:
  const DhModel& model_;
  std::vector<int> free_;
  std::vector<int> free_index_;  // per DOF: index into free_, or -1
  std::vector<double> base_, q_, last_x_;
  bool valid_ = false;
  std::vector<RigidTransform<double>> frames_;
  std::vector<Vec3> points_;
  std::vector<PointJacobian> jacobians_;
  std::vector<char> point_valid_, jacobian_valid_;
};

// What the cost functions read of the frame being solved.
struct FrameContext {
  std::array<Vec3, kJointCount> joints{};
  std::array<bool, kJointCount> joint_present{};
  std::array<Vec3, kGroupCount> target_e2{};  // the targets' e2 per group (unit)
  std::array<bool, kGroupCount> twist_present{};
  std::array<double, kGroupCount> cos_offset{}, sin_offset{};  // of the twist offsets
  std::vector<double> previous;                                // prior centre, per free DOF
  double twist_scale = 1.0;                                    // multiplies the twist weight
  double prior_scale = 1.0;  // multiplies every prior weight (a frame far from its start: ~0)
};

// Joint residual (3): w * (FK_j(q) - c_j); zero when the joint is missing in the frame.
class JointCentreCost : public ceres::CostFunction {
 public:
  JointCentreCost(KinematicsCache* cache, const FrameContext* frame, int joint, int point,
                  double weight);
  bool Evaluate(double const* const* x, double* residual, double** jacobian) const override;

 private:
  KinematicsCache* cache_;
  const FrameContext* frame_;
  int joint_, point_;
  double weight_;
};

// The model's e2 of a group (SPEC 6.2) from its start, end and offset points, turned by the
// twist offset about the long axis: e2' = c e2 + s (e1 x e2).
template <typename T>
Eigen::Matrix<T, 3, 1> TurnedE2(const Eigen::Matrix<T, 3, 1>& start,
                                const Eigen::Matrix<T, 3, 1>& end,
                                const Eigen::Matrix<T, 3, 1>& offset, double c, double s) {
  const Eigen::Matrix<T, 3, 1> e1 = (end - start).normalized();
  const Eigen::Matrix<T, 3, 1> v = offset - start;
  const Eigen::Matrix<T, 3, 1> e2 = (v - v.dot(e1) * e1).normalized();
  return T(c) * e2 + T(s) * e1.cross(e2);
}

// Twist residual of group g (3): s w * (e2'(q) - t_g), s the context's twist_scale; zero when
// not measured in the frame.
class TwistCost : public ceres::CostFunction {
 public:
  TwistCost(KinematicsCache* cache, const FrameContext* frame, int group, std::array<int, 3> points,
            double weight);
  bool Evaluate(double const* const* x, double* residual, double** jacobian) const override;

 private:
  KinematicsCache* cache_;
  const FrameContext* frame_;
  int group_;
  std::array<int, 3> points_;  // start, end, offset (indices into model.control_points)
  double weight_;
};

// Prior toward the previous frame (one per free DOF): s w_k * (x_k - previous_k), s the
// context's prior_scale.
class PreviousFramePriorCost : public ceres::CostFunction {
 public:
  PreviousFramePriorCost(const FrameContext* frame, std::vector<double> weights);
  bool Evaluate(double const* const* x, double* residual, double** jacobian) const override;

 private:
  const FrameContext* frame_;
  std::vector<double> weights_;
};

}  // namespace mannequin::ik_detail
