#include "retarget/retarget_root.h"

#include <Eigen/QR>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {
namespace {

const DhControlPoint& RequiredJoint(const DhModel& model, int joint) {
  return model.RequireControlPoint(kJoints[joint].name);
}

void CheckHistory(const DhModel& model, const JointAngleHistory& history) {
  if (history.dof_count != model.DofCount()) {
    throw Error("joint-angle history has " + std::to_string(history.dof_count) +
                " values per step, DH model '" + model.name + "' has " +
                std::to_string(model.DofCount()) + " DOFs");
  }
}

Eigen::Vector3d MidHips(const DhModel& model, const std::vector<RigidTransform<double>>& frames) {
  return 0.5 * (ControlPointInScan(model, frames.data(), RequiredJoint(model, kRightHipJoint)) +
                ControlPointInScan(model, frames.data(), RequiredJoint(model, kLeftHipJoint)));
}

}  // namespace

std::array<Eigen::Vector3d, kJointCount> JointCentresAt(const DhModel& model, const double* q) {
  std::vector<RigidTransform<double>> frames(model.dofs.size());
  ComputeDofFrames<double>(model, q, nullptr, nullptr, frames.data());
  std::array<Eigen::Vector3d, kJointCount> out;
  for (int j = 0; j < kJointCount; ++j) {
    const DhControlPoint* point = model.FindControlPoint(kJoints[j].name);
    out[j] = point == nullptr ? Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN())
                              : Eigen::Vector3d(ControlPointInScan(model, frames.data(), *point));
  }
  return out;
}

std::vector<Eigen::Vector3d> JointTrack(const DhModel& model, const JointAngleHistory& history,
                                        int joint) {
  CheckHistory(model, history);
  const DhControlPoint& point = RequiredJoint(model, joint);
  std::vector<RigidTransform<double>> frames(model.dofs.size());
  std::vector<Eigen::Vector3d> track;
  track.reserve(history.StepCount());
  for (int step = 0; step < history.StepCount(); ++step) {
    ComputeDofFrames<double>(model, history.Step(step), nullptr, nullptr, frames.data());
    track.push_back(ControlPointInScan(model, frames.data(), point));
  }
  return track;
}

double NeutralHipAboveAnkle(const DhModel& model) {
  const std::vector<double> neutral(model.DofCount(), 0.0);
  const std::vector<RigidTransform<double>> frames = DofFrames(model, neutral);
  double sum = 0.0;
  for (int side = 0; side < kSideCount; ++side) {
    const double hip_z =
        ControlPointInScan(model, frames.data(), RequiredJoint(model, kHipJoints[side])).z();
    const double ankle_z =
        ControlPointInScan(model, frames.data(), RequiredJoint(model, kAnkleJoints[side])).z();
    if (!(hip_z - ankle_z > 0.0)) {
      throw Error(model.control_points_location,
                  "DH model '" + model.name + "': the " + std::string(kSidePrefixes[side]) +
                      "ankle is not below the hip in the neutral posture");
    }
    sum += hip_z - ankle_z;
  }
  return sum / kSideCount;
}

std::vector<int> RootTranslationDofs(const DhModel& model) {
  std::vector<int> out;
  for (int i = 0; i < model.DofCount(); ++i) {
    bool root = true;
    for (int k = i; k >= 0 && root; k = model.dofs[k].parent) {
      root = model.dofs[k].type == DofType::kPrismatic;
    }
    if (root) out.push_back(i);
  }
  return out;
}

JointAngleHistory ScaleRootTranslation(const DhModel& source, const JointAngleHistory& history,
                                       const DhModel& target,
                                       const JointAngleHistory& target_angles, double scale,
                                       double floor_z) {
  CheckHistory(source, history);
  CheckHistory(target, target_angles);
  if (history.StepCount() != target_angles.StepCount()) {
    throw Error("the source's and the target's histories differ in step count");
  }
  const std::vector<int> translation = RootTranslationDofs(target);
  // Each root translation moves the hips along a fixed scan direction (no rotation above it):
  // its column of A, found by moving it one metre from neutral.
  Eigen::MatrixXd along(3, translation.size());
  std::vector<double> q(target.DofCount(), 0.0);
  const Eigen::Vector3d neutral = MidHips(target, DofFrames(target, q));
  for (std::size_t c = 0; c < translation.size(); ++c) {
    q[translation[c]] = 1.0;
    along.col(c) = MidHips(target, DofFrames(target, q)) - neutral;
    q[translation[c]] = 0.0;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> solve(along);
  if (solve.rank() < 3) {
    throw Error(ErrorLocation{target.name, 0, "dofs"},
                "the model's root translation (prismatic DOFs at the base) does not move the hips "
                "in three directions; the motion's root cannot be scaled");
  }

  JointAngleHistory out = target_angles;
  std::vector<RigidTransform<double>> frames(target.dofs.size());
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  for (int step = 0; step < history.StepCount(); ++step) {
    ComputeDofFrames<double>(source, history.Step(step), nullptr, nullptr, frames.data());
    const Eigen::Vector3d source_hips = MidHips(source, frames);
    if (step == 0) pivot = {source_hips.x(), source_hips.y(), floor_z};
    const Eigen::Vector3d wanted = pivot + scale * (source_hips - pivot);
    ComputeDofFrames<double>(target, out.Step(step), nullptr, nullptr, frames.data());
    const Eigen::VectorXd change = solve.solve(wanted - MidHips(target, frames));
    double* row = out.Step(step);
    for (std::size_t c = 0; c < translation.size(); ++c) row[translation[c]] += change[c];
  }
  return out;
}

double NeutralJointLever(const DhModel& model, int dof) {
  constexpr double kStep = 1e-6;  // rad or m: far below any lever's curvature, far above rounding
  std::vector<double> q(model.DofCount(), 0.0);
  const auto at_rest = JointCentresAt(model, q.data());
  q[dof] = kStep;
  const auto moved = JointCentresAt(model, q.data());
  double lever = 0.0;
  for (int j = 0; j < kJointCount; ++j) {
    if (at_rest[j].allFinite()) lever = std::max(lever, (moved[j] - at_rest[j]).norm() / kStep);
  }
  return lever;
}

std::vector<int> DofsUnseenBySource(const DhModel& source, const DhModel& target, double lever) {
  if (source.DofCount() != target.DofCount()) {
    throw Error("DH models '" + source.name + "' and '" + target.name + "' differ in DOF count");
  }
  std::vector<int> out;
  for (int i = 0; i < source.DofCount(); ++i) {
    if (NeutralJointLever(source, i) < lever && NeutralJointLever(target, i) >= lever) {
      out.push_back(i);
    }
  }
  return out;
}

}  // namespace mannequin
