#include "kinematics/dh_model.h"

#include <Eigen/LU>
#include <cmath>
#include <unordered_map>

namespace mannequin {
namespace {

bool Finite(double v) { return std::isfinite(v); }

}  // namespace

Eigen::Matrix3d DhModel::DefaultScanFromModel() {
  Eigen::Matrix3d m;
  // model x -> scan y (lateral), model y -> scan z (vertical), model z -> scan x (frontal)
  m << 0, 0, 1,  //
      1, 0, 0,   //
      0, 1, 0;
  return m;
}

int DhModel::DofIndex(std::string_view dof_name) const {
  for (int i = 0; i < DofCount(); ++i) {
    if (dofs[i].name == dof_name) return i;
  }
  return -1;
}

const DhControlPoint* DhModel::FindControlPoint(std::string_view point_name) const {
  for (const auto& p : control_points) {
    if (p.name == point_name) return &p;
  }
  return nullptr;
}

const DhControlPoint& DhModel::RequireControlPoint(std::string_view point_name) const {
  const DhControlPoint* point = FindControlPoint(point_name);
  if (point == nullptr) {
    throw Error(control_points_location, "DH model '" + name + "' defines no control point '" +
                                             std::string(point_name) + "'");
  }
  return *point;
}

void DhModel::Finalize() {
  evaluation_order.clear();
  link_constants.clear();
  if (dofs.empty()) throw Error("DH model '" + name + "' has no DOFs");
  const Eigen::Matrix3d should_be_identity = scan_from_model.transpose() * scan_from_model;
  if (!scan_from_model.allFinite() ||
      !should_be_identity.isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
      scan_from_model.determinant() < 0) {
    throw Error("axes mapping of DH model '" + name + "' is not a rotation (right-handed)");
  }
  const int n = DofCount();
  std::unordered_map<std::string_view, int> by_name;
  for (int i = 0; i < n; ++i) {
    const DhDof& dof = dofs[i];
    if (dof.name.empty()) throw Error("DOF " + std::to_string(i + 1) + " has no name");
    if (!by_name.emplace(dof.name, i).second) {
      throw Error("duplicate DOF name '" + dof.name + "'");
    }
    if (dof.parent < -1 || dof.parent >= n || dof.parent == i) {
      throw Error("DOF '" + dof.name + "' has an invalid parent index " +
                  std::to_string(dof.parent));
    }
    if (!Finite(dof.d) || !Finite(dof.a) || !Finite(dof.alpha) || !Finite(dof.theta)) {
      throw Error("DOF '" + dof.name + "' has a non-finite DH parameter");
    }
    if (dof.limits && (!Finite(dof.limits->lower) || !Finite(dof.limits->upper) ||
                       dof.limits->lower > dof.limits->upper)) {
      throw Error("DOF '" + dof.name + "' has invalid limits (need finite lower <= upper)");
    }
  }
  // Parents before children: depth-first from each DOF up to the base, emitting ancestors
  // first. state: 0 unvisited, 1 on the current path (a repeat means a cycle), 2 emitted.
  std::vector<int> state(n, 0);
  std::vector<int> path;
  evaluation_order.reserve(n);
  for (int start = 0; start < n; ++start) {
    path.clear();
    for (int i = start; i != -1 && state[i] != 2; i = dofs[i].parent) {
      if (state[i] == 1) {
        throw Error("DOF '" + dofs[i].name + "' is its own ancestor (parent cycle)");
      }
      state[i] = 1;
      path.push_back(i);
    }
    for (auto it = path.rbegin(); it != path.rend(); ++it) {
      state[*it] = 2;
      evaluation_order.push_back(*it);
    }
  }
  for (const auto& p : control_points) {
    if (p.dof < 0 || p.dof >= n) {
      throw Error("control point '" + p.name + "' is on a DOF that does not exist");
    }
    if (!p.offset_in_dof.allFinite()) {
      throw Error("control point '" + p.name + "' has a non-finite offset");
    }
  }
  for (std::size_t i = 0; i < control_points.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (control_points[i].name == control_points[j].name) {
        throw Error("duplicate control point '" + control_points[i].name + "'");
      }
    }
  }
  link_constants.resize(n);
  for (int i = 0; i < n; ++i) {
    link_constants[i] = {std::cos(dofs[i].alpha), std::sin(dofs[i].alpha), std::cos(dofs[i].theta),
                         std::sin(dofs[i].theta)};
  }
}

}  // namespace mannequin
