// A Denavit-Hartenberg skeleton (SPEC 5): a tree of one-DOF links, each described by its DH
// row (d, a, alpha, theta), its parent and its joint type, plus control points fixed in DOF
// frames and the mapping from model axes to scan axes. Plain data: the io/model reader fills
// it; Finalize() checks it and caches what forward kinematics needs (kinematics/
// forward_kinematics.h).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"

namespace mannequin {

enum class DhConvention {
  kStandard,  // T_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
  kModified,  // Craig: T_i = Rx(alpha_i) Tx(a_i) Rz(theta_i) Tz(d_i), each row's alpha/a first
};

enum class DofType {
  kRevolute,   // theta_i = theta + q_i (radians)
  kPrismatic,  // d_i = d + q_i (metres)
};

struct DofLimits {
  double lower = 0.0;  // smallest q (radians or metres)
  double upper = 0.0;  // largest q
};

struct DhDof {
  std::string name;
  int parent = -1;  // index into DhModel::dofs; -1 = the model's base frame
  DofType type = DofType::kRevolute;
  double d = 0.0;      // metres
  double a = 0.0;      // metres
  double alpha = 0.0;  // radians
  double theta = 0.0;  // radians
  std::optional<DofLimits> limits;
};

// A point fixed in the frame of one DOF: p_in_model = model_from_dof * [offset, 1].
struct DhControlPoint {
  std::string name;  // a control point name of SPEC 3 (body/body_model.h)
  int dof = -1;      // index into DhModel::dofs
  Eigen::Vector3d offset_in_dof = Eigen::Vector3d::Zero();
};

// A DH length that calibration may treat as a free parameter: dofs[dof].d or dofs[dof].a.
struct DhLengthRef {
  int dof = -1;
  char parameter = 'd';  // 'd' or 'a'
  bool operator==(const DhLengthRef&) const = default;
};

// Soft prior: the lengths split their sum in the given ratios (SPEC 6.4, e.g. spine links).
struct DhRatioPrior {
  std::vector<DhLengthRef> lengths;
  std::vector<double> ratios;  // same size as lengths, positive; normalised by the user
  double weight = 1.0;         // residual weight (1/metre)
};

// Left/right pair whose free lengths are tied (|right.d| = |left.d|, |right.a| = |left.a|).
struct DhSymmetryPair {
  int right_dof = -1;
  int left_dof = -1;
};

// The `calibration:` section of a model file (fixtures/dh/README.md documents the YAML).
// Read and written with the model; the link-length calibration (calib/) interprets it.
struct DhCalibrationSettings {
  std::vector<DhLengthRef> free;  // lengths the calibration solves for
  std::vector<DhRatioPrior> ratio_priors;
  std::vector<DhSymmetryPair> symmetry;  // pairs tied left = right
  double symmetry_weight = 10.0;         // residual weight (1/metre) of each symmetry tie
  std::optional<double> stature;         // metres; enables the Winter stature priors
  double stature_weight = 0.1;           // residual weight (1/metre) of the stature priors
};

// Precomputed per-DOF constants of forward kinematics (Finalize fills them).
struct DhLinkConstants {
  double cos_alpha = 1.0, sin_alpha = 0.0;
  double cos_theta = 1.0, sin_theta = 0.0;  // of the fixed theta (prismatic DOFs)
};

struct DhModel {
  std::string name;
  DhConvention convention = DhConvention::kStandard;
  // Columns are the scan-axis directions of model x, y, z. Default (SPEC 2): model +x lateral
  // (scan +y), +y vertical (scan +z), +z frontal (scan +x).
  Eigen::Matrix3d scan_from_model = DefaultScanFromModel();
  std::vector<DhDof> dofs;  // in file order = the column order of joint-angle histories
  std::vector<DhControlPoint> control_points;
  std::optional<DhCalibrationSettings> calibration;
  // Where the model's control points were declared (file, line of `control_points:`), so a
  // control point missing at use can be reported against the model file.
  ErrorLocation control_points_location;

  // Checks the invariants (valid parents, no cycles, finite numbers, unique names, control
  // points on existing DOFs, a rotation as axes mapping) and fills evaluation_order and
  // link_constants. Call it again after editing dofs. Throws Error (no file location).
  void Finalize();
  bool finalized() const { return link_constants.size() == dofs.size() && !dofs.empty(); }

  int DofCount() const { return static_cast<int>(dofs.size()); }
  // Index of the DOF called `dof_name`, or -1.
  int DofIndex(std::string_view dof_name) const;
  // The control point called `point_name`, or nullptr.
  const DhControlPoint* FindControlPoint(std::string_view point_name) const;
  // The control point called `point_name`; throws Error at control_points_location ("DH model
  // 'M' defines no control point 'P'") when the model has none.
  const DhControlPoint& RequireControlPoint(std::string_view point_name) const;

  static Eigen::Matrix3d DefaultScanFromModel();

  // Filled by Finalize(): DOF indices with every parent before its children.
  std::vector<int> evaluation_order;
  std::vector<DhLinkConstants> link_constants;
};

}  // namespace mannequin
