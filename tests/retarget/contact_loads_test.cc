// Clothing loads through the kinematics (retarget/contact_loads.h, retarget/node_rates.h):
// virtual work against FK differences, statics by hand, work, group wrenches.
#include "retarget/contact_loads.h"

#include <gtest/gtest.h>

#include <random>

#include "body/body_model.h"
#include "io/legacy/mannequin_directory.h"
#include "io/model/dh_model_file.h"
#include "kinematics/dof_jacobian.h"
#include "retarget/dh_control_points.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

std::vector<BodySegment> FixtureSegments() {
  const MannequinSegments segments = ReadMannequinDirectory(testing::FixturePath("mannequin"));
  std::vector<BodySegment> out(segments.begin(), segments.end());
  for (BodySegment& s : out) s.mesh = s.WorldMesh();
  return out;
}

DhModel FullBody() { return ReadDhModelFile(testing::FixturePath("dh/full_body.yaml")); }

JointAngleHistory HistoryOf(const DhModel& model, const std::vector<std::vector<double>>& rows) {
  JointAngleHistory history;
  history.dof_count = model.DofCount();
  for (const auto& row : rows) history.values.insert(history.values.end(), row.begin(), row.end());
  return history;
}

ContactTorques TorquesAt(const DhModel& model, const JointAngleHistory& history,
                         const std::vector<BodySegment>& segments,
                         const std::vector<NodalForce>& forces, ContactBody** body_out = nullptr) {
  static std::unique_ptr<ContactBody> body;
  const DhControlPointResult motion = DhControlPoints(model, history);
  body = std::make_unique<ContactBody>(segments, motion.series);
  if (body_out) *body_out = body.get();
  return ComputeContactTorques(model, history, *body,
                               SortForcesByFrame(forces, history.StepCount()));
}

// tau . dq = sum_n f_n . dp_n, dp_n from FK at q +- eps dq (central differences), for random
// q, dq and forces on every group. eps = 1e-5: the difference's truncation error is
// ~eps^2 |p'''| ~ 1e-10 of |dp|, its rounding ~1e-16 / eps ~ 1e-11; the bar is 1e-6.
TEST(ContactTorques, VirtualWorkEqualsForcesTimesFkDisplacements) {
  const DhModel model = FullBody();
  const std::vector<BodySegment> segments = FixtureSegments();
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double eps = 1e-5;
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> q(model.DofCount()), dq(model.DofCount());
    for (int i = 0; i < model.DofCount(); ++i) {
      const bool prismatic = model.dofs[i].type == DofType::kPrismatic;
      q[i] = (prismatic ? 0.1 : 0.5) * unit(rng);
      dq[i] = unit(rng);
    }
    std::vector<double> plus = q, minus = q;
    for (int i = 0; i < model.DofCount(); ++i) {
      plus[i] += eps * dq[i];
      minus[i] -= eps * dq[i];
    }
    std::vector<NodalForce> forces;
    for (int s = 0; s < kSegmentCount; ++s) {
      for (int repeat = 0; repeat < 5; ++repeat) {
        const int nodes = static_cast<int>(segments[s].mesh.nodes.size());
        forces.push_back({0, s, static_cast<int>(rng() % nodes),
                          Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 10.0});
      }
    }
    ContactBody* body = nullptr;
    const ContactTorques t =
        TorquesAt(model, HistoryOf(model, {q, plus, minus}), segments, forces, &body);
    const double virtual_work =
        t.tau.col(0).dot(Eigen::Map<const Eigen::VectorXd>(dq.data(), dq.size()));
    double expected = 0.0, scale = 0.0;
    for (const NodalForce& f : forces) {
      const Eigen::Vector3d dp =
          (body->NodePosition(1, f.segment, f.node) - body->NodePosition(2, f.segment, f.node)) /
          (2 * eps);
      expected += f.force.dot(dp);
      scale += std::abs(f.force.dot(dp));
    }
    EXPECT_NEAR(virtual_work, expected, 1e-6 * scale) << "trial " << trial;
  }
}

// 10 N straight down on a right-hand node, arms horizontal (q = 0 is the T-pose, the arm along
// -y). By hand, each DOF j gets z_j . (r x F) with r from a point of its axis. In the fixture
// skeleton (as in SPEC 5.1's arm) r_shoulder_3 turns about the frontal axis through the
// shoulder joint centre: tau = |r x F| about that axis = 10 N x the lateral lever arm;
// r_shoulder_1 about a frontal axis through the clavicle's end (r_shoulder_2's a = 0.15755 m
// further in), r_shoulder_2 about the vertical (parallel to F: no torque). No left-arm DOF
// sees anything.
TEST(ContactTorques, StaticsByHandTenNewtonsOnTheRightHand) {
  const DhModel model = FullBody();
  const std::vector<BodySegment> segments = FixtureSegments();
  const std::vector<double> q(model.DofCount(), 0.0);
  const int hand = *SegmentIndex("right_hand");
  const int node = static_cast<int>(segments[hand].mesh.nodes.size()) / 2;
  const Eigen::Vector3d force(0, 0, -10);
  ContactBody* body = nullptr;
  const ContactTorques t =
      TorquesAt(model, HistoryOf(model, {q, q}), segments, {{0, hand, node, force}}, &body);
  const Eigen::Vector3d p = body->NodePosition(0, hand, node);
  const auto frames = DofFrames(model, q);
  const Eigen::Vector3d centre =
      ControlPointInScan(model, frames.data(), *model.FindControlPoint("right_shoulder"));
  auto axis_in_scan = [&](const char* name) {
    const DofAxis axis = DofJointAxis(model, frames.data(), model.DofIndex(name));
    return std::pair<Eigen::Vector3d, Eigen::Vector3d>(model.scan_from_model * axis.direction,
                                                       model.scan_from_model * axis.pivot);
  };
  auto tau = [&](const char* name) { return t.tau(model.DofIndex(name), 0); };
  // Rounding of the DH angles (cos(pi/2) ~ 6e-17) leaves ~1e-15 in the axes.
  constexpr double kRounding = 1e-9;
  const auto [z3, pivot3] = axis_in_scan("r_shoulder_3");
  EXPECT_LT((z3 - Eigen::Vector3d::UnitX()).norm(), kRounding);
  EXPECT_LT((pivot3 - centre).norm(), kRounding);
  const double lever = centre.y() - p.y();  // lateral distance from the shoulder centre
  EXPECT_GT(lever, 0.4);                    // the hand is well out to the right
  EXPECT_NEAR(tau("r_shoulder_3"), 10.0 * lever, kRounding);
  EXPECT_NEAR(tau("r_shoulder_3"), (p - centre).cross(force).x(), kRounding);
  const auto [z1, pivot1] = axis_in_scan("r_shoulder_1");
  EXPECT_LT((z1 - Eigen::Vector3d::UnitX()).norm(), kRounding);
  EXPECT_NEAR(tau("r_shoulder_1"), 10.0 * (pivot1.y() - p.y()), kRounding);
  const auto [z2, pivot2] = axis_in_scan("r_shoulder_2");
  EXPECT_LT((z2 - Eigen::Vector3d::UnitZ()).norm(), kRounding);
  EXPECT_NEAR(tau("r_shoulder_2"), 0.0, kRounding);
  for (int j = 0; j < model.DofCount(); ++j) {
    const std::string& name = model.dofs[j].name;
    if (name.rfind("l_", 0) == 0) {
      EXPECT_EQ(t.tau(j, 0), 0.0) << name;
    }
  }
}

TEST(ContactTorques, WorkIsTrapezoidalIntegralOfPower) {
  const DhModel model = FullBody();
  const std::vector<BodySegment> segments = FixtureSegments();
  const int j = model.DofIndex("r_shoulder_1");
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < 11; ++k) {
    std::vector<double> q(model.DofCount(), 0.0);
    q[j] = 0.01 * k;  // constant rate 1 rad/s at 100 Hz
    rows.push_back(q);
  }
  std::vector<NodalForce> forces;
  const int hand = *SegmentIndex("right_hand");
  for (int k = 0; k < 11; ++k) forces.push_back({k, hand, 3, Eigen::Vector3d(0, 0, -10)});
  const ContactTorques t = TorquesAt(model, HistoryOf(model, rows), segments, forces);
  double expected = 0.0;
  for (int k = 0; k + 1 < 11; ++k) expected += 0.5 * (t.tau(j, k) + t.tau(j, k + 1)) * 0.01;
  EXPECT_NEAR(t.dq_dt(j, 5), 1.0, 1e-12);
  EXPECT_NEAR(t.work[j], expected, 1e-12);
  EXPECT_NE(t.work[j], 0.0);
  const auto joint = std::find_if(t.joints.begin(), t.joints.end(),
                                  [](const JointWork& w) { return w.name == "r_shoulder"; });
  ASSERT_NE(joint, t.joints.end());
  EXPECT_EQ(joint->dofs.size(), 3u);
  EXPECT_NEAR(joint->work, t.work[j], 1e-12);  // the other shoulder DOFs do not move
}

// The group wrench about the proximal joint, in group axes, equals the forces' resultant and
// their moment about P1 computed directly.
TEST(ContactWrenches, GroupWrenchAboutProximalJointInGroupAxes) {
  const DhModel model = FullBody();
  const std::vector<BodySegment> segments = FixtureSegments();
  std::vector<double> q(model.DofCount(), 0.0);
  q[model.DofIndex("r_elbow_1")] = 0.4;
  const DhControlPointResult motion = DhControlPoints(model, HistoryOf(model, {q}));
  const ContactBody body(segments, motion.series);
  const int lower = *SegmentIndex("right_lower_arm");
  const int hand = *SegmentIndex("right_hand");
  const std::vector<NodalForce> forces = {{0, lower, 1, Eigen::Vector3d(1, 2, 3)},
                                          {0, hand, 4, Eigen::Vector3d(-3, 0, 5)}};
  const GroupWrenchSeries series = ComputeGroupWrenches(body, SortForcesByFrame(forces, 1));
  const int g = body.SegmentGroup(lower);
  EXPECT_EQ(body.GroupName(g), "right_lower_arm");
  EXPECT_EQ(body.SegmentGroup(hand), g);
  const Eigen::Vector3d elbow = motion.series.At(0, *ControlPointNumber("right_elbow"));
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (const NodalForce& f : forces) {
    force += f.force;
    moment += (body.NodePosition(0, f.segment, f.node) - elbow).cross(f.force);
  }
  const Eigen::Matrix3d& e = body.Frame(0, g).frame_from_world;
  EXPECT_LT((series.At(0, g).force - e * force).norm(), 1e-12);
  EXPECT_LT((series.At(0, g).moment - e * moment).norm(), 1e-12);
  for (int other = 0; other < body.GroupCount(); ++other) {
    if (other != g) {
      EXPECT_EQ(series.At(0, other).force.norm(), 0.0);
    }
  }
}

TEST(ContactForces, FrameOutsideTheMotionIsAnError) {
  EXPECT_THROW(SortForcesByFrame({{3, 0, 0, Eigen::Vector3d::Zero()}}, 3), Error);
  EXPECT_THROW(SortForcesByFrame({{-1, 0, 0, Eigen::Vector3d::Zero()}}, 3), Error);
}

// The reduction's two kernels (four lanes with AVX, two without) give the same bits: random
// forces in runs of one segment and single ones, in every segment, at two frames.
TEST(ContactWrenches, VectorisedAndPortableSumsAreTheSameBits) {
  const DhModel model = FullBody();
  const std::vector<BodySegment> segments = FixtureSegments();
  std::vector<double> q(model.DofCount(), 0.1);
  const DhControlPointResult motion = DhControlPoints(model, HistoryOf(model, {q, q}));
  const ContactBody body(segments, motion.series);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<NodalForce> forces;
  for (int k = 0; k < 2; ++k) {
    for (int s = 0; s < kSegmentCount; ++s) {
      const int nodes = body.SegmentNodeCount(s);
      const int count = s % 3 == 0 ? 1 : 40;  // single forces and runs
      for (int i = 0; i < count; ++i) {
        forces.push_back(
            {k, s, (i * 7 + s) % nodes, Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 10.0});
      }
    }
  }
  const ForcesByFrame sorted = SortForcesByFrame(forces, 2);
  UsePortableContactSums(true);
  const GroupWrenchSeries portable = ComputeGroupWrenches(body, sorted);
  UsePortableContactSums(false);
  const GroupWrenchSeries chosen = ComputeGroupWrenches(body, sorted);
  ASSERT_EQ(portable.wrenches.size(), chosen.wrenches.size());
  for (std::size_t i = 0; i < chosen.wrenches.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(portable.wrenches[i].force[c], chosen.wrenches[i].force[c]) << i;
      EXPECT_EQ(portable.wrenches[i].moment[c], chosen.wrenches[i].moment[c]) << i;
    }
  }
}

}  // namespace
}  // namespace mannequin
