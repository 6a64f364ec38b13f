// Cost functors of the link-length calibration (calib/link_lengths.h gives the residuals and
// the parameter layout). Internal to calib/.
#pragma once

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Core>
#include <vector>

#include "calib/loss_and_priors.h"
#include "kinematics/dh_model.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin::link_length_detail {

using Vec3 = Eigen::Vector3d;

// Stride of the dynamic Jets (a joint's chain has up to ~40 varying scalars).
constexpr int kJetStride = 8;

// Control point positions in scan axes (model base at the scan origin, no global transform)
// for the lengths `values` of the `chain` entries of `free` and the angles `angles` of the
// posture DOFs `posture` (DOF indices); other lengths from the model, other q = 0.
template <typename T>
void PointsInScan(const DhModel& model, const std::vector<DhLengthRef>& free,
                  const std::vector<int>& chain, const T* const* values,
                  const std::vector<int>& posture, const T* const* angles,
                  const std::vector<int>& control_points,
                  std::vector<Eigen::Matrix<T, 3, 1>>& out) {
  const int n = model.DofCount();
  std::vector<T> q(n, T(0.0)), d(n), a(n);
  for (int i = 0; i < n; ++i) {
    d[i] = T(model.dofs[i].d);
    a[i] = T(model.dofs[i].a);
  }
  for (size_t k = 0; k < chain.size(); ++k) {
    const DhLengthRef& ref = free[chain[k]];
    (ref.parameter == 'd' ? d : a)[ref.dof] = values[k][0];
  }
  for (size_t k = 0; k < posture.size(); ++k) q[posture[k]] = angles[k][0];
  std::vector<RigidTransform<T>> frames(n);
  ComputeDofFrames<T>(model, q.data(), d.data(), a.data(), frames.data());
  out.resize(control_points.size());
  for (size_t c = 0; c < control_points.size(); ++c) {
    out[c] = ControlPointInScan(model, frames.data(), model.control_points[control_points[c]]);
  }
}

// Joint residual (3): w * (R(aa) * scan_from_model * FK_j(L, q) + t - (c + o)).
// Blocks: [0] angle-axis aa (3), [1] translation t (3), [2, 2+n) the n free lengths on the
// joint's chain (1 each), [2+n, 2+n+m) the m posture angles on it (1 each), [2+n+m] the
// offset o (3) for neck, pelvis_torso and hips of a scan.
struct JointCost {
  const DhModel* model;
  const std::vector<DhLengthRef>* free;
  std::vector<int> chain;    // indices into free
  std::vector<int> posture;  // DOF indices
  int control_point;
  Vec3 target;
  double weight;
  bool has_offset;

  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    const int n = static_cast<int>(chain.size());
    const int m = static_cast<int>(posture.size());
    std::vector<Eigen::Matrix<T, 3, 1>> points;
    PointsInScan<T>(*model, *free, chain, p + 2, posture, p + 2 + n, {control_point}, points);
    T rotated[3];
    ceres::AngleAxisRotatePoint(p[0], points[0].data(), rotated);
    for (int c = 0; c < 3; ++c) {
      T goal = T(target[c]);
      if (has_offset) goal += p[2 + n + m][c];
      r[c] = T(weight) * (rotated[c] + p[1][c] - goal);
    }
    return true;
  }

  static ceres::CostFunction* Create(const DhModel& model, const std::vector<DhLengthRef>& free,
                                     std::vector<int> chain, std::vector<int> posture,
                                     int control_point, const Vec3& target, double weight,
                                     bool has_offset) {
    const int n = static_cast<int>(chain.size());
    const int m = static_cast<int>(posture.size());
    auto* cost = new ceres::DynamicAutoDiffCostFunction<JointCost, kJetStride>(
        new JointCost{&model, &free, std::move(chain), std::move(posture), control_point, target,
                      weight, has_offset});
    cost->AddParameterBlock(3);
    cost->AddParameterBlock(3);
    for (int k = 0; k < n + m; ++k) cost->AddParameterBlock(1);
    if (has_offset) cost->AddParameterBlock(3);
    cost->SetNumResiduals(3);
    return cost;
  }
};

// Length prior (1): w * (L - start). Block: L (1).
struct LengthPriorCost {
  double start;
  double weight;

  template <typename T>
  bool operator()(const T* length, T* r) const {
    r[0] = T(weight) * (length[0] - T(start));
    return true;
  }
  static ceres::CostFunction* Create(double start, double weight) {
    return new ceres::AutoDiffCostFunction<LengthPriorCost, 1, 1>(
        new LengthPriorCost{start, weight});
  }
};

// Posture prior (1): w * q. Block: q (1).
struct PosturePriorCost {
  double weight;

  template <typename T>
  bool operator()(const T* q, T* r) const {
    r[0] = T(weight) * q[0];
    return true;
  }
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<PosturePriorCost, 1, 1>(new PosturePriorCost{weight});
  }
};

// The offset prior (3): OffsetPriorCost (calib/loss_and_priors.h), in scan axes.

// Ratio prior (n): w * (s_i L_i - r_i / sum(r) * sum_k s_k L_k). Blocks: L_1 .. L_n (1 each).
struct RatioPriorCost {
  std::vector<double> fractions;  // r_i / sum(r)
  std::vector<double> signs;
  double weight;

  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    T sum(0.0);
    for (size_t k = 0; k < signs.size(); ++k) sum += T(signs[k]) * p[k][0];
    for (size_t k = 0; k < signs.size(); ++k) {
      r[k] = T(weight) * (T(signs[k]) * p[k][0] - T(fractions[k]) * sum);
    }
    return true;
  }
  static ceres::CostFunction* Create(std::vector<double> fractions, std::vector<double> signs,
                                     double weight) {
    const int n = static_cast<int>(signs.size());
    auto* cost = new ceres::DynamicAutoDiffCostFunction<RatioPriorCost, kJetStride>(
        new RatioPriorCost{std::move(fractions), std::move(signs), weight});
    for (int k = 0; k < n; ++k) cost->AddParameterBlock(1);
    cost->SetNumResiduals(n);
    return cost;
  }
};

// Prior on the unobserved directions (k): w * N^T (L - start), N an n x k basis (orthonormal
// columns) of directions of the n lengths. Blocks: L_1 .. L_n (1 each).
struct NullSpacePriorCost {
  Eigen::MatrixXd basis;  // n x k
  std::vector<double> start;
  double weight;

  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    for (int c = 0; c < basis.cols(); ++c) {
      T sum(0.0);
      for (int k = 0; k < basis.rows(); ++k) sum += T(basis(k, c)) * (p[k][0] - T(start[k]));
      r[c] = T(weight) * sum;
    }
    return true;
  }
  static ceres::CostFunction* Create(Eigen::MatrixXd basis, std::vector<double> start,
                                     double weight) {
    const int n = static_cast<int>(basis.rows());
    const int k = static_cast<int>(basis.cols());
    auto* cost = new ceres::DynamicAutoDiffCostFunction<NullSpacePriorCost, kJetStride>(
        new NullSpacePriorCost{std::move(basis), std::move(start), weight});
    for (int i = 0; i < n; ++i) cost->AddParameterBlock(1);
    cost->SetNumResiduals(k);
    return cost;
  }
};

// Symmetry tie (1): w * (s_r L_r - s_l L_l). Blocks: L_r (1), L_l (1).
struct SymmetryCost {
  double sign_right, sign_left, weight;

  template <typename T>
  bool operator()(const T* right, const T* left, T* r) const {
    r[0] = T(weight) * (T(sign_right) * right[0] - T(sign_left) * left[0]);
    return true;
  }
  static ceres::CostFunction* Create(double sign_right, double sign_left, double weight) {
    return new ceres::AutoDiffCostFunction<SymmetryCost, 1, 1, 1>(
        new SymmetryCost{sign_right, sign_left, weight});
  }
};

// Stature prior (1): w * (measure(FK(L)) - ratio * H), measure = |p_a - p_b| or p_a.z (scan
// axes, model base at the origin, neutral posture). Blocks: the free lengths on the chains of a and
// b.
struct StatureCost {
  const DhModel* model;
  const std::vector<DhLengthRef>* free;
  std::vector<int> chain;
  std::vector<int> control_points;  // one (height) or two (distance)
  double expected;
  double weight;

  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::vector<Eigen::Matrix<T, 3, 1>> points;
    PointsInScan<T>(*model, *free, chain, p, {}, nullptr, control_points, points);
    const T measure = control_points.size() == 1 ? points[0].z() : (points[0] - points[1]).norm();
    r[0] = T(weight) * (measure - T(expected));
    return true;
  }
  static ceres::CostFunction* Create(const DhModel& model, const std::vector<DhLengthRef>& free,
                                     std::vector<int> chain, std::vector<int> control_points,
                                     double expected, double weight) {
    const int n = static_cast<int>(chain.size());
    auto* cost = new ceres::DynamicAutoDiffCostFunction<StatureCost, kJetStride>(new StatureCost{
        &model, &free, std::move(chain), std::move(control_points), expected, weight});
    for (int k = 0; k < n; ++k) cost->AddParameterBlock(1);
    cost->SetNumResiduals(1);
    return cost;
  }
};

}  // namespace mannequin::link_length_detail
