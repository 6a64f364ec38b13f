// CLI tests of `mannequin ik` (SPEC 6.8, issue 23): real walks through a subject calibrated
// from the same file, the history back through fk against the motion's own control points,
// and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>

#include "body/body_model.h"
#include "io/legacy/data_file.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::FixturePath;
using testing::MapPath;
using testing::RunCli;
using testing::SharedDataPath;
using testing::TempDir;

// The bars for a real walk.
constexpr double kJointRmsBar = 0.010;   // m
constexpr double kJointP99Bar = 0.025;   // m
constexpr double kTwistRmsBarDeg = 8.0;  // per group, after its constant offset
constexpr double kLimbStepBarDeg = 20.0;
// Frames the subject is calibrated from (the start of the same motion).
constexpr const char* kCalibrationFrames = "0:5";

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

struct Trial {
  const char* data;
  const char* map;
  const char* skip_twist;  // a group whose twist bar this trial does not meet yet ("" none)
};

// calibrate (frames 0:5) then ik over the whole motion; returns the ik report.
nlohmann::json RunTrial(const Trial& trial, const std::string& dir, std::string& model,
                        std::string& angles) {
  const std::string data = SharedDataPath(trial.data);
  model = dir + "/subject.yaml";
  angles = dir + "/motion.angles";
  auto r = RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"), "--targets", data,
                   "--map", MapPath(trial.map), "--frames", kCalibrationFrames, "--out", model,
                   "--report", dir + "/calibrate.json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"ik", "--model", model, "--targets", data, "--map", MapPath(trial.map), "--out",
              angles, "--report", dir + "/ik.json", "--max-rms", "10mm"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return ReadJson(dir + "/ik.json");
}

void ExpectWalkBars(const Trial& trial, const nlohmann::json& report, const DhModel& model,
                    const JointAngleHistory& history) {
  EXPECT_LE(report["rms"].get<double>(), kJointRmsBar) << trial.data;
  EXPECT_LE(report["p99"].get<double>(), kJointP99Bar) << trial.data;
  for (const auto& group : report["twist"]) {
    if (group["group"] == trial.skip_twist) continue;
    EXPECT_LE(group["rms_deg"].get<double>(), kTwistRmsBarDeg) << trial.data << " " << group;
  }
  // No limb DOF (every revolute DOF after the global chain) steps more than 20 deg.
  for (int i = 6; i < model.DofCount(); ++i) {
    double step = 0.0;
    for (int s = 1; s < history.StepCount(); ++s) {
      step = std::max(step, std::abs(history.Step(s)[i] - history.Step(s - 1)[i]));
    }
    EXPECT_LE(step * 180.0 / M_PI, kLimbStepBarDeg) << trial.data << " " << model.dofs[i].name;
  }
}

// Human ranges (AAOS, as fixtures/dh/full_body.yaml names them), degrees: a walk's history
// stays inside, independently of what the model file says.
struct AnatomicalRange {
  const char* dof;
  double min_deg, max_deg;
};
constexpr AnatomicalRange kAnatomicalRanges[] = {{"r_knee_1", -10, 135},  {"l_knee_1", -10, 135},
                                                 {"r_hip_3", -45, 45},    {"l_hip_3", -45, 45},
                                                 {"r_hip_2", -30, 120},   {"l_hip_2", -30, 120},
                                                 {"r_wrist_1", -15, 150}, {"l_wrist_1", -15, 150}};
// In a walk the knees bend forwards (> 30 deg in swing), and knees and elbows rest at their
// hyperextension bound in few frames (a limb on the branch bent backwards stays there).
constexpr double kWalkKneeSwingDeg = 30.0;
constexpr double kMaxFramesAtBendBound = 0.05;

// Every DOF within the model's limits (the template's are on), every knee, hip, thigh twist
// and elbow within its human range, each knee bending forwards.
void ExpectAnatomical(const Trial& trial, const DhModel& model, const JointAngleHistory& history) {
  constexpr double kRadToDeg = 180.0 / M_PI, kTolerance = 1e-6;
  constexpr double kToleranceDeg = 1e-3;  // the file's 6 decimals of a radian
  for (int i = 0; i < model.DofCount(); ++i) {
    const auto& limits = model.dofs[i].limits;
    if (!limits) continue;
    for (int s = 0; s < history.StepCount(); ++s) {
      const double q = history.Step(s)[i];
      ASSERT_TRUE(q >= limits->lower - kTolerance && q <= limits->upper + kTolerance)
          << trial.data << " " << model.dofs[i].name << " frame " << s << ": " << q;
    }
  }
  for (const AnatomicalRange& range : kAnatomicalRanges) {
    const int i = model.DofIndex(range.dof);
    ASSERT_GE(i, 0) << range.dof;
    ASSERT_TRUE(model.dofs[i].limits.has_value()) << trial.data << " " << range.dof;
    double lowest = 1e9, highest = -1e9;
    int at_lower = 0;
    for (int s = 0; s < history.StepCount(); ++s) {
      const double q = history.Step(s)[i] * kRadToDeg;
      lowest = std::min(lowest, q);
      highest = std::max(highest, q);
      if (q < range.min_deg + 0.01) ++at_lower;
    }
    EXPECT_GE(lowest, range.min_deg - kToleranceDeg) << trial.data << " " << range.dof;
    EXPECT_LE(highest, range.max_deg + kToleranceDeg) << trial.data << " " << range.dof;
    const std::string_view dof(range.dof);
    if (dof.ends_with("knee_1")) {
      EXPECT_GE(highest, kWalkKneeSwingDeg) << trial.data << " " << range.dof;
    }
    if (dof.ends_with("knee_1") || dof.ends_with("wrist_1")) {
      EXPECT_LE(at_lower, kMaxFramesAtBendBound * history.StepCount())
          << trial.data << " " << range.dof;
    }
  }
}

TEST(IkCli, Cmu131WalkThroughFkMatchesTheMotionsControlPoints) {
  const Trial trial{"cmu/131_01.bvh", "cmu_bvh.yaml", ""};
  MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath(trial.data));
  const std::string dir = TempDir("ik_cmu");
  std::string model_path, angles;
  const nlohmann::json report = RunTrial(trial, dir, model_path, angles);
  const DhModel model = ReadDhModelFile(model_path);
  const JointAngleHistory history = ReadJointAngleHistory(angles, model);
  EXPECT_EQ(history.StepCount(), 994);
  EXPECT_NEAR(history.rate_hz, 120.0, 1e-3);  // BVH Frame Time 0.008333
  ExpectWalkBars(trial, report, model, history);
  ExpectAnatomical(trial, model, history);
  // Independently of the report: fk of the history against control-points --from mocap.
  const std::string fk = dir + "/fk.dat", mocap = dir + "/mocap.dat";
  ASSERT_EQ(RunCli({"fk", "--model", model_path, "--angles", angles, "--out", fk}).exit_code, 0);
  ASSERT_EQ(RunCli({"control-points", "--from", "mocap", "--mocap", SharedDataPath(trial.data),
                    "--map", MapPath(trial.map), "--out", mocap})
                .exit_code,
            0);
  const ControlPointSeries a = ReadDataFile(fk), b = ReadDataFile(mocap);
  ASSERT_EQ(a.StepCount(), b.StepCount());
  std::vector<double> errors;
  for (int s = 0; s < a.StepCount(); ++s) {
    for (int n = 1; n <= kJointCount; ++n) errors.push_back((a.At(s, n) - b.At(s, n)).norm());
  }
  double sum = 0.0;
  for (const double e : errors) sum += e * e;
  std::sort(errors.begin(), errors.end());
  EXPECT_LE(std::sqrt(sum / errors.size()), kJointRmsBar);
  EXPECT_LE(errors[static_cast<size_t>(0.99 * errors.size())], kJointP99Bar);
}

TEST(IkCli, PluginGaitAndOpenSimWalks) {
  for (const Trial& trial :
       {Trial{"btk/PiG_Motion-FlatFoot-Full.c3d", "vicon_plugin_gait.yaml", ""},
        Trial{"opensim/subject01_walk1.trc", "opensim_trc.yaml", ""}}) {
    MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath(trial.data));
    const std::string dir = TempDir("ik_walk");
    std::string model_path, angles;
    const nlohmann::json report = RunTrial(trial, dir, model_path, angles);
    const DhModel model = ReadDhModelFile(model_path);
    const JointAngleHistory history = ReadJointAngleHistory(angles, model);
    ExpectWalkBars(trial, report, model, history);
    ExpectAnatomical(trial, model, history);
  }
}

TEST(IkCli, GateAndBadInput) {
  const std::string dir = TempDir("ik_bad");
  // An animation data file of the fixture walk (fk of the template) as targets.
  const std::string data = dir + "/walk.dat";
  ASSERT_EQ(RunCli({"fk", "--model", FixturePath("dh/full_body.yaml"), "--angles",
                    FixturePath("dh/walking.angles"), "--frames", "0:20", "--out", data})
                .exit_code,
            0);
  const std::string out = dir + "/h.angles", report = dir + "/r.json";
  auto r = RunCli({"ik", "--model", FixturePath("dh/full_body.yaml"), "--targets", data, "--out",
                   out, "--report", report, "--max-error", "0.01mm"});
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the gate: written, then failed
  EXPECT_TRUE(std::filesystem::exists(out));
  EXPECT_EQ(ReadJson(report)["gate"]["passed"], false);
  EXPECT_NE(r.err.find("quality gate failed"), std::string::npos) << r.err;

  // A model whose limits exclude the neutral posture: exit 2 naming file, line and DOF.
  std::ifstream in(FixturePath("dh/full_body.yaml"));
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  const std::string knee = "theta: -1.5707963267948966, min: -0.174533, max: 2.356194}";
  const size_t at = yaml.find(knee);  // r_knee_1, the first knee
  ASSERT_NE(at, std::string::npos);
  yaml.replace(at, knee.size(), "theta: -1.5707963267948966, min: 0.1, max: 2}");
  const std::string bad_model = dir + "/bad.yaml";
  std::ofstream(bad_model) << yaml;
  const std::string out2 = dir + "/h2.angles";
  r = RunCli(
      {"ik", "--model", bad_model, "--targets", data, "--out", out2, "--report", dir + "/r2.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.yaml:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("r_knee_1"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("neutral"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out2));

  // Targets with fewer than the 14 joint centres per frame.
  const std::string short_data = dir + "/short.dat";
  std::ofstream(short_data) << "0 0 0 1 1 1\n";
  r = RunCli({"ik", "--model", FixturePath("dh/full_body.yaml"), "--targets", short_data, "--out",
              out2, "--report", dir + "/r3.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("short.dat"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out2));
}

}  // namespace
}  // namespace mannequin
