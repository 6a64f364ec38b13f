// Peer cross-check of ComputeDofFrames against Orocos KDL (test-only dependency): every DOF
// frame of the golden chain and of random chains and trees, both DH conventions.
//
// KDL chains are serial, so a tree model is checked branch by branch: one KDL chain from the
// base to each leaf, and every DOF on that path compared.
//
// Standard DH: KDL Segment(Joint(RotZ|TransZ), Frame::DH(a, alpha, d, theta)) has pose
// Rz(q) Rz(theta) Tz(d) Tx(a) Rx(alpha) (resp. Tz(q) ...), our T_i exactly.
// Modified DH (Craig): T_i = Rx(alpha) Tx(a) Rz(theta + q) Tz(d). KDL's joint sits at the
// start of the segment, so the joint is a RotAxis/TransAxis joint along M z through M's
// origin, M = Rx(alpha) Tx(a): its pose M Rz(q) M^-1 times Frame::DH_Craig1989 gives
// M Rz(q) Rz(theta) Tz(d) = T_i.
#include <gtest/gtest.h>

#include <cstdio>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <numbers>
#include <random>

#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "kinematics/forward_kinematics.h"
#include "tests/kinematics/kdl_segment.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// Both implementations compose the same rotations in double; over 40 links with lengths up
// to 1 m the rounding differences stay near 1e-14.
constexpr double kAgreement = 1e-12;

// Largest absolute difference between our frame and KDL's (rotation and origin entries).
double FrameDifference(const RigidTransform<double>& ours, const KDL::Frame& kdl) {
  double worst = 0.0;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(ours.rotation(r, c) - kdl.M(r, c)));
    worst = std::max(worst, std::abs(ours.translation[r] - kdl.p[r]));
  }
  return worst;
}

// Compares every DOF frame of `model` at `q` with KDL, one chain per leaf; returns the worst
// difference seen. Every DOF is covered (each lies on some base-to-leaf path).
double WorstDifferenceToKdl(const DhModel& model, const std::vector<double>& q) {
  const auto frames = DofFrames(model, q);
  std::vector<bool> has_child(model.dofs.size(), false);
  for (const auto& dof : model.dofs) {
    if (dof.parent >= 0) has_child[dof.parent] = true;
  }
  std::vector<bool> covered(model.dofs.size(), false);
  double worst = 0.0;
  for (int leaf = 0; leaf < model.DofCount(); ++leaf) {
    if (has_child[leaf]) continue;
    std::vector<int> path;  // base ... leaf
    for (int i = leaf; i != -1; i = model.dofs[i].parent) path.insert(path.begin(), i);
    KDL::Chain chain;
    KDL::JntArray kdl_q(static_cast<unsigned>(path.size()));
    for (std::size_t k = 0; k < path.size(); ++k) {
      chain.addSegment(KdlSegment(model.convention, model.dofs[path[k]]));
      kdl_q(k) = q[path[k]];
    }
    KDL::ChainFkSolverPos_recursive solver(chain);
    std::vector<KDL::Frame> kdl_frames(path.size());
    EXPECT_GE(solver.JntToCart(kdl_q, kdl_frames), 0);
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double diff = FrameDifference(frames[path[k]], kdl_frames[k]);
      EXPECT_LT(diff, kAgreement) << "DOF " << model.dofs[path[k]].name << " (path to "
                                  << model.dofs[leaf].name << ")";
      worst = std::max(worst, diff);
      covered[path[k]] = true;
    }
  }
  for (int i = 0; i < model.DofCount(); ++i) EXPECT_TRUE(covered[i]) << model.dofs[i].name;
  return worst;
}

// A random model of `n` DOFs: random d, a in [-1, 1] m, alpha and theta in [-pi, pi] with
// the exact values 0 and +-pi/2 mixed in (they dominate real skeletons), random types.
// `tree`: each DOF's parent is a random earlier DOF or the base, and the file order is
// shuffled so parents may come after their children.
DhModel RandomModel(std::mt19937& rng, int n, DhConvention convention, bool tree) {
  std::uniform_real_distribution<double> length(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_int_distribution<int> pick(0, 5);
  const double special[] = {0.0, std::numbers::pi / 2, -std::numbers::pi / 2};
  auto random_angle = [&] { return pick(rng) < 3 ? special[pick(rng) % 3] : angle(rng); };
  std::vector<int> parent_in_build(n);
  for (int i = 0; i < n; ++i) {
    parent_in_build[i] = tree ? std::uniform_int_distribution<int>(-1, i - 1)(rng) : i - 1;
  }
  std::vector<int> file_position(n);  // build index -> file index
  for (int i = 0; i < n; ++i) file_position[i] = i;
  if (tree) std::shuffle(file_position.begin(), file_position.end(), rng);
  DhModel model;
  model.name = "random";
  model.convention = convention;
  model.dofs.resize(n);
  for (int i = 0; i < n; ++i) {
    DhDof& dof = model.dofs[file_position[i]];
    dof.name = "dof_" + std::to_string(i);
    dof.parent = parent_in_build[i] < 0 ? -1 : file_position[parent_in_build[i]];
    dof.type = pick(rng) < 2 ? DofType::kPrismatic : DofType::kRevolute;
    dof.d = pick(rng) == 0 ? 0.0 : length(rng);
    dof.a = pick(rng) == 0 ? 0.0 : length(rng);
    dof.alpha = random_angle();
    dof.theta = random_angle();
  }
  model.Finalize();
  return model;
}

std::vector<double> RandomQ(std::mt19937& rng, const DhModel& model) {
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> shift(-0.5, 0.5);
  std::vector<double> q;
  for (const auto& dof : model.dofs) {
    q.push_back(dof.type == DofType::kRevolute ? angle(rng) : shift(rng));
  }
  return q;
}

TEST(KdlCrossCheck, GoldenChainEveryFrame) {
  const std::string model_path = testing::FixturePath("dh/golden_right_arm.yaml");
  const DhModel model = ReadDhModelFile(model_path);
  const JointAngleHistory history =
      ReadJointAngleHistory(testing::FixturePath("dh/golden_first_step.angles"), model);
  const std::vector<double> q(history.Step(0), history.Step(0) + model.DofCount());
  WorstDifferenceToKdl(model, q);
  // The same rows read as Craig's convention are a different chain; KDL agrees there too.
  DhModel modified = model;
  modified.convention = DhConvention::kModified;
  modified.Finalize();
  WorstDifferenceToKdl(modified, q);
}

TEST(KdlCrossCheck, FullBodyTreeEveryBranch) {
  const DhModel model = ReadDhModelFile(testing::FixturePath("dh/full_body.yaml"));
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) WorstDifferenceToKdl(model, RandomQ(rng, model));
}

TEST(KdlCrossCheck, RandomChainsBothConventions) {
  std::mt19937 rng(20261214);
  for (const DhConvention convention : {DhConvention::kStandard, DhConvention::kModified}) {
    double worst = 0.0;
    for (int n = 1; n <= 40; ++n) {
      for (int trial = 0; trial < 5; ++trial) {
        const DhModel model = RandomModel(rng, n, convention, /*tree=*/false);
        worst = std::max(worst, WorstDifferenceToKdl(model, RandomQ(rng, model)));
      }
    }
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", worst);
    RecordProperty(convention == DhConvention::kStandard ? "worst_standard" : "worst_modified",
                   text);
    EXPECT_LT(worst, kAgreement);
  }
}

TEST(KdlCrossCheck, RandomTreesBothConventions) {
  std::mt19937 rng(42);
  for (const DhConvention convention : {DhConvention::kStandard, DhConvention::kModified}) {
    for (int n = 1; n <= 40; n += 3) {
      for (int trial = 0; trial < 3; ++trial) {
        const DhModel model = RandomModel(rng, n, convention, /*tree=*/true);
        WorstDifferenceToKdl(model, RandomQ(rng, model));
      }
    }
  }
}

TEST(KdlCrossCheck, ExplicitLengthArraysReplaceModelLengths) {
  // The calibration path: d and a passed as arrays instead of the model's values.
  std::mt19937 rng(3);
  DhModel model = RandomModel(rng, 12, DhConvention::kStandard, /*tree=*/true);
  const std::vector<double> q = RandomQ(rng, model);
  std::vector<double> d, a;
  std::uniform_real_distribution<double> length(-1.0, 1.0);
  for (int i = 0; i < model.DofCount(); ++i) {
    d.push_back(length(rng));
    a.push_back(length(rng));
  }
  std::vector<RigidTransform<double>> frames(model.dofs.size());
  ComputeDofFrames<double>(model, q.data(), d.data(), a.data(), frames.data());
  for (int i = 0; i < model.DofCount(); ++i) {
    model.dofs[i].d = d[i];
    model.dofs[i].a = a[i];
  }
  model.Finalize();
  const auto expected = DofFrames(model, q);
  for (int i = 0; i < model.DofCount(); ++i) {
    EXPECT_EQ(frames[i].Matrix(), expected[i].Matrix()) << i;  // same arithmetic, bit-exact
  }
  WorstDifferenceToKdl(model, q);
}

TEST(KdlCrossCheck, TemplatedOnTheScalar) {
  // long double runs the same code as a Ceres Jet would; it agrees with double.
  std::mt19937 rng(11);
  const DhModel model = RandomModel(rng, 30, DhConvention::kModified, /*tree=*/true);
  const std::vector<double> q = RandomQ(rng, model);
  const std::vector<long double> q_long(q.begin(), q.end());
  std::vector<RigidTransform<long double>> frames(model.dofs.size());
  ComputeDofFrames<long double>(model, q_long.data(), nullptr, nullptr, frames.data());
  const auto expected = DofFrames(model, q);
  for (int i = 0; i < model.DofCount(); ++i) {
    EXPECT_LT((frames[i].Matrix().cast<double>() - expected[i].Matrix()).cwiseAbs().maxCoeff(),
              kAgreement);
  }
}

}  // namespace
}  // namespace mannequin
