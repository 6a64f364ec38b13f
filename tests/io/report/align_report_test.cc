#include "io/report/align_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace mannequin {
namespace {

// A hand-made result: every joint 1 mm off except the right wrist (12 mm); the left ankle
// has weight 0.
AlignmentResult MadeUpResult() {
  AlignmentResult r;
  for (int j = 0; j < kJointCount; ++j) {
    JointFit& f = r.final.joints[j];
    f.target = Eigen::Vector3d(0.1 * j, 0.0, 1.0);
    f.residual = Eigen::Vector3d(j == 6 ? 0.012 : 0.001, 0.0, 0.0);
    f.fitted = f.target + f.residual;
    f.error = f.residual.norm();
    f.offset_joint = OffsetSlotOfJoint(j) >= 0;
    f.weight = j == 13 ? 0.0 : 1.0;
    r.initial.joints[j] = f;
    r.initial.joints[j].error = 0.05;
  }
  r.final.rms = 0.0035;
  r.final.max = 0.012;
  r.initial.rms = 0.05;
  r.groups[2].rotation_deg = Eigen::Vector3d(0, 0, 30);
  r.groups[2].angle_deg = 30;
  r.offsets[0] = Eigen::Vector3d(-0.03, 0, 0);
  r.solver.iterations = 7;
  r.solver.termination = "CONVERGENCE";
  r.solver.initial_cost = 1.0;
  r.solver.final_cost = 1e-4;
  r.solver.time_s = 0.002;
  return r;
}

AlignReportInput Input(const AlignmentResult& r, QualityGate gate) {
  return AlignReportInput{&r, AlignOptions{}, gate, "mannequin/", "walk.dat", {}};
}

TEST(AlignReport, JsonHasTheSpecKeys) {
  const AlignmentResult r = MadeUpResult();
  const auto json = nlohmann::json::parse(AlignReportJson(Input(r, {})));
  EXPECT_EQ(json["units"], "m");
  ASSERT_EQ(json["joints"].size(), static_cast<size_t>(kJointCount));
  for (const char* key : {"name", "target", "fitted", "residual", "error"}) {
    EXPECT_TRUE(json["joints"][0].contains(key)) << key;
  }
  EXPECT_EQ(json["joints"][6]["name"], "right_wrist");
  EXPECT_DOUBLE_EQ(json["joints"][6]["error"].get<double>(), 0.012);
  EXPECT_DOUBLE_EQ(json["joints"][6]["initial_error"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(json["rms"].get<double>(), 0.0035);
  EXPECT_DOUBLE_EQ(json["max"].get<double>(), 0.012);
  EXPECT_DOUBLE_EQ(json["initial"]["rms"].get<double>(), 0.05);
  EXPECT_DOUBLE_EQ(json["offsets"]["neck"][0].get<double>(), -0.03);
  for (const char* key : {"neck", "pelvis_torso", "right_hip", "left_hip"}) {
    EXPECT_TRUE(json["offsets"].contains(key)) << key;
  }
  for (const char* key : {"iterations", "initial_cost", "final_cost", "termination", "time_s"}) {
    EXPECT_TRUE(json["solver"].contains(key)) << key;
  }
  EXPECT_EQ(json["solver"]["iterations"], 7);
  EXPECT_EQ(json["groups"][2]["name"], "right_upper_arm");
  EXPECT_DOUBLE_EQ(json["groups"][2]["rotation_deg"][2].get<double>(), 30.0);
  EXPECT_TRUE(json["gate"]["passed"].get<bool>());
}

TEST(AlignReport, GateNamesJointsOverMaxErrorAndSkipsUnweighted) {
  AlignmentResult r = MadeUpResult();
  r.final.joints[13].error = 1.0;  // weight 0: never gated
  const QualityGateResult gate = EvaluateAlignGate(r, QualityGate{std::nullopt, 0.01});
  EXPECT_FALSE(gate.passed);
  ASSERT_EQ(gate.failed.size(), 1u);
  EXPECT_EQ(gate.failed[0].joint, kJoints[6].name);
  EXPECT_DOUBLE_EQ(gate.failed[0].error, r.final.joints[6].error);
  EXPECT_FALSE(gate.failed[0].frame.has_value());
  EXPECT_FALSE(gate.rms_failed);
  EXPECT_TRUE(EvaluateAlignGate(r, QualityGate{0.004, std::nullopt}).passed);
  EXPECT_TRUE(EvaluateAlignGate(r, QualityGate{0.003, std::nullopt}).rms_failed);
  EXPECT_TRUE(EvaluateAlignGate(r, QualityGate{}).passed);
}

TEST(AlignReport, JunitHasOneTestcasePerJointAndFailsTheGatedOnes) {
  const AlignmentResult r = MadeUpResult();
  const std::string xml = AlignJunitXml(Input(r, QualityGate{0.001, 0.0005}));
  std::size_t cases = 0;
  for (std::size_t at = xml.find("<testcase"); at != std::string::npos;
       at = xml.find("<testcase", at + 1)) {
    ++cases;
  }
  EXPECT_EQ(cases, static_cast<std::size_t>(kJointCount) + 1);  // + the RMS testcase
  EXPECT_NE(xml.find("name=\"right_wrist\""), std::string::npos);
  // 13 weighted joints over 0.5 mm, plus the RMS.
  EXPECT_NE(xml.find("failures=\"14\""), std::string::npos) << xml;
  EXPECT_NE(xml.find("skipped=\"1\""), std::string::npos);
  EXPECT_NE(xml.find("error 12.000 mm exceeds --max-error 0.500 mm"), std::string::npos);
  EXPECT_EQ(xml.rfind("<?xml", 0), 0u);
}

TEST(AlignReport, JunitWithoutGateHasNoFailures) {
  const AlignmentResult r = MadeUpResult();
  const std::string xml = AlignJunitXml(Input(r, {}));
  EXPECT_EQ(xml.find("<failure"), std::string::npos);
  EXPECT_NE(xml.find("tests=\"14\" failures=\"0\""), std::string::npos) << xml;
}

TEST(AlignReport, MarkdownTableListsEveryJoint) {
  const AlignmentResult r = MadeUpResult();
  const std::string md = AlignMarkdown(Input(r, QualityGate{std::nullopt, 0.01}));
  for (const auto& joint : kJoints)
    EXPECT_NE(md.find("| " + std::string(joint.name)), std::string::npos);
  EXPECT_NE(md.find("| right_wrist | "), std::string::npos);
  EXPECT_NE(md.find("| 12.00 | 50.00 | FAIL |"), std::string::npos) << md;
  EXPECT_NE(md.find("skipped"), std::string::npos);
  EXPECT_NE(md.find("Gate: FAILED"), std::string::npos);
}

}  // namespace
}  // namespace mannequin
