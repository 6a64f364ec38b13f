#include "calib/inverse_kinematics.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <numbers>

#include "calib/inverse_kinematics_costs.h"
#include "core/angle_units.h"
#include "core/error.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {
namespace {

using namespace ik_detail;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// The prior's weight, relative, on a frame far from its start (the first frame, the spread
// frames of the twist-offset fit): enough to hold what nothing sees, too weak to bias the rest.
constexpr double kFarPriorScale = 0.01;
// A DOF within this of a bound (rad or m) is reported at its limit.
constexpr double kAtLimit = 1e-4;
// A Jacobian column below this (m/rad) at two postures: the DOF moves no control point.
constexpr double kMovesNothing = 1e-9;
// Below this |P3 - O| / |P2 - P1| (or |P2 - P1| in m), a group's three points fix no e2.
constexpr double kDegenerate = 1e-6;

// Indices into model.control_points of what the problem reads.
struct IkSetup {
  std::array<int, kJointCount> joint_point{};                  // control point of each joint
  std::array<std::array<int, 3>, kGroupCount> group_points{};  // start, end, offset; offset -1
  std::vector<bool> moves_nothing;                             // per DOF
  std::vector<int> global_dofs;                                // on the chain of every joint
  std::vector<double> lower, upper;                            // per DOF (+-inf when unbounded)
};

int PointIndex(const DhModel& model, std::string_view name) {
  const DhControlPoint* point = model.FindControlPoint(name);
  return point == nullptr ? -1 : static_cast<int>(point - model.control_points.data());
}

// The DOFs on the chain from the base to `dof`.
std::vector<bool> ChainOf(const DhModel& model, int dof) {
  std::vector<bool> on(model.dofs.size(), false);
  for (int i = dof; i >= 0; i = model.dofs[i].parent) on[i] = true;
  return on;
}

// Whether each DOF moves some control point the problem reads, tested at the neutral posture
// and at a bent one (a DOF whose axis runs through every point beyond it at both moves none).
std::vector<bool> MovesNothing(const DhModel& model, const IkSetup& setup) {
  std::vector<int> all(model.dofs.size());
  for (int i = 0; i < model.DofCount(); ++i) all[i] = i;
  std::vector<double> norm(model.dofs.size(), 0.0);
  for (const double bend : {0.0, 0.3}) {
    std::vector<double> q(model.dofs.size(), 0.0);
    for (int i = 0; i < model.DofCount(); ++i) {
      if (model.dofs[i].type == DofType::kRevolute) q[i] = bend * (1 + i % 3);
    }
    KinematicsCache cache(model, all, q);
    cache.Update(q.data());
    auto add = [&](int point) {
      if (point < 0) return;
      const PointJacobian& j = cache.Jacobian(point);
      for (int i = 0; i < model.DofCount(); ++i) norm[i] = std::max(norm[i], j.col(i).norm());
    };
    for (const int p : setup.joint_point) add(p);
    for (const auto& g : setup.group_points) add(g[2]);
  }
  std::vector<bool> out(model.dofs.size());
  for (int i = 0; i < model.DofCount(); ++i) out[i] = norm[i] < kMovesNothing;
  return out;
}

IkSetup MakeSetup(const DhModel& model, const IkOptions& options) {
  if (!model.finalized()) throw Error("ik: the model is not finalized");
  IkSetup s;
  std::vector<bool> common(model.dofs.size(), true);
  for (int j = 0; j < kJointCount; ++j) {
    s.joint_point[j] = PointIndex(model, kJoints[j].name);
    if (s.joint_point[j] < 0) {
      throw Error(
          ErrorLocation{model.control_points_location.file, 0, std::string(kJoints[j].name)},
          "the model has no control point for this joint (ik fits all 14)");
    }
    const std::vector<bool> chain = ChainOf(model, model.control_points[s.joint_point[j]].dof);
    for (size_t i = 0; i < common.size(); ++i) common[i] = common[i] && chain[i];
  }
  for (int i = 0; i < model.DofCount(); ++i) {
    if (common[i]) s.global_dofs.push_back(i);
  }
  for (int g = 0; g < kGroupCount; ++g) {
    const auto& cp = kGroups[g].control_points;
    s.group_points[g] = {s.joint_point[cp[0] - 1], s.joint_point[cp[1] - 1],
                         PointIndex(model, kGroups[g].name)};
  }
  s.moves_nothing = MovesNothing(model, s);
  const double inf = std::numeric_limits<double>::infinity();
  s.lower.assign(model.dofs.size(), -inf);
  s.upper.assign(model.dofs.size(), inf);
  for (int i = 0; i < model.DofCount(); ++i) {
    const auto& limits = model.dofs[i].limits;
    if (!limits || !options.use_limits) continue;
    if (limits->lower > 0.0 || limits->upper < 0.0 || limits->lower > limits->upper) {
      throw Error(ErrorLocation{model.control_points_location.file, 0, model.dofs[i].name},
                  "limits exclude the neutral posture q = 0");
    }
    s.lower[i] = limits->lower;
    s.upper[i] = limits->upper;
  }
  return s;
}

// The targets' e2 of group g (SPEC 6.2), or nullopt when its points are missing/degenerate.
std::optional<Vec3> TargetE2(const IkFrameTargets& t, int g) {
  const auto& cp = kGroups[g].control_points;
  const int a = cp[0] - 1, b = cp[1] - 1;
  if (!t.joint_present[a] || !t.joint_present[b] || !t.offset_present[g]) return std::nullopt;
  const Vec3 axis = t.joints[b] - t.joints[a];
  if (axis.norm() < kDegenerate) return std::nullopt;
  const Vec3 e1 = axis.normalized();
  const Vec3 v = t.offset_points[g] - t.joints[a];
  const Vec3 w = v - v.dot(e1) * e1;
  if (w.norm() < kDegenerate * axis.norm()) return std::nullopt;
  return w.normalized();
}

// One frame's least-squares problem over a set of free DOFs, kept across frames: the cost
// functions read the FrameContext, which each frame refills.
class FrameProblem {
 public:
  FrameProblem(const DhModel& model, const IkSetup& setup, const std::vector<int>& free,
               const std::vector<double>& base, const JointWeights& joint_weight,
               double twist_weight, const IkOptions& options)
      : setup_(setup), cache_(model, free, base), x_(free.size()) {
    for (size_t k = 0; k < free.size(); ++k) x_[k] = base[free[k]];
    ctx_.previous = x_;
    ceres::Problem::Options po;
    po.enable_fast_removal = false;
    problem_ = std::make_unique<ceres::Problem>(po);
    problem_->AddParameterBlock(x_.data(), static_cast<int>(x_.size()));
    for (int j = 0; j < kJointCount; ++j) {
      if (joint_weight[j] <= 0.0) continue;
      auto* cost = new JointCentreCost(&cache_, &ctx_, j, setup.joint_point[j], joint_weight[j]);
      data_costs_.push_back(cost);
      problem_->AddResidualBlock(cost, MakeRobustLoss(options.loss), x_.data());
    }
    for (int g = 0; g < kGroupCount && twist_weight > 0.0; ++g) {
      if (setup.group_points[g][2] < 0) continue;
      auto* cost = new TwistCost(&cache_, &ctx_, g, setup.group_points[g], twist_weight);
      data_costs_.push_back(cost);
      problem_->AddResidualBlock(cost, MakeRobustLoss(options.loss), x_.data());
    }
    std::vector<double> prior(free.size());
    for (size_t k = 0; k < free.size(); ++k) {
      prior[k] = model.dofs[free[k]].type == DofType::kRevolute ? options.prior_weight
                                                                : options.prismatic_prior_weight;
    }
    if (std::any_of(prior.begin(), prior.end(), [](double w) { return w > 0.0; })) {
      problem_->AddResidualBlock(new PreviousFramePriorCost(&ctx_, prior), nullptr, x_.data());
    }
    for (size_t k = 0; k < free.size(); ++k) {
      if (std::isfinite(setup.lower[free[k]])) {
        problem_->SetParameterLowerBound(x_.data(), static_cast<int>(k), setup.lower[free[k]]);
      }
      if (std::isfinite(setup.upper[free[k]])) {
        problem_->SetParameterUpperBound(x_.data(), static_cast<int>(k), setup.upper[free[k]]);
      }
    }
  }

  // Fills the context from a frame's targets; the prior's centre is the current x, its weight
  // scaled by `prior_scale` (a frame far from the previous one: nearly 0).
  void SetFrame(const IkFrameTargets& t, const std::array<double, kGroupCount>& twist_offset,
                double prior_scale = 1.0) {
    ctx_.prior_scale = prior_scale;
    ctx_.joints = t.joints;
    ctx_.joint_present = t.joint_present;
    for (int g = 0; g < kGroupCount; ++g) {
      const std::optional<Vec3> e2 = TargetE2(t, g);
      ctx_.twist_present[g] = e2.has_value();
      if (e2) ctx_.target_e2[g] = *e2;
      ctx_.cos_offset[g] = std::cos(twist_offset[g]);
      ctx_.sin_offset[g] = std::sin(twist_offset[g]);
    }
    ctx_.previous = x_;
  }

  void SetTwistScale(double scale) { ctx_.twist_scale = scale; }

  SolveSummary Run(const SolverOptions& options) { return Solve(*problem_, options, "ik"); }

  // Free DOFs (indices into x) the targets do not pin: after the others, a unit of DOF k
  // changes the data residuals by less than `stiffness` (m/rad or m/m).
  std::vector<int> WeaklyPinned(double stiffness) {
    const int m = static_cast<int>(x_.size());
    Eigen::MatrixXd h = Eigen::MatrixXd::Zero(m, m);
    Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> j(3, m);
    double r[3];
    const double* params[] = {x_.data()};
    for (ceres::CostFunction* cost : data_costs_) {
      double* jac[] = {j.data()};
      cost->Evaluate(params, r, jac);
      h.noalias() += j.transpose() * j;
    }
    // Pivoted LDL^T of H = J^T J: the pivots come largest first, so the DOFs left with a
    // pivot below stiffness^2 are the ones the others (or nothing) already account for: one
    // per direction the targets do not see.
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(h);
    // order[i]: the DOF at pivot i (P H P^T = L D L^T, so (P H P^T)_ii = H_order[i]).
    const Eigen::VectorXd order =
        ldlt.transpositionsP() * Eigen::VectorXd::LinSpaced(m, 0.0, m - 1.0);
    const Eigen::VectorXd& d = ldlt.vectorD();
    std::vector<int> out;
    for (int i = 0; i < m; ++i) {
      if (d[i] < stiffness * stiffness) out.push_back(static_cast<int>(std::lround(order[i])));
    }
    std::sort(out.begin(), out.end());
    return out;
  }

  std::vector<double>& x() { return x_; }
  KinematicsCache& cache() {
    cache_.Update(x_.data());
    return cache_;
  }
  const FrameContext& context() const { return ctx_; }
  const IkSetup& setup() const { return setup_; }

 private:
  const IkSetup& setup_;
  KinematicsCache cache_;
  FrameContext ctx_;
  std::vector<double> x_;
  std::unique_ptr<ceres::Problem> problem_;
  std::vector<ceres::CostFunction*> data_costs_;  // owned by problem_
};

}  // namespace

bool IkFrameTargets::AllJointsPresent() const {
  return std::all_of(joint_present.begin(), joint_present.end(), [](bool p) { return p; });
}

std::vector<IkFrameTargets> IkTargetsOfSeries(const ControlPointSeries& series,
                                              const std::vector<int>& source_frames,
                                              const std::vector<std::uint8_t>& missing) {
  if (series.point_count < kJointCount) {
    throw Error(ErrorLocation{"", 0, "control points"},
                "expected at least " + std::to_string(kJointCount) + " control points per step");
  }
  const int points = std::min(series.point_count, kControlPointCount);
  std::vector<IkFrameTargets> out;
  out.reserve(series.StepCount());
  for (int step = 0; step < series.StepCount(); ++step) {
    IkFrameTargets t;
    t.source_frame = step < static_cast<int>(source_frames.size()) ? source_frames[step] : step;
    t.offset_present.fill(false);
    for (int n = 1; n <= points; ++n) {
      const size_t at = static_cast<size_t>(step) * series.point_count + (n - 1);
      const bool present = missing.empty() || missing[at] == 0;
      const Vec3& p = series.At(step, n);
      if (present && !p.allFinite()) {
        throw Error(ErrorLocation{"", 0, std::string(ControlPointName(n))},
                    "not finite in frame " + std::to_string(t.source_frame));
      }
      if (n <= kJointCount) {
        t.joints[n - 1] = p;
        t.joint_present[n - 1] = present;
      } else {
        t.offset_points[n - kJointCount - 1] = p;
        t.offset_present[n - kJointCount - 1] = present;
      }
    }
    out.push_back(t);
  }
  return out;
}

void IkOptions::Check() const {
  auto weight = [](double w) { return std::isfinite(w) && w >= 0.0; };
  for (const double w : joint_weight) {
    if (!weight(w)) throw Error("ik options: joint weights must be finite and >= 0");
  }
  if (!weight(twist_weight) || !weight(prior_weight) || !weight(prismatic_prior_weight)) {
    throw Error("ik options: twist and prior weights must be finite and >= 0");
  }
  if (!(singular_stiffness > 0.0) || !std::isfinite(singular_stiffness)) {
    throw Error("ik options: singular_stiffness must be > 0");
  }
  if (twist_fit_frames < 1) throw Error("ik options: twist_fit_frames must be >= 1");
  if (twist_offset) {
    for (const double a : *twist_offset) {
      if (!std::isfinite(a)) throw Error("ik options: twist offsets must be finite");
    }
  }
  loss.Check("ik");
  solver.Check("ik");
  first_frame_solver.Check("ik first frame");
}

double TwistAngleAbout(const Eigen::Vector3d& axis, const Eigen::Vector3d& from,
                       const Eigen::Vector3d& to) {
  const Vec3 f = from - from.dot(axis) * axis;
  const Vec3 t = to - to.dot(axis) * axis;
  return std::atan2(axis.dot(f.cross(t)), f.dot(t));
}

namespace {

// The free DOFs of the solve: options.free_dofs (all when empty) minus those that move no
// control point.
std::vector<int> FreeDofs(const DhModel& model, const IkSetup& setup, const IkOptions& options) {
  std::vector<int> free;
  for (int i = 0; i < model.DofCount(); ++i) {
    const bool wanted = options.free_dofs.empty() || options.free_dofs[i];
    if (wanted && !setup.moves_nothing[i]) free.push_back(i);
  }
  return free;
}

// The start posture of the first frame: the body as `q` holds it, its global chain turned and
// moved onto the frame's trunk joints (neck, pelvis_torso, shoulders, hips), from a grid of
// headings over the global chain's revolute DOFs (the body may face any way).
void FitGlobalChain(const DhModel& model, const IkSetup& setup, const IkFrameTargets& first,
                    const IkOptions& options, std::vector<double>& q) {
  std::vector<int> global;
  for (const int i : setup.global_dofs) {
    if (!setup.moves_nothing[i] && (options.free_dofs.empty() || options.free_dofs[i])) {
      global.push_back(i);
    }
  }
  if (global.empty()) return;
  JointWeights trunk{};
  for (const int j : {kNeckJoint, kPelvisTorsoJoint, kRightShoulderJoint, kLeftShoulderJoint,
                      kRightHipJoint, kLeftHipJoint}) {
    trunk[j] = 1.0;
  }
  IkOptions rigid = options;
  rigid.prior_weight = rigid.prismatic_prior_weight = 0.0;
  rigid.use_limits = false;
  std::vector<int> revolute;
  for (const int i : global) {
    if (model.dofs[i].type == DofType::kRevolute && revolute.size() < 3) revolute.push_back(i);
  }
  int starts = 1;
  for (size_t k = 0; k < revolute.size(); ++k) starts *= 4;
  double best_cost = std::numeric_limits<double>::infinity();
  std::vector<double> best = q;
  for (int start = 0; start < starts; ++start) {
    std::vector<double> trial = q;
    for (size_t k = 0, code = start; k < revolute.size(); ++k, code /= 4) {
      trial[revolute[k]] = (code % 4) * std::numbers::pi / 2.0;
    }
    FrameProblem problem(model, setup, global, trial, trunk, 0.0, rigid);
    problem.SetFrame(first, {});
    const SolveSummary summary = problem.Run({.max_iterations = 50, .normal_equations = true});
    if (summary.final_cost < best_cost) {
      best_cost = summary.final_cost;
      for (size_t k = 0; k < global.size(); ++k) trial[global[k]] = problem.x()[k];
      best = trial;
    }
  }
  for (const int i : revolute) {
    if (!model.dofs[i].limits) best[i] = std::remainder(best[i], 2.0 * std::numbers::pi);
  }
  q = best;
}

// A limb of the first frame's start (root, middle and far joint: shoulder, elbow, wrist; hip,
// knee, ankle), its free DOFs (those that move the middle or far joint but never the root) and
// the start values tried for the two DOFs that pick its IK branch: the upper segment's turn
// about its own axis (twist: a DOF of the upper segment that never moves the middle joint) and
// the middle joint's bend (flex: the lower segment's DOF that moves the far joint most at the
// neutral posture). Bending the middle joint one way or the other, with the upper segment turned
// by half a turn, reaches the same far joint: a solve started from the straight T-pose takes
// whichever side its first step leans to, and with limits it stops at the bound there.
struct LimbStart {
  std::array<int, 3> joints{};  // kJoints: root, middle, far
  std::array<int, 2> groups{};  // upper, lower segment's group
  std::vector<int> dofs;        // model DOF indices
  int twist = -1, flex = -1;    // model DOF indices, -1: none found
};

// Each free DOF's largest move (m/rad) of each joint centre, at the neutral posture and at a
// bent one (as MovesNothing): reach[dof][joint].
std::vector<std::array<double, kJointCount>> JointReach(const DhModel& model, const IkSetup& setup,
                                                        bool neutral_only) {
  std::vector<int> all(model.dofs.size());
  for (int i = 0; i < model.DofCount(); ++i) all[i] = i;
  std::vector<std::array<double, kJointCount>> reach(model.dofs.size());
  for (const double bend : {0.0, 0.3}) {
    if (neutral_only && bend > 0.0) break;
    std::vector<double> q(model.dofs.size(), 0.0);
    for (int i = 0; i < model.DofCount(); ++i) {
      if (model.dofs[i].type == DofType::kRevolute) q[i] = bend * (1 + i % 3);
    }
    KinematicsCache cache(model, all, q);
    cache.Update(q.data());
    for (int j = 0; j < kJointCount; ++j) {
      const PointJacobian& jac = cache.Jacobian(setup.joint_point[j]);
      for (int i = 0; i < model.DofCount(); ++i) {
        reach[i][j] = std::max(reach[i][j], jac.col(i).norm());
      }
    }
  }
  return reach;
}

std::vector<LimbStart> FindLimbs(const DhModel& model, const IkSetup& setup,
                                 const std::vector<int>& free) {
  const auto reach = JointReach(model, setup, false);
  const auto neutral = JointReach(model, setup, true);
  std::vector<LimbStart> limbs;
  for (int upper = kFirstLimbGroup; upper < kGroupCount; ++upper) {
    if (ParentGroup(upper) != kTorsoGroup && ParentGroup(upper) != kRootGroup) continue;
    for (int lower = kFirstLimbGroup; lower < kGroupCount; ++lower) {
      if (ParentGroup(lower) != upper) continue;
      LimbStart limb;
      limb.joints = {PivotJoint(upper), DistalJoint(upper), DistalJoint(lower)};
      limb.groups = {upper, lower};
      const auto [root, middle, far] = limb.joints;
      const std::vector<bool> upper_chain =
          ChainOf(model, model.control_points[setup.joint_point[middle]].dof);
      double flex_reach = kMovesNothing;
      for (const int i : free) {
        if (reach[i][root] >= kMovesNothing) continue;
        if (reach[i][middle] < kMovesNothing && reach[i][far] < kMovesNothing) continue;
        limb.dofs.push_back(i);
        if (upper_chain[i] && reach[i][middle] < kMovesNothing) limb.twist = i;
        if (!upper_chain[i] && neutral[i][far] > flex_reach) {
          flex_reach = neutral[i][far];
          limb.flex = i;
        }
      }
      if (!limb.dofs.empty()) limbs.push_back(limb);
    }
  }
  return limbs;
}

// The start values tried for a branch DOF (-1: none, the current value only): a twist's four
// quarter turns, a flex's +-0.5 rad either way; a limited DOF's clamped to half its range each
// side (inside, so that no solve starts on a bound).
std::vector<double> BranchStarts(const IkSetup& setup, int dof, bool twist, double current) {
  if (dof < 0) return {current};
  const double pi = std::numbers::pi;
  const std::vector<double> values =
      twist ? std::vector<double>{0.0, pi / 2.0, pi, -pi / 2.0} : std::vector<double>{0.5, -0.5};
  std::vector<double> out;
  for (double v : values) {
    if (std::isfinite(setup.lower[dof])) v = std::max(v, 0.5 * setup.lower[dof]);
    if (std::isfinite(setup.upper[dof])) v = std::min(v, 0.5 * setup.upper[dof]);
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  return out;
}

// Solves the DOFs `dofs` of q alone against the joints `weights` keeps (and every group's
// twist), started from q; returns the final cost and leaves the solution in q.
double SolvePart(const DhModel& model, const IkSetup& setup, const IkFrameTargets& frame,
                 const std::vector<int>& dofs, const JointWeights& weights,
                 const std::array<double, kGroupCount>& offset, const IkOptions& options,
                 std::vector<double>& q) {
  FrameProblem problem(model, setup, dofs, q, weights, options.twist_weight, options);
  problem.SetFrame(frame, offset, kFarPriorScale);
  const SolveSummary summary = problem.Run({.max_iterations = 50, .normal_equations = true});
  for (size_t k = 0; k < dofs.size(); ++k) q[dofs[k]] = problem.x()[k];
  return summary.final_cost;
}

// The global chain's rigid fit (FitGlobalChain from q = 0) of each frame asked for, computed once.
class RigidStarts {
 public:
  RigidStarts(const DhModel& model, const IkSetup& setup, const std::vector<IkFrameTargets>& frames,
              const IkOptions& options)
      : model_(model), setup_(setup), frames_(frames), options_(options) {}

  const std::vector<double>& At(int frame) {
    auto it = fits_.find(frame);
    if (it == fits_.end()) {
      std::vector<double> q(model_.dofs.size(), 0.0);
      FitGlobalChain(model_, setup_, frames_[frame], options_, q);
      it = fits_.emplace(frame, std::move(q)).first;
    }
    return it->second;
  }

 private:
  const DhModel& model_;
  const IkSetup& setup_;
  const std::vector<IkFrameTargets>& frames_;
  const IkOptions& options_;
  std::map<int, std::vector<double>> fits_;
};

// The first frame's start (see the header) after the global chain's (q holds RigidStarts'):
// each limb (its DOFs alone, the rest held; only `only_limb` when >= 0) from every pair of its
// branch starts (BranchStarts), the one of lowest cost kept; within the limits, so that no
// start is on the wrong side of a knee or an elbow. The spine, neck, clavicles and pelvis links
// stay at their start values: the joints they move (the trunk's) hardly fix them from a start
// this far (the pelvis links would turn the hips about the pelvis by tens of degrees); the
// frame's own solve sets them.
void StartLimbs(const DhModel& model, const IkSetup& setup, const IkFrameTargets& first,
                const std::vector<int>& free, const std::array<double, kGroupCount>& offset,
                const IkOptions& options, std::vector<double>& q, int only_limb = -1) {
  const std::vector<LimbStart> limbs = FindLimbs(model, setup, free);
  for (int l = 0; l < static_cast<int>(limbs.size()); ++l) {
    if (only_limb >= 0 && l != only_limb) continue;
    const LimbStart& limb = limbs[l];
    JointWeights weights{};
    for (const int j : {limb.joints[1], limb.joints[2]}) {
      if (first.joint_present[j]) weights[j] = options.joint_weight[j];
    }
    double best_cost = std::numeric_limits<double>::infinity();
    std::vector<double> best = q;
    for (const double twist : BranchStarts(setup, limb.twist, true, 0.0)) {
      for (const double flex : BranchStarts(setup, limb.flex, false, 0.0)) {
        std::vector<double> trial = q;
        if (limb.twist >= 0) trial[limb.twist] = twist;
        if (limb.flex >= 0) trial[limb.flex] = flex;
        const double cost =
            SolvePart(model, setup, first, limb.dofs, weights, offset, options, trial);
        if (cost < best_cost) {
          best_cost = cost;
          best = trial;
        }
      }
    }
    for (const int i : limb.dofs) {
      if (!std::isfinite(setup.lower[i]) && !std::isfinite(setup.upper[i])) {
        best[i] = std::remainder(best[i], 2.0 * std::numbers::pi);
      }
    }
    q = best;
  }
}

// Evenly spread frame indices (at most `count`), first and last included.
std::vector<int> SpreadFrames(int frames, int count) {
  std::vector<int> out;
  if (frames <= count) {
    for (int f = 0; f < frames; ++f) out.push_back(f);
    return out;
  }
  for (int k = 0; k < count; ++k) {
    out.push_back(
        static_cast<int>(std::lround(static_cast<double>(k) * (frames - 1) / (count - 1))));
  }
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

// The model's e1 and (unturned) e2 of group g at the cache's posture.
std::pair<Vec3, Vec3> ModelAxes(KinematicsCache& cache, const std::array<int, 3>& points) {
  const Vec3& a = cache.Point(points[0]);
  const Vec3 e1 = (cache.Point(points[1]) - a).normalized();
  const Vec3 v = cache.Point(points[2]) - a;
  return {e1, (v - v.dot(e1) * e1).normalized()};
}

// A limb bent more than this at its middle joint (rad, 20 deg: a forearm of 0.25 m then moves
// 9 cm off the upper arm's axis) fixes its upper segment's turn.
constexpr double kSeedBend = 0.35;

// Seeds of the twist offsets (see the header; 0 where none). The pelvis's from the rigid fit of
// the first complete frame: its turn about the hip axis is its pitch, which the joints
// hardly fix (the spine's DOFs at the pelvis take it up), so a marker set whose pelvis offset
// point is not frontal would tilt the pelvis by as much (the legs then out of their hip range).
// Per limb, the frame where its
// middle joint is bent most, from the targets alone; when bent more than kSeedBend, that frame
// is solved by StartLimbs from the joints alone (the bend fixes the upper segment's turn,
// whatever the marker set's offset points) and the upper group's twist left is its seed. Without
// it the first frame's branch would be picked by twist targets whose offset is not known yet:
// a straight limb at the start, turned half a turn, bent backwards at its bound ever after.
std::array<double, kGroupCount> BentLimbTwistSeeds(const DhModel& model, const IkSetup& setup,
                                                   const std::vector<IkFrameTargets>& frames,
                                                   const std::vector<int>& free,
                                                   const IkOptions& options, RigidStarts& rigid) {
  std::array<double, kGroupCount> offset{};
  IkOptions joints_only = options;
  joints_only.twist_weight = 0.0;
  // The pelvis's: the global chain's rigid fit to the trunk joints, the spine straight, in the
  // first frame that holds them all.
  const auto complete = std::find_if(frames.begin(), frames.end(),
                                     [](const IkFrameTargets& t) { return t.AllJointsPresent(); });
  const std::optional<Vec3> pelvis = TargetE2(*complete, kRootGroup);
  if (pelvis && setup.group_points[kRootGroup][2] >= 0) {
    const int f = static_cast<int>(complete - frames.begin());
    FrameProblem trunk(model, setup, free, rigid.At(f), options.joint_weight, 0.0, joints_only);
    const auto [e1, e2] = ModelAxes(trunk.cache(), setup.group_points[kRootGroup]);
    offset[kRootGroup] = TwistAngleAbout(e1, e2, *pelvis);
  }
  const std::vector<LimbStart> limbs = FindLimbs(model, setup, free);
  for (int l = 0; l < static_cast<int>(limbs.size()); ++l) {
    const auto [root, middle, far] = limbs[l].joints;
    const int upper = limbs[l].groups[0];
    int bent = -1;
    double most = kSeedBend;
    for (int f = 0; f < static_cast<int>(frames.size()); ++f) {
      const IkFrameTargets& t = frames[f];
      if (!t.joint_present[root] || !t.joint_present[middle] || !t.joint_present[far]) continue;
      const Vec3 a = t.joints[middle] - t.joints[root], b = t.joints[far] - t.joints[middle];
      const double bend = std::atan2(a.cross(b).norm(), a.dot(b));
      if (bend > most) {
        most = bend;
        bent = f;
      }
    }
    const std::optional<Vec3> target = bent < 0 ? std::nullopt : TargetE2(frames[bent], upper);
    if (!target || setup.group_points[upper][2] < 0) continue;
    std::vector<double> q = rigid.At(bent);
    StartLimbs(model, setup, frames[bent], free, offset, joints_only, q, l);
    FrameProblem solved(model, setup, free, q, options.joint_weight, 0.0, joints_only);
    const auto [e1, e2] = ModelAxes(solved.cache(), setup.group_points[upper]);
    offset[upper] = TwistAngleAbout(e1, e2, *target);
  }
  return offset;
}

// How well the joint centres alone fix group g's turn about its long axis at this posture:
// the largest (distance from the axis / axis length)^2 of the joints the group carries and of
// its children's far joints (a bent elbow fixes the upper arm's turn). 0: nothing does.
double TurnObservability(KinematicsCache& cache, const IkSetup& setup, int g) {
  const auto& gp = setup.group_points[g];
  const Vec3& a = cache.Point(gp[0]);
  const Vec3 axis = cache.Point(gp[1]) - a;
  const double length2 = axis.squaredNorm();
  if (length2 <= 0.0) return 0.0;
  const Vec3 e1 = axis / std::sqrt(length2);
  double best = 0.0;
  auto consider = [&](int joint) {
    const Vec3 v = cache.Point(setup.joint_point[joint]) - a;
    best = std::max(best, (v - v.dot(e1) * e1).squaredNorm() / length2);
  };
  for (int j = 0; j < kJointCount; ++j) {
    if (CarrierGroup(j) == g) consider(j);
  }
  for (int c = 0; c < kGroupCount; ++c) {
    if (c != kRootGroup && ParentGroup(c) == g) consider(DistalJoint(c));
  }
  return best;
}

// Per group, the weighted circular mean of the angles measured in the spread frames; a group
// whose own turn nothing fixes takes its parent's weights; 0 when no frame weighs.
std::array<double, kGroupCount> WeightedMeanTwist(
    const std::vector<std::array<double, kGroupCount>>& angle,
    const std::vector<std::array<double, kGroupCount>>& observability) {
  std::array<double, kGroupCount> mean{};
  for (int g = 0; g < kGroupCount; ++g) {
    for (int h = g; h >= 0; h = ParentGroup(h)) {
      double sum = 0.0, s = 0.0, c = 0.0;
      int count = 0;
      for (size_t f = 0; f < angle.size(); ++f) {
        if (std::isnan(angle[f][g])) continue;
        const double w = observability[f][h];
        s += w * std::sin(angle[f][g]);
        c += w * std::cos(angle[f][g]);
        sum += w;
        ++count;
      }
      if (count > 0 && sum > 1e-3 * count) {
        mean[g] = std::atan2(s, c);
        break;
      }
    }
  }
  return mean;
}

// The constant twist offsets (see the header), by fixed-point iteration over the spread
// frames: solve them with the current offsets (0 at first) and a weaker twist residual,
// measure per group the twist left
// between the turned model e2 and the targets', add its mean (weighted by how well the joints
// alone fix the group's turn, TurnObservability) to the offset. Where the joints fix the turn
// the residual converges to the marker set's offset (each pass leaves a fraction of about
// (twist_weight / lever)^2); where nothing but the twist target fixes it (a forearm's own
// twist) the DOF follows the target and the offset stays 0.
std::array<double, kGroupCount> FitTwistOffsets(const DhModel& model, const IkSetup& setup,
                                                const std::vector<IkFrameTargets>& frames,
                                                const std::vector<int>& free,
                                                const std::vector<double>& start,
                                                std::array<double, kGroupCount> offset,
                                                const IkOptions& options) {
  constexpr int kPasses = 4;
  // After the first pass (the motion's twist weight, so that no limb starts on a half-turned
  // branch) a weaker twist: where the joints fix a turn they then decide it (each pass leaves
  // a fraction (w / lever)^2 of the offset), and each frame starts from its own solution.
  constexpr double kFitTwistScale = 0.2;
  FrameProblem problem(model, setup, free, start, options.joint_weight, options.twist_weight,
                       options);
  const std::vector<int> spread =
      SpreadFrames(static_cast<int>(frames.size()), options.twist_fit_frames);
  std::vector<std::vector<double>> solved(spread.size(), problem.x());
  for (int pass = 0; pass < kPasses; ++pass) {
    std::vector<std::array<double, kGroupCount>> angle(spread.size()), observability(spread.size());
    for (size_t k = 0; k < spread.size(); ++k) {
      // The first pass starts each frame from the one before; later ones from its own.
      if (pass > 0) problem.x() = solved[k];
      problem.SetFrame(frames[spread[k]], offset, pass == 0 && k == 0 ? kFarPriorScale : 1.0);
      problem.SetTwistScale(pass == 0 ? 1.0 : kFitTwistScale);
      problem.Run(pass == 0 && k == 0 ? options.first_frame_solver : options.solver);
      solved[k] = problem.x();
      KinematicsCache& cache = problem.cache();
      for (int g = 0; g < kGroupCount; ++g) {
        observability[k][g] = TurnObservability(cache, setup, g);
        angle[k][g] = kNaN;
        if (!problem.context().twist_present[g]) continue;
        const auto [e1, e2] = ModelAxes(cache, setup.group_points[g]);
        const Vec3 turned = std::cos(offset[g]) * e2 + std::sin(offset[g]) * e1.cross(e2);
        angle[k][g] = TwistAngleAbout(e1, turned, problem.context().target_e2[g]);
      }
    }
    const std::array<double, kGroupCount> step = WeightedMeanTwist(angle, observability);
    for (int g = 0; g < kGroupCount; ++g) {
      offset[g] = std::remainder(offset[g] + step[g], 2.0 * std::numbers::pi);
    }
  }
  return offset;
}

}  // namespace

namespace {

// Residuals of a solved frame: joint errors (m) and twist errors after the offset (deg).
IkFrameFit EvaluateFrame(FrameProblem& problem, const IkFrameTargets& t,
                         const std::array<double, kGroupCount>& offset) {
  IkFrameFit fit;
  fit.source_frame = t.source_frame;
  KinematicsCache& cache = problem.cache();
  const IkSetup& setup = problem.setup();
  double sum = 0.0;
  int count = 0;
  for (int j = 0; j < kJointCount; ++j) {
    fit.joint_error[j] = kNaN;
    if (!t.joint_present[j]) continue;
    const double e = (cache.Point(setup.joint_point[j]) - t.joints[j]).norm();
    fit.joint_error[j] = e;
    sum += e * e;
    ++count;
    fit.max = std::max(fit.max, e);
  }
  fit.rms = count > 0 ? std::sqrt(sum / count) : 0.0;
  for (int g = 0; g < kGroupCount; ++g) {
    fit.twist_error_deg[g] = kNaN;
    const std::optional<Vec3> target = TargetE2(t, g);
    if (!target || setup.group_points[g][2] < 0) continue;
    const auto [e1, e2] = ModelAxes(cache, setup.group_points[g]);
    const Vec3 turned = std::cos(offset[g]) * e2 + std::sin(offset[g]) * e1.cross(e2);
    fit.twist_error_deg[g] = TwistAngleAbout(e1, turned, *target) * kDegreesPerRadian;
  }
  return fit;
}

void CheckInputs(const DhModel& model, const std::vector<IkFrameTargets>& frames,
                 const IkOptions& options, const std::vector<double>* start_q,
                 const IkSetup& setup) {
  const size_t n = model.dofs.size();
  if (!options.free_dofs.empty() && options.free_dofs.size() != n) {
    throw Error("ik options: free_dofs has " + std::to_string(options.free_dofs.size()) +
                " entries for a model of " + std::to_string(n) + " DOFs");
  }
  if (start_q != nullptr) {
    if (start_q->size() != n) {
      throw Error(ErrorLocation{"", 0, "start"}, "expected " + std::to_string(n) + " DOF values");
    }
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite((*start_q)[i]) || (*start_q)[i] < setup.lower[i] ||
          (*start_q)[i] > setup.upper[i]) {
        throw Error(ErrorLocation{"", 0, model.dofs[i].name},
                    "the start value is not finite or outside the DOF's limits");
      }
    }
  }
  if (std::none_of(frames.begin(), frames.end(),
                   [](const IkFrameTargets& t) { return t.AllJointsPresent(); })) {
    throw Error(ErrorLocation{"", 0, "joints"},
                "no frame holds all 14 joint centres (ik needs at least one)");
  }
}

// Sums over the frames of one error (NaN where it was not measured): its squares, the frames
// measured, and its largest magnitude with the source frame where it first occurs.
struct OverFrames {
  double sum_of_squares = 0.0;
  int frames = 0;
  double max = 0.0;
  int max_frame = 0;

  template <typename Error>
  OverFrames(const std::vector<IkFrameFit>& fits, Error error) {
    for (const IkFrameFit& f : fits) {
      const double x = error(f);
      if (std::isnan(x)) continue;
      sum_of_squares += x * x;
      ++frames;
      if (std::abs(x) > max) {
        max = std::abs(x);
        max_frame = f.source_frame;
      }
    }
  }
  // Root mean square over the frames measured (0 when none was).
  static double Rms(double sum_of_squares, int frames) {
    return frames > 0 ? std::sqrt(sum_of_squares / frames) : 0.0;
  }
  double Rms() const { return Rms(sum_of_squares, frames); }
};

// Per joint, per group and per DOF statistics over the solved frames.
void Summarise(const DhModel& model, const IkSetup& setup, IkResult& r) {
  r.joints.resize(kJointCount);
  double all = 0.0;
  int all_count = 0;
  for (int j = 0; j < kJointCount; ++j) {
    const OverFrames s(r.frames, [j](const IkFrameFit& f) { return f.joint_error[j]; });
    r.joints[j] = {std::string(kJoints[j].name), s.Rms(), s.max, s.max_frame, s.frames};
    all += s.sum_of_squares;
    all_count += s.frames;
    r.max = std::max(r.max, s.max);
  }
  r.rms = OverFrames::Rms(all, all_count);
  r.twist.resize(kGroupCount);
  double twist_all = 0.0;
  int twist_count = 0;
  for (int g = 0; g < kGroupCount; ++g) {
    const OverFrames s(r.frames, [g](const IkFrameFit& f) { return f.twist_error_deg[g]; });
    r.twist[g] = {std::string(kGroups[g].name), r.twist_offset[g] * kDegreesPerRadian, s.Rms(),
                  s.max, s.frames};
    twist_all += s.sum_of_squares;
    twist_count += s.frames;
  }
  r.twist_rms_deg = OverFrames::Rms(twist_all, twist_count);
  const int n = model.DofCount();
  r.dofs.resize(n);
  for (int i = 0; i < n; ++i) {
    IkDofSummary& d = r.dofs[i];
    d.name = model.dofs[i].name;
    d.moves_nothing = setup.moves_nothing[i];
    for (int s = 0; s < r.history.StepCount(); ++s) {
      const double q = r.history.Step(s)[i];
      if (q - setup.lower[i] < kAtLimit || setup.upper[i] - q < kAtLimit) ++d.frames_at_limit;
      if (s == 0) continue;
      const double step = std::abs(q - r.history.Step(s - 1)[i]);
      if (step > d.max_step) {
        d.max_step = step;
        d.max_step_frame = r.source_frames[s];
      }
    }
  }
  for (const IkFrameFit& f : r.frames) {
    for (const int i : f.held_by_prior) ++r.dofs[i].frames_held_by_prior;
  }
}

void AddToTotals(const SolveSummary& frame, bool first, SolveSummary& total) {
  total.iterations += frame.iterations;
  total.initial_cost += frame.initial_cost;
  total.final_cost += frame.final_cost;
  total.time_s += frame.time_s;
  total.residuals = frame.residuals;
  total.parameters = frame.parameters;
  if (first || frame.termination != "CONVERGENCE") {
    if (first || total.termination == "CONVERGENCE") total.termination = frame.termination;
    total.message = frame.message;
  }
}

}  // namespace

IkResult SolveInverseKinematics(const DhModel& model, const std::vector<IkFrameTargets>& frames,
                                const IkOptions& options, const std::vector<double>* start_q) {
  const auto started = std::chrono::steady_clock::now();
  options.Check();
  const IkSetup setup = MakeSetup(model, options);
  CheckInputs(model, frames, options, start_q, setup);
  const int n = model.DofCount();
  std::vector<double> start = start_q != nullptr ? *start_q : std::vector<double>(n, 0.0);
  const std::vector<int> free = FreeDofs(model, setup, options);
  IkResult result;
  result.twist_offset_fitted = !options.twist_offset && options.twist_weight > 0.0;
  result.twist_offset = options.twist_offset.value_or(std::array<double, kGroupCount>{});
  RigidStarts rigid(model, setup, frames, options);
  if (result.twist_offset_fitted) {
    result.twist_offset = BentLimbTwistSeeds(model, setup, frames, free, options, rigid);
  }
  if (start_q == nullptr) {
    start = rigid.At(0);
    StartLimbs(model, setup, frames.front(), free, result.twist_offset, options, start);
  }
  if (result.twist_offset_fitted) {
    result.twist_offset =
        FitTwistOffsets(model, setup, frames, free, start, result.twist_offset, options);
    if (start_q == nullptr) {
      // Again with the fitted offsets: the first frame's branch by its own twist targets.
      start = rigid.At(0);
      StartLimbs(model, setup, frames.front(), free, result.twist_offset, options, start);
    }
  }
  result.history.dof_count = n;
  for (const DhDof& dof : model.dofs) result.history.dof_names.push_back(dof.name);
  result.history.values.reserve(static_cast<size_t>(n) * frames.size());

  FrameProblem problem(model, setup, free, start, options.joint_weight, options.twist_weight,
                       options);
  const int total = static_cast<int>(frames.size());
  for (int f = 0; f < total; ++f) {
    problem.SetFrame(frames[f], result.twist_offset, f == 0 ? kFarPriorScale : 1.0);
    const SolveSummary summary = problem.Run(f == 0 ? options.first_frame_solver : options.solver);
    AddToTotals(summary, f == 0, result.solver);
    if (summary.termination == "NO_CONVERGENCE") ++result.frames_not_converged;
    IkFrameFit fit = EvaluateFrame(problem, frames[f], result.twist_offset);
    fit.iterations = summary.iterations;
    fit.termination = summary.termination;
    for (const int k : problem.WeaklyPinned(options.singular_stiffness)) {
      fit.held_by_prior.push_back(free[k]);
    }
    const std::vector<double>& q = problem.cache().q();
    result.history.values.insert(result.history.values.end(), q.begin(), q.end());
    result.source_frames.push_back(frames[f].source_frame);
    result.frames.push_back(std::move(fit));
    if (options.progress) options.progress(f + 1, total);
  }
  Summarise(model, setup, result);
  result.solver.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace mannequin
