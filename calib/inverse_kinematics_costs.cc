#include "calib/inverse_kinematics_costs.h"

#include <algorithm>
#include <cstring>

#include "kinematics/dof_jacobian.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin::ik_detail {

KinematicsCache::KinematicsCache(const DhModel& model, std::vector<int> free,
                                 std::vector<double> base)
    : model_(model), free_(std::move(free)), base_(std::move(base)) {
  free_index_.assign(model.dofs.size(), -1);
  for (int k = 0; k < FreeCount(); ++k) free_index_[free_[k]] = k;
  q_ = base_;
  last_x_.assign(free_.size(), 0.0);
  frames_.resize(model.dofs.size());
  points_.resize(model.control_points.size());
  jacobians_.assign(model.control_points.size(), PointJacobian::Zero(3, FreeCount()));
  point_valid_.assign(model.control_points.size(), 0);
  jacobian_valid_.assign(model.control_points.size(), 0);
}

void KinematicsCache::Update(const double* x) {
  const size_t bytes = free_.size() * sizeof(double);
  if (valid_ && std::memcmp(x, last_x_.data(), bytes) == 0) return;
  std::memcpy(last_x_.data(), x, bytes);
  q_ = base_;
  for (int k = 0; k < FreeCount(); ++k) q_[free_[k]] = x[k];
  ComputeDofFrames<double>(model_, q_.data(), nullptr, nullptr, frames_.data());
  std::fill(point_valid_.begin(), point_valid_.end(), 0);
  std::fill(jacobian_valid_.begin(), jacobian_valid_.end(), 0);
  valid_ = true;
}

const Vec3& KinematicsCache::Point(int index) {
  if (!point_valid_[index]) {
    points_[index] = ControlPointInScan(model_, frames_.data(), model_.control_points[index]);
    point_valid_[index] = 1;
  }
  return points_[index];
}

// dp/dq_j = z_j x (p - pivot_j) (revolute) or z_j (prismatic) along the point's chain
// (kinematics/dof_jacobian.h), for the free DOFs only, then to scan axes.
const PointJacobian& KinematicsCache::Jacobian(int index) {
  PointJacobian& jacobian = jacobians_[index];
  if (jacobian_valid_[index]) return jacobian;
  const DhControlPoint& point = model_.control_points[index];
  const Vec3 p = ControlPointInModel(frames_.data(), point);
  jacobian.setZero();
  for (int j = point.dof; j >= 0; j = model_.dofs[j].parent) {
    const int k = free_index_[j];
    if (k < 0) continue;
    const DofAxis axis = DofJointAxis(model_, frames_.data(), j);
    jacobian.col(k) = model_.dofs[j].type == DofType::kRevolute
                          ? Vec3(axis.direction.cross(p - axis.pivot))
                          : axis.direction;
  }
  jacobian = model_.scan_from_model * jacobian;
  jacobian_valid_[index] = 1;
  return jacobian;
}

JointCentreCost::JointCentreCost(KinematicsCache* cache, const FrameContext* frame, int joint,
                                 int point, double weight)
    : cache_(cache), frame_(frame), joint_(joint), point_(point), weight_(weight) {
  set_num_residuals(3);
  mutable_parameter_block_sizes()->push_back(cache->FreeCount());
}

bool JointCentreCost::Evaluate(double const* const* x, double* residual, double** jacobian) const {
  const int m = cache_->FreeCount();
  if (!frame_->joint_present[joint_]) {
    std::fill(residual, residual + 3, 0.0);
    if (jacobian != nullptr && jacobian[0] != nullptr)
      std::fill(jacobian[0], jacobian[0] + 3 * m, 0.0);
    return true;
  }
  cache_->Update(x[0]);
  Eigen::Map<Vec3> r(residual);
  r = weight_ * (cache_->Point(point_) - frame_->joints[joint_]);
  if (jacobian != nullptr && jacobian[0] != nullptr) {
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>>(jacobian[0], 3, m) =
        weight_ * cache_->Jacobian(point_);
  }
  return true;
}

TwistCost::TwistCost(KinematicsCache* cache, const FrameContext* frame, int group,
                     std::array<int, 3> points, double weight)
    : cache_(cache), frame_(frame), group_(group), points_(points), weight_(weight) {
  set_num_residuals(3);
  mutable_parameter_block_sizes()->push_back(cache->FreeCount());
}

// The residual is a function of the three points (9 numbers): differentiated by a Jet over
// them, then chained with the points' analytic Jacobians.
bool TwistCost::Evaluate(double const* const* x, double* residual, double** jacobian) const {
  const int m = cache_->FreeCount();
  const bool want = jacobian != nullptr && jacobian[0] != nullptr;
  if (!frame_->twist_present[group_]) {
    std::fill(residual, residual + 3, 0.0);
    if (want) std::fill(jacobian[0], jacobian[0] + 3 * m, 0.0);
    return true;
  }
  cache_->Update(x[0]);
  using Jet = ceres::Jet<double, 9>;
  using Vec3J = Eigen::Matrix<Jet, 3, 1>;
  std::array<Vec3J, 3> p;
  for (int i = 0; i < 3; ++i) {
    const Vec3& point = cache_->Point(points_[i]);
    for (int c = 0; c < 3; ++c) p[i][c] = Jet(point[c], 3 * i + c);
  }
  const Vec3J e2 =
      TurnedE2<Jet>(p[0], p[1], p[2], frame_->cos_offset[group_], frame_->sin_offset[group_]);
  Eigen::Matrix<double, 3, 9> dr_dp;
  const double weight = weight_ * frame_->twist_scale;
  for (int c = 0; c < 3; ++c) {
    residual[c] = weight * (e2[c].a - frame_->target_e2[group_][c]);
    dr_dp.row(c) = weight * e2[c].v.transpose();
  }
  if (want) {
    Eigen::Matrix<double, 3, Eigen::Dynamic> j =
        Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, m);
    for (int i = 0; i < 3; ++i) j += dr_dp.middleCols<3>(3 * i) * cache_->Jacobian(points_[i]);
    Eigen::Map<Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>>(jacobian[0], 3, m) = j;
  }
  return true;
}

PreviousFramePriorCost::PreviousFramePriorCost(const FrameContext* frame,
                                               std::vector<double> weights)
    : frame_(frame), weights_(std::move(weights)) {
  set_num_residuals(static_cast<int>(weights_.size()));
  mutable_parameter_block_sizes()->push_back(static_cast<int>(weights_.size()));
}

bool PreviousFramePriorCost::Evaluate(double const* const* x, double* residual,
                                      double** jacobian) const {
  const int m = static_cast<int>(weights_.size());
  const double scale = frame_->prior_scale;
  for (int k = 0; k < m; ++k) {
    residual[k] = scale * weights_[k] * (x[0][k] - frame_->previous[k]);
  }
  if (jacobian != nullptr && jacobian[0] != nullptr) {
    std::fill(jacobian[0], jacobian[0] + m * m, 0.0);
    for (int k = 0; k < m; ++k) jacobian[0][k * m + k] = scale * weights_[k];
  }
  return true;
}

}  // namespace mannequin::ik_detail
