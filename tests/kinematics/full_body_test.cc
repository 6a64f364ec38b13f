// The full-body DH fixture (fixtures/dh/full_body.yaml) against the agreed fixture
// geometry: SPEC 5.1 rows, neutral posture at q = 0, the 24 control points of SPEC 3 at the
// fixture mannequin's proportions, left side mirrored, calibration section consistent.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <random>

#include "body/body_model.h"
#include "io/model/dh_model_file.h"
#include "kinematics/forward_kinematics.h"
#include "retarget/dh_control_points.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// The fixture writes pi/2 in full, so the neutral posture is exact up to rounding (~1e-15
// per link); 1e-9 m leaves room for the 9-decimal numbers of the fixture proportions.
constexpr double kGeometryTolerance = 1e-9;

DhModel FullBody() { return ReadDhModelFile(testing::FixturePath("dh/full_body.yaml")); }

// Control points of SPEC 3 in scan axes at posture q.
std::map<std::string, Eigen::Vector3d> PointsInScan(const DhModel& model,
                                                    const std::vector<double>& q) {
  const auto frames = DofFrames(model, q);
  std::map<std::string, Eigen::Vector3d> out;
  for (const auto& p : model.control_points)
    out[p.name] = ControlPointInScan(model, frames.data(), p);
  return out;
}

// Agreed fixture geometry (scan axes, metres; /work/prompts/preamble.md): skeletal joint
// centres, and offset points 0.10 m frontal of the midpoint of each group's two end joints.
std::map<std::string, Eigen::Vector3d> ExpectedNeutralPoints() {
  std::map<std::string, Eigen::Vector3d> e;
  e["neck"] = {0, 0, 1.500};
  e["pelvis_torso"] = {0, 0, 1.045};
  for (const double side : {-1.0, 1.0}) {
    const std::string s = side < 0 ? "right_" : "left_";
    e[s + "shoulder"] = {0, side * 0.174903, 1.430};
    e[s + "elbow"] = {0, side * 0.461847, 1.430};
    e[s + "wrist"] = {0, side * 0.688985, 1.430};
    e[s + "hip"] = {0, side * 0.09, 0.89};
    e[s + "knee"] = {0, side * 0.09, 0.48};
    e[s + "ankle"] = {0, side * 0.09, 0.08};
  }
  const Eigen::Vector3d frontal(0.10, 0, 0);
  for (const GroupSpec& g : kGroups) {
    const Eigen::Vector3d a = e.at(std::string(ControlPointName(g.control_points[0])));
    const Eigen::Vector3d b = e.at(std::string(ControlPointName(g.control_points[1])));
    e[std::string(g.name)] = 0.5 * (a + b) + frontal;
  }
  return e;
}

TEST(FullBodyModel, HasTheStructureOfTheIssue) {
  const DhModel m = FullBody();
  EXPECT_EQ(m.convention, DhConvention::kStandard);
  EXPECT_EQ(m.scan_from_model, DhModel::DefaultScanFromModel());
  // Global chain: 3 prismatic then 3 revolute, from the base.
  ASSERT_GE(m.DofCount(), 6);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(m.dofs[i].type, i < 3 ? DofType::kPrismatic : DofType::kRevolute) << i;
    EXPECT_EQ(m.dofs[i].parent, i - 1) << i;
  }
  auto count_prefix = [&](const std::string& prefix) {
    int n = 0;
    for (const auto& d : m.dofs) n += d.name.rfind(prefix, 0) == 0;
    return n;
  };
  EXPECT_EQ(count_prefix("spine_"), 12);
  EXPECT_GE(count_prefix("neck_"), 2);
  EXPECT_LE(count_prefix("neck_"), 3);
  for (const std::string side : {"r_", "l_"}) {
    EXPECT_EQ(count_prefix(side + "clavicle_"), 1);
    EXPECT_EQ(count_prefix(side + "shoulder_"), 3);
    EXPECT_EQ(count_prefix(side + "elbow_"), 2);
    EXPECT_EQ(count_prefix(side + "wrist_"), 2);
    EXPECT_EQ(count_prefix(side + "hip_"), 3);
    EXPECT_EQ(count_prefix(side + "knee_"), 1);
    EXPECT_EQ(count_prefix(side + "ankle_"), 2);
  }
  // All 24 control points of SPEC 3.
  for (int n = 1; n <= kControlPointCount; ++n) {
    EXPECT_NE(m.FindControlPoint(ControlPointName(n)), nullptr) << ControlPointName(n);
  }
  EXPECT_EQ(m.control_points.size(), static_cast<std::size_t>(kControlPointCount));
}

TEST(FullBodyModel, SpineAndRightArmAreSpecRows6To25) {
  const DhModel full = FullBody();
  const DhModel golden = ReadDhModelFile(testing::FixturePath("dh/golden_right_arm.yaml"));
  // The path from the base to r_wrist_2 in the full model is the golden chain's rows, with
  // the global vertical offset of the fixture mannequin (0.90427 m instead of 0.778413 m)
  // and an extra yaw DOF (global_ry, zero link) completing the 3 + 3 global chain.
  std::vector<int> path;
  for (int i = full.DofIndex("r_wrist_2"); i != -1; i = full.dofs[i].parent) {
    path.insert(path.begin(), i);
  }
  ASSERT_EQ(path.size(), 26u);
  EXPECT_EQ(full.dofs[path[5]].name, "global_ry");
  for (int row = 6; row <= 25; ++row) {
    const DhDof& f = full.dofs[path[row]];  // path[row] skips global_ry at path[5]
    const DhDof& g = golden.dofs[row - 1];
    SCOPED_TRACE(f.name);
    EXPECT_EQ(f.name, g.name);
    EXPECT_EQ(f.type, g.type);
    EXPECT_EQ(f.d, g.d);
    EXPECT_EQ(f.a, g.a);
    // SPEC prints pi/2 as 1.570796; the fixture writes it in full.
    EXPECT_NEAR(f.alpha, g.alpha, 5e-7);
    EXPECT_NEAR(f.theta, g.theta, 5e-7);
  }
  EXPECT_DOUBLE_EQ(full.dofs[full.DofIndex("global_ty")].d, 0.90427);
}

TEST(FullBodyModel, ZeroPostureIsTheNeutralPostureAtFixtureProportions) {
  const DhModel m = FullBody();
  const auto points = PointsInScan(m, std::vector<double>(m.DofCount(), 0.0));
  const auto expected = ExpectedNeutralPoints();
  ASSERT_EQ(expected.size(), 24u);
  for (const auto& [name, p] : expected) {
    ASSERT_TRUE(points.count(name)) << name;
    EXPECT_LT((points.at(name) - p).norm(), kGeometryTolerance)
        << name << ": " << points.at(name).transpose() << " expected " << p.transpose();
  }
}

TEST(FullBodyModel, ZeroPostureStandsUprightArmsHorizontalFacingFrontal) {
  const DhModel m = FullBody();
  auto p = PointsInScan(m, std::vector<double>(m.DofCount(), 0.0));
  const Eigen::Vector3d up(0, 0, 1), left(0, 1, 0), front(1, 0, 0);
  // Directions are exact in the neutral posture (rounding only).
  constexpr double kDirection = 1e-12;
  for (const std::string side : {"right_", "left_"}) {
    const double s = side == "right_" ? -1.0 : 1.0;
    // Arms straight out sideways: shoulder -> elbow -> wrist along -+y, horizontal.
    const Eigen::Vector3d upper = (p[side + "elbow"] - p[side + "shoulder"]).normalized();
    const Eigen::Vector3d lower = (p[side + "wrist"] - p[side + "elbow"]).normalized();
    EXPECT_LT((upper - s * left).norm(), kDirection) << side;
    EXPECT_LT((lower - s * left).norm(), kDirection) << side;
    // Legs vertical: hip -> knee -> ankle straight down.
    EXPECT_LT(((p[side + "knee"] - p[side + "hip"]).normalized() + up).norm(), kDirection);
    EXPECT_LT(((p[side + "ankle"] - p[side + "knee"]).normalized() + up).norm(), kDirection);
  }
  // Spine upright.
  EXPECT_LT(((p["neck"] - p["pelvis_torso"]).normalized() - up).norm(), kDirection);
  // Facing +x: right-to-left across the hips, crossed with up, points frontal; every offset
  // point (0.1 m frontal of its group) lies in front.
  const Eigen::Vector3d across = (p["left_hip"] - p["right_hip"]).normalized();
  EXPECT_LT((across.cross(up) - front).norm(), kDirection);
  for (const GroupSpec& g : kGroups) EXPECT_NEAR(p[std::string(g.name)].x(), 0.1, 1e-9) << g.name;
}

TEST(FullBodyModel, OffsetPointsLieOffTheirGroupsJointLine) {
  const DhModel m = FullBody();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-0.6, 0.6);
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> q(m.DofCount(), 0.0);
    if (trial > 0) {
      for (auto& v : q) v = angle(rng);
    }
    const auto p = PointsInScan(m, q);
    for (const GroupSpec& g : kGroups) {
      const Eigen::Vector3d a = p.at(std::string(ControlPointName(g.control_points[0])));
      const Eigen::Vector3d b = p.at(std::string(ControlPointName(g.control_points[1])));
      const Eigen::Vector3d o = p.at(std::string(g.name));
      const double distance = (o - a).cross(b - a).norm() / (b - a).norm();
      // Limb groups are one rigid DH link: always the 0.10 m of the neutral posture. The
      // torso spans several spine links (and the pelvis the two *_pelvis_1 links), which
      // bend between its ends, so there the point only has to stay well off the line.
      const std::string name(g.name);
      if (name == "torso" || name == "pelvis") {
        EXPECT_GT(distance, 0.03) << g.name << " trial " << trial;
      } else {
        EXPECT_NEAR(distance, 0.10, 1e-9) << g.name << " trial " << trial;
      }
      // Between the ends: its projection falls inside the segment.
      const double lambda = (o - a).dot(b - a) / (b - a).squaredNorm();
      EXPECT_GT(lambda, 0.0) << g.name;
      EXPECT_LT(lambda, 1.0) << g.name;
    }
  }
}

TEST(FullBodyModel, LeftSideMirrorsTheRightForTheSameAngles) {
  // Mirror in the median plane (scan y -> -y): the same q on both sides gives mirrored
  // limbs, except the clavicle and pelvis links whose q changes sign.
  const DhModel m = FullBody();
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  std::vector<double> q(m.DofCount(), 0.0);
  for (int i = 0; i < m.DofCount(); ++i) {
    const std::string& name = m.dofs[i].name;
    if (name.rfind("r_", 0) != 0) continue;
    const int left = m.DofIndex("l_" + name.substr(2));
    ASSERT_GE(left, 0) << name;
    q[i] = angle(rng);
    const bool flips = name == "r_clavicle_1" || name == "r_pelvis_1";
    q[left] = flips ? -q[i] : q[i];
  }
  const auto p = PointsInScan(m, q);
  const Eigen::Vector3d mirror(1, -1, 1);
  for (const auto& [name, point] : p) {
    if (name.rfind("right_", 0) != 0) continue;
    const std::string left = "left_" + name.substr(6);
    EXPECT_LT((p.at(left) - point.cwiseProduct(mirror)).norm(), 1e-12) << name;
  }
}

TEST(FullBodyModel, CalibrationFreesEveryNonZeroLinkLength) {
  // SPEC 6.4: the calibration fits the d/a that carry the body's proportions; those are
  // exactly the non-zero lengths of the model (zero links are coincident rotation axes).
  const DhModel m = FullBody();
  ASSERT_TRUE(m.calibration.has_value());
  const DhCalibrationSettings& c = *m.calibration;
  std::vector<DhLengthRef> non_zero;
  for (int i = 0; i < m.DofCount(); ++i) {
    if (m.dofs[i].d != 0.0) non_zero.push_back({i, 'd'});
    if (m.dofs[i].a != 0.0) non_zero.push_back({i, 'a'});
  }
  EXPECT_THAT(c.free, ::testing::UnorderedElementsAreArray(non_zero));
  // Spine links split by the SPEC 6.4 default ratios.
  ASSERT_EQ(c.ratio_priors.size(), 1u);
  EXPECT_EQ(c.ratio_priors[0].ratios, (std::vector<double>{0.15, 0.15, 0.15, 0.55}));
  // Each symmetry pair is a right DOF and its mirror, with equal |d| and |a|.
  EXPECT_EQ(c.symmetry.size(), 7u);
  for (const auto& pair : c.symmetry) {
    const DhDof& r = m.dofs[pair.right_dof];
    const DhDof& l = m.dofs[pair.left_dof];
    EXPECT_EQ("l_" + r.name.substr(2), l.name);
    EXPECT_EQ(std::abs(r.d), std::abs(l.d)) << r.name;
    EXPECT_EQ(std::abs(r.a), std::abs(l.a)) << r.name;
  }
  ASSERT_TRUE(c.stature.has_value());
  EXPECT_DOUBLE_EQ(*c.stature, 1.75);
}

TEST(FullBodyModel, FkWritesAll24PointsInSpec3Order) {
  const DhModel m = FullBody();
  JointAngleHistory history;
  history.dof_count = m.DofCount();
  history.values.assign(2 * m.DofCount(), 0.0);
  const DhControlPointResult r = DhControlPoints(m, history);
  ASSERT_EQ(r.series.point_count, 24);
  ASSERT_EQ(r.series.StepCount(), 2);
  for (int n = 1; n <= 24; ++n) EXPECT_EQ(r.names[n - 1], ControlPointName(n));
  const auto expected = ExpectedNeutralPoints();
  for (int n = 1; n <= 24; ++n) {
    EXPECT_LT((r.series.At(1, n) - expected.at(r.names[n - 1])).norm(), kGeometryTolerance);
  }
}

}  // namespace
}  // namespace mannequin
