#include "calib/link_lengths.h"

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <memory>
#include <numbers>
#include <set>
#include <sstream>

#include "calib/link_length_costs.h"
#include "calib/rank_diagnosis.h"
#include "core/error.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {
namespace {

using namespace link_length_detail;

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

// Winter's ratios of stature H (SPEC 6.4) that joint centres can measure: the distance
// between two joints, or a joint's standing height (scan z with the model base on the floor).
// Not his shoulder width (0.259 H) and hip width (0.191 H): in his figure (Winter,
// "Biomechanics and Motor Control of Human Movement", fig. 4.1) they are breadths of the
// body's outline, skin to skin, not distances between joint centres (the hip joint centres
// are about half the hip breadth apart: 0.18 m on the MakeHuman body against 0.191 H =
// 0.33 m). As joint-centre priors they pulled the hips, whose lateral offset from the edge
// centroid is loosely known, 45 mm outward, and so lengthened the thighs by 10 mm.
struct WinterEntry {
  const char* what;
  double ratio;
  int joint_a;
  int joint_b;  // -1: standing height of joint_a
};
constexpr std::array<WinterEntry, 16> kWinterTable = {{
    {"right upper arm", 0.186, kRightShoulderJoint, kRightElbowJoint},
    {"left upper arm", 0.186, kLeftShoulderJoint, kLeftElbowJoint},
    {"right forearm", 0.146, kRightElbowJoint, kRightWristJoint},
    {"left forearm", 0.146, kLeftElbowJoint, kLeftWristJoint},
    {"right thigh", 0.245, kRightHipJoint, kRightKneeJoint},
    {"left thigh", 0.245, kLeftHipJoint, kLeftKneeJoint},
    {"right shank", 0.246, kRightKneeJoint, kRightAnkleJoint},
    {"left shank", 0.246, kLeftKneeJoint, kLeftAnkleJoint},
    {"right hip height", 0.530, kRightHipJoint, -1},
    {"left hip height", 0.530, kLeftHipJoint, -1},
    {"right knee height", 0.285, kRightKneeJoint, -1},
    {"left knee height", 0.285, kLeftKneeJoint, -1},
    {"right ankle height", 0.039, kRightAnkleJoint, -1},
    {"left ankle height", 0.039, kLeftAnkleJoint, -1},
    {"right shoulder height", 0.818, kRightShoulderJoint, -1},
    {"left shoulder height", 0.818, kLeftShoulderJoint, -1},
}};

// The joints a Winter entry measures: a and b, or a alone for a height.
std::vector<int> StatureJoints(const WinterEntry& entry) {
  if (entry.joint_b < 0) return {entry.joint_a};
  return {entry.joint_a, entry.joint_b};
}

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
  // Posture DOFs (file order) and, per joint, the indices into `posture` on its chain.
  std::vector<int> posture;
  std::vector<double> posture_weight;  // prior weight (m/rad) per posture DOF
  std::array<std::vector<int>, kJointCount> posture_chain;
  // The offset priors' means in the mannequin's axes (options' offset_prior_in_body through
  // body_from_mannequin), kOffsetJoints order: the offsets' start and the closed form's centre.
  std::array<Vec3, kOffsetJointCount> offset_mean_in_mannequin{};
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

// DOFs from the base to `dof` (inclusive).
std::set<int> AncestorsOf(const DhModel& model, int dof) {
  std::set<int> out;
  for (int i = dof; i >= 0; i = model.dofs[i].parent) out.insert(i);
  return out;
}

// The posture DOFs: revolute DOFs on some fitted joint's chain but not on every one (those
// move all joints rigidly, which the global transform does).
void FindPostureDofs(const DhModel& model, Setup& s) {
  std::set<int> any, every;
  bool first = true;
  for (int j = 0; j < kJointCount; ++j) {
    if (s.control_point[j] < 0 || s.weight[j] <= 0.0) continue;
    const std::set<int> chain = AncestorsOf(model, model.control_points[s.control_point[j]].dof);
    any.insert(chain.begin(), chain.end());
    if (first) {
      every = chain;
    } else {
      std::set<int> both;
      std::set_intersection(every.begin(), every.end(), chain.begin(), chain.end(),
                            std::inserter(both, both.begin()));
      every = both;
    }
    first = false;
  }
  for (int i = 0; i < model.DofCount(); ++i) {
    if (model.dofs[i].type == DofType::kRevolute && any.count(i) && !every.count(i)) {
      s.posture.push_back(i);
    }
  }
  for (int j = 0; j < kJointCount; ++j) {
    if (s.control_point[j] < 0) continue;
    const std::set<int> chain = AncestorsOf(model, model.control_points[s.control_point[j]].dof);
    for (size_t k = 0; k < s.posture.size(); ++k) {
      if (chain.count(s.posture[k])) s.posture_chain[j].push_back(static_cast<int>(k));
    }
  }
}

// Depth of a DOF in the tree (the base's children are 1).
int DepthOf(const DhModel& model, int dof) {
  int depth = 0;
  for (int i = dof; i >= 0; i = model.dofs[i].parent) ++depth;
  return depth;
}

// Prior weight of each posture DOF: joint or segment (LinkLengthOptions). The nearest fitted
// joint on the DOF's chain is the one whose control point hangs from the deepest ancestor (or
// the DOF itself); the distance of its neutral position from the DOF's axis is how far a
// point fixed in the DOF's frame there moves per radian (a small turn, measured).
void WeighPostureDofs(const DhModel& model, const LinkLengthOptions& options, Setup& s) {
  const std::vector<double> zero(model.DofCount(), 0.0);
  const std::vector<RigidTransform<double>> neutral = DofFrames(model, zero);
  constexpr double kTurn = 1e-4;  // rad
  for (const int dof : s.posture) {
    const std::set<int> chain = AncestorsOf(model, dof);
    int nearest = -1, depth = -1;
    for (int j = 0; j < kJointCount; ++j) {
      if (s.control_point[j] < 0 || s.weight[j] <= 0.0) continue;
      const int at = model.control_points[s.control_point[j]].dof;
      if (chain.count(at) && DepthOf(model, at) > depth) {
        nearest = j;
        depth = DepthOf(model, at);
      }
    }
    bool about_joint = false;
    if (nearest >= 0) {
      const DhControlPoint& cp = model.control_points[s.control_point[nearest]];
      const Vec3 p = neutral[cp.dof] * cp.offset_in_dof;
      const Vec3 local = neutral[dof].rotation.transpose() * (p - neutral[dof].translation);
      std::vector<double> q = zero;
      q[dof] = kTurn;
      const Vec3 moved = DofFrames(model, q)[dof] * local;
      about_joint = (moved - p).norm() / kTurn < options.joint_axis_tolerance;
    }
    s.posture_weight.push_back(about_joint ? options.posture_prior_weight
                                           : options.segment_posture_prior_weight);
  }
}

// Every present target of the fitted joints is finite.
void CheckTargets(const CalibrationTargets& targets) {
  if (targets.frames.empty()) throw Error("calibrate: no target frame");
  for (const CalibrationFrame& frame : targets.frames) {
    for (int j = 0; j < kJointCount; ++j) {
      if (frame.present[j] && !frame.joints[j].allFinite()) {
        throw Error(ErrorLocation{"", 0, std::string(kJoints[j].name)},
                    targets.edge_centroids ? std::string("the edge centroid is not finite")
                                           : "the target is not finite in frame " +
                                                 std::to_string(frame.source_frame));
      }
    }
  }
}

// The free lengths, checked against the model, and the signs of their template values.
void FindFreeLengths(const DhModel& model, const DhCalibrationSettings& settings, Setup& s) {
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
}

// Each joint's control point in the model (the last of its name), the free lengths on its
// chain and its weight; at least three joints must be both fitted and in the model.
void FindFittedJoints(const DhModel& model, const LinkLengthOptions& options, Setup& s) {
  int joints = 0;
  for (int j = 0; j < kJointCount; ++j) {
    s.control_point[j] = -1;
    for (int c = 0; c < static_cast<int>(model.control_points.size()); ++c) {
      if (model.control_points[c].name == kJoints[j].name) s.control_point[j] = c;
    }
    if (s.control_point[j] < 0) continue;
    s.chain[j] = ChainLengths(model, s.free, model.control_points[s.control_point[j]].dof);
    s.weight[j] = options.joint_weight[j];
    if (s.weight[j] > 0.0) ++joints;
  }
  if (joints < 3) {
    throw Error(
        "calibrate: fewer than three joints are both fitted and control points of the model");
  }
}

// The model's ratio priors, else the default split of the free spine lengths (when the
// option gives one ratio per such length).
std::vector<DhRatioPrior> RatioPriorsOf(const DhModel& model, const DhCalibrationSettings& settings,
                                        const LinkLengthOptions& options, const Setup& s) {
  std::vector<DhRatioPrior> ratios = settings.ratio_priors;
  if (!ratios.empty() || options.default_spine_ratios.empty()) return ratios;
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
  return ratios;
}

// One ratio prior, checked, as fractions of the free lengths it names.
Setup::Ratio MakeRatio(const DhModel& model, const DhRatioPrior& prior, const Setup& s) {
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
  for (size_t k = 0; k < prior.ratios.size(); ++k) r.what += (k ? ":" : "") + Num(prior.ratios[k]);
  r.weight = prior.weight;
  return r;
}

void AddRatioPriors(const DhModel& model, const DhCalibrationSettings& settings,
                    const LinkLengthOptions& options, Setup& s) {
  for (const DhRatioPrior& prior : RatioPriorsOf(model, settings, options, s)) {
    Setup::Ratio r = MakeRatio(model, prior, s);
    if (r.weight > 0.0) s.ratios.push_back(std::move(r));
  }
}

// |right| = |left| for the d and a of every symmetric pair whose lengths are both free.
void AddSymmetryPriors(const DhModel& model, const DhCalibrationSettings& settings, Setup& s) {
  if (!(settings.symmetry_weight >= 0.0) || !std::isfinite(settings.symmetry_weight)) {
    throw Error("calibrate: the symmetry weight must be finite and >= 0");
  }
  if (settings.symmetry_weight <= 0.0) return;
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

// The free lengths a Winter entry depends on; empty when it cannot be used. On a scan, a
// ratio through a hip (thigh, hip height) would decide the hip's offset from its edge
// centroid (where the joint lies inside the section), which the offset prior describes and
// Winter's table does not: it moved MakeHuman's hips 5-8 mm up and lengthened its thighs by
// as much. Such ratios are left out for scans.
std::vector<int> StatureChain(const WinterEntry& entry, const CalibrationTargets& targets,
                              const Setup& s) {
  std::vector<int> chain;
  for (int j : StatureJoints(entry)) {
    if (targets.edge_centroids && OffsetSlotOfJoint(j) >= 0) return {};
    if (s.control_point[j] < 0) return {};
    chain = UnionOf(chain, s.chain[j]);
  }
  return chain;
}

// Winter's ratios of the given stature that the fitted joints can measure.
void AddStaturePriors(const DhCalibrationSettings& settings, const CalibrationTargets& targets,
                      Setup& s) {
  if (!settings.stature) return;
  const double h = *settings.stature;
  if (!(h > 0.5 && h < 3.0)) throw Error("calibrate: stature must be in (0.5, 3) m");
  if (!(settings.stature_weight >= 0.0) || !std::isfinite(settings.stature_weight)) {
    throw Error("calibrate: the stature weight must be finite and >= 0");
  }
  if (settings.stature_weight == 0.0) return;
  for (const WinterEntry& entry : kWinterTable) {
    const std::vector<int> chain = StatureChain(entry, targets, s);
    if (chain.empty()) continue;
    s.stature.push_back({StatureJoints(entry), chain, entry.ratio * h, settings.stature_weight,
                         std::string(entry.what) + " = " + Num(entry.ratio) + " H"});
  }
}

// Everything both solvers need, checked once: free lengths, fitted joints, posture DOFs,
// then the priors on the lengths.
Setup MakeSetup(const DhModel& model, const DhCalibrationSettings& settings,
                const CalibrationTargets& targets, const LinkLengthOptions& options) {
  options.Check();
  CheckTargets(targets);
  if (!model.finalized()) throw Error("calibrate: the DH model is not finalized");
  Setup s;
  for (int k = 0; k < kOffsetJointCount; ++k) {
    s.offset_mean_in_mannequin[k] =
        options.body_from_mannequin.transpose() * options.offset_prior_in_body[k].mean;
  }
  FindFreeLengths(model, settings, s);
  FindFittedJoints(model, options, s);
  if (options.fit_posture) {
    FindPostureDofs(model, s);
    WeighPostureDofs(model, options, s);
  }
  AddRatioPriors(model, settings, options, s);
  AddSymmetryPriors(model, settings, s);
  AddStaturePriors(settings, targets, s);
  return s;
}

// Joint positions (scan axes, model base at the origin) for lengths L and the model's q.
std::array<Vec3, kJointCount> PosedJoints(const DhModel& model, const Setup& s,
                                          const std::vector<double>& lengths,
                                          const std::vector<double>& q) {
  std::vector<int> all(s.free.size());
  std::vector<const double*> values(all.size());
  for (size_t k = 0; k < all.size(); ++k) {
    all[k] = static_cast<int>(k);
    values[k] = &lengths[k];
  }
  std::vector<int> dofs(model.DofCount());
  std::vector<const double*> angles(dofs.size());
  for (size_t i = 0; i < dofs.size(); ++i) {
    dofs[i] = static_cast<int>(i);
    angles[i] = &q[i];
  }
  std::vector<int> cps;
  for (int j = 0; j < kJointCount; ++j) cps.push_back(std::max(s.control_point[j], 0));
  std::vector<Vec3> points;
  PointsInScan<double>(model, s.free, all, values.data(), dofs, angles.data(), cps, points);
  std::array<Vec3, kJointCount> out{};
  for (int j = 0; j < kJointCount; ++j) out[j] = points[j];
  return out;
}

// The same in the neutral posture.
std::array<Vec3, kJointCount> NeutralJoints(const DhModel& model, const Setup& s,
                                            const std::vector<double>& lengths) {
  return PosedJoints(model, s, lengths, std::vector<double>(model.DofCount(), 0.0));
}

// Neutral FK is affine in the lengths: p(L) = p(0) + A L, column k of A = p(e_k) - p(0).
// Also the template's neutral joints (for the directions of the stature distances).
struct NeutralAffine {
  std::array<Vec3, kJointCount> p0;
  std::vector<std::array<Vec3, kJointCount>> columns;  // one per free length
  std::array<Vec3, kJointCount> p_template;
};

NeutralAffine LinearizeNeutralJoints(const DhModel& model, const Setup& s) {
  const int n = static_cast<int>(s.free.size());
  std::vector<double> zero(n, 0.0), template_values(n);
  for (int k = 0; k < n; ++k) template_values[k] = TemplateValue(model, s.free[k]);
  NeutralAffine out;
  out.p0 = NeutralJoints(model, s, zero);
  out.columns.resize(n);
  for (int k = 0; k < n; ++k) {
    std::vector<double> unit(n, 0.0);
    unit[k] = 1.0;
    out.columns[k] = NeutralJoints(model, s, unit);
    for (int j = 0; j < kJointCount; ++j) out.columns[k][j] -= out.p0[j];
  }
  out.p_template = NeutralJoints(model, s, template_values);
  return out;
}

// Directions of the lengths (orthonormal columns, n x k) that a neutral posture does not
// observe: null vectors of the neutral joints' Jacobian in the lengths and the global
// transform (translation; rotation about the template's neutral joints; each when fitted),
// stacked with the
// ratio and symmetry ties' rows, restricted to the lengths. FK is affine in the lengths at
// q = 0, so the Jacobian is exact and its null directions exactly null.
Eigen::MatrixXd NeutralNullSpace(const DhModel& model, const Setup& s,
                                 const LinkLengthOptions& options) {
  const NeutralAffine fk = LinearizeNeutralJoints(model, s);
  const int n = static_cast<int>(s.free.size());
  std::vector<Eigen::RowVectorXd> rows;
  for (int j = 0; j < kJointCount; ++j) {
    if (s.control_point[j] < 0 || s.weight[j] <= 0.0) continue;
    for (int c = 0; c < 3; ++c) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n + 6);
      for (int k = 0; k < n; ++k) row[k] = fk.columns[k][j][c];
      if (options.fit_translation) row[n + c] = 1.0;
      // d(omega x p)_c / d omega = -[p]x, row c.
      const Eigen::Matrix3d cross =
          -(Eigen::Matrix3d() << 0, -fk.p_template[j].z(), fk.p_template[j].y(),
            fk.p_template[j].z(), 0, -fk.p_template[j].x(), -fk.p_template[j].y(),
            fk.p_template[j].x(), 0)
               .finished();
      if (options.fit_rotation) row.segment<3>(n + 3) = cross.row(c);
      rows.push_back(row);
    }
  }
  for (const Setup::Ratio& r : s.ratios) {
    for (size_t i = 0; i < r.members.size(); ++i) {
      Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n + 6);
      for (size_t k = 0; k < r.members.size(); ++k) {
        row[r.members[k]] -= r.fractions[i] * s.signs[r.members[k]];
      }
      row[r.members[i]] += s.signs[r.members[i]];
      rows.push_back(row);
    }
  }
  for (const Setup::Symmetry& sym : s.symmetry) {
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(n + 6);
    row[sym.right] += s.signs[sym.right];
    row[sym.left] -= s.signs[sym.left];
    rows.push_back(row);
  }
  Eigen::MatrixXd m(rows.size(), n + 6);
  for (size_t i = 0; i < rows.size(); ++i) m.row(i) = rows[i];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double floor = options.rank_tolerance * (sigma.size() > 0 ? sigma[0] : 0.0);
  std::vector<Eigen::VectorXd> null_lengths;
  for (int c = 0; c < n + 6; ++c) {
    if (c < sigma.size() && sigma[c] > floor) continue;
    null_lengths.push_back(svd.matrixV().col(c).head(n));
  }
  if (null_lengths.empty()) return Eigen::MatrixXd(n, 0);
  Eigen::MatrixXd stacked(n, null_lengths.size());
  for (size_t c = 0; c < null_lengths.size(); ++c) stacked.col(c) = null_lengths[c];
  // An orthonormal basis of their span (a null vector may be mostly global transform).
  const Eigen::JacobiSVD<Eigen::MatrixXd> span(stacked, Eigen::ComputeThinU);
  int rank = 0;
  for (int c = 0; c < span.singularValues().size(); ++c) {
    if (span.singularValues()[c] > 1e-6) ++rank;
  }
  return span.matrixU().leftCols(rank);
}

// The rows of the closed form's least-squares system M x = y. Unknowns: the n lengths, then
// the offsets (3 each) of the fitted offset joints.
struct LinearRows {
  int lengths = 0;
  int unknowns = 0;
  std::array<int, kJointCount> offset_column{};  // first column of joint j's offset, or -1
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<double> rhs;

  Eigen::RowVectorXd Zero() const { return Eigen::RowVectorXd::Zero(unknowns); }
  void Add(Eigen::RowVectorXd row, double value) {
    rows.push_back(std::move(row));
    rhs.push_back(value);
  }
};

LinearRows LayOutUnknowns(const Setup& s) {
  LinearRows sys;
  sys.lengths = static_cast<int>(s.free.size());
  sys.unknowns = sys.lengths;
  for (int j = 0; j < kJointCount; ++j) {
    sys.offset_column[j] = -1;
    if (s.control_point[j] < 0 || s.weight[j] <= 0.0 || OffsetSlotOfJoint(j) < 0) continue;
    sys.offset_column[j] = sys.unknowns;
    sys.unknowns += 3;
  }
  return sys;
}

// w (p0 + A L - (c + o)) = 0 per fitted joint, and (B o - mean) target_sigma / sigma = 0 per
// offset (B = body_from_mannequin: the prior is in body axes).
void AddJointRows(const Setup& s, const NeutralAffine& fk, const JointTargets& centroid,
                  const LinkLengthOptions& options, LinearRows& sys) {
  for (int j = 0; j < kJointCount; ++j) {
    if (s.control_point[j] < 0 || s.weight[j] <= 0.0) continue;
    const int offset = sys.offset_column[j];
    for (int c = 0; c < 3; ++c) {
      Eigen::RowVectorXd row = sys.Zero();
      for (int k = 0; k < sys.lengths; ++k) row[k] = s.weight[j] * fk.columns[k][j][c];
      if (offset >= 0) row[offset + c] = -s.weight[j];
      sys.Add(row, s.weight[j] * (centroid[j][c] - fk.p0[j][c]));
    }
    if (offset < 0) continue;
    const OffsetPrior& prior = options.offset_prior_in_body[OffsetSlotOfJoint(j)];
    for (int c = 0; c < 3; ++c) {
      Eigen::RowVectorXd row = sys.Zero();
      const double scale = options.target_sigma / prior.sigma[c];
      row.segment<3>(offset) = scale * options.body_from_mannequin.row(c);
      sys.Add(row, scale * prior.mean[c]);
    }
  }
}

// The ratio and symmetry priors, linear in the signed lengths.
void AddRatioAndSymmetryRows(const Setup& s, LinearRows& sys) {
  for (const Setup::Ratio& r : s.ratios) {
    for (size_t i = 0; i < r.members.size(); ++i) {
      Eigen::RowVectorXd row = sys.Zero();
      for (size_t k = 0; k < r.members.size(); ++k) {
        row[r.members[k]] -= r.weight * r.fractions[i] * s.signs[r.members[k]];
      }
      row[r.members[i]] += r.weight * s.signs[r.members[i]];
      sys.Add(row, 0.0);
    }
  }
  for (const Setup::Symmetry& sym : s.symmetry) {
    Eigen::RowVectorXd row = sys.Zero();
    row[sym.right] += sym.weight * s.signs[sym.right];
    row[sym.left] -= sym.weight * s.signs[sym.left];
    sys.Add(row, 0.0);
  }
}

// The stature priors. Neutral directions do not change with the lengths:
// |p_a - p_b| = u^T (p_a - p_b), u the template's direction.
void AddStatureRows(const Setup& s, const NeutralAffine& fk, LinearRows& sys) {
  for (const Setup::Stature& st : s.stature) {
    Eigen::RowVectorXd row = sys.Zero();
    const int a = st.joints[0];
    if (st.joints.size() == 1) {
      for (int k = 0; k < sys.lengths; ++k) row[k] = st.weight * fk.columns[k][a].z();
      sys.Add(row, st.weight * (st.expected - fk.p0[a].z()));
      continue;
    }
    const int b = st.joints[1];
    const Vec3 span = fk.p_template[a] - fk.p_template[b];
    if (span.norm() < 1e-9) continue;
    const Vec3 u = span.normalized();
    for (int k = 0; k < sys.lengths; ++k) {
      row[k] = st.weight * u.dot(fk.columns[k][a] - fk.columns[k][b]);
    }
    sys.Add(row, st.weight * (st.expected - u.dot(fk.p0[a] - fk.p0[b])));
  }
}

// Minimum-norm change from the template (lengths at their template values, offsets at their
// prior means): undecided directions keep the template's value. Returns the lengths.
std::vector<double> SolveFromTemplate(const DhModel& model, const Setup& s, const LinearRows& sys,
                                      const LinkLengthOptions& options) {
  Eigen::MatrixXd m(sys.rows.size(), sys.unknowns);
  Eigen::VectorXd y(sys.rows.size());
  for (size_t i = 0; i < sys.rows.size(); ++i) {
    m.row(i) = sys.rows[i];
    y[i] = sys.rhs[i];
  }
  Eigen::VectorXd l0 = Eigen::VectorXd::Zero(sys.unknowns);
  for (int k = 0; k < sys.lengths; ++k) l0[k] = TemplateValue(model, s.free[k]);
  for (int j = 0; j < kJointCount; ++j) {
    if (sys.offset_column[j] >= 0) {
      l0.segment<3>(sys.offset_column[j]) = s.offset_mean_in_mannequin[OffsetSlotOfJoint(j)];
    }
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod(m);
  cod.setThreshold(options.rank_tolerance);
  const Eigen::VectorXd delta = cod.solve(y - m * l0);
  std::vector<double> out(sys.lengths);
  for (int k = 0; k < sys.lengths; ++k) out[k] = l0[k] + delta[k];
  return out;
}

// The lengths of a neutral scan in closed form: the joint, offset and length priors as one
// linear least-squares system.
std::vector<double> ClosedForm(const DhModel& model, const Setup& s, const JointTargets& centroid,
                               const LinkLengthOptions& options) {
  const NeutralAffine fk = LinearizeNeutralJoints(model, s);
  LinearRows sys = LayOutUnknowns(s);
  AddJointRows(s, fk, centroid, options, sys);
  AddRatioAndSymmetryRows(s, sys);
  AddStatureRows(s, fk, sys);
  return SolveFromTemplate(model, s, sys, options);
}

const char* kAxis[3] = {"x", "y", "z"};

// ---- The problem: unknowns, start, residuals ------------------------------------------------

// The unknowns, laid out once so that Ceres can hold pointers into them.
struct Parameters {
  std::vector<double> lengths;                               // s.free order
  std::vector<std::array<double, 3>> rotation, translation;  // per frame (angle-axis, m)
  std::vector<std::vector<double>> q;                        // per frame, s.posture order
  std::array<std::array<double, 3>, kOffsetJointCount> offsets{};
};

// A named parameter block, for the diagnosis and the report.
struct NamedBlock {
  double* data;
  int size;
  std::string name;
  double prior = 0.0;  // weight of a prior row w * x on this (size-1) block alone
};

struct CalibrationProblem {
  std::unique_ptr<ceres::Problem> problem = std::make_unique<ceres::Problem>();
  std::vector<NamedBlock> shared;                  // lengths, offsets; one frame: its R and t
  std::vector<std::vector<NamedBlock>> per_frame;  // posture; several frames: R and t too
  std::vector<std::pair<ceres::ResidualBlockId, LinkLengthPriorInfo>> priors;  // id null: done
  ceres::ResidualBlockId unobserved_prior = nullptr;  // AddUnobservedLengthPrior's block
  int residuals = 0;
};

// The target of joint j at frame f as the start sees it (centroid + the offset prior mean).
Vec3 StartTarget(const Setup& s, const CalibrationTargets& targets, int f, int j) {
  Vec3 target = targets.frames[f].joints[j];
  if (targets.edge_centroids && OffsetSlotOfJoint(j) >= 0) {
    target += s.offset_mean_in_mannequin[OffsetSlotOfJoint(j)];
  }
  return target;
}

// Similarity (Umeyama) from the neutral model joints to frame f's targets over the core
// joints (all fitted joints when fewer than three core ones are present).
Eigen::Matrix4d SimilarityStart(const Setup& s, const std::array<Vec3, kJointCount>& neutral,
                                const CalibrationTargets& targets, int f) {
  auto usable = [&](int j) {
    return s.control_point[j] >= 0 && s.weight[j] > 0.0 && targets.frames[f].present[j];
  };
  std::vector<int> joints;
  for (int j : kCoreJoints) {
    if (usable(j)) joints.push_back(j);
  }
  if (joints.size() < 3) {
    joints.clear();
    for (int j = 0; j < kJointCount; ++j) {
      if (usable(j)) joints.push_back(j);
    }
  }
  if (joints.size() < 3) return Eigen::Matrix4d::Identity();
  Eigen::Matrix3Xd from(3, joints.size()), to(3, joints.size());
  for (size_t i = 0; i < joints.size(); ++i) {
    from.col(i) = neutral[joints[i]];
    to.col(i) = StartTarget(s, targets, f, joints[i]);
  }
  return Eigen::umeyama(from, to, true);
}

// Frame f's posture DOFs from options.start_postures[f] (within their limits), its global
// transform the rigid (Kabsch) fit of that posture's joints to the frame's targets.
void StartFromPosture(const DhModel& model, const Setup& s, const CalibrationTargets& targets,
                      int f, const LinkLengthOptions& options, Parameters& p) {
  if (options.start_postures.size() != targets.frames.size()) {
    throw Error(ErrorLocation{"", 0, "start_postures"},
                std::to_string(options.start_postures.size()) + " postures for " +
                    std::to_string(targets.frames.size()) + " frames");
  }
  const std::vector<double>& given = options.start_postures[f];
  if (given.size() != static_cast<size_t>(model.DofCount())) {
    throw Error(ErrorLocation{"", 0, "start_postures"},
                "frame " + std::to_string(f) + " has " + std::to_string(given.size()) +
                    " values, the model " + std::to_string(model.DofCount()) + " DOFs");
  }
  std::vector<double> q(model.DofCount(), 0.0);
  for (size_t k = 0; k < s.posture.size(); ++k) {
    const DhDof& dof = model.dofs[s.posture[k]];
    double angle = given[s.posture[k]];
    if (!std::isfinite(angle)) angle = 0.0;
    if (dof.limits && dof.limits->lower <= 0.0 && dof.limits->upper >= 0.0) {
      angle = std::clamp(angle, dof.limits->lower, dof.limits->upper);
    }
    p.q[f][k] = q[s.posture[k]] = angle;
  }
  const std::array<Vec3, kJointCount> posed = PosedJoints(model, s, p.lengths, q);
  std::vector<int> joints;
  for (int j = 0; j < kJointCount; ++j) {
    if (s.control_point[j] >= 0 && s.weight[j] > 0.0 && targets.frames[f].present[j]) {
      joints.push_back(j);
    }
  }
  Eigen::Matrix4d rigid = Eigen::Matrix4d::Identity();
  if (joints.size() >= 3) {
    Eigen::Matrix3Xd from(3, joints.size()), to(3, joints.size());
    for (size_t i = 0; i < joints.size(); ++i) {
      from.col(i) = posed[joints[i]];
      to.col(i) = StartTarget(s, targets, f, joints[i]);
    }
    rigid = Eigen::umeyama(from, to, false);
  }
  Eigen::Matrix3d rotation = rigid.block<3, 3>(0, 0);
  if (!options.fit_rotation) rotation.setIdentity();
  ceres::RotationMatrixToAngleAxis(
      ceres::ColumnMajorAdapter3x3(static_cast<const double*>(rotation.data())),
      p.rotation[f].data());
  if (options.fit_translation) {
    const Vec3 t = rigid.block<3, 1>(0, 3);
    for (int c = 0; c < 3; ++c) p.translation[f][c] = t[c];
  }
}

// Start: lengths from the closed form (a neutral fit) or the template scaled to the subject;
// each frame's global transform from the similarity; neutral posture; offsets at their means.
Parameters StartParameters(const DhModel& model, const Setup& s, const CalibrationTargets& targets,
                           const LinkLengthOptions& options) {
  const int frames = static_cast<int>(targets.frames.size());
  const int n = static_cast<int>(s.free.size());
  Parameters p;
  p.rotation.assign(frames, {0.0, 0.0, 0.0});
  p.translation.assign(frames, {0.0, 0.0, 0.0});
  p.q.assign(frames, std::vector<double>(s.posture.size(), 0.0));
  for (int k = 0; k < kOffsetJointCount; ++k) {
    for (int c = 0; c < 3; ++c) p.offsets[k][c] = s.offset_mean_in_mannequin[k][c];
  }
  p.lengths.resize(n);
  for (int k = 0; k < n; ++k) p.lengths[k] = TemplateValue(model, s.free[k]);
  if (!options.start_lengths.empty()) {
    if (options.start_lengths.size() != p.lengths.size()) {
      throw Error(ErrorLocation{"", 0, "start_lengths"},
                  std::to_string(options.start_lengths.size()) + " values for " +
                      std::to_string(p.lengths.size()) + " free lengths");
    }
    p.lengths = options.start_lengths;
  } else if (targets.edge_centroids && s.posture.empty()) {
    // Neutral: the closed form is the answer but for the scan's small departures from it.
    p.lengths = ClosedForm(model, s, targets.frames[0].joints, options);
  } else {
    // The closed form reads a bent limb as a short one and takes the scan's origin for the
    // model's base: start from the template at the subject's size instead.
    const Eigen::Matrix4d similarity =
        SimilarityStart(s, NeutralJoints(model, s, p.lengths), targets, 0);
    const double scale = std::clamp(similarity.block<3, 1>(0, 0).norm(), 0.5, 2.0);
    for (double& length : p.lengths) length *= scale;
  }
  const std::array<Vec3, kJointCount> neutral = NeutralJoints(model, s, p.lengths);
  for (int f = 0; f < frames; ++f) {
    if (!options.start_postures.empty()) {
      StartFromPosture(model, s, targets, f, options, p);
      continue;
    }
    const Eigen::Matrix4d similarity = SimilarityStart(s, neutral, targets, f);
    const double scale = similarity.block<3, 1>(0, 0).norm();
    Eigen::Matrix3d rotation = similarity.block<3, 3>(0, 0) / scale;
    if (!options.fit_rotation) rotation.setIdentity();
    ceres::RotationMatrixToAngleAxis(
        ceres::ColumnMajorAdapter3x3(static_cast<const double*>(rotation.data())),
        p.rotation[f].data());
    if (options.fit_translation) {
      // The translation that matches the core joints' mean under the (unscaled) rotation.
      Vec3 from = Vec3::Zero(), to = Vec3::Zero();
      int count = 0;
      for (int j = 0; j < kJointCount; ++j) {
        if (s.control_point[j] < 0 || s.weight[j] <= 0.0 || !targets.frames[f].present[j]) continue;
        from += neutral[j];
        to += StartTarget(s, targets, f, j);
        ++count;
      }
      const Vec3 t = (to - rotation * from) / std::max(count, 1);
      for (int c = 0; c < 3; ++c) p.translation[f][c] = t[c];
    }
  }
  return p;
}

// The global transform and posture blocks of every frame.
void AddFrameBlocks(const DhModel& model, const Setup& s, const LinkLengthOptions& options,
                    Parameters& p, CalibrationProblem& built) {
  const int frames = static_cast<int>(p.q.size());
  ceres::Problem& problem = *built.problem;
  built.per_frame.assign(frames, {});
  for (int f = 0; f < frames; ++f) {
    const std::string prefix = frames == 1 ? "" : "frame " + std::to_string(f) + " ";
    std::vector<NamedBlock>& globals = frames == 1 ? built.shared : built.per_frame[f];
    problem.AddParameterBlock(p.rotation[f].data(), 3);
    problem.AddParameterBlock(p.translation[f].data(), 3);
    if (options.fit_rotation) {
      globals.push_back({p.rotation[f].data(), 3, prefix + "rotation"});
    } else {
      problem.SetParameterBlockConstant(p.rotation[f].data());
    }
    if (options.fit_translation) {
      globals.push_back({p.translation[f].data(), 3, prefix + "translation"});
    } else {
      problem.SetParameterBlockConstant(p.translation[f].data());
    }
    for (size_t k = 0; k < s.posture.size(); ++k) {
      double* q = &p.q[f][k];
      const DhDof& dof = model.dofs[s.posture[k]];
      problem.AddResidualBlock(PosturePriorCost::Create(s.posture_weight[k]), nullptr, q);
      ++built.residuals;
      if (dof.limits && dof.limits->lower <= 0.0 && dof.limits->upper >= 0.0) {
        problem.SetParameterLowerBound(q, 0, dof.limits->lower);
        problem.SetParameterUpperBound(q, 0, dof.limits->upper);
      }
      built.per_frame[f].push_back({q, 1, prefix + dof.name, s.posture_weight[k]});
    }
  }
}

// One joint residual per fitted joint and frame (and the offset priors of a scan).
void AddJointResiduals(const DhModel& model, const Setup& s, const CalibrationTargets& targets,
                       const LinkLengthOptions& options, Parameters& p, CalibrationProblem& built) {
  ceres::Problem& problem = *built.problem;
  std::array<bool, kOffsetJointCount> offset_used{};
  for (size_t f = 0; f < targets.frames.size(); ++f) {
    for (int j = 0; j < kJointCount; ++j) {
      if (s.control_point[j] < 0 || s.weight[j] <= 0.0 || !targets.frames[f].present[j]) continue;
      const int slot = targets.edge_centroids ? OffsetSlotOfJoint(j) : -1;
      std::vector<double*> parameters = {p.rotation[f].data(), p.translation[f].data()};
      for (int k : s.chain[j]) parameters.push_back(&p.lengths[k]);
      std::vector<int> posture;
      for (int k : s.posture_chain[j]) {
        parameters.push_back(&p.q[f][k]);
        posture.push_back(s.posture[k]);
      }
      if (slot >= 0) {
        parameters.push_back(p.offsets[slot].data());
        if (!offset_used[slot]) {
          offset_used[slot] = true;
          built.shared.push_back(
              {p.offsets[slot].data(), 3, "offset." + std::string(kJoints[j].name)});
          const ceres::ResidualBlockId id = problem.AddResidualBlock(
              OffsetPriorCost::Create(options.offset_prior_in_body[slot], options.target_sigma,
                                      options.body_from_mannequin),
              nullptr, p.offsets[slot].data());
          built.priors.push_back({id, {"offset", std::string(kJoints[j].name), 1.0, 0.0}});
          built.residuals += 3;
        }
      }
      problem.AddResidualBlock(
          JointCost::Create(model, s.free, s.chain[j], std::move(posture), s.control_point[j],
                            targets.frames[f].joints[j], s.weight[j], slot >= 0),
          MakeRobustLoss(options.loss), parameters);
      built.residuals += 3;
    }
  }
}

// sqrt(frames) for joint centres with postures, else 1: the factor of the priors that decide
// how a collinear chain's observed sum is split (ratio, unobserved). Such a split is seen
// only through the bends of each frame's posture, whose priors trade with it frame by frame;
// a prior that did not grow with the frames lost to them (CMU, 60 frames: the spine split
// 0.15:0.15:0.07:0.36 of the ratio prior's 0.15:0.15:0.15:0.55, and the body driven by the
// history bent at other levels than the subject's).
double PerFramePriorScale(const Setup& s, const CalibrationTargets& targets) {
  if (targets.edge_centroids || s.posture.empty()) return 1.0;
  return std::sqrt(static_cast<double>(targets.frames.size()));
}

// Ratio, symmetry and stature priors on the lengths.
void AddLengthPriors(const DhModel& model, const Setup& s, const CalibrationTargets& targets,
                     Parameters& p, CalibrationProblem& built) {
  ceres::Problem& problem = *built.problem;
  std::vector<double>& lengths = p.lengths;
  for (Setup::Ratio r : s.ratios) {
    r.weight *= PerFramePriorScale(s, targets);
    std::vector<double> signs;
    std::vector<double*> parameters;
    for (int k : r.members) {
      signs.push_back(s.signs[k]);
      parameters.push_back(&lengths[k]);
    }
    const ceres::ResidualBlockId id = problem.AddResidualBlock(
        RatioPriorCost::Create(r.fractions, signs, r.weight), nullptr, parameters);
    built.priors.push_back({id, {"ratio", r.what, r.weight, 0.0}});
    built.residuals += static_cast<int>(r.members.size());
  }
  for (const Setup::Symmetry& sym : s.symmetry) {
    const ceres::ResidualBlockId id = problem.AddResidualBlock(
        SymmetryCost::Create(s.signs[sym.right], s.signs[sym.left], sym.weight), nullptr,
        &lengths[sym.right], &lengths[sym.left]);
    built.priors.push_back({id, {"symmetry", sym.what, sym.weight, 0.0}});
    built.residuals += 1;
  }
  for (const Setup::Stature& st : s.stature) {
    std::vector<int> cps;
    for (int j : st.joints) cps.push_back(s.control_point[j]);
    std::vector<double*> parameters;
    for (int k : st.chain) parameters.push_back(&lengths[k]);
    const ceres::ResidualBlockId id = problem.AddResidualBlock(
        StatureCost::Create(model, s.free, st.chain, cps, st.expected, st.weight), nullptr,
        parameters);
    built.priors.push_back({id, {"stature", st.what, st.weight, 0.0}});
    built.residuals += 1;
  }
}

// The prior on the lengths' neutral null space (mocap targets with postures; see
// LinkLengthOptions::unobserved_length_weight), toward the start lengths.
void AddUnobservedLengthPrior(const DhModel& model, const Setup& s,
                              const CalibrationTargets& targets, const LinkLengthOptions& options,
                              Parameters& p, CalibrationProblem& built) {
  if (targets.edge_centroids || s.posture.empty() || options.unobserved_length_weight <= 0.0) {
    return;
  }
  Eigen::MatrixXd basis = NeutralNullSpace(model, s, options);
  if (basis.cols() == 0) return;
  const int directions = static_cast<int>(basis.cols());
  const double weight = options.unobserved_length_weight * PerFramePriorScale(s, targets);
  std::vector<double*> parameters;
  for (double& length : p.lengths) parameters.push_back(&length);
  const ceres::ResidualBlockId id = built.problem->AddResidualBlock(
      NullSpacePriorCost::Create(std::move(basis), p.lengths, weight), nullptr, parameters);
  built.unobserved_prior = id;
  built.priors.push_back(
      {id,
       {"unobserved",
        std::to_string(directions) + " length directions a neutral posture does not see = start",
        weight, 0.0}});
  built.residuals += directions;
}

void BuildProblem(const DhModel& model, const Setup& s, const CalibrationTargets& targets,
                  const LinkLengthOptions& options, Parameters& p, CalibrationProblem& built) {
  for (size_t k = 0; k < p.lengths.size(); ++k) {
    built.problem->AddParameterBlock(&p.lengths[k], 1);
    const double weight = s.posture.empty() ? 0.0 : options.length_prior_weight;
    built.shared.push_back({&p.lengths[k], 1, LengthName(model, s.free[k]), weight});
    if (weight > 0.0) {
      built.problem->AddResidualBlock(LengthPriorCost::Create(p.lengths[k], weight), nullptr,
                                      &p.lengths[k]);
      ++built.residuals;
    }
  }
  AddFrameBlocks(model, s, options, p, built);
  AddJointResiduals(model, s, targets, options, p, built);
  AddLengthPriors(model, s, targets, p, built);
  AddUnobservedLengthPrior(model, s, targets, options, p, built);
}

// ---- Solve -----------------------------------------------------------------------------------

// With a posture to find, first the postures and global transforms with the lengths held
// (the start's lengths are roughly right, its neutral posture may be far off), then all;
// from given start postures all at once.
SolveSummary SolveInStages(const Setup& s, const CalibrationTargets& targets,
                           const LinkLengthOptions& options, Parameters& p,
                           CalibrationProblem& built) {
  ceres::Problem& problem = *built.problem;
  SolverOptions solver = options.solver;
  solver.sparse = targets.frames.size() > 1;
  const std::string what = "calibrate";
  // Started from given postures (ik's) the first stage has nothing to find.
  if (s.posture.empty() || !options.start_postures.empty()) return Solve(problem, solver, what);
  for (double& length : p.lengths) problem.SetParameterBlockConstant(&length);
  const SolveSummary posture = Solve(problem, solver, what);
  for (double& length : p.lengths) problem.SetParameterBlockVariable(&length);
  return Then(posture, Solve(problem, solver, what));
}

// ---- Diagnose: null space, standard deviations, correlations -------------------------------

// Scalar names of blocks ("rotation.x" for a 3-block).
std::vector<std::string> ScalarNames(const std::vector<NamedBlock>& blocks) {
  std::vector<std::string> names;
  for (const NamedBlock& b : blocks) {
    if (b.size == 1) {
      names.push_back(b.name);
    } else {
      for (int c = 0; c < b.size; ++c) names.push_back(b.name + "." + kAxis[c]);
    }
  }
  return names;
}

// The unobserved-length prior evaluated for the report, then taken out of the problem: the
// diagnosis asks what the data leave to the priors, and that prior decides exactly the
// directions the data do not see (the diagnosis then names them unobservable).
void SetAsideUnobservedPrior(CalibrationProblem& built) {
  if (built.unobserved_prior == nullptr) return;
  for (auto& [id, info] : built.priors) {
    if (id != built.unobserved_prior) continue;
    double cost = 0.0;
    built.problem->EvaluateResidualBlock(id, false, &cost, nullptr, nullptr);
    info.residual = std::sqrt(2.0 * cost);
    id = nullptr;
  }
  built.problem->RemoveResidualBlock(built.unobserved_prior);
  built.unobserved_prior = nullptr;
}

// Jacobian at the solution with the shared blocks first, then each frame's; the Schur
// diagnosis of it.
SchurDiagnosis DiagnoseProblem(const CalibrationProblem& built, const LinkLengthOptions& options) {
  std::vector<double*> order;
  SchurPartition partition;
  for (const NamedBlock& b : built.shared) {
    order.push_back(b.data);
    partition.shared += b.size;
    for (int c = 0; c < b.size; ++c) partition.shared_prior_weight.push_back(b.prior);
  }
  int column = partition.shared;
  for (const std::vector<NamedBlock>& frame : built.per_frame) {
    partition.frame_begin.push_back(column);
    std::vector<double> diagonal;
    for (const NamedBlock& b : frame) {
      order.push_back(b.data);
      for (int c = 0; c < b.size; ++c) diagonal.push_back(b.prior);
    }
    partition.frame_size.push_back(static_cast<int>(diagonal.size()));
    partition.frame_prior_weight.push_back(std::move(diagonal));
    column += partition.frame_size.back();
  }
  ceres::CRSMatrix jacobian;
  EvaluateJacobian(*built.problem, order, true, jacobian);
  return DiagnoseSchur(jacobian, partition, options.rank_tolerance);
}

// Unobservable names, standard deviations and correlations of the shared parameters.
void ReportObservability(const CalibrationProblem& built, const SchurDiagnosis& diagnosis,
                         const LinkLengthOptions& options, LinkLengthResult& result) {
  const std::vector<std::string> names = ScalarNames(built.shared);
  const int m = static_cast<int>(names.size());
  const Eigen::MatrixXd covariance =
      diagnosis.shared_covariance * (options.target_sigma * options.target_sigma);
  for (int i = 0; i < m; ++i) {
    if (diagnosis.shared_null[i]) result.unobservable.push_back(names[i]);
  }
  const Eigen::VectorXd std_dev = StandardDeviations(covariance);
  for (size_t k = 0; k < result.lengths.size(); ++k) {
    FittedLength& fl = result.lengths[k];
    fl.observable = !diagnosis.shared_null[k];
    if (fl.observable) fl.std_dev = std_dev[k];
  }
  for (const Correlation& c :
       StrongCorrelations(covariance, diagnosis.shared_null, options.correlation_threshold)) {
    result.correlated.push_back({names[c.first], names[c.second], c.value});
  }
  std::set<std::string> from_prior;
  for (size_t f = 0; f < built.per_frame.size(); ++f) {
    int column = 0;
    for (const NamedBlock& b : built.per_frame[f]) {
      if (b.size == 1 && diagnosis.frame_from_prior[f][column]) {
        from_prior.insert(b.name.substr(b.name.rfind(' ') + 1));
      }
      column += b.size;
    }
  }
  result.posture_from_prior.assign(from_prior.begin(), from_prior.end());
}

// ---- Report ----------------------------------------------------------------------------------

void ReportLengths(const DhModel& model, const Setup& s, const CalibrationTargets& targets,
                   const LinkLengthOptions& options, const Parameters& p,
                   LinkLengthResult& result) {
  const int n = static_cast<int>(s.free.size());
  std::vector<double> closed_form;
  if (targets.edge_centroids) closed_form = ClosedForm(model, s, targets.frames[0].joints, options);
  result.lengths.resize(n);
  for (int k = 0; k < n; ++k) {
    FittedLength& fl = result.lengths[k];
    fl.ref = s.free[k];
    fl.name = LengthName(model, s.free[k]);
    fl.template_value = TemplateValue(model, s.free[k]);
    fl.fitted = p.lengths[k];
    if (!closed_form.empty()) fl.closed_form = closed_form[k];
  }
  result.calibrated = model;
  for (int k = 0; k < n; ++k) {
    DhDof& dof = result.calibrated.dofs[s.free[k].dof];
    (s.free[k].parameter == 'd' ? dof.d : dof.a) = p.lengths[k];
  }
  result.calibrated.Finalize();
}

// q wrapped into (-pi, pi]: the same posture, as a reader expects it.
double WrappedAngle(double q) { return std::remainder(q, 2.0 * std::numbers::pi); }

LinkLengthFrameFit ReportFrame(const DhModel& model, const Setup& s,
                               const CalibrationTargets& targets, const Parameters& p, int f,
                               const std::vector<bool>& from_prior) {
  const CalibrationFrame& frame = targets.frames[f];
  LinkLengthFrameFit out;
  out.source_frame = frame.source_frame;
  out.q.assign(model.DofCount(), 0.0);
  for (size_t k = 0; k < s.posture.size(); ++k) {
    out.q[s.posture[k]] = WrappedAngle(p.q[f][k]);
    out.posture.push_back({model.dofs[s.posture[k]].name,
                           out.q[s.posture[k]] * 180.0 / std::numbers::pi,
                           k < from_prior.size() && from_prior[k]});
  }
  const std::array<Vec3, kJointCount> posed = PosedJoints(model, s, p.lengths, out.q);
  Eigen::Matrix3d r_world;
  ceres::AngleAxisToRotationMatrix(p.rotation[f].data(),
                                   ceres::ColumnMajorAdapter3x3(r_world.data()));
  const Vec3 t(p.translation[f][0], p.translation[f][1], p.translation[f][2]);
  double sum_sq = 0.0;
  int fitted = 0;
  out.joints.resize(kJointCount);
  for (int j = 0; j < kJointCount; ++j) {
    LinkLengthJointFit& fit = out.joints[j];
    fit.name = std::string(kJoints[j].name);
    fit.centroid = frame.joints[j];
    fit.in_model = s.control_point[j] >= 0;
    fit.weight = fit.in_model && frame.present[j] ? s.weight[j] : 0.0;
    const int slot = targets.edge_centroids ? OffsetSlotOfJoint(j) : -1;
    fit.offset_joint = slot >= 0;
    fit.target = fit.centroid;
    if (slot >= 0 && fit.weight > 0.0) {
      fit.target += Vec3(p.offsets[slot][0], p.offsets[slot][1], p.offsets[slot][2]);
    }
    if (!fit.in_model) continue;
    fit.fitted = r_world * posed[j] + t;
    fit.residual = fit.fitted - fit.target;
    fit.error = fit.residual.norm();
    if (fit.weight > 0.0) {
      sum_sq += fit.error * fit.error;
      out.max = std::max(out.max, fit.error);
      ++fitted;
    }
  }
  out.rms = fitted > 0 ? std::sqrt(sum_sq / fitted) : 0.0;
  out.rotation_deg =
      Vec3(p.rotation[f][0], p.rotation[f][1], p.rotation[f][2]) * (180.0 / std::numbers::pi);
  out.translation = t;
  return out;
}

// Every frame, the overall RMS / max, frame 0's summary fields, the priors' residuals.
void ReportFrames(const DhModel& model, const Setup& s, const CalibrationTargets& targets,
                  const LinkLengthOptions& options, const Parameters& p,
                  const CalibrationProblem& built, const SchurDiagnosis& diagnosis,
                  LinkLengthResult& result) {
  double sum_sq = 0.0;
  int fitted = 0;
  for (size_t f = 0; f < targets.frames.size(); ++f) {
    // The posture blocks of a frame follow its global blocks (several frames only).
    std::vector<bool> from_prior = diagnosis.frame_from_prior[f];
    const size_t globals = from_prior.size() - s.posture.size();
    from_prior.erase(from_prior.begin(), from_prior.begin() + globals);
    result.frames.push_back(ReportFrame(model, s, targets, p, static_cast<int>(f), from_prior));
    const LinkLengthFrameFit& frame = result.frames.back();
    for (const LinkLengthJointFit& joint : frame.joints) {
      if (!joint.in_model || joint.weight <= 0.0) continue;
      sum_sq += joint.error * joint.error;
      ++fitted;
    }
    result.max = std::max(result.max, frame.max);
    if (!s.posture.empty()) {
      double prior_sq = 0.0;
      for (size_t k = 0; k < s.posture.size(); ++k) {
        prior_sq += std::pow(s.posture_weight[k] * p.q[f][k], 2);
      }
      result.priors.push_back({"posture",
                               "frame " + std::to_string(frame.source_frame) + ": " +
                                   std::to_string(s.posture.size()) + " angles towards q = 0",
                               options.posture_prior_weight, std::sqrt(prior_sq)});
    }
  }
  result.rms = fitted > 0 ? std::sqrt(sum_sq / fitted) : 0.0;
  result.joints = result.frames[0].joints;
  result.rotation_deg = result.frames[0].rotation_deg;
  result.translation = result.frames[0].translation;
  for (int k = 0; k < kOffsetJointCount; ++k) {
    result.offsets[k] = Vec3(p.offsets[k][0], p.offsets[k][1], p.offsets[k][2]);
  }
  for (const auto& [id, info] : built.priors) {
    if (id == nullptr) {
      result.priors.push_back(info);
      continue;
    }
    double cost = 0.0;
    built.problem->EvaluateResidualBlock(id, false, &cost, nullptr, nullptr);
    LinkLengthPriorInfo evaluated = info;
    evaluated.residual = std::sqrt(2.0 * cost);
    result.priors.push_back(evaluated);
  }
}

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
    if (!IsValidOffsetPrior(offset_prior_in_body[k])) {
      throw Error("calibrate options: offset prior of " +
                  std::string(kJoints[kOffsetJoints[k]].name) +
                  " needs a finite mean and sigmas > 0");
    }
  }
  if (!body_from_mannequin.allFinite() ||
      !(body_from_mannequin.transpose() * body_from_mannequin).isIdentity(1e-9) ||
      body_from_mannequin.determinant() < 0.0) {
    throw Error(
        "calibrate options: body_from_mannequin must be a rotation (the mannequin's body axes)");
  }
  for (double r : default_spine_ratios) {
    if (!(r > 0.0) || !std::isfinite(r)) {
      throw Error("calibrate options: spine ratios must be positive");
    }
  }
  if (!(default_spine_ratio_weight >= 0.0)) {
    throw Error("calibrate options: default_spine_ratio_weight must be >= 0");
  }
  loss.Check("calibrate");
  if (!(posture_prior_weight > 0.0) || !std::isfinite(posture_prior_weight) ||
      !(segment_posture_prior_weight > 0.0) || !std::isfinite(segment_posture_prior_weight)) {
    throw Error("calibrate options: the posture prior weights must be finite and > 0");
  }
  if (!(length_prior_weight >= 0.0) || !std::isfinite(length_prior_weight)) {
    throw Error("calibrate options: length_prior_weight must be finite and >= 0");
  }
  if (!(unobserved_length_weight >= 0.0) || !std::isfinite(unobserved_length_weight)) {
    throw Error("calibrate options: unobserved_length_weight must be finite and >= 0");
  }
  if (!(joint_axis_tolerance >= 0.0) || !std::isfinite(joint_axis_tolerance)) {
    throw Error("calibrate options: joint_axis_tolerance must be finite and >= 0");
  }
  if (!(correlation_threshold >= 0.0 && correlation_threshold <= 1.0)) {
    throw Error("calibrate options: correlation_threshold must be in [0, 1]");
  }
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) {
    throw Error("calibrate options: rank_tolerance must be in (0, 1)");
  }
  solver.Check("calibrate");
}

CalibrationTargets TargetsOfScan(const ScanJoints& scan) {
  CalibrationTargets targets;
  targets.edge_centroids = true;
  targets.frames.resize(1);
  targets.frames[0].joints = scan.centroid;
  if (scan.stature > 0.0) targets.stature = scan.stature;
  return targets;
}

CalibrationTargets TargetsOfSeries(const ControlPointSeries& series,
                                   const std::vector<int>& source_frames,
                                   const std::vector<std::uint8_t>& missing) {
  if (series.point_count < kJointCount) {
    throw Error(ErrorLocation{"", 0, "control points"},
                "expected at least " + std::to_string(kJointCount) + " control points per step");
  }
  CalibrationTargets targets;
  targets.edge_centroids = false;
  for (int step = 0; step < series.StepCount(); ++step) {
    CalibrationFrame frame;
    frame.source_frame = step < static_cast<int>(source_frames.size()) ? source_frames[step] : step;
    for (int j = 0; j < kJointCount; ++j) {
      const size_t at = static_cast<size_t>(step) * series.point_count + j;
      frame.present[j] = missing.empty() || missing[at] == 0;
      frame.joints[j] = series.At(step, j + 1);
      if (frame.present[j] && !frame.joints[j].allFinite()) {
        throw Error(ErrorLocation{"", 0, std::string(kJoints[j].name)},
                    "not finite in frame " + std::to_string(frame.source_frame));
      }
    }
    targets.frames.push_back(frame);
  }
  return targets;
}

std::vector<double> ClosedFormLinkLengths(const DhModel& model,
                                          const DhCalibrationSettings& settings,
                                          const ScanJoints& scan,
                                          const LinkLengthOptions& options) {
  const CalibrationTargets targets = TargetsOfScan(scan);
  const Setup s = MakeSetup(model, settings, targets, options);
  return ClosedForm(model, s, targets.frames[0].joints, options);
}

LinkLengthResult CalibrateLinkLengths(const DhModel& model, const DhCalibrationSettings& settings,
                                      const ScanJoints& scan, const LinkLengthOptions& options) {
  return CalibrateLinkLengths(model, settings, TargetsOfScan(scan), options);
}

LinkLengthResult CalibrateLinkLengths(const DhModel& model, const DhCalibrationSettings& settings,
                                      const CalibrationTargets& targets,
                                      const LinkLengthOptions& options) {
  const Setup s = MakeSetup(model, settings, targets, options);
  Parameters p = StartParameters(model, s, targets, options);
  CalibrationProblem built;
  BuildProblem(model, s, targets, options, p, built);
  LinkLengthResult result;
  result.solver = SolveInStages(s, targets, options, p, built);
  result.solver.parameters = static_cast<int>(ScalarNames(built.shared).size());
  for (const std::vector<NamedBlock>& frame : built.per_frame) {
    result.solver.parameters += static_cast<int>(ScalarNames(frame).size());
  }
  SetAsideUnobservedPrior(built);
  const SchurDiagnosis diagnosis = DiagnoseProblem(built, options);
  ReportLengths(model, s, targets, options, p, result);
  ReportObservability(built, diagnosis, options, result);
  ReportFrames(model, s, targets, options, p, built, diagnosis, result);
  return result;
}

}  // namespace mannequin
