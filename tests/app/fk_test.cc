// `mannequin fk` (SPEC 7): golden wrist, data files, JSON, step selection, and bad input
// exiting 2 with file:line while writing nothing.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "body/body_model.h"
#include "io/legacy/data_file.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "kinematics/forward_kinematics.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::FixturePath;
using ::testing::HasSubstr;
using testing::RunCli;

// SPEC 5.1 prints the wrist with three decimals.
constexpr double kPrintedTolerance = 1e-3;

std::string WriteText(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `steps` lines of zeros for a model with `dofs` DOFs; frame s (from 0) gets s/1000 in its
// first column (global_tz) so that frames can be told apart.
std::string ZeroHistory(int dofs, int steps) {
  std::string out;
  for (int s = 0; s < steps; ++s) {
    out += std::to_string(s / 1000.0);
    for (int i = 1; i < dofs; ++i) out += " 0";
    out += "\n";
  }
  return out;
}

void ExpectWrist(const nlohmann::json& json, const Eigen::Vector3d& expected) {
  ASSERT_TRUE(json.contains("steps"));
  ASSERT_EQ(json["steps"].size(), 1u);
  const auto& wrist = json["steps"][0]["control_points"]["right_wrist"];
  ASSERT_EQ(wrist.size(), 3u);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(wrist[c].get<double>(), expected[c], kPrintedTolerance);
}

TEST(FkCommand, GoldenFixturePrintsSpecWrist) {
  const auto model_axes =
      RunCli({"fk", "--model", FixturePath("dh/golden_right_arm.yaml"), "--angles",
              FixturePath("dh/golden_first_step.angles"), "--json", "--axes", "model"});
  ASSERT_EQ(model_axes.exit_code, 0) << model_axes.err;
  const auto json = nlohmann::json::parse(model_axes.out);
  EXPECT_EQ(json["axes"], "model");
  EXPECT_EQ(json["units"], "m");
  EXPECT_EQ(json["steps"][0]["frame"], 0);  // frames count from 0 (SPEC 7.1)
  ExpectWrist(json, {-0.332, 0.871, 0.455});

  // Scan axes (default): x frontal = model z, y lateral = model x, z vertical = model y.
  const auto scan = RunCli({"fk", "--model", FixturePath("dh/golden_right_arm.yaml"), "--angles",
                            FixturePath("dh/golden_first_step.angles"), "--json"});
  ASSERT_EQ(scan.exit_code, 0) << scan.err;
  ExpectWrist(nlohmann::json::parse(scan.out), {0.455, -0.332, 0.871});
}

TEST(FkCommand, DataFileNeedsAll24ControlPoints) {
  const std::string dir = testing::TempDir("fk_cli");
  const std::string out = dir + "/golden.dat";
  const auto r = RunCli({"fk", "--model", FixturePath("dh/golden_right_arm.yaml"), "--angles",
                         FixturePath("dh/golden_first_step.angles"), "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("golden_right_arm.yaml:34"));  // its control_points entries
  EXPECT_THAT(r.err, HasSubstr("no control point 'neck'"));
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(FkCommand, FullBodyWritesDataFileWithStepsAndStride) {
  const std::string model = FixturePath("dh/full_body.yaml");
  const int dofs = ReadDhModelFile(model).DofCount();
  const std::string dir = testing::TempDir("fk_cli");
  const std::string angles = WriteText(dir, "zeros.angles", ZeroHistory(dofs, 10));
  const std::string out = dir + "/all.dat";
  const auto all = RunCli({"fk", "--model", model, "--angles", angles, "--out", out});
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_THAT(all.out, HasSubstr("10 frames x 24 control points"));
  EXPECT_THAT(all.out, HasSubstr("from frames 0..9"));
  const ControlPointSeries series = ReadDataFile(out, 24);
  ASSERT_EQ(series.StepCount(), 10);

  // Frames 2..8, every third: 2, 5, 8. global_tz (frame/1000) moves everything frontally.
  const std::string picked = dir + "/picked.dat";
  const auto some = RunCli({"fk", "--model", model, "--angles", angles, "--out", picked, "--frames",
                            "2:9", "--stride", "3", "--json"});
  ASSERT_EQ(some.exit_code, 0) << some.err;
  const ControlPointSeries part = ReadDataFile(picked, 24);
  ASSERT_EQ(part.StepCount(), 3);
  const int expected_steps[] = {2, 5, 8};
  const auto json = nlohmann::json::parse(some.out);
  ASSERT_EQ(json["steps"].size(), 3u);
  for (int s = 0; s < 3; ++s) {
    EXPECT_EQ(json["steps"][s]["frame"], expected_steps[s]);
    EXPECT_EQ(json["steps"][s]["control_points"].size(), 24u);
    for (int p = 1; p <= 24; ++p) {
      // The data file prints 9 decimals.
      EXPECT_NEAR((part.At(s, p) - series.At(expected_steps[s], p)).norm(), 0.0, 1e-9);
    }
  }
  // Control points in JSON follow SPEC 3 order.
  EXPECT_EQ(nlohmann::ordered_json::parse(some.out)["steps"][0]["control_points"].begin().key(),
            "neck");
  // One millimetre of global_tz per step moves every point 1 mm frontally (scan +x).
  EXPECT_NEAR(part.At(1, 7).x() - part.At(0, 7).x(), 0.003, 1e-9);

  const auto open_end =
      RunCli({"fk", "--model", model, "--angles", angles, "--json", "--frames", "8:"});
  ASSERT_EQ(open_end.exit_code, 0) << open_end.err;
  EXPECT_EQ(nlohmann::json::parse(open_end.out)["steps"].size(), 2u);
}

struct BadHistory {
  const char* label;
  std::string text;   // history file content
  std::string where;  // expected in the message after the file name
  std::string what;   // expected in the message
};

TEST(FkCommand, BadInputExits2WithFileAndLineAndWritesNothing) {
  const std::string model = FixturePath("dh/full_body.yaml");
  const DhModel m = ReadDhModelFile(model);
  const int dofs = m.DofCount();
  std::string header = "# dofs:";
  for (const auto& d : m.dofs) header += " " + d.name;
  header += "\n";
  std::string nan_line = ZeroHistory(dofs, 2);
  nan_line.replace(nan_line.rfind(" 0\n"), 3, " nan\n");
  std::string wrong_header = header;
  wrong_header.replace(wrong_header.find("global_tx"), 9, "global_xx");
  const std::vector<BadHistory> cases = {
      {"NaN angle", nan_line, ":2: column " + std::to_string(dofs), "finite number"},
      {"too few columns", ZeroHistory(dofs, 1) + ZeroHistory(dofs - 1, 1), ":2: time step 2",
       "expected " + std::to_string(dofs) + " values"},
      {"column count of the model", ZeroHistory(dofs + 1, 3), ":1: time step 1",
       "expected " + std::to_string(dofs) + " values"},
      {"header names another DOF", "# comment\n" + wrong_header + ZeroHistory(dofs, 1),
       ":2: # dofs column 2", "'global_xx'"},
      {"header misses a DOF", header.substr(0, header.rfind(' ')) + "\n" + ZeroHistory(dofs, 1),
       ":1: # dofs", "the model has " + std::to_string(dofs)},
      {"not a number", "0 x" + ZeroHistory(dofs, 1).substr(std::string("0.001000 0").size()),
       ":1: column 2 (global_tx)", "expected a number"},
      {"empty", "# dofs: nothing yet\n", "", "# dofs"},
  };
  for (const BadHistory& c : cases) {
    SCOPED_TRACE(c.label);
    const std::string dir = testing::TempDir("fk_cli_bad");
    const std::string angles = WriteText(dir, "bad.angles", c.text);
    const std::string out = dir + "/out.dat";
    const auto r = RunCli({"fk", "--model", model, "--angles", angles, "--out", out, "--json"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_THAT(r.err, HasSubstr(angles + c.where));
    EXPECT_THAT(r.err, HasSubstr(c.what));
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(FkCommand, FailedRunLeavesEarlierOutputUntouched) {
  const std::string model = FixturePath("dh/full_body.yaml");
  const int dofs = ReadDhModelFile(model).DofCount();
  const std::string dir = testing::TempDir("fk_cli");
  const std::string out = WriteText(dir, "earlier.dat", "earlier output\n");
  const std::string angles = WriteText(dir, "short.angles", ZeroHistory(dofs - 1, 2));
  const auto r = RunCli({"fk", "--model", model, "--angles", angles, "--out", out});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(ReadText(out), "earlier output\n");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    EXPECT_THAT(entry.path().filename().string(), ::testing::Not(HasSubstr("tmp")));
  }
}

TEST(FkCommand, BadModelExits2WithItsLine) {
  const std::string dir = testing::TempDir("fk_cli");
  std::string text = ReadText(FixturePath("dh/golden_right_arm.yaml"));
  text.replace(text.find("d: 0.286944"), 11, "d: .nan");
  const std::string model = WriteText(dir, "bad.yaml", text);
  const auto r = RunCli(
      {"fk", "--model", model, "--angles", FixturePath("dh/golden_first_step.angles"), "--json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr(model + ":30: dof 'r_elbow_2' d"));
  EXPECT_TRUE(r.out.empty());
}

TEST(FkCommand, UsageErrorsExit2) {
  const std::string model = FixturePath("dh/golden_right_arm.yaml");
  const std::string angles = FixturePath("dh/golden_first_step.angles");
  const std::vector<std::vector<std::string>> cases = {
      {"fk", "--model", model, "--angles", angles},  // neither --out nor --json
      {"fk", "--model", model, "--angles", angles, "--json", "--stride", "0"},
      {"fk", "--model", model, "--angles", angles, "--json", "--steps", "0:1"},  // retired
      {"fk", "--model", model, "--angles", angles, "--json", "--frames", "3"},
      {"fk", "--model", model, "--angles", angles, "--json", "--frames", "1:2"},  // 1 frame only
      {"fk", "--model", model, "--angles", angles, "--json", "--frame", "-1"},
      {"fk", "--model", model, "--angles", angles, "--json", "--axes", "dh"},
      {"fk", "--angles", angles, "--json"},
  };
  for (const auto& args : cases) {
    const auto r = RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << "\n" << r.err;
    EXPECT_FALSE(r.err.empty());
  }
}

TEST(FkCommand, WalkingHistoryBecomesA24PointDataFile) {
  const std::string model_path = FixturePath("dh/full_body.yaml");
  const std::string angles = FixturePath("dh/walking.angles");
  const std::string out = testing::TempDir("fk_walk") + "/walking.dat";
  const auto r = RunCli({"fk", "--model", model_path, "--angles", angles, "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ControlPointSeries series = ReadDataFile(out, 24);
  // Two steps at 100 Hz over 2 s, both ends included.
  ASSERT_EQ(series.StepCount(), 201);

  // The first step is the model's posture at t = 0 (9 decimals in the data file).
  const DhModel model = ReadDhModelFile(model_path);
  const JointAngleHistory history = ReadJointAngleHistory(angles, model);
  const std::vector<double> q0(history.Step(0), history.Step(0) + model.DofCount());
  const auto frames = DofFrames(model, q0);
  for (int n = 1; n <= 24; ++n) {
    const DhControlPoint* p = model.FindControlPoint(ControlPointName(n));
    ASSERT_NE(p, nullptr);
    EXPECT_LT((series.At(0, n) - ControlPointInScan(model, frames.data(), *p)).norm(), 1e-8)
        << ControlPointName(n);
  }

  // Plausibility of the walk (scan axes): the lower ankle stays at the neutral ankle height
  // (the generator puts it there; 1 mm covers the 9-decimal angles), the swing ankle stays
  // below mid-shank, the pelvis moves forwards by two steps, the head stays up.
  const int right_ankle = *ControlPointNumber("right_ankle");
  const int left_ankle = *ControlPointNumber("left_ankle");
  const int neck = *ControlPointNumber("neck");
  const int pelvis = *ControlPointNumber("pelvis");
  for (int s = 0; s < series.StepCount(); ++s) {
    const double low = std::min(series.At(s, right_ankle).z(), series.At(s, left_ankle).z());
    const double high = std::max(series.At(s, right_ankle).z(), series.At(s, left_ankle).z());
    EXPECT_NEAR(low, 0.08, 1e-3) << "step " << s + 1;
    EXPECT_LT(high, 0.28) << "step " << s + 1;
    EXPECT_GT(series.At(s, neck).z(), 1.45) << "step " << s + 1;
    if (s > 0) {
      EXPECT_GT(series.At(s, pelvis).x(), series.At(s - 1, pelvis).x()) << "step " << s + 1;
    }
  }
  const double travelled = series.At(200, pelvis).x() - series.At(0, pelvis).x();
  EXPECT_GT(travelled, 0.5);
  EXPECT_LT(travelled, 1.6);
}

}  // namespace
}  // namespace mannequin
