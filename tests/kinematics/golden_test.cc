// SPEC 5.1 golden case: the 25-DOF chain from the global origin to the right wrist at the
// first time step of the method's walking example.
#include <gtest/gtest.h>

#include <array>

#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "kinematics/forward_kinematics.h"
#include "retarget/dh_control_points.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// SPEC prints T_0^25 with three decimals and pi/2 as 1.570796: 1e-3 covers the rounding of
// the printed matrix (half a unit of the last digit plus the 3e-7 of the rounded pi/2
// propagated along 25 links).
constexpr double kPrintedTolerance = 1e-3;

struct GoldenRow {
  double d, a, alpha, theta, q;
};

// SPEC 5.1 table (rows 1-3 prismatic, the rest revolute).
constexpr std::array<GoldenRow, 25> kGoldenRows = {{
    {0, 0, 1.570796, 1.570796, 0.362771},
    {0, 0, 1.570796, 1.570796, 0.001885},
    {0.778413, 0, 1.570796, 1.570796, -0.037680},
    {0, 0, 1.570796, 1.570796, -0.071637},
    {0, 0, 1.570796, 1.570796, -0.100210},
    {0.086630, 0, 1.570796, 1.570796, -0.126591},
    {0, 0, 1.570796, 1.570796, 0.038677},
    {0, 0, 1.570796, 1.570796, 0.117550},
    {0.054160, 0, 1.570796, 1.570796, 0.039112},
    {0, 0, 1.570796, 1.570796, 0.007405},
    {0, 0, 1.570796, 1.570796, 0.030859},
    {0.072677, 0, 1.570796, 1.570796, -0.010429},
    {0, 0, 1.570796, 1.570796, 0.017453},
    {0, 0, 1.570796, 1.570796, 0.031919},
    {0.080113, 0, 1.570796, 1.570796, -0.017453},
    {0, 0, 1.570796, 1.570796, 0.012969},
    {0, 0, 1.570796, 1.570796, 0.033906},
    {0.232150, 0.017353, -1.570796, -1.570796, -0.017453},
    {0, 0, 1.570796, 0, -0.168525},
    {0, 0.157550, -1.570796, 0, -0.486400},
    {0, 0, 1.570796, 0, 1.435947},
    {0, 0, 1.570796, 1.570796, 0.296334},
    {0.286944, 0, 1.570796, 1.570796, -2.112103},
    {0, 0, -1.570796, 0, -0.631891},
    {0.227138, 0, 1.570796, 0, -0.170146},
}};

Eigen::Matrix4d ExpectedT025() {
  Eigen::Matrix4d t;
  t << 0.386, -0.327, 0.863, -0.332,  //
      0.509, -0.705, -0.495, 0.871,   //
      0.769, 0.630, -0.106, 0.455,    //
      0, 0, 0, 1;
  return t;
}

DhModel GoldenModelInCode() {
  DhModel model;
  model.name = "golden_in_code";
  for (int i = 0; i < 25; ++i) {
    const GoldenRow& r = kGoldenRows[i];
    DhDof dof;
    dof.name = "dof_" + std::to_string(i + 1);
    dof.parent = i - 1;
    dof.type = i < 3 ? DofType::kPrismatic : DofType::kRevolute;
    dof.d = r.d;
    dof.a = r.a;
    dof.alpha = r.alpha;
    dof.theta = r.theta;
    model.dofs.push_back(dof);
  }
  model.control_points.push_back({"right_wrist", 24, Eigen::Vector3d::Zero()});
  model.Finalize();
  return model;
}

std::vector<double> GoldenQ() {
  std::vector<double> q;
  for (const auto& r : kGoldenRows) q.push_back(r.q);
  return q;
}

void ExpectMatrixNear(const Eigen::Matrix4d& actual, const Eigen::Matrix4d& expected,
                      double tolerance) {
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      EXPECT_NEAR(actual(r, c), expected(r, c), tolerance) << "T_0^25(" << r << "," << c << ")";
    }
  }
}

TEST(GoldenChain, InCodeChainGivesSpecT025) {
  const DhModel model = GoldenModelInCode();
  const auto frames = DofFrames(model, GoldenQ());
  ExpectMatrixNear(frames[24].Matrix(), ExpectedT025(), kPrintedTolerance);
}

TEST(GoldenChain, ModelFileAndHistoryGiveSpecWrist) {
  const DhModel model = ReadDhModel(testing::FixturePath("dh/golden_right_arm.yaml"));
  ASSERT_EQ(model.DofCount(), 25);
  EXPECT_EQ(model.dofs[0].type, DofType::kPrismatic);
  EXPECT_EQ(model.dofs[2].type, DofType::kPrismatic);
  EXPECT_EQ(model.dofs[3].type, DofType::kRevolute);
  const JointAngleHistory history =
      ReadJointAngleHistory(testing::FixturePath("dh/golden_first_step.angles"), model);
  ASSERT_EQ(history.StepCount(), 1);
  // The fixture holds the SPEC table exactly.
  const DhModel in_code = GoldenModelInCode();
  const std::vector<double> q = GoldenQ();
  for (int i = 0; i < 25; ++i) {
    EXPECT_EQ(model.dofs[i].d, in_code.dofs[i].d) << i;
    EXPECT_EQ(model.dofs[i].a, in_code.dofs[i].a) << i;
    EXPECT_EQ(model.dofs[i].alpha, in_code.dofs[i].alpha) << i;
    EXPECT_EQ(model.dofs[i].theta, in_code.dofs[i].theta) << i;
    EXPECT_EQ(history.Step(0)[i], q[i]) << i;
  }
  std::vector<RigidTransform<double>> frames(25);
  ComputeDofFrames<double>(model, history.Step(0), nullptr, nullptr, frames.data());
  ExpectMatrixNear(frames[24].Matrix(), ExpectedT025(), kPrintedTolerance);

  DhControlPointOptions options;
  options.points = DhPointSelection::kDefined;
  options.scan_axes = false;
  const DhControlPointResult result = DhControlPoints(model, history, options);
  ASSERT_EQ(result.names, std::vector<std::string>{"right_wrist"});
  ASSERT_EQ(result.series.StepCount(), 1);
  const Eigen::Vector3d wrist = result.series.At(0, 1);
  EXPECT_NEAR(wrist.x(), -0.332, kPrintedTolerance);
  EXPECT_NEAR(wrist.y(), 0.871, kPrintedTolerance);
  EXPECT_NEAR(wrist.z(), 0.455, kPrintedTolerance);

  // Scan axes: model x lateral = scan y, model y vertical = scan z, model z frontal = scan x.
  options.scan_axes = true;
  const Eigen::Vector3d in_scan = DhControlPoints(model, history, options).series.At(0, 1);
  EXPECT_NEAR(in_scan.x(), 0.455, kPrintedTolerance);
  EXPECT_NEAR(in_scan.y(), -0.332, kPrintedTolerance);
  EXPECT_NEAR(in_scan.z(), 0.871, kPrintedTolerance);
}

TEST(GoldenChain, LinkTransformMatchesStandardDhProduct) {
  // T = Rz(theta) Tz(d) Tx(a) Rx(alpha) written out as the textbook matrix.
  const double d = 0.23, a = 0.017, alpha = -1.1, theta = 0.4, q = 0.3;
  const RigidTransform<double> t =
      DhLinkTransform<double>(DhConvention::kStandard, DofType::kRevolute, d, a, alpha, theta, q);
  const double ct = std::cos(theta + q), st = std::sin(theta + q);
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d expected;
  expected << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,          //
      0, sa, ca, d,                           //
      0, 0, 0, 1;
  // Same formula, different operation order: a few ulps.
  EXPECT_TRUE(t.Matrix().isApprox(expected, 1e-14)) << t.Matrix();
}

}  // namespace
}  // namespace mannequin
