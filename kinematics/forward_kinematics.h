// DH forward kinematics (SPEC 5, 6.3), templated on the scalar so that Ceres autodiff can
// differentiate through it (T = double or ceres::Jet). One call computes the frames of all
// DOFs for one time step in one pass over the tree (parents before children, each parent
// once) into caller-owned storage: no allocation per step.
//
// Calibration use (free link lengths): pass per-DOF d and/or a arrays of T; DOFs whose
// length is not free simply carry the model's value in those arrays:
//   std::vector<Jet> d(model.DofCount()), a(...);  // d[i] = Jet(model.dofs[i].d) or a param
//   ComputeDofFrames<Jet>(model, q, d.data(), a.data(), frames.data());
#pragma once

#include <Eigen/Core>
#include <cassert>
#include <cmath>
#include <vector>

#include "core/rigid_transform.h"
#include "kinematics/dh_model.h"

namespace mannequin {

// Frames of every DOF for one time step: model_from_dof[i] = T_0..i, the product of the DH
// link transforms from the base along the parent links to DOF i (in model axes).
//   q: DofCount() values in model DOF order (radians for revolute, metres for prismatic).
//   d, a: DofCount() link lengths replacing the model's d and a, or nullptr for the model's.
//   model_from_dof: DofCount() outputs.
// The model must be finalized (DhModel::Finalize()).
//
// Standard: T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i). With the parent frame's axes
// P0, P1, P2 (columns) and u = c P0 + s P1, v = -s P0 + c P1 (c, s of theta_i):
//   x_i = u, y_i = ca v + sa P2, z_i = -sa v + ca P2, o_i = o_parent + d_i P2 + a_i u.
// Modified (Craig): T_i = Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i). With P1' = ca P1 + sa P2,
// P2' = -sa P1 + ca P2: x_i = c P0 + s P1', y_i = -s P0 + c P1', z_i = P2',
// o_i = o_parent + a_i P0 + d_i P2'.
template <typename T>
void ComputeDofFrames(const DhModel& model, const T* q, const T* d, const T* a,
                      RigidTransform<T>* model_from_dof) {
  using std::cos;
  using std::sin;
  using Vec = Eigen::Matrix<T, 3, 1>;
  assert(model.finalized());
  static const RigidTransform<T> kBase{};
  const bool standard = model.convention == DhConvention::kStandard;
  for (const int i : model.evaluation_order) {
    const DhDof& dof = model.dofs[i];
    const DhLinkConstants& k = model.link_constants[i];
    const RigidTransform<T>& parent = dof.parent < 0 ? kBase : model_from_dof[dof.parent];
    RigidTransform<T>& out = model_from_dof[i];
    T di = d != nullptr ? d[i] : T(dof.d);
    const T ai = a != nullptr ? a[i] : T(dof.a);
    T c, s;
    if (dof.type == DofType::kRevolute) {
      const T theta = T(dof.theta) + q[i];
      c = cos(theta);
      s = sin(theta);
    } else {
      di += q[i];
      c = T(k.cos_theta);
      s = T(k.sin_theta);
    }
    const T ca(k.cos_alpha);
    const T sa(k.sin_alpha);
    const auto p0 = parent.rotation.col(0);
    const auto p1 = parent.rotation.col(1);
    const auto p2 = parent.rotation.col(2);
    if (standard) {
      const Vec u = c * p0 + s * p1;
      const Vec v = c * p1 - s * p0;
      out.rotation.col(0) = u;
      out.rotation.col(1) = ca * v + sa * p2;
      out.rotation.col(2) = ca * p2 - sa * v;
      out.translation = parent.translation + di * p2 + ai * u;
    } else {
      const Vec p1r = ca * p1 + sa * p2;
      const Vec p2r = ca * p2 - sa * p1;
      out.rotation.col(0) = c * p0 + s * p1r;
      out.rotation.col(1) = c * p1r - s * p0;
      out.rotation.col(2) = p2r;
      out.translation = parent.translation + ai * p0 + di * p2r;
    }
  }
}

// The link transform of one DOF alone (T_{parent}^{i}), e.g. for checks and tools.
template <typename T>
RigidTransform<T> DhLinkTransform(DhConvention convention, DofType type, T d, T a, double alpha,
                                  double theta, T q) {
  DhModel single;
  single.convention = convention;
  single.dofs.push_back(DhDof{"dof", -1, type, 0.0, 0.0, alpha, theta, std::nullopt});
  single.Finalize();
  RigidTransform<T> out;
  ComputeDofFrames<T>(single, &q, &d, &a, &out);
  return out;
}

// A control point in model axes: p = T_0..dof * [offset, 1].
template <typename T>
Eigen::Matrix<T, 3, 1> ControlPointInModel(const RigidTransform<T>* model_from_dof,
                                           const DhControlPoint& point) {
  return model_from_dof[point.dof] * point.offset_in_dof.template cast<T>();
}

// A control point in scan axes (the model's axes mapping applied).
template <typename T>
Eigen::Matrix<T, 3, 1> ControlPointInScan(const DhModel& model,
                                          const RigidTransform<T>* model_from_dof,
                                          const DhControlPoint& point) {
  return model.scan_from_model.template cast<T>() * ControlPointInModel(model_from_dof, point);
}

// Convenience for double (allocates): frames of all DOFs for joint values q.
inline std::vector<RigidTransform<double>> DofFrames(const DhModel& model,
                                                     const std::vector<double>& q) {
  assert(static_cast<int>(q.size()) == model.DofCount());
  std::vector<RigidTransform<double>> frames(model.dofs.size());
  ComputeDofFrames<double>(model, q.data(), nullptr, nullptr, frames.data());
  return frames;
}

}  // namespace mannequin
