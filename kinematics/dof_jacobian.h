// Analytic (geometric) Jacobians of DH forward kinematics (kinematics/forward_kinematics.h):
// how a point fixed in one DOF's frame moves when the joint values q change.
//
// Each DOF i moves everything beyond it about (revolute) or along (prismatic) one line, its
// joint axis, with unit direction z and a pivot point on it:
//   standard DH (T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)): the PARENT frame's z axis
//     through the parent frame's origin (the base frame's z through 0 for a root DOF);
//   modified DH (T_i = Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i)): DOF i's own z axis through
//     its own origin (Rz and Tz come last, so they leave z_i and the line fixed).
// A point p rigidly attached beyond DOF j then has dp/dq_j = z_j x (p - pivot_j) (revolute)
// or z_j (prismatic), and dp/dq_j = 0 for every DOF j not on the path from the base to the
// point's DOF. (Siciliano et al., Robotics, 2009, eq. 3.30; the same columns as KDL's
// ChainJntToJacSolver, tests/kinematics/dof_jacobian_test.cc compares them.)
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kinematics/dh_model.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {

// The joint axis of DOF `dof` at the frames `model_from_dof` (of ComputeDofFrames), model axes.
struct DofAxis {
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  // unit
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();       // a point on the axis
};

inline DofAxis DofJointAxis(const DhModel& model, const RigidTransform<double>* model_from_dof,
                            int dof) {
  if (model.convention == DhConvention::kModified) {
    return {model_from_dof[dof].rotation.col(2), model_from_dof[dof].translation};
  }
  const int parent = model.dofs[dof].parent;
  if (parent < 0) return {};
  return {model_from_dof[parent].rotation.col(2), model_from_dof[parent].translation};
}

// Column j of the 3 x DofCount Jacobian of a point p_in_model rigidly attached to DOF `dof`'s
// frame (every other column is left as the caller set it: pass a zeroed matrix). Model axes;
// metres per radian (revolute) or metres per metre (prismatic).
inline void AddPointJacobian(const DhModel& model, const RigidTransform<double>* model_from_dof,
                             int dof, const Eigen::Vector3d& p_in_model,
                             Eigen::Ref<Eigen::Matrix3Xd> jacobian) {
  for (int j = dof; j >= 0; j = model.dofs[j].parent) {
    const DofAxis axis = DofJointAxis(model, model_from_dof, j);
    if (model.dofs[j].type == DofType::kRevolute) {
      jacobian.col(j) = axis.direction.cross(p_in_model - axis.pivot);
    } else {
      jacobian.col(j) = axis.direction;
    }
  }
}

// The Jacobian of a control point in scan axes (the model's axes mapping applied): 3 x
// DofCount, zero for DOFs that do not move it.
inline Eigen::Matrix3Xd ControlPointJacobianInScan(const DhModel& model,
                                                   const RigidTransform<double>* model_from_dof,
                                                   const DhControlPoint& point) {
  Eigen::Matrix3Xd jacobian = Eigen::Matrix3Xd::Zero(3, model.DofCount());
  AddPointJacobian(model, model_from_dof, point.dof, ControlPointInModel(model_from_dof, point),
                   jacobian);
  return model.scan_from_model * jacobian;
}

}  // namespace mannequin
