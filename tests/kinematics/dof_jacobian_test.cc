// The analytic point Jacobian (kinematics/dof_jacobian.h) against Orocos KDL's
// ChainJntToJacSolver (peer) and central differences of FK, both DH conventions.
#include "kinematics/dof_jacobian.h"

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <numbers>
#include <random>

#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "tests/kinematics/kdl_segment.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// The bar for J^T f against KDL: both are sums of cross products of the same frames in
// double, so over 40 links of up to 1 m and unit forces the differences stay near 1e-14.
constexpr double kKdlAgreement = 1e-9;

DhModel RandomChain(std::mt19937& rng, int n, DhConvention convention) {
  std::uniform_real_distribution<double> length(-1.0, 1.0),
      angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_int_distribution<int> pick(0, 5);
  DhModel model;
  model.name = "random";
  model.convention = convention;
  for (int i = 0; i < n; ++i) {
    DhDof dof;
    dof.name = "dof_" + std::to_string(i);
    dof.parent = i - 1;
    dof.type = pick(rng) < 2 ? DofType::kPrismatic : DofType::kRevolute;
    dof.d = length(rng);
    dof.a = length(rng);
    dof.alpha = pick(rng) < 3 ? std::numbers::pi / 2 * (pick(rng) % 3 - 1) : angle(rng);
    dof.theta = angle(rng);
    model.dofs.push_back(dof);
  }
  model.Finalize();
  return model;
}

// max |J^T f (ours) - J^T f (KDL)| for a point at `offset` in the last DOF's frame.
double WorstToKdl(const DhModel& model, const std::vector<double>& q, const Eigen::Vector3d& offset,
                  const Eigen::Vector3d& f) {
  const int n = model.DofCount();
  KDL::Chain chain;
  KDL::JntArray kdl_q(n);
  for (int i = 0; i < n; ++i) {
    chain.addSegment(KdlSegment(model.convention, model.dofs[i]));
    kdl_q(i) = q[i];
  }
  // A fixed segment carries the point: KDL's Jacobian is the tip's twist at the tip origin.
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None),
                                KDL::Frame(KDL::Vector(offset.x(), offset.y(), offset.z()))));
  KDL::ChainJntToJacSolver solver(chain);
  KDL::Jacobian kdl_jacobian(n);
  EXPECT_GE(solver.JntToJac(kdl_q, kdl_jacobian), 0);
  const auto frames = DofFrames(model, q);
  Eigen::Matrix3Xd ours = Eigen::Matrix3Xd::Zero(3, n);
  AddPointJacobian(model, frames.data(), n - 1, frames[n - 1] * offset, ours);
  const Eigen::VectorXd ours_tau = ours.transpose() * f;
  const Eigen::VectorXd kdl_tau = kdl_jacobian.data.topRows(3).transpose() * f;
  return (ours_tau - kdl_tau).cwiseAbs().maxCoeff();
}

TEST(DofJacobian, TransposeTimesForceMatchesKdlOnGoldenArm) {
  const DhModel model = ReadDhModelFile(testing::FixturePath("dh/golden_right_arm.yaml"));
  const JointAngleHistory history =
      ReadJointAngleHistory(testing::FixturePath("dh/golden_first_step.angles"), model);
  const std::vector<double> q(history.Step(0), history.Step(0) + model.DofCount());
  EXPECT_LT(WorstToKdl(model, q, Eigen::Vector3d(0.02, -0.05, 0.08), Eigen::Vector3d(0, -10, 3)),
            kKdlAgreement);
}

TEST(DofJacobian, TransposeTimesForceMatchesKdlOnRandomChains) {
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> unit(-1.0, 1.0),
      angle(-std::numbers::pi, std::numbers::pi);
  double worst = 0.0;
  for (const DhConvention convention : {DhConvention::kStandard, DhConvention::kModified}) {
    for (int n = 1; n <= 40; n += 3) {
      for (int trial = 0; trial < 4; ++trial) {
        const DhModel model = RandomChain(rng, n, convention);
        std::vector<double> q;
        for (const auto& dof : model.dofs)
          q.push_back(dof.type == DofType::kRevolute ? angle(rng) : 0.5 * unit(rng));
        const Eigen::Vector3d offset(unit(rng), unit(rng), unit(rng));
        const Eigen::Vector3d f(unit(rng), unit(rng), unit(rng));
        worst = std::max(worst, WorstToKdl(model, q, offset, f));
      }
    }
  }
  RecordProperty("worst_abs", std::to_string(worst));
  EXPECT_LT(worst, kKdlAgreement);
}

TEST(DofJacobian, ControlPointColumnsEqualCentralDifferencesOnFullBody) {
  const DhModel model = ReadDhModelFile(testing::FixturePath("dh/full_body.yaml"));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-0.8, 0.8);
  std::vector<double> q;
  for (int i = 0; i < model.DofCount(); ++i) q.push_back(angle(rng));
  const auto frames = DofFrames(model, q);
  // h = 1e-5: truncation error ~h^2 |p'''| ~ 1e-10 m, rounding ~1e-16 / h ~ 1e-11.
  const double h = 1e-5;
  for (const DhControlPoint& point : model.control_points) {
    const Eigen::Matrix3Xd jacobian = ControlPointJacobianInScan(model, frames.data(), point);
    for (int j = 0; j < model.DofCount(); ++j) {
      std::vector<double> plus = q, minus = q;
      plus[j] += h;
      minus[j] -= h;
      const Eigen::Vector3d difference =
          (ControlPointInScan(model, DofFrames(model, plus).data(), point) -
           ControlPointInScan(model, DofFrames(model, minus).data(), point)) /
          (2 * h);
      EXPECT_LT((jacobian.col(j) - difference).norm(), 1e-8)
          << point.name << " / " << model.dofs[j].name;
    }
  }
}

}  // namespace
}  // namespace mannequin
