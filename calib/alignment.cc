#include "calib/alignment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "core/error.h"

namespace mannequin {
namespace {

constexpr int kTorso = 0;
constexpr int kPelvis = 1;
constexpr int kPelvisTorsoJoint = 1;
constexpr int kRightHipJoint = 8;
constexpr int kLeftHipJoint = 9;
constexpr double kRadToDeg = 180.0 / M_PI;

// The kinematic tree of SPEC 6.5 over kGroups: parent group, the joint it pivots about and the
// joint at the far end of its long axis (-1 for the pelvis, whose axis is hip to hip).
struct TreeLink {
  int parent;
  int pivot_joint;
  int end_joint;
};
constexpr std::array<TreeLink, kGroupCount> kTree = {{
    {kPelvis, kPelvisTorsoJoint, 0},  // torso about pelvis_torso, axis to the neck
    {-1, kPelvisTorsoJoint, -1},      // pelvis: the root
    {kTorso, 2, 4},                   // right upper arm about the shoulder
    {kTorso, 3, 5},
    {2, 4, 6},  // right lower arm about the elbow
    {3, 5, 7},
    {kPelvis, 8, 10},  // right upper leg about the hip
    {kPelvis, 9, 11},
    {6, 10, 12},  // right lower leg about the knee
    {7, 11, 13},
}};
// The group whose transform places each joint's modelled point (kJoints order).
constexpr std::array<int, kJointCount> kCarrierGroup = {kTorso, kPelvis, kTorso,  kTorso, 2, 3, 4,
                                                        5,      kPelvis, kPelvis, 6,      7, 8, 9};

// Neutral-posture geometry the residuals need.
struct Geometry {
  std::array<Eigen::Vector3d, kJointCount> centroid;
  std::array<Eigen::Vector3d, kGroupCount> axis;  // unit long axis per group
  Eigen::Vector3d reference;                      // c_ref: the root rotates about it
};

// Pointers to the parameter blocks one residual sees (Ceres order for quaternions: w, x, y, z).
template <typename T>
struct ParameterView {
  const T* translation = nullptr;
  std::array<const T*, kGroupCount> rotation{};
  std::array<const T*, kGroupCount> scale{};
  std::array<const T*, kOffsetJointCount> offset{};
};

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// The modelled joint in the scan frame: its centroid, plus the offset for the four offset joints.
template <typename T>
Vec3<T> ModelledJointInScan(const Geometry& geo, int joint, const ParameterView<T>& v) {
  Vec3<T> p = geo.centroid[joint].cast<T>();
  const int slot = OffsetSlotOfJoint(joint);
  if (slot >= 0) p += Eigen::Map<const Vec3<T>>(v.offset[slot]);
  return p;
}

// x_world of a scan point x of `group`. A group's scale stretches only its own points, not
// its descendants (a longer upper arm moves the forearm, it does not lengthen it): with
// anchor a = x and arm u = 0, for g from the group up to the root
//   u <- R_g (S_g (a - pivot_g) + u),  a <- pivot_g,
// and finally x_world = t + u (the root's pivot is c_ref, which t places).
// S_g = I + (s_g - 1) axis_g axis_g^T scales along the group's neutral long axis.
template <typename T>
Vec3<T> PoseInWorld(const Geometry& geo, int group, const Vec3<T>& x, const ParameterView<T>& v) {
  Vec3<T> anchor = x;
  Vec3<T> arm = Vec3<T>::Zero();
  for (int g = group; g != -1; g = kTree[g].parent) {
    const Vec3<T> pivot = g == kPelvis ? Vec3<T>(geo.reference.cast<T>())
                                       : ModelledJointInScan(geo, kTree[g].pivot_joint, v);
    Vec3<T> d = anchor - pivot;
    const Vec3<T> a = geo.axis[g].cast<T>();
    d += (*v.scale[g] - T(1)) * a * a.dot(d);
    d += arm;
    ceres::QuaternionRotatePoint(v.rotation[g], d.data(), arm.data());
    anchor = pivot;
  }
  return Vec3<T>(Eigen::Map<const Vec3<T>>(v.translation)) + arm;
}

// Twist angle of unit quaternion q about unit axis a (swing-twist decomposition q = swing *
// twist, twist about a): 2 atan2(v.a, w), with the sign of q chosen so that w >= 0.
template <typename T>
T TwistAngle(const T* q, const Eigen::Vector3d& a) {
  T along = q[1] * a.x() + q[2] * a.y() + q[3] * a.z();
  T w = q[0];
  if (w < T(0)) {
    w = -w;
    along = -along;
  }
  return T(2) * atan2(along, w);
}

enum class BlockKind { kTranslation, kRotation, kScale, kOffset };
struct BlockRef {
  BlockKind kind;
  int index;
};

// Residual of one joint target, r = w (X_j(params) - target_j) with X_j the modelled joint
// posed through the tree (PoseInWorld). Blocks (dynamic, listed in `layout`): the root
// translation [3], then per group on the joint's path to the root its rotation [4] and scale
// [1], then each offset the joint or a pivot on the path uses [3].
struct JointTargetCost {
  const Geometry* geometry;
  int joint;
  Eigen::Vector3d target;
  double weight;
  std::vector<BlockRef> layout;

  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    ParameterView<T> v;
    for (std::size_t i = 0; i < layout.size(); ++i) {
      switch (layout[i].kind) {
        case BlockKind::kTranslation:
          v.translation = parameters[i];
          break;
        case BlockKind::kRotation:
          v.rotation[layout[i].index] = parameters[i];
          break;
        case BlockKind::kScale:
          v.scale[layout[i].index] = parameters[i];
          break;
        case BlockKind::kOffset:
          v.offset[layout[i].index] = parameters[i];
          break;
      }
    }
    const Vec3<T> x = ModelledJointInScan(*geometry, joint, v);
    const Vec3<T> posed = PoseInWorld(*geometry, kCarrierGroup[joint], x, v);
    for (int k = 0; k < 3; ++k) residual[k] = T(weight) * (posed[k] - T(target[k]));
    return true;
  }

  // The blocks joint `joint` depends on, in the order the functor expects them.
  static std::vector<BlockRef> LayoutFor(int joint) {
    std::vector<BlockRef> layout{{BlockKind::kTranslation, 0}};
    std::array<bool, kOffsetJointCount> offset_used{};
    if (const int slot = OffsetSlotOfJoint(joint); slot >= 0) offset_used[slot] = true;
    for (int g = kCarrierGroup[joint]; g != -1; g = kTree[g].parent) {
      layout.push_back({BlockKind::kRotation, g});
      layout.push_back({BlockKind::kScale, g});
      if (g != kPelvis) {
        if (const int slot = OffsetSlotOfJoint(kTree[g].pivot_joint); slot >= 0) {
          offset_used[slot] = true;
        }
      }
    }
    for (int k = 0; k < kOffsetJointCount; ++k) {
      if (offset_used[k]) layout.push_back({BlockKind::kOffset, k});
    }
    return layout;
  }

  static ceres::CostFunction* Create(const Geometry* geometry, int joint,
                                     const Eigen::Vector3d& target, double weight) {
    auto* functor = new JointTargetCost{geometry, joint, target, weight, LayoutFor(joint)};
    auto* cost = new ceres::DynamicAutoDiffCostFunction<JointTargetCost, 8>(functor);
    for (const BlockRef& b : functor->layout) {
      cost->AddParameterBlock(b.kind == BlockKind::kRotation ? 4
                              : b.kind == BlockKind::kScale  ? 1
                                                             : 3);
    }
    cost->SetNumResiduals(3);
    return cost;
  }
};

// Twist penalty of one group, r = w * twist(q_g, a_g) (radians; w in m/rad). Block: q_g [4].
struct TwistPenalty {
  Eigen::Vector3d axis;
  double weight;

  template <typename T>
  bool operator()(const T* q, T* residual) const {
    residual[0] = T(weight) * TwistAngle(q, axis);
    return true;
  }
  static ceres::CostFunction* Create(const Eigen::Vector3d& axis, double weight) {
    return new ceres::AutoDiffCostFunction<TwistPenalty, 1, 4>(new TwistPenalty{axis, weight});
  }
};

// Gaussian prior on an offset o (scan axes) given in the body axes B = scan_from_body,
// r_k = (sigma_target / sigma_k) (B_k . o - mean_k), B_k the k-th body axis. Block: o [3].
struct OffsetPriorCost {
  Eigen::Matrix3d body_from_scan;
  Eigen::Vector3d mean;
  Eigen::Vector3d scale;  // sigma_target / sigma_k

  template <typename T>
  bool operator()(const T* o, T* residual) const {
    const Vec3<T> in_body = body_from_scan.cast<T>() * Eigen::Map<const Vec3<T>>(o);
    for (int k = 0; k < 3; ++k) residual[k] = T(scale[k]) * (in_body[k] - T(mean[k]));
    return true;
  }
  static ceres::CostFunction* Create(const OffsetPrior& prior, double target_sigma,
                                     const Eigen::Matrix3d& scan_from_body) {
    return new ceres::AutoDiffCostFunction<OffsetPriorCost, 3, 3>(
        new OffsetPriorCost{scan_from_body.transpose(), prior.mean,
                            Eigen::Vector3d::Constant(target_sigma).cwiseQuotient(prior.sigma)});
  }
};

// Prior on a length scale factor, r = (sigma_target / sigma_s) (s - 1). Block: s [1].
struct ScalePriorCost {
  double scale;

  template <typename T>
  bool operator()(const T* s, T* residual) const {
    residual[0] = T(scale) * (s[0] - T(1));
    return true;
  }
  static ceres::CostFunction* Create(double target_sigma, double scale_sigma) {
    return new ceres::AutoDiffCostFunction<ScalePriorCost, 1, 1>(
        new ScalePriorCost{target_sigma / scale_sigma});
  }
};

// All parameters of the problem, in the blocks Ceres sees.
struct Parameters {
  std::array<double, 3> translation{};
  std::array<std::array<double, 4>, kGroupCount> rotation{};  // w, x, y, z
  std::array<double, kGroupCount> scale{};
  std::array<std::array<double, 3>, kOffsetJointCount> offset{};

  Parameters() {
    for (auto& q : rotation) q = {1.0, 0.0, 0.0, 0.0};
    scale.fill(1.0);
  }
  ParameterView<double> View() const {
    ParameterView<double> v;
    v.translation = translation.data();
    for (int g = 0; g < kGroupCount; ++g) {
      v.rotation[g] = rotation[g].data();
      v.scale[g] = &scale[g];
    }
    for (int k = 0; k < kOffsetJointCount; ++k) v.offset[k] = offset[k].data();
    return v;
  }
  void SetRotation(int g, const Eigen::Matrix3d& r) {
    const Eigen::Quaterniond q(r);
    rotation[g] = {q.w(), q.x(), q.y(), q.z()};
  }
  Eigen::Matrix3d Rotation(int g) const {
    return Eigen::Quaterniond(rotation[g][0], rotation[g][1], rotation[g][2], rotation[g][3])
        .normalized()
        .toRotationMatrix();
  }
};

Geometry MakeGeometry(const ScanJoints& scan) {
  Geometry geo;
  geo.centroid = scan.centroid;
  geo.reference = scan.centroid[kPelvisTorsoJoint];
  for (int g = 0; g < kGroupCount; ++g) {
    const Eigen::Vector3d from =
        g == kPelvis ? scan.centroid[kRightHipJoint] : scan.centroid[kTree[g].pivot_joint];
    const Eigen::Vector3d to =
        g == kPelvis ? scan.centroid[kLeftHipJoint] : scan.centroid[kTree[g].end_joint];
    const Eigen::Vector3d d = to - from;
    if (!(d.norm() > 1e-6)) {
      throw Error("scan: the edge centroids at both ends of group '" +
                  std::string(kGroups[g].name) + "' coincide; the group has no long axis");
    }
    geo.axis[g] = d.normalized();
  }
  return geo;
}

std::array<Eigen::Matrix3d, kGroupCount> WorldRotations(const Parameters& p) {
  std::array<Eigen::Matrix3d, kGroupCount> world;
  // kTree lists every parent before its children except the torso (whose parent, the pelvis,
  // is index 1), so resolve the pelvis first.
  world[kPelvis] = p.Rotation(kPelvis);
  world[kTorso] = world[kPelvis] * p.Rotation(kTorso);
  for (int g = 2; g < kGroupCount; ++g) world[g] = world[kTree[g].parent] * p.Rotation(g);
  return world;
}

// Least-squares rotation taking the `from` points onto the `to` points (Kabsch, about their
// centroids); identity when fewer than three points are given.
Eigen::Matrix3d KabschRotation(const std::vector<Eigen::Vector3d>& from,
                               const std::vector<Eigen::Vector3d>& to) {
  if (from.size() < 3) return Eigen::Matrix3d::Identity();
  Eigen::Matrix3Xd a(3, from.size()), b(3, to.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    a.col(i) = from[i];
    b.col(i) = to[i];
  }
  const Eigen::Matrix4d t = Eigen::umeyama(a, b, false);
  return t.topLeftCorner<3, 3>();
}

// The closed-form start (SPEC 6.5's manual sequence, each step solved exactly): torso and
// pelvis rotated onto their joints (the manual's final torso rotation about the shoulder line
// and its lower-body rotation), the whole body translated onto the trunk targets (the
// manual's shoulder translation, spread over the trunk), then each upper arm, lower arm,
// upper leg and lower leg rotated without twist about its proximal joint so that its distal
// joint points at its target.
Parameters Initialise(const Geometry& geo, const JointTargets& targets,
                      const AlignOptions& options) {
  Parameters p;
  for (int k = 0; k < kOffsetJointCount; ++k) {
    const Eigen::Vector3d mean = options.scan_from_body * options.offset_prior[k].mean;
    for (int c = 0; c < 3; ++c) p.offset[k][c] = mean[c];
  }
  const ParameterView<double> view = p.View();
  auto modelled = [&](int j) { return ModelledJointInScan(geo, j, view); };
  auto used = [&](int j) { return options.joint_weight[j] > 0.0; };
  auto kabsch = [&](std::initializer_list<int> joints) {
    std::vector<Eigen::Vector3d> from, to;
    for (int j : joints) {
      if (!used(j)) continue;
      from.push_back(modelled(j));
      to.push_back(targets[j]);
    }
    return KabschRotation(from, to);
  };
  if (!options.closed_form_start) {
    for (int c = 0; c < 3; ++c) p.translation[c] = targets[kPelvisTorsoJoint][c];
    return p;
  }
  const Eigen::Matrix3d torso_world = kabsch({kPelvisTorsoJoint, 0, 2, 3});
  const int pelvis_points = used(kPelvisTorsoJoint) + used(kRightHipJoint) + used(kLeftHipJoint);
  const Eigen::Matrix3d pelvis_world =
      pelvis_points == 3 ? kabsch({kPelvisTorsoJoint, kRightHipJoint, kLeftHipJoint}) : torso_world;
  p.SetRotation(kPelvis, pelvis_world);
  p.SetRotation(kTorso, pelvis_world.transpose() * torso_world);

  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  double weight_sum = 0.0;
  for (int j : {0, 1, 2, 3, 8, 9}) {
    const double w = options.joint_weight[j];
    if (w <= 0.0) continue;
    shift += w * (targets[j] - PoseInWorld(geo, kCarrierGroup[j], modelled(j), p.View()));
    weight_sum += w;
  }
  if (weight_sum > 0.0) {
    for (int c = 0; c < 3; ++c) p.translation[c] = shift[c] / weight_sum;
  }

  for (int g = 2; g < kGroupCount; ++g) {
    const TreeLink& link = kTree[g];
    if (!used(link.end_joint)) continue;
    const ParameterView<double> v = p.View();
    const Eigen::Vector3d pivot = PoseInWorld(geo, link.parent, modelled(link.pivot_joint), v);
    const Eigen::Vector3d now = PoseInWorld(geo, link.parent, modelled(link.end_joint), v) - pivot;
    const Eigen::Vector3d wanted = targets[link.end_joint] - pivot;
    if (!(wanted.norm() > 1e-6)) {
      throw Error("targets: '" + std::string(kJoints[link.pivot_joint].name) + "' and '" +
                  std::string(kJoints[link.end_joint].name) + "' coincide, so group '" +
                  std::string(kGroups[g].name) + "' has no direction");
    }
    const Eigen::Matrix3d parent_world = WorldRotations(p)[link.parent];
    const Eigen::Matrix3d swing =
        Eigen::Quaterniond::FromTwoVectors(now, wanted).toRotationMatrix();
    p.SetRotation(g, parent_world.transpose() * swing * parent_world);
  }
  return p;
}

JointResidualSummary Summarise(const Geometry& geo, const Parameters& p,
                               const JointTargets& targets, const AlignOptions& options) {
  JointResidualSummary out;
  const ParameterView<double> v = p.View();
  double sum = 0.0, sum_non_offset = 0.0;
  int n = 0, n_non_offset = 0;
  for (int j = 0; j < kJointCount; ++j) {
    JointFit& f = out.joints[j];
    f.target = targets[j];
    f.fitted = PoseInWorld(geo, kCarrierGroup[j], ModelledJointInScan(geo, j, v), v);
    f.residual = f.fitted - f.target;
    f.error = f.residual.norm();
    f.centroid = PoseInWorld(geo, kCarrierGroup[j], Eigen::Vector3d(geo.centroid[j]), v);
    f.centroid_error = (f.centroid - f.target).norm();
    f.offset_joint = OffsetSlotOfJoint(j) >= 0;
    f.weight = options.joint_weight[j];
    if (f.weight <= 0.0) continue;
    sum += f.error * f.error;
    out.max = std::max(out.max, f.error);
    ++n;
    if (!f.offset_joint) {
      sum_non_offset += f.error * f.error;
      out.max_non_offset = std::max(out.max_non_offset, f.error);
      ++n_non_offset;
    }
  }
  out.rms = n > 0 ? std::sqrt(sum / n) : 0.0;
  out.rms_non_offset = n_non_offset > 0 ? std::sqrt(sum_non_offset / n_non_offset) : 0.0;
  return out;
}

// A free parameter block with the name errors use for it.
struct NamedBlock {
  double* data;
  std::string name;
};

// The parameter the problem leaves undetermined at the solution, or "" when the Jacobian
// (tangent space, robust loss not applied) has full column rank. Columns are scaled to unit
// norm first so that metres, radians and scale factors compare; the block holding the largest
// share of the null vector names the cause.
std::string UndeterminedParameter(ceres::Problem& problem, const std::vector<NamedBlock>& blocks,
                                  double rank_tolerance) {
  ceres::Problem::EvaluateOptions evaluate;
  for (const NamedBlock& b : blocks) evaluate.parameter_blocks.push_back(b.data);
  evaluate.apply_loss_function = false;
  evaluate.num_threads = 1;
  ceres::CRSMatrix crs;
  if (!problem.Evaluate(evaluate, nullptr, nullptr, nullptr, &crs)) {
    return "(the Jacobian could not be evaluated at the solution)";
  }
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
  for (int r = 0; r < crs.num_rows; ++r) {
    for (int i = crs.rows[r]; i < crs.rows[r + 1]; ++i) jacobian(r, crs.cols[i]) = crs.values[i];
  }
  std::vector<int> column_block;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const int size = problem.ParameterBlockTangentSize(blocks[k].data);
    column_block.insert(column_block.end(), size, static_cast<int>(k));
  }
  for (int c = 0; c < jacobian.cols(); ++c) {
    const double norm = jacobian.col(c).norm();
    if (!(norm > 0.0)) return blocks[column_block[c]].name;
    jacobian.col(c) /= norm;
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  const Eigen::VectorXd& sv = svd.singularValues();
  if (sv.size() == 0 || sv[sv.size() - 1] > rank_tolerance * sv[0]) return "";
  const Eigen::VectorXd null = svd.matrixV().col(sv.size() - 1);
  std::vector<double> share(blocks.size(), 0.0);
  for (int c = 0; c < null.size(); ++c) share[column_block[c]] += null[c] * null[c];
  const auto worst = std::max_element(share.begin(), share.end()) - share.begin();
  return blocks[worst].name;
}

}  // namespace

std::optional<RobustLoss> RobustLossFromName(std::string_view name) {
  for (RobustLoss loss : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
    if (RobustLossName(loss) == name) return loss;
  }
  return std::nullopt;
}

ceres::LossFunction* MakeRobustLoss(RobustLoss loss, double scale) {
  switch (loss) {
    case RobustLoss::kNone:
      return nullptr;
    case RobustLoss::kHuber:
      return new ceres::HuberLoss(scale);
    case RobustLoss::kCauchy:
      return new ceres::CauchyLoss(scale);
  }
  return nullptr;
}

std::string_view RobustLossName(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::kNone:
      return "none";
    case RobustLoss::kHuber:
      return "huber";
    case RobustLoss::kCauchy:
      return "cauchy";
  }
  return "none";
}

void AlignOptions::Check() const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  for (int j = 0; j < kJointCount; ++j) {
    if (!std::isfinite(joint_weight[j]) || joint_weight[j] < 0.0) {
      throw Error("align options: weight of joint '" + std::string(kJoints[j].name) +
                  "' must be a finite number >= 0");
    }
  }
  if (!positive(target_sigma)) throw Error("align options: target_sigma must be > 0 (m)");
  for (int k = 0; k < kOffsetJointCount; ++k) {
    const OffsetPrior& prior = offset_prior[k];
    if (!prior.mean.allFinite() || !(prior.sigma.array() > 0.0).all() || !prior.sigma.allFinite()) {
      throw Error("align options: offset prior of '" + std::string(kJoints[kOffsetJoints[k]].name) +
                  "' needs a finite mean and sigmas > 0 (m)");
    }
  }
  if (!std::isfinite(twist_weight) || twist_weight < 0.0 || !std::isfinite(torso_twist_weight) ||
      torso_twist_weight < 0.0) {
    throw Error("align options: twist weights must be finite and >= 0 (m/rad)");
  }
  if (!positive(scale_sigma)) throw Error("align options: scale_sigma must be > 0");
  if (!positive(loss_scale)) throw Error("align options: loss_scale must be > 0 (m)");
  if (max_iterations < 1) throw Error("align options: max_iterations must be >= 1");
  // A signed permutation: every entry 0 or +-1, orthogonal, right-handed.
  const bool entries_ok =
      ((scan_from_body.array() == 0.0) || (scan_from_body.array().abs() == 1.0)).all();
  if (!entries_ok || !(scan_from_body.transpose() * scan_from_body).isIdentity(1e-12) ||
      scan_from_body.determinant() < 0.0) {
    throw Error(
        "align options: axes must map front, lateral (left) and up onto distinct scan axes "
        "(x, y, z, -x, -y, -z) forming a right-handed frame");
  }
  if (!std::isfinite(rank_tolerance) || !(rank_tolerance > 0.0) || rank_tolerance >= 1.0) {
    throw Error("align options: rank_tolerance must be in (0, 1)");
  }
  if (!positive(function_tolerance) || !positive(parameter_tolerance)) {
    throw Error("align options: solver tolerances must be > 0");
  }
}

JointTargets JointTargetsFromSeries(const ControlPointSeries& series, int step) {
  if (series.point_count < kJointCount) {
    throw Error("targets: need at least " + std::to_string(kJointCount) +
                " control points (the joint centres) per step, got " +
                std::to_string(series.point_count));
  }
  if (step < 0 || step >= series.StepCount()) {
    throw Error("targets: no time step " + std::to_string(step + 1) + " (the data has " +
                std::to_string(series.StepCount()) + ")");
  }
  JointTargets targets;
  for (int j = 0; j < kJointCount; ++j) {
    targets[j] = series.At(step, j + 1);
  }
  return targets;
}

AlignmentResult Align(const ScanJoints& scan, const JointTargets& targets,
                      const AlignOptions& options) {
  options.Check();
  for (int j = 0; j < kJointCount; ++j) {
    if (!targets[j].allFinite()) {
      throw Error("targets: joint '" + std::string(kJoints[j].name) + "' is not finite");
    }
    if (!scan.centroid[j].allFinite()) {
      throw Error("scan: centroid of joint '" + std::string(kJoints[j].name) + "' is not finite");
    }
  }
  for (int g = 0; g < kGroupCount; ++g) {
    const int a = g == kPelvis ? kRightHipJoint : kTree[g].pivot_joint;
    const int b = g == kPelvis ? kLeftHipJoint : kTree[g].end_joint;
    if (options.joint_weight[a] > 0.0 && options.joint_weight[b] > 0.0 &&
        !((targets[a] - targets[b]).norm() > 1e-6)) {
      throw Error("targets: '" + std::string(kJoints[a].name) + "' and '" +
                  std::string(kJoints[b].name) + "' coincide, so group '" +
                  std::string(kGroups[g].name) + "' has no direction");
    }
  }
  const Geometry geo = MakeGeometry(scan);
  Parameters p = Initialise(geo, targets, options);
  AlignmentResult result;
  result.initial = Summarise(geo, p, targets, options);

  ceres::Problem problem;
  problem.AddParameterBlock(p.translation.data(), 3);
  for (int g = 0; g < kGroupCount; ++g) {
    problem.AddParameterBlock(p.rotation[g].data(), 4, new ceres::QuaternionManifold);
    problem.AddParameterBlock(&p.scale[g], 1);
  }
  for (int k = 0; k < kOffsetJointCount; ++k) problem.AddParameterBlock(p.offset[k].data(), 3);

  std::array<bool, kGroupCount> rotation_observed{};
  for (int j = 0; j < kJointCount; ++j) {
    if (options.joint_weight[j] <= 0.0) continue;
    auto* cost = JointTargetCost::Create(&geo, j, targets[j], options.joint_weight[j]);
    std::vector<double*> blocks;
    for (const BlockRef& b : JointTargetCost::LayoutFor(j)) {
      switch (b.kind) {
        case BlockKind::kTranslation:
          blocks.push_back(p.translation.data());
          break;
        case BlockKind::kRotation:
          blocks.push_back(p.rotation[b.index].data());
          break;
        case BlockKind::kScale:
          blocks.push_back(&p.scale[b.index]);
          break;
        case BlockKind::kOffset:
          blocks.push_back(p.offset[b.index].data());
          break;
      }
    }
    problem.AddResidualBlock(cost, MakeRobustLoss(options.loss, options.loss_scale), blocks);
    for (int g = kCarrierGroup[j]; g != -1; g = kTree[g].parent) rotation_observed[g] = true;
  }
  for (int g = 0; g < kGroupCount; ++g) {
    if (g == kPelvis) continue;
    const double w = g == kTorso ? options.torso_twist_weight : options.twist_weight;
    if (w > 0.0) {
      problem.AddResidualBlock(TwistPenalty::Create(geo.axis[g], w), nullptr, p.rotation[g].data());
    }
  }
  for (int k = 0; k < kOffsetJointCount; ++k) {
    problem.AddResidualBlock(OffsetPriorCost::Create(options.offset_prior[k], options.target_sigma,
                                                     options.scan_from_body),
                             nullptr, p.offset[k].data());
  }
  for (int g = 0; g < kGroupCount; ++g) {
    // A group no weighted joint rides on keeps its closed-form (identity) rotation: nothing
    // observes it, and a free block would only make the problem singular.
    if (!rotation_observed[g]) problem.SetParameterBlockConstant(p.rotation[g].data());
    if (options.scale_segments) {
      problem.AddResidualBlock(ScalePriorCost::Create(options.target_sigma, options.scale_sigma),
                               nullptr, &p.scale[g]);
      problem.SetParameterLowerBound(&p.scale[g], 0, 0.5);
      problem.SetParameterUpperBound(&p.scale[g], 0, 2.0);
    } else {
      problem.SetParameterBlockConstant(&p.scale[g]);
    }
  }

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.gradient_tolerance = 1e-14;
  solver_options.logging_type = ceres::SILENT;
  solver_options.num_threads = 1;
  ceres::Solver::Summary summary;
  const auto start = std::chrono::steady_clock::now();
  ceres::Solve(solver_options, &problem, &summary);
  const auto stop = std::chrono::steady_clock::now();
  if (!summary.IsSolutionUsable()) {
    throw Error("align: the solver found no usable solution (" +
                std::string(ceres::TerminationTypeToString(summary.termination_type)) + ": " +
                summary.message + ")");
  }
  {
    std::vector<NamedBlock> free_blocks{{p.translation.data(), "the global translation"}};
    for (int g = 0; g < kGroupCount; ++g) {
      if (!problem.IsParameterBlockConstant(p.rotation[g].data())) {
        free_blocks.push_back(
            {p.rotation[g].data(),
             "the rotation of group '" + std::string(kGroups[g].name) +
                 "' (a twist about its long axis needs twist_weight > 0, a swing a target on "
                 "its distal joint)"});
      }
      if (!problem.IsParameterBlockConstant(&p.scale[g])) {
        free_blocks.push_back(
            {&p.scale[g], "the length scale of group '" + std::string(kGroups[g].name) + "'"});
      }
    }
    for (int k = 0; k < kOffsetJointCount; ++k) {
      free_blocks.push_back({p.offset[k].data(), "the offset of joint '" +
                                                     std::string(kJoints[kOffsetJoints[k]].name) +
                                                     "' (its prior or its target is missing)"});
    }
    const std::string undetermined =
        UndeterminedParameter(problem, free_blocks, options.rank_tolerance);
    if (!undetermined.empty()) {
      throw Error(
          "align: the problem is rank-deficient: the targets, penalties and priors do "
          "not determine " +
          undetermined);
    }
  }
  result.solver.iterations = static_cast<int>(summary.iterations.size());
  result.solver.initial_cost = summary.initial_cost;
  result.solver.final_cost = summary.final_cost;
  result.solver.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.solver.message = summary.message;
  result.solver.time_s = std::chrono::duration<double>(stop - start).count();

  result.final = Summarise(geo, p, targets, options);
  const ParameterView<double> v = p.View();
  const auto world = WorldRotations(p);
  for (int g = 0; g < kGroupCount; ++g) {
    GroupFit& fit = result.groups[g];
    const Eigen::AngleAxisd aa(p.Rotation(g));
    fit.rotation_deg = aa.axis() * aa.angle() * kRadToDeg;
    fit.angle_deg = aa.angle() * kRadToDeg;
    fit.twist_deg = g == kPelvis ? 0.0 : TwistAngle(p.rotation[g].data(), geo.axis[g]) * kRadToDeg;
    fit.scale = p.scale[g];
    const Eigen::Vector3d origin = PoseInWorld(geo, g, Eigen::Vector3d(0, 0, 0), v);
    for (int c = 0; c < 3; ++c) {
      fit.world_from_scan_linear.col(c) =
          PoseInWorld(geo, g, Eigen::Vector3d(Eigen::Vector3d::Unit(c)), v) - origin;
    }
    fit.world_from_scan_translation = origin;
    fit.world_rotation = world[g];
  }
  for (int k = 0; k < kOffsetJointCount; ++k) {
    result.offsets[k] = options.scan_from_body.transpose() *
                        Eigen::Vector3d(p.offset[k][0], p.offset[k][1], p.offset[k][2]);
  }
  return result;
}

std::vector<BodySegment> ApplyAlignment(const std::vector<BodySegment>& segments,
                                        const AlignmentResult& result) {
  if (segments.size() != static_cast<std::size_t>(kSegmentCount)) {
    throw Error("align: expected " + std::to_string(kSegmentCount) + " segments, got " +
                std::to_string(segments.size()));
  }
  std::vector<BodySegment> out = segments;
  for (int s = 0; s < kSegmentCount; ++s) {
    const GroupFit& fit = result.groups[GroupOfSegment(kSegmentNames[s])];
    BodySegment& seg = out[s];
    seg.world_from_file_translation = fit.world_from_scan_linear * seg.world_from_file_translation +
                                      fit.world_from_scan_translation;
    seg.world_from_file_rotation = fit.world_from_scan_linear * seg.world_from_file_rotation;
  }
  return out;
}

std::array<BodySegment, kSegmentCount> ApplyAlignment(
    const std::array<BodySegment, kSegmentCount>& segments, const AlignmentResult& result) {
  const std::vector<BodySegment> aligned =
      ApplyAlignment(std::vector<BodySegment>(segments.begin(), segments.end()), result);
  std::array<BodySegment, kSegmentCount> out;
  std::copy(aligned.begin(), aligned.end(), out.begin());
  return out;
}

}  // namespace mannequin
