#include "retarget/retarget_trunk.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>

#include "body/body_model.h"
#include "kinematics/forward_kinematics.h"
#include "retarget/retarget_root.h"

namespace mannequin {
namespace {

std::vector<bool> AncestorsOrSelf(const DhModel& model, int dof) {
  std::vector<bool> on(model.DofCount(), false);
  for (int k = dof; k >= 0; k = model.dofs[k].parent) on[k] = true;
  return on;
}

int PointDof(const DhModel& model, int joint) {
  const DhControlPoint* p = model.FindControlPoint(kJoints[joint].name);
  return p == nullptr ? -1 : p->dof;
}

// The deepest DOF that is an ancestor-or-self of every DOF in `dofs`.
int CommonAncestor(const DhModel& model, const std::vector<int>& dofs) {
  std::vector<int> count(model.DofCount(), 0);
  for (int d : dofs) {
    const std::vector<bool> on = AncestorsOrSelf(model, d);
    for (int i = 0; i < model.DofCount(); ++i) count[i] += on[i] ? 1 : 0;
  }
  for (int k = dofs.front(); k >= 0; k = model.dofs[k].parent) {
    if (count[k] == static_cast<int>(dofs.size())) return k;
  }
  return -1;
}

// Whether turning DOF `dof` (q = 0 elsewhere) leaves the point `p`, carried by its frame, in
// place: its axis passes through p.
bool TurnsAbout(const DhModel& model, int dof, const Eigen::Vector3d& p_in_model) {
  std::vector<double> q(model.DofCount(), 0.0);
  const RigidTransform<double> rest = DofFrames(model, q)[dof];
  const Eigen::Vector3d local = rest.rotation.transpose() * (p_in_model - rest.translation);
  q[dof] = 0.1;
  const RigidTransform<double> turned = DofFrames(model, q)[dof];
  return (turned * local - p_in_model).norm() < 1e-6;
}

Eigen::Matrix3d TorsoFrame(const std::array<Eigen::Vector3d, kJointCount>& j) {
  const Eigen::Vector3d e1 = (j[kNeckJoint] - j[kPelvisTorsoJoint]).normalized();
  const Eigen::Vector3d lateral = j[kLeftShoulderJoint] - j[kRightShoulderJoint];
  const Eigen::Vector3d e2 = (lateral - lateral.dot(e1) * e1).normalized();
  Eigen::Matrix3d f;
  f << e1, e2, e1.cross(e2);
  return f;
}

// Gauss-Newton on three DOFs of `row` (starting from their values there) towards a zero of
// `residual` (a rotation error, 3-vector).
template <typename Residual>
double SolveThree(const std::array<int, 3>& dofs, const Residual& residual, double* row) {
  constexpr double kStep = 1e-7;
  constexpr int kIterations = 12;
  Eigen::Vector3d error = residual(row);
  for (int it = 0; it < kIterations && error.norm() > 1e-10; ++it) {
    Eigen::Matrix3d jacobian;
    for (int c = 0; c < 3; ++c) {
      row[dofs[c]] += kStep;
      jacobian.col(c) = (residual(row) - error) / kStep;
      row[dofs[c]] -= kStep;
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(jacobian);
    if (lu.rank() < 3) break;  // the axes are aligned (gimbal): keep what we have
    const Eigen::Vector3d step = lu.solve(-error);
    for (int c = 0; c < 3; ++c) row[dofs[c]] += step[c];
    error = residual(row);
  }
  return error.norm();
}

Eigen::Vector3d RotationError(const Eigen::Matrix3d& wanted, const Eigen::Matrix3d& got) {
  const Eigen::AngleAxisd error(wanted.transpose() * got);
  return error.angle() * error.axis();
}

// The first three revolute DOFs on the path from `from` (exclusive) down to `to` (inclusive)
// whose axes pass through `point` at neutral (-1 entries when there are fewer): the ball
// joint there.
std::array<int, 3> BallAt(const DhModel& model, int from, int to, const Eigen::Vector3d& point) {
  std::vector<int> path;
  for (int k = to; k >= 0 && k != from; k = model.dofs[k].parent) path.push_back(k);
  std::reverse(path.begin(), path.end());
  std::array<int, 3> out{-1, -1, -1};
  int n = 0;
  for (int k : path) {
    if (n < 3 && model.dofs[k].type == DofType::kRevolute && TurnsAbout(model, k, point)) {
      out[n++] = k;
    }
  }
  return out;
}

}  // namespace

RigidTrunk FindRigidTrunk(const DhModel& model) {
  RigidTrunk trunk;
  const std::vector<int> hips = {PointDof(model, kRightHipJoint), PointDof(model, kLeftHipJoint)};
  const std::vector<int> upper = {PointDof(model, kNeckJoint), PointDof(model, kRightShoulderJoint),
                                  PointDof(model, kLeftShoulderJoint)};
  const int pelvis_torso = PointDof(model, kPelvisTorsoJoint);
  for (int d : {hips[0], hips[1], upper[0], upper[1], upper[2], pelvis_torso}) {
    if (d < 0) return trunk;
  }
  const int pelvis = CommonAncestor(model, hips);
  const int torso = CommonAncestor(model, upper);
  if (pelvis < 0 || torso < 0) return trunk;
  const std::vector<double> q(model.DofCount(), 0.0);
  const DhControlPoint& pt = *model.FindControlPoint(kJoints[kPelvisTorsoJoint].name);
  const Eigen::Vector3d pivot = ControlPointInModel(DofFrames(model, q).data(), pt);
  const std::vector<bool> below = AncestorsOrSelf(model, pelvis);
  std::vector<int> spine;
  for (int k = torso; k >= 0 && !below[k]; k = model.dofs[k].parent) spine.push_back(k);
  std::reverse(spine.begin(), spine.end());
  int pivots = 0;
  for (int k : spine) {
    if (model.dofs[k].type == DofType::kRevolute && pivots < 3 && TurnsAbout(model, k, pivot)) {
      trunk.pivot_dofs[pivots++] = k;
    } else {
      trunk.held.push_back(k);
    }
  }
  trunk.found = pivots == 3;
  for (int side = 0; side < kSideCount; ++side) {
    const DhControlPoint& shoulder = *model.FindControlPoint(kJoints[kShoulderJoints[side]].name);
    trunk.shoulder_dofs[side] = BallAt(model, torso, PointDof(model, kWristJoints[side]),
                                       ControlPointInModel(DofFrames(model, q).data(), shoulder));
    if (trunk.shoulder_dofs[side][2] < 0) trunk.found = false;
  }
  return trunk;
}

double MakeTrunkRigid(const DhModel& source, const JointAngleHistory& source_history,
                      const DhModel& target, const RigidTrunk& trunk, JointAngleHistory& history) {
  if (!trunk.found) return 0.0;
  const std::vector<double> neutral(target.DofCount(), 0.0);
  const Eigen::Matrix3d source_rest = TorsoFrame(JointCentresAt(source, neutral.data()));
  const Eigen::Matrix3d target_rest = TorsoFrame(JointCentresAt(target, neutral.data()));
  const JointAngleHistory original = source_history;  // `history` may be the same object
  std::array<double, 3> previous{};
  double worst = 0.0;
  for (int f = 0; f < history.StepCount(); ++f) {
    const Eigen::Matrix3d wanted = TorsoFrame(JointCentresAt(source, original.Step(f))) *
                                   source_rest.transpose() * target_rest;
    double* row = history.Step(f);
    for (int dof : trunk.held) row[dof] = 0.0;
    for (int c = 0; c < 3; ++c) row[trunk.pivot_dofs[c]] = previous[c];
    const auto torso_error = [&](const double* q) {
      return RotationError(wanted, TorsoFrame(JointCentresAt(target, q)));
    };
    worst = std::max(worst, SolveThree(trunk.pivot_dofs, torso_error, row));
    for (int c = 0; c < 3; ++c) previous[c] = row[trunk.pivot_dofs[c]];
    // The arms keep the world orientation they had: their shoulders absorb the torso's change.
    const std::vector<RigidTransform<double>> before = DofFrames(
        target, std::vector<double>(original.Step(f), original.Step(f) + target.DofCount()));
    for (int side = 0; side < kSideCount; ++side) {
      const int arm = trunk.shoulder_dofs[side][2];
      const auto arm_error = [&](const double* q) {
        return RotationError(
            before[arm].rotation,
            DofFrames(target, std::vector<double>(q, q + target.DofCount()))[arm].rotation);
      };
      SolveThree(trunk.shoulder_dofs[side], arm_error, row);
    }
  }
  return worst;
}

}  // namespace mannequin
