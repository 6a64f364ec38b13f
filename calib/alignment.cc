#include "calib/alignment.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include "calib/rank_diagnosis.h"
#include "core/angle_units.h"
#include "core/error.h"
#include "kinematics/group_tree.h"

namespace mannequin {
namespace {

// The kinematic tree of SPEC 6.5 over kGroups (body/body_model.h), tabled for the residuals:
// parent group, the joint it pivots about and the joint at the far end of its long axis (-1
// for the pelvis, the root, whose axis is hip to hip).
struct TreeLink {
  int parent;
  int pivot_joint;
  int end_joint;
};
constexpr std::array<TreeLink, kGroupCount> kTree = [] {
  std::array<TreeLink, kGroupCount> tree{};
  for (int g = 0; g < kGroupCount; ++g) tree[g] = {ParentGroup(g), PivotJoint(g), DistalJoint(g)};
  return tree;
}();
// The same tree for its forward model (kinematics/group_tree.h).
constexpr GroupTree<kGroupCount> kBodyTree = MakeGroupTree(kGroupParents);
// The group whose transform places each joint's modelled point (kJoints order).
constexpr std::array<int, kJointCount> kCarrierGroup = [] {
  std::array<int, kJointCount> carrier{};
  for (int j = 0; j < kJointCount; ++j) carrier[j] = CarrierGroup(j);
  return carrier;
}();

// The joints modelled as centroid + offset here: kOffsetJoints (spine, hips), then the two
// shoulders (the girdle rises with raised arms; fitted with scaling, else held at 0).
constexpr int kModelOffsetCount = kOffsetJointCount + kSideCount;
constexpr std::array<int, kModelOffsetCount> kModelOffsetJoints = {
    kOffsetJoints[0], kOffsetJoints[1],   kOffsetJoints[2],
    kOffsetJoints[3], kShoulderJoints[0], kShoulderJoints[1]};
constexpr int ModelOffsetSlot(int joint) {
  for (int k = 0; k < kModelOffsetCount; ++k) {
    if (kModelOffsetJoints[k] == joint) return k;
  }
  return -1;
}
const OffsetPrior& ModelOffsetPrior(const AlignOptions& options, int k) {
  return k < kOffsetJointCount ? options.offset_prior_in_body[k]
                               : options.shoulder_offset_prior_in_body[k - kOffsetJointCount];
}  // groups carrying the right / left foot

// Names of each group's scale axes (long axis first), SPEC 3 body terms.
constexpr std::array<std::string_view, 3> kTorsoScaleAxes = {"length", "depth", "width"};
constexpr std::array<std::string_view, 3> kPelvisScaleAxes = {"width", "depth", "height"};
constexpr std::array<std::string_view, 3> kLimbScaleAxes = {"length", "girth", "girth"};
constexpr const std::array<std::string_view, 3>& ScaleAxisNames(int g) {
  return g == kTorsoGroup ? kTorsoScaleAxes : g == kPelvisGroup ? kPelvisScaleAxes : kLimbScaleAxes;
}
// Limbs scale along their long axis only: no joint centre sees their girth.
constexpr bool AcrossScaleFitted(int g) { return g == kTorsoGroup || g == kPelvisGroup; }

// Neutral-posture geometry the residuals need.
struct Geometry {
  std::array<Eigen::Vector3d, kJointCount> centroid;
  std::array<Eigen::Vector3d, kGroupCount> axis;  // unit long axis per group
  // Columns: the group's scale axes (long, frontal made orthogonal to it, their cross product).
  std::array<Eigen::Matrix3d, kGroupCount> scale_frame;
  Eigen::Vector3d reference;                         // c_ref: the root rotates about it
  std::array<std::vector<Eigen::Vector3d>, 2> sole;  // right / left foot sole nodes
};

// Pointers to the parameter blocks one residual sees (Ceres order for quaternions: w, x, y, z).
template <typename T>
struct ParameterView {
  const T* translation = nullptr;
  std::array<const T*, kGroupCount> rotation{};
  std::array<const T*, kGroupCount> scale{};
  std::array<const T*, kModelOffsetCount> offset{};
  const T* foot = nullptr;  // foot height scale f
};

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;

// The modelled joint in the mannequin's frame: its centroid, plus the offset of the four offset
// joints.
template <typename T>
Vec3<T> ModelledJointInMannequin(const Geometry& geo, int joint, const ParameterView<T>& v) {
  Vec3<T> p = geo.centroid[joint].cast<T>();
  const int slot = ModelOffsetSlot(joint);
  if (slot >= 0) p += Eigen::Map<const Vec3<T>>(v.offset[slot]);
  return p;
}

// The parameters as the group tree's posture (kinematics/group_tree.h): group g turns about
// its pivot joint's modelled point (the root about c_ref, which t places) by its quaternion
// block and stretches along geo.scale_frame[g] by its scale block.
template <typename T>
struct AlignPosture {
  const Geometry& geo;
  const ParameterView<T>& v;
  Vec3<T> Pivot(int g) const {
    return g == kRootGroup ? Vec3<T>(geo.reference.cast<T>())
                           : ModelledJointInMannequin(geo, kTree[g].pivot_joint, v);
  }
  Vec3<T> Stretch(int g, const Vec3<T>& d) const {
    return StretchAlong(geo.scale_frame[g], v.scale[g], d);
  }
  Vec3<T> Rotate(int g, const Vec3<T>& d) const {
    Vec3<T> out;
    ceres::QuaternionRotatePoint(v.rotation[g], d.data(), out.data());
    return out;
  }
  Vec3<T> Translation() const { return Vec3<T>(Eigen::Map<const Vec3<T>>(v.translation)); }
};

// x_world of a scan point x of `group` (PointInWorld of the tree). A point of a foot
// (`in_foot`, group a lower leg) starts with anchor = ankle and arm = F (x - ankle), F the
// foot's height scale along the lower leg's axis, instead of anchor = x and arm = 0.
template <typename T>
Vec3<T> PoseInWorld(const Geometry& geo, int group, const Vec3<T>& x, const ParameterView<T>& v,
                    bool in_foot = false) {
  Vec3<T> anchor = x;
  Vec3<T> arm = Vec3<T>::Zero();
  if (in_foot) {
    const Vec3<T> ankle = geo.centroid[kTree[group].end_joint].cast<T>();
    const Vec3<T> a = geo.axis[group].cast<T>();
    const Vec3<T> below = x - ankle;
    arm = below + (*v.foot - T(1)) * a * a.dot(below);
    anchor = ankle;
  }
  return PointInWorld<T>(kBodyTree, AlignPosture<T>{geo, v}, group, anchor, arm);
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

enum class BlockKind { kTranslation, kRotation, kScale, kOffset, kFoot };
struct BlockRef {
  BlockKind kind;
  int index;
};

// The parameter view of a dynamic cost's blocks, listed in `layout`.
template <typename T>
ParameterView<T> ViewOf(const std::vector<BlockRef>& layout, T const* const* parameters) {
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
      case BlockKind::kFoot:
        v.foot = parameters[i];
        break;
    }
  }
  return v;
}

// The blocks the pose of points carried by `carriers` depends on (plus the offset of
// `own_offset_joint`, -1 for none): the root translation, per group on each path to the root
// its rotation and scale, the offsets of pivots on those paths, and the foot scale when asked.
std::vector<BlockRef> LayoutForGroups(std::initializer_list<int> carriers, int own_offset_joint,
                                      bool foot) {
  std::vector<BlockRef> layout{{BlockKind::kTranslation, 0}};
  std::array<bool, kGroupCount> group_used{};
  std::array<bool, kModelOffsetCount> offset_used{};
  if (const int slot = ModelOffsetSlot(own_offset_joint); own_offset_joint >= 0 && slot >= 0) {
    offset_used[slot] = true;
  }
  for (int carrier : carriers) {
    for (int g = carrier; g != -1; g = kTree[g].parent) {
      if (group_used[g]) continue;
      group_used[g] = true;
      layout.push_back({BlockKind::kRotation, g});
      layout.push_back({BlockKind::kScale, g});
      if (g != kPelvisGroup) {
        if (const int slot = ModelOffsetSlot(kTree[g].pivot_joint); slot >= 0) {
          offset_used[slot] = true;
        }
      }
    }
  }
  for (int k = 0; k < kModelOffsetCount; ++k) {
    if (offset_used[k]) layout.push_back({BlockKind::kOffset, k});
  }
  if (foot) layout.push_back({BlockKind::kFoot, 0});
  return layout;
}

int BlockSize(BlockKind kind) {
  switch (kind) {
    case BlockKind::kRotation:
      return 4;
    case BlockKind::kScale:
    case BlockKind::kTranslation:
    case BlockKind::kOffset:
      return 3;
    case BlockKind::kFoot:
      return 1;
  }
  return 0;
}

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
    const ParameterView<T> v = ViewOf(layout, parameters);
    const Vec3<T> x = ModelledJointInMannequin(*geometry, joint, v);
    const Vec3<T> posed = PoseInWorld(*geometry, kCarrierGroup[joint], x, v);
    for (int k = 0; k < 3; ++k) residual[k] = T(weight) * (posed[k] - T(target[k]));
    return true;
  }

  // The blocks joint `joint` depends on, in the order the functor expects them.
  static std::vector<BlockRef> LayoutFor(int joint) {
    return LayoutForGroups({kCarrierGroup[joint]}, joint, false);
  }

  static ceres::CostFunction* Create(const Geometry* geometry, int joint,
                                     const Eigen::Vector3d& target, double weight) {
    auto* functor = new JointTargetCost{geometry, joint, target, weight, LayoutFor(joint)};
    auto* cost = new ceres::DynamicAutoDiffCostFunction<JointTargetCost, 8>(functor);
    for (const BlockRef& b : functor->layout) cost->AddParameterBlock(BlockSize(b.kind));
    cost->SetNumResiduals(3);
    return cost;
  }
};

// Lowest posed sole node of one foot (z, the targets' vertical).
template <typename T>
T LowestSoleZ(const Geometry& geo, const ParameterView<T>& v, int side) {
  T lowest = T(std::numeric_limits<double>::infinity());
  for (const Eigen::Vector3d& node : geo.sole[side]) {
    const Vec3<T> p = PoseInWorld(geo, kLowerLegGroups[side], Vec3<T>(node.cast<T>()), v, true);
    if (p.z() < lowest) lowest = p.z();
  }
  return lowest;
}

// Floor contact of the stance foot, r = w (min_i z_i - z_floor) over its posed sole nodes i
// (the minimum is piecewise smooth; its active node carries the derivative). The stance foot
// is the one whose ankle target is lower: in a standing trial either, in a walking frame the
// planted one (the other foot's orientation follows its shank, with no ankle joint to flex,
// so it is reported, not constrained). Blocks (dynamic, `layout`): translation, rotation and
// scale of the stance leg's groups and the pelvis, its hip offset, the foot height scale f [1].
struct FloorContactCost {
  const Geometry* geometry;
  int side;
  double floor_height;
  double weight;
  std::vector<BlockRef> layout;

  template <typename T>
  bool operator()(T const* const* parameters, T* residual) const {
    const ParameterView<T> v = ViewOf(layout, parameters);
    residual[0] = T(weight) * (LowestSoleZ(*geometry, v, side) - T(floor_height));
    return true;
  }

  static std::vector<BlockRef> Layout(int side) {
    return LayoutForGroups({kLowerLegGroups[side]}, -1, true);
  }

  static ceres::CostFunction* Create(const Geometry* geometry, int side, double floor_height,
                                     double weight) {
    auto* functor = new FloorContactCost{geometry, side, floor_height, weight, Layout(side)};
    auto* cost = new ceres::DynamicAutoDiffCostFunction<FloorContactCost, 8>(functor);
    for (const BlockRef& b : functor->layout) cost->AddParameterBlock(BlockSize(b.kind));
    cost->SetNumResiduals(1);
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

// Prior on a group's scale factors, r_k = (sigma_target / sigma_k) (s_k - 1), sigma_0 the
// long axis' and sigma_1 = sigma_2 the across axes'. Block: s [3].
struct ScalePriorCost {
  Eigen::Vector3d scale;

  template <typename T>
  bool operator()(const T* s, T* residual) const {
    for (int k = 0; k < 3; ++k) residual[k] = T(scale[k]) * (s[k] - T(1));
    return true;
  }
  static ceres::CostFunction* Create(double target_sigma, double long_sigma, double across_sigma) {
    return new ceres::AutoDiffCostFunction<ScalePriorCost, 3, 3>(new ScalePriorCost{
        {target_sigma / long_sigma, target_sigma / across_sigma, target_sigma / across_sigma}});
  }
};

// Prior on the foot height scale, r = (sigma_target / sigma_f) (f - 1). Block: f [1].
struct FootPriorCost {
  double scale;

  template <typename T>
  bool operator()(const T* f, T* residual) const {
    residual[0] = T(scale) * (f[0] - T(1));
    return true;
  }
  static ceres::CostFunction* Create(double target_sigma, double foot_sigma) {
    return new ceres::AutoDiffCostFunction<FootPriorCost, 1, 1>(
        new FootPriorCost{target_sigma / foot_sigma});
  }
};

// All parameters of the problem, in the blocks Ceres sees.
struct Parameters {
  std::array<double, 3> translation{};
  std::array<std::array<double, 4>, kGroupCount> rotation{};  // w, x, y, z
  std::array<std::array<double, 3>, kGroupCount> scale{};
  std::array<std::array<double, 3>, kModelOffsetCount> offset{};
  double foot = 1.0;

  Parameters() {
    for (auto& q : rotation) q = {1.0, 0.0, 0.0, 0.0};
    for (auto& s : scale) s = {1.0, 1.0, 1.0};
  }
  ParameterView<double> View() const {
    ParameterView<double> v;
    v.translation = translation.data();
    for (int g = 0; g < kGroupCount; ++g) {
      v.rotation[g] = rotation[g].data();
      v.scale[g] = scale[g].data();
    }
    for (int k = 0; k < kModelOffsetCount; ++k) v.offset[k] = offset[k].data();
    v.foot = &foot;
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

Geometry MakeGeometry(const ScanJoints& scan, const Eigen::Matrix3d& body_from_mannequin) {
  Geometry geo;
  geo.centroid = scan.centroid;
  geo.reference = scan.centroid[kPelvisTorsoJoint];
  geo.sole = scan.sole;
  for (int g = 0; g < kGroupCount; ++g) {
    const Eigen::Vector3d from =
        g == kPelvisGroup ? scan.centroid[kRightHipJoint] : scan.centroid[kTree[g].pivot_joint];
    const Eigen::Vector3d to =
        g == kPelvisGroup ? scan.centroid[kLeftHipJoint] : scan.centroid[kTree[g].end_joint];
    const Eigen::Vector3d d = to - from;
    if (!(d.norm() > 1e-6)) {
      throw Error("scan: the edge centroids at both ends of group '" +
                  std::string(kGroups[g].name) + "' coincide; the group has no long axis");
    }
    geo.axis[g] = d.normalized();
    // Across axes: the body's frontal axis made orthogonal to the long one (the vertical for
    // a group whose long axis is frontal), and their cross product.
    const Eigen::Vector3d frontal = body_from_mannequin.row(0).transpose();
    const Eigen::Vector3d vertical = body_from_mannequin.row(2).transpose();
    Eigen::Vector3d across = frontal - frontal.dot(geo.axis[g]) * geo.axis[g];
    if (across.norm() < 0.3) across = vertical - vertical.dot(geo.axis[g]) * geo.axis[g];
    across.normalize();
    geo.scale_frame[g].col(0) = geo.axis[g];
    geo.scale_frame[g].col(1) = across;
    geo.scale_frame[g].col(2) = geo.axis[g].cross(across);
  }
  return geo;
}

// The parameter blocks of `layout`, in its order, as Ceres takes them.
std::vector<double*> BlockPointers(const std::vector<BlockRef>& layout, Parameters& p) {
  std::vector<double*> blocks;
  blocks.reserve(layout.size());
  for (const BlockRef& b : layout) {
    switch (b.kind) {
      case BlockKind::kTranslation:
        blocks.push_back(p.translation.data());
        break;
      case BlockKind::kRotation:
        blocks.push_back(p.rotation[b.index].data());
        break;
      case BlockKind::kScale:
        blocks.push_back(p.scale[b.index].data());
        break;
      case BlockKind::kOffset:
        blocks.push_back(p.offset[b.index].data());
        break;
      case BlockKind::kFoot:
        blocks.push_back(&p.foot);
        break;
    }
  }
  return blocks;
}

std::array<Eigen::Matrix3d, kGroupCount> WorldRotations(const Parameters& p) {
  std::array<Eigen::Matrix3d, kGroupCount> relative;
  for (int g = 0; g < kGroupCount; ++g) relative[g] = p.Rotation(g);
  return GroupWorldRotations(kBodyTree, relative);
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
  for (int k = 0; k < kModelOffsetCount; ++k) {
    const Eigen::Vector3d mean =
        options.body_from_mannequin.transpose() * ModelOffsetPrior(options, k).mean;
    for (int c = 0; c < 3; ++c) p.offset[k][c] = mean[c];
  }
  const ParameterView<double> view = p.View();
  auto modelled = [&](int j) { return ModelledJointInMannequin(geo, j, view); };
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
  const Eigen::Matrix3d torso_world =
      kabsch({kPelvisTorsoJoint, kNeckJoint, kRightShoulderJoint, kLeftShoulderJoint});
  const int pelvis_points = used(kPelvisTorsoJoint) + used(kRightHipJoint) + used(kLeftHipJoint);
  const Eigen::Matrix3d pelvis_world =
      pelvis_points == 3 ? kabsch({kPelvisTorsoJoint, kRightHipJoint, kLeftHipJoint}) : torso_world;
  p.SetRotation(kPelvisGroup, pelvis_world);
  p.SetRotation(kTorsoGroup, pelvis_world.transpose() * torso_world);

  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  double weight_sum = 0.0;
  for (int j : kCoreJoints) {
    const double w = options.joint_weight[j];
    if (w <= 0.0) continue;
    shift += w * (targets[j] - PoseInWorld(geo, kCarrierGroup[j], modelled(j), p.View()));
    weight_sum += w;
  }
  if (weight_sum > 0.0) {
    for (int c = 0; c < 3; ++c) p.translation[c] = shift[c] / weight_sum;
  }

  for (int g = kFirstLimbGroup; g < kGroupCount; ++g) {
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
    f.fitted = PoseInWorld(geo, kCarrierGroup[j], ModelledJointInMannequin(geo, j, v), v);
    f.residual = f.fitted - f.target;
    f.error = f.residual.norm();
    f.centroid = PoseInWorld(geo, kCarrierGroup[j], Eigen::Vector3d(geo.centroid[j]), v);
    f.centroid_error = (f.centroid - f.target).norm();
    f.offset_joint =
        OffsetSlotOfJoint(j) >= 0 || (options.scale_segments && ModelOffsetSlot(j) >= 0);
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

// The foot whose ankle target is lower (0 right, 1 left); a foot without an ankle target
// cannot stand.
int StanceFoot(const JointTargets& targets, const AlignOptions& options) {
  if (options.joint_weight[kLeftAnkleJoint] <= 0.0) return 0;
  if (options.joint_weight[kRightAnkleJoint] <= 0.0) return 1;
  return targets[kLeftAnkleJoint].z() < targets[kRightAnkleJoint].z() ? 1 : 0;
}

FloorFit SummariseFloor(const Geometry& geo, const Parameters& p, const AlignOptions& options,
                        bool used) {
  FloorFit out;
  out.used = used;
  out.floor_height = options.floor_height.value_or(0.0);
  out.foot_height_scale = p.foot;
  out.foot_height_fitted = used;
  out.measured = !geo.sole[0].empty() && !geo.sole[1].empty();
  if (!out.measured) return out;
  const ParameterView<double> v = p.View();
  for (int side = 0; side < 2; ++side) {
    double lowest = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& node : geo.sole[side]) {
      lowest = std::min(lowest, PoseInWorld(geo, kLowerLegGroups[side], node, v, true).z());
    }
    out.lowest_sole_z[side] = lowest;
    out.sole_height[side] = options.floor_height ? lowest - *options.floor_height : 0.0;
  }
  return out;
}

// A free parameter block with the name errors use for it.
struct NamedBlock {
  double* data;
  std::string name;
};

// The parameter the problem leaves undetermined at the solution, or "" when the Jacobian
// (tangent space, robust loss not applied) has full column rank (UndeterminedBlock).
std::string UndeterminedParameter(ceres::Problem& problem, const std::vector<NamedBlock>& blocks,
                                  double rank_tolerance) {
  std::vector<double*> data;
  std::vector<int> column_block;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    data.push_back(blocks[k].data);
    const int size = problem.ParameterBlockTangentSize(blocks[k].data);
    column_block.insert(column_block.end(), size, static_cast<int>(k));
  }
  ceres::CRSMatrix crs;
  if (!EvaluateJacobian(problem, data, false, crs)) {
    return "(the Jacobian could not be evaluated at the solution)";
  }
  const std::optional<int> block = UndeterminedBlock(DenseOf(crs), column_block, rank_tolerance);
  return block ? blocks[*block].name : "";
}

// ---- Build: parameter blocks, residuals, priors ----------------------------------------------

// Finite targets and centroids; the two targets that give each weighted group its direction
// apart.
void CheckInputs(const ScanJoints& scan, const JointTargets& targets, const AlignOptions& options) {
  for (int j = 0; j < kJointCount; ++j) {
    if (!targets[j].allFinite()) {
      throw Error("targets: joint '" + std::string(kJoints[j].name) + "' is not finite");
    }
    if (!scan.centroid[j].allFinite()) {
      throw Error("scan: centroid of joint '" + std::string(kJoints[j].name) + "' is not finite");
    }
  }
  for (int g = 0; g < kGroupCount; ++g) {
    const int a = g == kPelvisGroup ? kRightHipJoint : kTree[g].pivot_joint;
    const int b = g == kPelvisGroup ? kLeftHipJoint : kTree[g].end_joint;
    if (options.joint_weight[a] > 0.0 && options.joint_weight[b] > 0.0 &&
        !((targets[a] - targets[b]).norm() > 1e-6)) {
      throw Error("targets: '" + std::string(kJoints[a].name) + "' and '" +
                  std::string(kJoints[b].name) + "' coincide, so group '" +
                  std::string(kGroups[g].name) + "' has no direction");
    }
  }
}

// Every block, with its manifold: quaternions on the sphere, a limb's scale along its long
// axis only (the girth factors held) when scaling.
void AddParameterBlocks(const AlignOptions& options, Parameters& p, ceres::Problem& problem) {
  problem.AddParameterBlock(p.translation.data(), 3);
  for (int g = 0; g < kGroupCount; ++g) {
    problem.AddParameterBlock(p.rotation[g].data(), 4, new ceres::QuaternionManifold);
    if (options.scale_segments && !AcrossScaleFitted(g)) {
      problem.AddParameterBlock(p.scale[g].data(), 3, new ceres::SubsetManifold(3, {1, 2}));
    } else {
      problem.AddParameterBlock(p.scale[g].data(), 3);
    }
  }
  for (int k = 0; k < kModelOffsetCount; ++k) problem.AddParameterBlock(p.offset[k].data(), 3);
  problem.AddParameterBlock(&p.foot, 1);
}

// One residual per weighted joint; returns which groups' rotations some joint observes.
std::array<bool, kGroupCount> AddJointResiduals(const Geometry& geo, const JointTargets& targets,
                                                const AlignOptions& options, Parameters& p,
                                                ceres::Problem& problem) {
  std::array<bool, kGroupCount> rotation_observed{};
  for (int j = 0; j < kJointCount; ++j) {
    if (options.joint_weight[j] <= 0.0) continue;
    auto* cost = JointTargetCost::Create(&geo, j, targets[j], options.joint_weight[j]);
    const std::vector<double*> blocks = BlockPointers(JointTargetCost::LayoutFor(j), p);
    problem.AddResidualBlock(cost, MakeRobustLoss(options.loss), blocks);
    for (int g = kCarrierGroup[j]; g != -1; g = kTree[g].parent) rotation_observed[g] = true;
  }
  return rotation_observed;
}

// The stance foot's floor contact and the foot height scale's prior, or the scale held at 1.
void AddFloorContact(const Geometry& geo, const AlignOptions& options, bool floor_used, int stance,
                     Parameters& p, ceres::Problem& problem) {
  if (!floor_used) {
    problem.SetParameterBlockConstant(&p.foot);
    return;
  }
  const std::vector<double*> blocks = BlockPointers(FloorContactCost::Layout(stance), p);
  problem.AddResidualBlock(
      FloorContactCost::Create(&geo, stance, *options.floor_height, options.floor_weight), nullptr,
      blocks);
  problem.AddResidualBlock(FootPriorCost::Create(options.target_sigma, options.foot_height_sigma),
                           nullptr, &p.foot);
  problem.SetParameterLowerBound(&p.foot, 0, kFootHeightBounds[0]);
  problem.SetParameterUpperBound(&p.foot, 0, kFootHeightBounds[1]);
}

void AddTwistPenalties(const Geometry& geo, const AlignOptions& options, Parameters& p,
                       ceres::Problem& problem) {
  for (int g = 0; g < kGroupCount; ++g) {
    if (g == kPelvisGroup) continue;
    const double w = g == kTorsoGroup ? options.torso_twist_weight : options.twist_weight;
    if (w > 0.0) {
      problem.AddResidualBlock(TwistPenalty::Create(geo.axis[g], w), nullptr, p.rotation[g].data());
    }
  }
}

void AddOffsetPriors(const AlignOptions& options, Parameters& p, ceres::Problem& problem) {
  for (int k = 0; k < kModelOffsetCount; ++k) {
    problem.AddResidualBlock(
        OffsetPriorCost::Create(ModelOffsetPrior(options, k), options.target_sigma,
                                options.body_from_mannequin),
        nullptr, p.offset[k].data());
    // The shoulders' offsets belong to another person's girdle: held at the prior's mean
    // unless the proportions are fitted too.
    if (k >= kOffsetJointCount && !options.scale_segments) {
      problem.SetParameterBlockConstant(p.offset[k].data());
    }
  }
}

// Unobserved rotations held; with scaling, the scale priors and bounds, else scales held.
void AddGroupPriors(const AlignOptions& options, const std::array<bool, kGroupCount>& observed,
                    Parameters& p, ceres::Problem& problem) {
  for (int g = 0; g < kGroupCount; ++g) {
    // A group no weighted joint rides on keeps its closed-form (identity) rotation: nothing
    // observes it, and a free block would only make the problem singular.
    if (!observed[g]) problem.SetParameterBlockConstant(p.rotation[g].data());
    if (options.scale_segments) {
      problem.AddResidualBlock(ScalePriorCost::Create(options.target_sigma, options.scale_sigma,
                                                      options.across_scale_sigma),
                               nullptr, p.scale[g].data());
      for (int k = 0; k < 3; ++k) {
        problem.SetParameterLowerBound(p.scale[g].data(), k, kScaleBounds[0]);
        problem.SetParameterUpperBound(p.scale[g].data(), k, kScaleBounds[1]);
      }
    } else {
      problem.SetParameterBlockConstant(p.scale[g].data());
    }
  }
}

// The whole problem, residuals in a fixed order (joints, floor, twists, offsets, groups).
void BuildProblem(const Geometry& geo, const JointTargets& targets, const AlignOptions& options,
                  bool floor_used, int stance, Parameters& p, ceres::Problem& problem) {
  AddParameterBlocks(options, p, problem);
  const std::array<bool, kGroupCount> observed =
      AddJointResiduals(geo, targets, options, p, problem);
  AddFloorContact(geo, options, floor_used, stance, p, problem);
  AddTwistPenalties(geo, options, p, problem);
  AddOffsetPriors(options, p, problem);
  AddGroupPriors(options, observed, p, problem);
}

// ---- Diagnose: a parameter the data, penalties and priors leave free -------------------------

// The free blocks, each named as the error says what would determine it.
std::vector<NamedBlock> FreeBlocks(const ceres::Problem& problem, Parameters& p) {
  std::vector<NamedBlock> free_blocks{{p.translation.data(), "the global translation"}};
  for (int g = 0; g < kGroupCount; ++g) {
    if (!problem.IsParameterBlockConstant(p.rotation[g].data())) {
      free_blocks.push_back(
          {p.rotation[g].data(),
           "the rotation of group '" + std::string(kGroups[g].name) +
               "' (a twist about its long axis needs twist_weight > 0, a swing a target on "
               "its distal joint)"});
    }
    if (!problem.IsParameterBlockConstant(p.scale[g].data())) {
      free_blocks.push_back(
          {p.scale[g].data(), "the scale factors of group '" + std::string(kGroups[g].name) + "'"});
    }
  }
  if (!problem.IsParameterBlockConstant(&p.foot)) {
    free_blocks.push_back({&p.foot, "the foot height scale (the floor contact sees it)"});
  }
  for (int k = 0; k < kModelOffsetCount; ++k) {
    if (problem.IsParameterBlockConstant(p.offset[k].data())) continue;
    free_blocks.push_back(
        {p.offset[k].data(), "the offset of joint '" +
                                 std::string(kJoints[kModelOffsetJoints[k]].name) +
                                 "' (its prior or its target is missing)"});
  }
  return free_blocks;
}

// Throws Error naming the parameter the solved problem does not determine.
void CheckRank(ceres::Problem& problem, Parameters& p, const AlignOptions& options) {
  const std::string undetermined =
      UndeterminedParameter(problem, FreeBlocks(problem, p), options.rank_tolerance);
  if (!undetermined.empty()) {
    throw Error(
        "align: the problem is rank-deficient: the targets, penalties and priors do "
        "not determine " +
        undetermined);
  }
}

// ---- Report ----------------------------------------------------------------------------------

// p_world = linear p_mannequin + translation of a group's (or with in_foot, its foot's) points.
ScaledTransform<double> PlacementOf(const Geometry& geo, int g, const ParameterView<double>& v,
                                    bool in_foot = false) {
  ScaledTransform<double> out;
  const Eigen::Vector3d origin = PoseInWorld(geo, g, Eigen::Vector3d(0, 0, 0), v, in_foot);
  for (int c = 0; c < 3; ++c) {
    out.linear.col(c) =
        PoseInWorld(geo, g, Eigen::Vector3d(Eigen::Vector3d::Unit(c)), v, in_foot) - origin;
  }
  out.translation = origin;
  return out;
}

void ReportGroups(const Geometry& geo, const Parameters& p, const ceres::Problem& problem,
                  AlignmentResult& result) {
  const ParameterView<double> v = p.View();
  const auto world = WorldRotations(p);
  for (int g = 0; g < kGroupCount; ++g) {
    GroupFit& fit = result.groups[g];
    const Eigen::AngleAxisd aa(p.Rotation(g));
    fit.rotation_deg = aa.axis() * aa.angle() * kDegreesPerRadian;
    fit.angle_deg = aa.angle() * kDegreesPerRadian;
    fit.twist_deg =
        g == kPelvisGroup ? 0.0 : TwistAngle(p.rotation[g].data(), geo.axis[g]) * kDegreesPerRadian;
    fit.scale = p.scale[g][0];
    fit.scale_axes = Eigen::Vector3d(p.scale[g][0], p.scale[g][1], p.scale[g][2]);
    fit.scale_axis_names = ScaleAxisNames(g);
    const bool fitted = !problem.IsParameterBlockConstant(p.scale[g].data());
    fit.scale_fitted = {fitted, fitted && AcrossScaleFitted(g), fitted && AcrossScaleFitted(g)};
    fit.world_from_mannequin = PlacementOf(geo, g, v);
    fit.world_rotation = world[g];
  }
}

// The offsets in the body axes; the feet's placements; the floor.
void ReportOffsetsAndFeet(const Geometry& geo, const Parameters& p, const AlignOptions& options,
                          bool floor_used, AlignmentResult& result) {
  for (int k = 0; k < kModelOffsetCount; ++k) {
    const Eigen::Vector3d in_body = options.body_from_mannequin *
                                    Eigen::Vector3d(p.offset[k][0], p.offset[k][1], p.offset[k][2]);
    if (k < kOffsetJointCount) {
      result.offsets[k] = in_body;
    } else {
      result.shoulder_offsets[k - kOffsetJointCount] = in_body;
    }
  }
  const ParameterView<double> v = p.View();
  for (int side = 0; side < 2; ++side)
    result.feet[side] = PlacementOf(geo, kLowerLegGroups[side], v, true);
  result.floor = SummariseFloor(geo, p, options, floor_used);
}

}  // namespace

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

namespace {

// "scale pelvis width 0.500 is at its lower bound 0.5" for each fitted parameter at a bound.
std::vector<std::string> BoundWarnings(const AlignmentResult& result) {
  std::vector<std::string> out;
  auto check = [&](const std::string& what, double value, const std::array<double, 2>& bounds) {
    const double tolerance = 1e-6;
    for (int side = 0; side < 2; ++side) {
      if (std::abs(value - bounds[side]) <= tolerance * bounds[side]) {
        char text[200];
        std::snprintf(text, sizeof text, "%s %.4f is at its %s bound %g", what.c_str(), value,
                      side == 0 ? "lower" : "upper", bounds[side]);
        out.emplace_back(text);
      }
    }
  };
  for (int g = 0; g < kGroupCount; ++g) {
    const GroupFit& fit = result.groups[g];
    for (int k = 0; k < 3; ++k) {
      if (!fit.scale_fitted[k]) continue;
      check("scale " + std::string(kGroups[g].name) + " " + std::string(fit.scale_axis_names[k]),
            fit.scale_axes[k], kScaleBounds);
    }
  }
  if (result.floor.foot_height_fitted) {
    check("foot height scale", result.floor.foot_height_scale, kFootHeightBounds);
  }
  return out;
}

}  // namespace

AlignmentResult Align(const ScanJoints& scan, const JointTargets& targets,
                      const AlignOptions& options) {
  options.Check();
  CheckInputs(scan, targets, options);
  const Geometry geo = MakeGeometry(scan, options.body_from_mannequin);
  // The floor decides the foot height scale; without scaling the feet keep the scan's height
  // and the contact would only fight the joint targets, so it is left out (the sole height is
  // still reported).
  const bool floor_used = options.floor_height.has_value() && options.floor_weight > 0.0 &&
                          options.scale_segments && !scan.sole[0].empty() && !scan.sole[1].empty();
  const int stance = StanceFoot(targets, options);
  Parameters p = Initialise(geo, targets, options);
  AlignmentResult result;
  result.initial = Summarise(geo, p, targets, options);

  ceres::Problem problem;
  BuildProblem(geo, targets, options, floor_used, stance, p, problem);
  result.solver = Solve(problem, options.solver, "align");
  CheckRank(problem, p, options);

  result.final = Summarise(geo, p, targets, options);
  ReportGroups(geo, p, problem, result);
  ReportOffsetsAndFeet(geo, p, options, floor_used, result);
  result.floor.stance_foot = stance;
  result.warnings = BoundWarnings(result);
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
    ScaledTransform<double> world_from_mannequin = fit.world_from_mannequin;
    for (int side = 0; side < kSideCount; ++side) {
      if (s == kFootSegments[side]) world_from_mannequin = result.feet[side];
    }
    BodySegment& seg = out[s];
    seg.world_from_file = world_from_mannequin * seg.world_from_file;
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
