#include "calib/link_lengths.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>

#include "core/error.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {
namespace {

using Vec3 = Eigen::Vector3d;

// Stride of the dynamic Jets: a joint's chain has at most ~16 varying scalars.
constexpr int kJetStride = 8;

double SignOf(double value) { return value < 0.0 ? -1.0 : 1.0; }

double TemplateValue(const DhModel& model, const DhLengthRef& ref) {
  const DhDof& dof = model.dofs[ref.dof];
  return ref.parameter == 'd' ? dof.d : dof.a;
}

// Indices into `free` of the lengths on the chain from the base to `dof` (inclusive): the
// only lengths a point fixed in that DOF's frame depends on.
std::vector<int> ChainLengths(const DhModel& model, const std::vector<DhLengthRef>& free, int dof) {
  std::set<int> ancestors;
  for (int i = dof; i >= 0; i = model.dofs[i].parent) ancestors.insert(i);
  std::vector<int> chain;
  for (int k = 0; k < static_cast<int>(free.size()); ++k) {
    if (ancestors.count(free[k].dof) != 0) chain.push_back(k);
  }
  return chain;
}

std::vector<int> UnionOf(const std::vector<int>& a, const std::vector<int>& b) {
  std::vector<int> out;
  std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

// Control point positions in scan axes (model base at the scan origin, no global transform)
// for the lengths `values` of the `chain` entries of `free`; other lengths from the model.
template <typename T>
void NeutralPointsInScan(const DhModel& model, const std::vector<DhLengthRef>& free,
                         const std::vector<int>& chain, const T* const* values,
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
  std::vector<RigidTransform<T>> frames(n);
  ComputeDofFrames<T>(model, q.data(), d.data(), a.data(), frames.data());
  out.resize(control_points.size());
  for (size_t c = 0; c < control_points.size(); ++c) {
    out[c] = ControlPointInScan(model, frames.data(), model.control_points[control_points[c]]);
  }
}

// Joint residual (3): w * (R(aa) * scan_from_model * FK_j(L) + t - (c + o)).
// Blocks: [0] angle-axis aa (3), [1] translation t (3), [2, 2+n) the n free lengths on the
// joint's chain (1 each), [2+n] the offset o (3) for neck, pelvis_torso and hips.
struct JointCost {
  const DhModel* model;
  const std::vector<DhLengthRef>* free;
  std::vector<int> chain;
  int control_point;
  Vec3 centroid;
  double weight;
  bool has_offset;

  template <typename T>
  bool operator()(T const* const* p, T* r) const {
    std::vector<Eigen::Matrix<T, 3, 1>> points;
    NeutralPointsInScan<T>(*model, *free, chain, p + 2, {control_point}, points);
    T rotated[3];
    ceres::AngleAxisRotatePoint(p[0], points[0].data(), rotated);
    const int n = static_cast<int>(chain.size());
    for (int c = 0; c < 3; ++c) {
      T target = T(centroid[c]);
      if (has_offset) target += p[2 + n][c];
      r[c] = T(weight) * (rotated[c] + p[1][c] - target);
    }
    return true;
  }

  static ceres::CostFunction* Create(const DhModel& model, const std::vector<DhLengthRef>& free,
                                     std::vector<int> chain, int control_point,
                                     const Vec3& centroid, double weight, bool has_offset) {
    const int n = static_cast<int>(chain.size());
    auto* cost = new ceres::DynamicAutoDiffCostFunction<JointCost, kJetStride>(new JointCost{
        &model, &free, std::move(chain), control_point, centroid, weight, has_offset});
    cost->AddParameterBlock(3);
    cost->AddParameterBlock(3);
    for (int k = 0; k < n; ++k) cost->AddParameterBlock(1);
    if (has_offset) cost->AddParameterBlock(3);
    cost->SetNumResiduals(3);
    return cost;
  }
};

// Offset prior (3): (o - mean) * target_sigma / sigma, per component. Block: o (3).
struct OffsetPriorCost {
  Vec3 mean;
  Vec3 scale;  // target_sigma / sigma

  template <typename T>
  bool operator()(const T* o, T* r) const {
    for (int c = 0; c < 3; ++c) r[c] = (o[c] - T(mean[c])) * T(scale[c]);
    return true;
  }
  static ceres::CostFunction* Create(const OffsetPrior& prior, double target_sigma) {
    return new ceres::AutoDiffCostFunction<OffsetPriorCost, 3, 3>(new OffsetPriorCost{
        prior.mean, Vec3(target_sigma / prior.sigma.x(), target_sigma / prior.sigma.y(),
                         target_sigma / prior.sigma.z())});
  }
};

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

// Winter's ratios of stature H (SPEC 6.4) that joint centres can measure: the distance
// between two joints, or a joint's standing height (scan z with the model base on the floor).
struct WinterEntry {
  const char* what;
  double ratio;
  int joint_a;
  int joint_b;  // -1: standing height of joint_a
};
constexpr std::array<WinterEntry, 18> kWinterTable = {{
    {"right upper arm", 0.186, 2, 4},
    {"left upper arm", 0.186, 3, 5},
    {"right forearm", 0.146, 4, 6},
    {"left forearm", 0.146, 5, 7},
    {"right thigh", 0.245, 8, 10},
    {"left thigh", 0.245, 9, 11},
    {"right shank", 0.246, 10, 12},
    {"left shank", 0.246, 11, 13},
    {"shoulder width", 0.259, 2, 3},
    {"hip width", 0.191, 8, 9},
    {"right hip height", 0.530, 8, -1},
    {"left hip height", 0.530, 9, -1},
    {"right knee height", 0.285, 10, -1},
    {"left knee height", 0.285, 11, -1},
    {"right ankle height", 0.039, 12, -1},
    {"left ankle height", 0.039, 13, -1},
    {"right shoulder height", 0.818, 2, -1},
    {"left shoulder height", 0.818, 3, -1},
}};

// Stature prior (1): w * (measure(FK(L)) - ratio * H), measure = |p_a - p_b| or p_a.z (scan
// axes, model base at the origin). Blocks: the free lengths on the chains of a and b.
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
    NeutralPointsInScan<T>(*model, *free, chain, p, control_points, points);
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

// Everything both solvers need, checked once.
struct Setup {
  std::vector<DhLengthRef> free;
  std::vector<double> signs;                     // of the template values
  std::array<int, kJointCount> control_point{};  // index into model.control_points or -1
  std::array<double, kJointCount> weight{};      // 0: not fitted
  std::array<std::vector<int>, kJointCount> chain;
  struct Ratio {
    std::vector<int> members;  // indices into free
    std::vector<double> fractions;
    double weight;
    std::string what;
  };
  std::vector<Ratio> ratios;
  struct Symmetry {
    int right, left;  // indices into free
    double weight;
    std::string what;
  };
  std::vector<Symmetry> symmetry;
  struct Stature {
    std::vector<int> joints;  // joint indices (1 or 2)
    std::vector<int> chain;
    double expected, weight;
    std::string what;
  };
  std::vector<Stature> stature;
};

int FreeIndex(const std::vector<DhLengthRef>& free, const DhLengthRef& ref) {
  const auto it = std::find(free.begin(), free.end(), ref);
  return it == free.end() ? -1 : static_cast<int>(it - free.begin());
}

std::string Num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

Setup MakeSetup(const DhModel& model, const DhCalibrationSettings& settings, const ScanJoints& scan,
                const LinkLengthOptions& options) {
  options.Check();
  if (!model.finalized()) throw Error("calibrate: the DH model is not finalized");
  Setup s;
  s.free = settings.free;
  if (s.free.empty()) {
    throw Error("calibrate: the model declares no free link length (calibration: free:)");
  }
  for (const DhLengthRef& ref : s.free) {
    if (ref.dof < 0 || ref.dof >= model.DofCount() ||
        (ref.parameter != 'd' && ref.parameter != 'a')) {
      throw Error("calibrate: a free length names no DOF of the model");
    }
    s.signs.push_back(SignOf(TemplateValue(model, ref)));
  }
  int joints = 0;
  for (int j = 0; j < kJointCount; ++j) {
    s.control_point[j] = -1;
    for (int c = 0; c < static_cast<int>(model.control_points.size()); ++c) {
      if (model.control_points[c].name == kJoints[j].name) s.control_point[j] = c;
    }
    if (s.control_point[j] < 0) continue;
    if (!scan.centroid[j].allFinite()) {
      throw Error(ErrorLocation{"", 0, std::string(kJoints[j].name)},
                  "the edge centroid is not finite");
    }
    s.chain[j] = ChainLengths(model, s.free, model.control_points[s.control_point[j]].dof);
    s.weight[j] = options.joint_weight[j];
    if (s.weight[j] > 0.0) ++joints;
  }
  if (joints < 3) {
    throw Error(
        "calibrate: fewer than three joints are both fitted and control points of the model");
  }
  // Ratio priors (the model's, else the default spine split).
  std::vector<DhRatioPrior> ratios = settings.ratio_priors;
  if (ratios.empty() && !options.default_spine_ratios.empty()) {
    DhRatioPrior spine;
    for (const DhLengthRef& ref : s.free) {
      if (ref.parameter == 'd' && model.dofs[ref.dof].name.rfind("spine_", 0) == 0) {
        spine.lengths.push_back(ref);
      }
    }
    if (spine.lengths.size() == options.default_spine_ratios.size()) {
      spine.ratios = options.default_spine_ratios;
      spine.weight = options.default_spine_ratio_weight;
      ratios.push_back(spine);
    }
  }
  for (const DhRatioPrior& prior : ratios) {
    if (prior.lengths.size() != prior.ratios.size() || prior.lengths.size() < 2) {
      throw Error("calibrate: a ratio prior needs as many ratios as lengths (at least two)");
    }
    if (!(prior.weight >= 0.0) || !std::isfinite(prior.weight)) {
      throw Error("calibrate: a ratio prior's weight must be finite and >= 0");
    }
    Setup::Ratio r;
    double total = 0.0;
    for (double v : prior.ratios) {
      if (!(v > 0.0) || !std::isfinite(v)) throw Error("calibrate: ratios must be positive");
      total += v;
    }
    for (size_t k = 0; k < prior.lengths.size(); ++k) {
      const int index = FreeIndex(s.free, prior.lengths[k]);
      if (index < 0) {
        throw Error("calibrate: ratio prior on " + LengthName(model, prior.lengths[k]) +
                    ", which is not a free length");
      }
      r.members.push_back(index);
      r.fractions.push_back(prior.ratios[k] / total);
      r.what += (k ? ":" : "") + LengthName(model, prior.lengths[k]);
    }
    r.what += " = ";
    for (size_t k = 0; k < prior.ratios.size(); ++k)
      r.what += (k ? ":" : "") + Num(prior.ratios[k]);
    r.weight = prior.weight;
    if (r.weight > 0.0) s.ratios.push_back(std::move(r));
  }
  if (!(settings.symmetry_weight >= 0.0) || !std::isfinite(settings.symmetry_weight)) {
    throw Error("calibrate: the symmetry weight must be finite and >= 0");
  }
  if (settings.symmetry_weight > 0.0) {
    for (const DhSymmetryPair& pair : settings.symmetry) {
      for (const char parameter : {'d', 'a'}) {
        const int right = FreeIndex(s.free, DhLengthRef{pair.right_dof, parameter});
        const int left = FreeIndex(s.free, DhLengthRef{pair.left_dof, parameter});
        if (right < 0 || left < 0) continue;
        s.symmetry.push_back({right, left, settings.symmetry_weight,
                              "|" + LengthName(model, s.free[right]) + "| = |" +
                                  LengthName(model, s.free[left]) + "|"});
      }
    }
  }
  if (settings.stature) {
    const double h = *settings.stature;
    if (!(h > 0.5 && h < 3.0)) throw Error("calibrate: stature must be in (0.5, 3) m");
    if (!(settings.stature_weight >= 0.0) || !std::isfinite(settings.stature_weight)) {
      throw Error("calibrate: the stature weight must be finite and >= 0");
    }
    for (const WinterEntry& entry : kWinterTable) {
      if (settings.stature_weight == 0.0) break;
      std::vector<int> joints_used{entry.joint_a};
      if (entry.joint_b >= 0) joints_used.push_back(entry.joint_b);
      bool usable = true;
      std::vector<int> chain;
      for (int j : joints_used) {
        if (s.control_point[j] < 0)
          usable = false;
        else
          chain = UnionOf(chain, s.chain[j]);
      }
      if (!usable || chain.empty()) continue;
      s.stature.push_back({joints_used, chain, entry.ratio * h, settings.stature_weight,
                           std::string(entry.what) + " = " + Num(entry.ratio) + " H"});
    }
  }
  return s;
}

// Neutral points (scan axes, model base at the origin) of the fitted joints for lengths L.
std::array<Vec3, kJointCount> NeutralJoints(const DhModel& model, const Setup& s,
                                            const std::vector<double>& lengths) {
  std::vector<int> all(s.free.size());
  for (size_t k = 0; k < all.size(); ++k) all[k] = static_cast<int>(k);
  std::vector<const double*> values(all.size());
  for (size_t k = 0; k < all.size(); ++k) values[k] = &lengths[k];
  std::vector<int> cps;
  for (int j = 0; j < kJointCount; ++j) cps.push_back(std::max(s.control_point[j], 0));
  std::vector<Vec3> points;
  NeutralPointsInScan<double>(model, s.free, all, values.data(), cps, points);
  std::array<Vec3, kJointCount> out{};
  for (int j = 0; j < kJointCount; ++j) out[j] = points[j];
  return out;
}

std::vector<double> ClosedForm(const DhModel& model, const Setup& s, const ScanJoints& scan,
                               const LinkLengthOptions& options) {
  const int n = static_cast<int>(s.free.size());
  std::vector<double> zero(n, 0.0), template_values(n);
  for (int k = 0; k < n; ++k) template_values[k] = TemplateValue(model, s.free[k]);
  // Neutral FK is affine in the lengths: p(L) = p(0) + A L; column k = p(e_k) - p(0).
  const std::array<Vec3, kJointCount> p0 = NeutralJoints(model, s, zero);
  std::vector<std::array<Vec3, kJointCount>> columns(n);
  for (int k = 0; k < n; ++k) {
    std::vector<double> unit(n, 0.0);
    unit[k] = 1.0;
    columns[k] = NeutralJoints(model, s, unit);
    for (int j = 0; j < kJointCount; ++j) columns[k][j] -= p0[j];
  }
  const std::array<Vec3, kJointCount> p_template = NeutralJoints(model, s, template_values);
  // Unknowns: the n lengths, then the offsets (3 each) of the fitted offset joints.
  std::array<int, kJointCount> offset_column{};
  int unknowns = n;
  for (int j = 0; j < kJointCount; ++j) {
    offset_column[j] = -1;
    if (s.control_point[j] < 0 || s.weight[j] <= 0.0 || OffsetSlotOfJoint(j) < 0) continue;
    offset_column[j] = unknowns;
    unknowns += 3;
  }
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;
  auto add = [&](Eigen::RowVectorXd row, double value) {
    rows.push_back(std::move(row));
    rhs.push_back(value);
  };
  for (int j = 0; j < kJointCount; ++j) {
    if (s.control_point[j] < 0 || s.weight[j] <= 0.0) continue;
    // w (p0 + A L - (c + o)) = 0, and (o - mean) target_sigma / sigma = 0.
    for (int c = 0; c < 3; ++c) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(unknowns);
      for (int k = 0; k < n; ++k) row[k] = s.weight[j] * columns[k][j][c];
      if (offset_column[j] >= 0) row[offset_column[j] + c] = -s.weight[j];
      add(row, s.weight[j] * (scan.centroid[j][c] - p0[j][c]));
    }
    if (offset_column[j] >= 0) {
      const OffsetPrior& prior = options.offset_prior[OffsetSlotOfJoint(j)];
      for (int c = 0; c < 3; ++c) {
        Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(unknowns);
        const double scale = options.target_sigma / prior.sigma[c];
        row[offset_column[j] + c] = scale;
        add(row, scale * prior.mean[c]);
      }
    }
  }
  for (const Setup::Ratio& r : s.ratios) {
    for (size_t i = 0; i < r.members.size(); ++i) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(unknowns);
      for (size_t k = 0; k < r.members.size(); ++k) {
        row[r.members[k]] -= r.weight * r.fractions[i] * s.signs[r.members[k]];
      }
      row[r.members[i]] += r.weight * s.signs[r.members[i]];
      add(row, 0.0);
    }
  }
  for (const Setup::Symmetry& sym : s.symmetry) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(unknowns);
    row[sym.right] += sym.weight * s.signs[sym.right];
    row[sym.left] -= sym.weight * s.signs[sym.left];
    add(row, 0.0);
  }
  for (const Setup::Stature& st : s.stature) {
    // Neutral directions do not change with the lengths: |p_a - p_b| = u^T (p_a - p_b).
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(unknowns);
    const int a = st.joints[0];
    if (st.joints.size() == 1) {
      for (int k = 0; k < n; ++k) row[k] = st.weight * columns[k][a].z();
      add(row, st.weight * (st.expected - p0[a].z()));
    } else {
      const int b = st.joints[1];
      const Vec3 span = p_template[a] - p_template[b];
      if (span.norm() < 1e-9) continue;
      const Vec3 u = span.normalized();
      for (int k = 0; k < n; ++k) row[k] = st.weight * u.dot(columns[k][a] - columns[k][b]);
      add(row, st.weight * (st.expected - u.dot(p0[a] - p0[b])));
    }
  }
  Eigen::MatrixXd m(rows.size(), unknowns);
  Eigen::VectorXd y(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    m.row(i) = rows[i];
    y[i] = rhs[i];
  }
  Eigen::VectorXd l0 = Eigen::VectorXd::Zero(unknowns);
  for (int k = 0; k < n; ++k) l0[k] = template_values[k];
  for (int j = 0; j < kJointCount; ++j) {
    if (offset_column[j] >= 0) {
      l0.segment<3>(offset_column[j]) = options.offset_prior[OffsetSlotOfJoint(j)].mean;
    }
  }
  // Minimum-norm change from the template: undecided directions keep the template's value.
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(m);
  cod.setThreshold(options.rank_tolerance);
  const Eigen::VectorXd delta = cod.solve(y - m * l0);
  std::vector<double> out(n);
  for (int k = 0; k < n; ++k) out[k] = l0[k] + delta[k];
  return out;
}

const char* kAxis[3] = {"x", "y", "z"};

}  // namespace

std::string LengthName(const DhModel& model, const DhLengthRef& ref) {
  return model.dofs.at(ref.dof).name + "." + ref.parameter;
}

void LinkLengthOptions::Check() const {
  for (int j = 0; j < kJointCount; ++j) {
    if (!(joint_weight[j] >= 0.0) || !std::isfinite(joint_weight[j])) {
      throw Error("calibrate options: joint weight of " + std::string(kJoints[j].name) +
                  " must be finite and >= 0");
    }
  }
  if (!(target_sigma > 0.0) || !std::isfinite(target_sigma)) {
    throw Error("calibrate options: target_sigma must be > 0");
  }
  for (int k = 0; k < kOffsetJointCount; ++k) {
    const OffsetPrior& p = offset_prior[k];
    if (!p.mean.allFinite() || !(p.sigma.minCoeff() > 0.0) || !p.sigma.allFinite()) {
      throw Error("calibrate options: offset prior of " +
                  std::string(kJoints[kOffsetJoints[k]].name) +
                  " needs a finite mean and sigmas > 0");
    }
  }
  for (double r : default_spine_ratios) {
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw Error("calibrate options: spine ratios must be positive");
    }
  }
  if (!(default_spine_ratio_weight >= 0.0)) {
    throw Error("calibrate options: default_spine_ratio_weight must be >= 0");
  }
  if (!(loss_scale > 0.0) || !std::isfinite(loss_scale)) {
    throw Error("calibrate options: loss_scale must be > 0");
  }
  if (!(correlation_threshold >= 0.0 && correlation_threshold <= 1.0)) {
    throw Error("calibrate options: correlation_threshold must be in [0, 1]");
  }
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) {
    throw Error("calibrate options: rank_tolerance must be in (0, 1)");
  }
  if (max_iterations < 1) throw Error("calibrate options: max_iterations must be >= 1");
  if (!(function_tolerance > 0.0) || !(parameter_tolerance > 0.0) || !(gradient_tolerance > 0.0)) {
    throw Error("calibrate options: solver tolerances must be > 0");
  }
}

std::vector<double> ClosedFormLinkLengths(const DhModel& model,
                                          const DhCalibrationSettings& settings,
                                          const ScanJoints& scan,
                                          const LinkLengthOptions& options) {
  const Setup s = MakeSetup(model, settings, scan, options);
  return ClosedForm(model, s, scan, options);
}

LinkLengthResult CalibrateLinkLengths(const DhModel& model, const DhCalibrationSettings& settings,
                                      const ScanJoints& scan, const LinkLengthOptions& options) {
  const Setup s = MakeSetup(model, settings, scan, options);
  const int n = static_cast<int>(s.free.size());
  LinkLengthResult result;

  // Parameters. The solver starts at the closed form, so only the scan's departure from the
  // exact neutral posture is left to iterate on.
  const std::vector<double> closed_form = ClosedForm(model, s, scan, options);
  std::vector<double> lengths = closed_form;
  double rotation[3] = {0.0, 0.0, 0.0};
  double translation[3] = {0.0, 0.0, 0.0};
  std::array<std::array<double, 3>, kOffsetJointCount> offsets{};
  for (int k = 0; k < kOffsetJointCount; ++k) {
    for (int c = 0; c < 3; ++c) offsets[k][c] = options.offset_prior[k].mean[c];
  }

  ceres::Problem problem;
  problem.AddParameterBlock(rotation, 3);
  problem.AddParameterBlock(translation, 3);
  for (int k = 0; k < n; ++k) problem.AddParameterBlock(&lengths[k], 1);
  if (!options.fit_rotation) problem.SetParameterBlockConstant(rotation);
  if (!options.fit_translation) problem.SetParameterBlockConstant(translation);

  // Named scalar parameters in one order: the lengths, then rotation, translation, offsets.
  std::vector<double*> blocks;
  std::vector<int> block_size;
  std::vector<std::string> block_name;
  for (int k = 0; k < n; ++k) {
    blocks.push_back(&lengths[k]);
    block_size.push_back(1);
    block_name.push_back(LengthName(model, s.free[k]));
  }
  if (options.fit_rotation) {
    blocks.push_back(rotation);
    block_size.push_back(3);
    block_name.push_back("rotation");
  }
  if (options.fit_translation) {
    blocks.push_back(translation);
    block_size.push_back(3);
    block_name.push_back("translation");
  }

  std::vector<std::pair<ceres::ResidualBlockId, LinkLengthPriorInfo>> prior_blocks;
  int residual_count = 0;
  for (int j = 0; j < kJointCount; ++j) {
    if (s.control_point[j] < 0 || s.weight[j] <= 0.0) continue;
    const int slot = OffsetSlotOfJoint(j);
    std::vector<double*> parameters = {rotation, translation};
    for (int k : s.chain[j]) parameters.push_back(&lengths[k]);
    if (slot >= 0) {
      parameters.push_back(offsets[slot].data());
      blocks.push_back(offsets[slot].data());
      block_size.push_back(3);
      block_name.push_back("offset." + std::string(kJoints[j].name));
      const ceres::ResidualBlockId id = problem.AddResidualBlock(
          OffsetPriorCost::Create(options.offset_prior[slot], options.target_sigma), nullptr,
          offsets[slot].data());
      prior_blocks.push_back({id, {"offset", std::string(kJoints[j].name), 1.0, 0.0}});
      residual_count += 3;
    }
    problem.AddResidualBlock(JointCost::Create(model, s.free, s.chain[j], s.control_point[j],
                                               scan.centroid[j], s.weight[j], slot >= 0),
                             MakeRobustLoss(options.loss, options.loss_scale), parameters);
    residual_count += 3;
  }
  for (const Setup::Ratio& r : s.ratios) {
    std::vector<double> signs;
    std::vector<double*> parameters;
    for (int k : r.members) {
      signs.push_back(s.signs[k]);
      parameters.push_back(&lengths[k]);
    }
    const ceres::ResidualBlockId id = problem.AddResidualBlock(
        RatioPriorCost::Create(r.fractions, signs, r.weight), nullptr, parameters);
    prior_blocks.push_back({id, {"ratio", r.what, r.weight, 0.0}});
    residual_count += static_cast<int>(r.members.size());
  }
  for (const Setup::Symmetry& sym : s.symmetry) {
    const ceres::ResidualBlockId id = problem.AddResidualBlock(
        SymmetryCost::Create(s.signs[sym.right], s.signs[sym.left], sym.weight), nullptr,
        &lengths[sym.right], &lengths[sym.left]);
    prior_blocks.push_back({id, {"symmetry", sym.what, sym.weight, 0.0}});
    residual_count += 1;
  }
  for (const Setup::Stature& st : s.stature) {
    std::vector<int> cps;
    for (int j : st.joints) cps.push_back(s.control_point[j]);
    std::vector<double*> parameters;
    for (int k : st.chain) parameters.push_back(&lengths[k]);
    const ceres::ResidualBlockId id = problem.AddResidualBlock(
        StatureCost::Create(model, s.free, st.chain, cps, st.expected, st.weight), nullptr,
        parameters);
    prior_blocks.push_back({id, {"stature", st.what, st.weight, 0.0}});
    residual_count += 1;
  }

  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.max_num_iterations = options.max_iterations;
  solver_options.function_tolerance = options.function_tolerance;
  solver_options.parameter_tolerance = options.parameter_tolerance;
  solver_options.gradient_tolerance = options.gradient_tolerance;
  solver_options.num_threads = 1;
  solver_options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  const auto start = std::chrono::steady_clock::now();
  ceres::Solve(solver_options, &problem, &summary);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!summary.IsSolutionUsable()) {
    throw Error("calibrate: the link-length solve did not give a usable solution (" +
                summary.message + ")");
  }
  result.solver.iterations = static_cast<int>(summary.iterations.size()) - 1;
  result.solver.initial_cost = summary.initial_cost;
  result.solver.final_cost = summary.final_cost;
  result.solver.termination = ceres::TerminationTypeToString(summary.termination_type);
  result.solver.message = summary.message;
  result.solver.time_s = seconds;
  result.solver.residuals = residual_count;

  // Scalar parameter names in `blocks` order.
  std::vector<std::string> names;
  for (size_t b = 0; b < blocks.size(); ++b) {
    if (block_size[b] == 1) {
      names.push_back(block_name[b]);
    } else {
      for (int c = 0; c < 3; ++c) names.push_back(block_name[b] + "." + kAxis[c]);
    }
  }
  const int m = static_cast<int>(names.size());
  result.solver.parameters = m;

  // Null space of the Jacobian at the solution: the parameters it touches are unobservable.
  std::vector<bool> observable(m, true);
  {
    ceres::Problem::EvaluateOptions evaluate;
    evaluate.parameter_blocks = blocks;
    ceres::CRSMatrix crs;
    problem.Evaluate(evaluate, nullptr, nullptr, nullptr, &crs);
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(crs.num_rows, crs.num_cols);
    for (int r = 0; r < crs.num_rows; ++r) {
      for (int i = crs.rows[r]; i < crs.rows[r + 1]; ++i) jacobian(r, crs.cols[i]) = crs.values[i];
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
    const Eigen::VectorXd& sv = svd.singularValues();
    const double largest = sv.size() > 0 ? sv[0] : 0.0;
    Eigen::VectorXd null_weight = Eigen::VectorXd::Zero(m);
    for (int c = 0; c < m; ++c) {
      const double value = c < sv.size() ? sv[c] : 0.0;
      if (value <= options.rank_tolerance * largest) {
        null_weight += svd.matrixV().col(c).cwiseAbs2();
      }
    }
    for (int i = 0; i < m; ++i) {
      if (null_weight[i] > 1e-8) {
        observable[i] = false;
        result.unobservable.push_back(names[i]);
      }
    }
  }

  // Covariance (pseudo-inverse), scaled by the centroids' expected accuracy.
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(m, m);
  bool have_covariance = false;
  {
    ceres::Covariance::Options covariance_options;
    covariance_options.algorithm_type = ceres::DENSE_SVD;
    covariance_options.null_space_rank = -1;
    covariance_options.min_reciprocal_condition_number =
        options.rank_tolerance * options.rank_tolerance;
    covariance_options.num_threads = 1;
    ceres::Covariance cov(covariance_options);
    std::vector<std::pair<const double*, const double*>> pairs;
    for (size_t a = 0; a < blocks.size(); ++a) {
      for (size_t b = a; b < blocks.size(); ++b) pairs.emplace_back(blocks[a], blocks[b]);
    }
    if (cov.Compute(pairs, &problem)) {
      std::vector<const double*> const_blocks(blocks.begin(), blocks.end());
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(m, m);
      if (cov.GetCovarianceMatrix(const_blocks, full.data())) {
        covariance = full * (options.target_sigma * options.target_sigma);
        have_covariance = true;
      }
    }
  }

  result.lengths.resize(n);
  for (int k = 0; k < n; ++k) {
    FittedLength& fl = result.lengths[k];
    fl.ref = s.free[k];
    fl.name = names[k];
    fl.template_value = TemplateValue(model, s.free[k]);
    fl.fitted = lengths[k];
    fl.closed_form = closed_form[k];
    fl.observable = observable[k];
    if (observable[k] && have_covariance) fl.std_dev = std::sqrt(std::max(0.0, covariance(k, k)));
  }
  if (have_covariance) {
    for (int a = 0; a < m; ++a) {
      for (int b = a + 1; b < m; ++b) {
        if (!observable[a] || !observable[b]) continue;
        const double denom = std::sqrt(covariance(a, a) * covariance(b, b));
        if (!(denom > 0.0)) continue;
        const double rho = covariance(a, b) / denom;
        if (std::abs(rho) > options.correlation_threshold) {
          result.correlated.push_back({names[a], names[b], rho});
        }
      }
    }
  }

  for (auto& [id, info] : prior_blocks) {
    double cost = 0.0;
    problem.EvaluateResidualBlock(id, false, &cost, nullptr, nullptr);
    info.residual = std::sqrt(2.0 * cost);
    result.priors.push_back(info);
  }

  // Joints.
  const std::array<Vec3, kJointCount> neutral = NeutralJoints(model, s, lengths);
  Eigen::Matrix3d r_world;
  ceres::AngleAxisToRotationMatrix(rotation, ceres::ColumnMajorAdapter3x3(r_world.data()));
  const Vec3 t(translation[0], translation[1], translation[2]);
  double sum_sq = 0.0;
  int fitted = 0;
  result.joints.resize(kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    LinkLengthJointFit& fit = result.joints[j];
    fit.name = std::string(kJoints[j].name);
    fit.centroid = scan.centroid[j];
    fit.in_model = s.control_point[j] >= 0;
    fit.weight = fit.in_model ? s.weight[j] : 0.0;
    const int slot = OffsetSlotOfJoint(j);
    fit.offset_joint = slot >= 0;
    fit.target = fit.centroid;
    if (slot >= 0 && fit.weight > 0.0) {
      fit.target += Vec3(offsets[slot][0], offsets[slot][1], offsets[slot][2]);
    }
    if (!fit.in_model) continue;
    fit.fitted = r_world * neutral[j] + t;
    fit.residual = fit.fitted - fit.target;
    fit.error = fit.residual.norm();
    if (fit.weight > 0.0) {
      sum_sq += fit.error * fit.error;
      result.max = std::max(result.max, fit.error);
      ++fitted;
    }
  }
  result.rms = fitted > 0 ? std::sqrt(sum_sq / fitted) : 0.0;
  result.rotation_deg = Vec3(rotation[0], rotation[1], rotation[2]) * (180.0 / M_PI);
  result.translation = t;
  for (int k = 0; k < kOffsetJointCount; ++k) {
    result.offsets[k] = Vec3(offsets[k][0], offsets[k][1], offsets[k][2]);
  }

  result.calibrated = model;
  for (int k = 0; k < n; ++k) {
    DhDof& dof = result.calibrated.dofs[s.free[k].dof];
    (s.free[k].parameter == 'd' ? dof.d : dof.a) = lengths[k];
  }
  result.calibrated.Finalize();
  return result;
}

}  // namespace mannequin
