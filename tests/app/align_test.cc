// `mannequin align` end to end: the fixture mannequin (fixtures/mannequin, or the same
// synthetic mannequin written to a temporary folder while the fixture is absent) aligned to
// its own control points and to a posed copy of them.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>

#include "body/edge_loops.h"
#include "body/synth_mannequin.h"
#include "calib/option_fields.h"
#include "calib/scan_joints.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

struct Inputs {
  std::string root, mannequin, neutral_data;
  std::array<Eigen::Vector3d, kControlPointCount> neutral;
};

Inputs WriteInputs(const std::string& tag) {
  Inputs in;
  in.root = testing::TempDir(tag);
  const std::string fixture = testing::FixturePath("mannequin");
  if (fs::exists(fs::path(fixture) / "control_points.dat")) {
    in.mannequin = fixture;
    in.neutral_data = fixture + "/control_points.dat";
    const ControlPointSeries series = ReadDataFile(in.neutral_data);
    for (int p = 0; p < kControlPointCount; ++p) in.neutral[p] = series.At(0, p + 1);
  } else {
    in.mannequin = in.root + "/mannequin";
    in.neutral_data = in.root + "/control_points.dat";
    const SyntheticMannequin m = GenerateSyntheticMannequin();
    WriteMannequinDirectory(in.mannequin, m.segments);
    in.neutral = m.joints.neutral_control_points;
    ControlPointSeries series;
    series.point_count = kControlPointCount;
    series.AppendStep({in.neutral.begin(), in.neutral.end()});
    WriteDataFile(in.neutral_data, series);
  }
  return in;
}

std::string WriteSteps(const std::string& path, const std::vector<Eigen::Vector3d>& points) {
  ControlPointSeries series;
  series.point_count = static_cast<int>(points.size());
  series.AppendStep(points);
  WriteDataFile(path, series);
  return path;
}

// The neutral control points with the right arm lowered 30 degrees about the shoulder (a
// rotation about the frontal axis), the whole body turned 25 degrees about the vertical and
// moved.
std::vector<Eigen::Vector3d> Posed(const Inputs& in) {
  std::vector<Eigen::Vector3d> p(in.neutral.begin(), in.neutral.end());
  const Eigen::Vector3d shoulder = p[2];
  const Eigen::Matrix3d lower =
      Eigen::AngleAxisd(-30.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitX())
          .toRotationMatrix();
  for (int number : {5, 7, 17, 19}) p[number - 1] = shoulder + lower * (p[number - 1] - shoulder);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(25.0 * std::numbers::pi / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  for (auto& x : p) x = turn * x + Eigen::Vector3d(0.3, -0.2, 0.01);
  return p;
}

nlohmann::json ReadJson(const std::string& path) {
  return nlohmann::json::parse(ReadTextFile(path));
}

TEST(AlignCommand, FixtureToItsOwnControlPoints) {
  const Inputs in = WriteInputs("cli_align_neutral");
  const std::string report = in.root + "/report.json";
  // The fixture's hip centroids sit 22 mm below the hip centres (the tilted half of the cut),
  // more than the default prior's 10 mm vertical sigma allows for: loosen it, as a user of
  // such a cut would, so that the data decide.
  const std::string config = in.root + "/loose_hips.yaml";
  {
    std::ofstream(config) << "offset_priors:\n  right_hip: {sigma: [0.005, 0.05, 0.05]}\n"
                             "  left_hip: {sigma: [0.005, 0.05, 0.05]}\n";
  }
  const auto r = RunCli({"align", "--mannequin", in.mannequin, "--targets", in.neutral_data,
                         "--out", in.root + "/aligned", "--report", report, "--markdown",
                         in.root + "/report.md", "--config", config});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = ReadJson(report);
  EXPECT_EQ(json["units"], "m");
  // The mannequin is in its own neutral posture: the ten round joints sit on their targets
  // up to what the remaining hip-offset prior (weight 0.06) trades against the thighs.
  EXPECT_LT(json["rms_non_offset"].get<double>(), 2e-4);
  for (const auto& joint : json["joints"]) {
    if (!joint["offset_joint"].get<bool>()) {
      EXPECT_LT(joint["error"].get<double>(), 4e-4) << joint;
    }
  }
  // The spinal offsets come out as the fixture has them: 3 cm behind the centroids.
  EXPECT_NEAR(json["offsets"]["neck"][0].get<double>(), -0.030, 0.002);
  EXPECT_NEAR(json["offsets"]["pelvis_torso"][0].get<double>(), -0.030, 0.002);
  EXPECT_TRUE(fs::exists(in.root + "/report.md"));
  for (int s = 0; s < kSegmentCount; ++s) {
    EXPECT_TRUE(fs::exists(MannequinSegmentPath(in.root + "/aligned", s)));
  }
}

TEST(AlignCommand, PosedTargetsMoveTheSegments) {
  const Inputs in = WriteInputs("cli_align_posed");
  const std::string targets = WriteSteps(in.root + "/posed.dat", Posed(in));
  const std::string report = in.root + "/report.json";
  const auto r = RunCli({"align", "--mannequin", in.mannequin, "--targets", targets, "--out",
                         in.root + "/aligned", "--report", report, "--loss", "huber",
                         "--loss-scale", "0.05", "--max-rms", "0.005"});
  ASSERT_EQ(r.exit_code, 0) << r.err << r.out;
  const auto json = ReadJson(report);
  EXPECT_LT(json["rms_non_offset"].get<double>(), 2e-3);
  EXPECT_EQ(json["solver"]["loss"], "huber");
  EXPECT_NEAR(json["groups"][2]["angle_deg"].get<double>(), 30.0, 1.0);  // right upper arm
  // The written segments, read back through the legacy R and t, carry their edges to the
  // fitted centroids the report gives (each joint's edge on its proximal segment).
  const MannequinSegments aligned = ReadMannequinDirectory(in.root + "/aligned");
  for (int j = 0; j < kJointCount; ++j) {
    const auto& c = json["joints"][j]["centroid"];
    const Eigen::Vector3d centroid(c[0].get<double>(), c[1].get<double>(), c[2].get<double>());
    double nearest = 1e9;
    for (const EdgeLoop& loop :
         FindEdgeLoops(aligned[*SegmentIndex(kJoints[j].proximal_segment)].WorldMesh()).loops) {
      nearest = std::min(nearest, (loop.centroid - centroid).norm());
    }
    EXPECT_LT(nearest, 1e-6) << kJoints[j].name;  // the segment file's 8 decimals
  }
}

TEST(AlignCommand, ImpossibleMaxErrorExitsOneAndJunitNamesTheJoints) {
  const Inputs in = WriteInputs("cli_align_gate");
  const std::string targets = WriteSteps(in.root + "/posed.dat", Posed(in));
  const std::string junit = in.root + "/align.xml";
  const auto r = RunCli({"align", "--mannequin", in.mannequin, "--targets", targets, "--out",
                         in.root + "/aligned", "--report", in.root + "/report.json", "--junit",
                         junit, "--max-error", "1e-12"});
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("quality gate failed"), std::string::npos) << r.err;
  const std::string xml = ReadTextFile(junit);
  for (const auto& joint : kJoints) {
    const auto at = xml.find("name=\"" + std::string(joint.name) + "\"");
    ASSERT_NE(at, std::string::npos) << joint.name;
    const auto end = xml.find("</testcase>", at);
    EXPECT_NE(xml.substr(at, end - at).find("<failure"), std::string::npos) << joint.name;
  }
  EXPECT_FALSE(ReadJson(in.root + "/report.json")["gate"]["passed"].get<bool>());
}

TEST(AlignCommand, MalformedTargetsExitTwo) {
  const Inputs in = WriteInputs("cli_align_bad");
  auto run = [&](const std::string& targets) {
    return RunCli({"align", "--mannequin", in.mannequin, "--targets", targets, "--out",
                   in.root + "/aligned", "--report", in.root + "/report.json"});
  };
  // Too few control points: 10 per line.
  const auto few = run(WriteSteps(in.root + "/few.dat", std::vector<Eigen::Vector3d>(10)));
  EXPECT_EQ(few.exit_code, 2);
  EXPECT_NE(few.err.find("at least 14"), std::string::npos) << few.err;
  // A non-finite coordinate.
  std::string text = ReadTextFile(in.neutral_data);
  const auto first = text.find_first_not_of(" ");
  text.replace(first, text.find(' ', first) - first, "nan");
  { std::ofstream(in.root + "/nan.dat") << text; }
  const auto nan = run(in.root + "/nan.dat");
  EXPECT_EQ(nan.exit_code, 2);
  EXPECT_NE(nan.err.find("nan.dat:1"), std::string::npos) << nan.err;
  // A missing file.
  EXPECT_EQ(run(in.root + "/absent.dat").exit_code, 2);
  EXPECT_FALSE(fs::exists(in.root + "/report.json"));  // nothing written on bad input
}

TEST(AlignCommand, MissingSegmentOrJointExitsTwo) {
  const Inputs in = WriteInputs("cli_align_missing");
  const std::string copy = in.root + "/copy";
  fs::create_directories(copy);
  for (int s = 0; s < kSegmentCount; ++s) {
    fs::copy_file(MannequinSegmentPath(in.mannequin, s), MannequinSegmentPath(copy, s));
  }
  fs::remove(MannequinSegmentPath(copy, *SegmentIndex("left_hand")));
  auto run = [&] {
    return RunCli({"align", "--mannequin", copy, "--targets", in.neutral_data, "--out",
                   in.root + "/aligned", "--report", in.root + "/report.json"});
  };
  const auto missing = run();
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("left_hand.seg"), std::string::npos) << missing.err;
  // The left hand replaced by a copy of the right hand: the left wrist edge is not shared.
  fs::copy_file(MannequinSegmentPath(in.mannequin, *SegmentIndex("right_hand")),
                MannequinSegmentPath(copy, *SegmentIndex("left_hand")));
  const auto joint = run();
  EXPECT_EQ(joint.exit_code, 2);
  EXPECT_NE(joint.err.find("left_wrist"), std::string::npos) << joint.err;
}

TEST(AlignCommand, FrameFlagPicksALineAndBeyondTheTrialExitsTwo) {
  const Inputs in = WriteInputs("cli_align_frame");
  ControlPointSeries series;
  series.point_count = kControlPointCount;
  series.AppendStep({in.neutral.begin(), in.neutral.end()});
  const std::vector<Eigen::Vector3d> posed = Posed(in);
  series.AppendStep(posed);
  const std::string targets = in.root + "/two.dat";
  WriteDataFile(targets, series);
  const std::string report = in.root + "/report.json";
  auto run = [&](const std::string& frame) {
    return RunCli({"align", "--mannequin", in.mannequin, "--targets", targets, "--out",
                   in.root + "/aligned", "--report", report, "--frame", frame});
  };
  const auto ok = run("1");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto json = ReadJson(report);
  EXPECT_EQ(json["frame"].get<int>(), 1);
  EXPECT_EQ(json["target_kind"], "data");
  EXPECT_NEAR(json["groups"][2]["angle_deg"].get<double>(), 30.0, 1.0);  // the posed line
  // A data file is DH FK of the scan's own model: no scaling unless asked.
  for (const auto& group : json["groups"]) {
    EXPECT_TRUE(group["scales_fitted"].empty()) << group;
    EXPECT_EQ(group["scale"].get<double>(), 1.0);
  }
  const auto beyond = run("2");
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.err.find("--frame"), std::string::npos) << beyond.err;
  EXPECT_EQ(run("-1").exit_code, 2);
}

TEST(AlignCommand, GatesTakeUnitsAndRefuseBareMillimetres) {
  const Inputs in = WriteInputs("cli_align_gate_units");
  auto run = [&](const std::string& flag, const std::string& value) {
    return RunCli({"align", "--mannequin", in.mannequin, "--targets", in.neutral_data, "--out",
                   in.root + "/aligned", "--report", in.root + "/report.json", flag, value});
  };
  EXPECT_EQ(run("--max-rms", "30mm").exit_code, 0);
  EXPECT_EQ(run("--max-error", "5cm").exit_code, 0);
  const auto bare = run("--max-rms", "5");  // 5 m: surely millimetres
  EXPECT_EQ(bare.exit_code, 2);
  EXPECT_NE(bare.err.find("--max-rms"), std::string::npos) << bare.err;
  const auto both = RunCli({"align", "--mannequin", in.mannequin, "--targets", in.neutral_data,
                            "--out", in.root + "/aligned", "--report", in.root + "/report.json",
                            "--scale-segments", "--no-scale"});
  EXPECT_EQ(both.exit_code, 2);
}

TEST(AlignCommand, CoincidentHipsExitTwoNamingThePoints) {
  const Inputs in = WriteInputs("cli_align_coincident");
  std::vector<Eigen::Vector3d> points(in.neutral.begin(), in.neutral.end());
  points[9] = points[8];  // left hip on the right hip: the pelvis has no direction
  const std::string targets = WriteSteps(in.root + "/hips.dat", points);
  const auto r = RunCli({"align", "--mannequin", in.mannequin, "--targets", targets, "--out",
                         in.root + "/aligned", "--report", in.root + "/report.json"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("right_hip"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("left_hip"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("hips.dat"), std::string::npos) << r.err;
}

TEST(AlignCommand, ConfigIsReadAndUnknownKeysFail) {
  const Inputs in = WriteInputs("cli_align_config");
  const std::string config = in.root + "/align.yaml";
  { std::ofstream(config) << "loss: cauchy\nloss_scale: 0.01\nweights: {left_ankle: 0}\n"; }
  const std::string report = in.root + "/report.json";
  auto run = [&] {
    return RunCli({"align", "--mannequin", in.mannequin, "--targets", in.neutral_data, "--out",
                   in.root + "/aligned", "--report", report, "--config", config});
  };
  const auto ok = run();
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto json = ReadJson(report);
  EXPECT_EQ(json["solver"]["loss"], "cauchy");
  EXPECT_EQ(json["joints"][13]["weight"].get<double>(), 0.0);
  { std::ofstream(config) << "loss: cauchy\nlos_scale: 0.01\n"; }
  const auto bad = run();
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("align.yaml:2"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("unknown key 'los_scale'"), std::string::npos) << bad.err;
}

// Every registered field bound to a flag is a flag of align, with the registration's help:
// the CLI and the YAML keys come from one list.
TEST(AlignCli, EveryRegisteredFlagIsDeclared) {
  const auto r = RunCli({"align", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& field : AlignOptionFields().fields()) {
    if (!field.OnCli()) continue;
    EXPECT_NE(r.out.find(field.Flag()), std::string::npos) << field.name;
    EXPECT_NE(r.out.find(field.HelpText()), std::string::npos) << field.name;
  }
}

}  // namespace
}  // namespace mannequin
