// `mannequin retarget` end to end (SPEC 6.9, issue 23): CMU 131_01 onto MakeHuman (segmented
// from its skeleton) and onto the SMPL man (landmarks found), each segmented once per test
// binary; the body keeps its shape (every limb link of target.dat at the body's own
// edge-centroid distances in every frame), the planted ankles stay put, and the body aligns to
// target.dat's first frame without scaling. A frame range of the walk keeps the tests cheap.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>

#include "body/body_model.h"
#include "calib/scan_joints.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

// Two strides of the walk (2.5 s at 120 Hz): three to four stances per foot.
constexpr const char* kFrames = "0:300";
// Issue 23's bars: a limb link within 5 mm of the body's own centroid distance in every frame
// (the thigh 10 mm: its hip centre is the centroid plus a fitted offset), a planted ankle drifting
// at most 2 cm within a stance (or the source's own plus 1 cm), align --no-scale of the body to
// target.dat's first frame within 5 mm RMS.
constexpr double kLinkTolerance = 0.005;
constexpr double kThighTolerance = 0.010;
constexpr double kDriftBar = 0.02;
constexpr double kDriftOverSource = 0.01;
constexpr double kAlignRms = 0.005;

nlohmann::json ReadJson(const std::string& path) {
  return nlohmann::json::parse(ReadTextFile(path));
}

// A shared body segmented once per test binary (the segment runs dominate otherwise).
std::string SegmentedOnce(const std::string& tag, const std::vector<std::string>& segment_args) {
  static std::mutex mutex;
  static std::map<std::string, std::string> bodies;
  const std::lock_guard lock(mutex);
  if (const auto it = bodies.find(tag); it != bodies.end()) return it->second;
  const std::string out = testing::TempDir("retarget_body_" + tag) + "/body";
  std::vector<std::string> args = {"segment"};
  args.insert(args.end(), segment_args.begin(), segment_args.end());
  args.insert(args.end(), {"--out", out});
  const auto r = RunCli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return bodies[tag] = out;
}

std::string MakeHuman() {
  return SegmentedOnce("makehuman",
                       {"--mesh", testing::SharedDataPath("makehuman/base.obj"), "--group", "body",
                        "--units", "dm", "--up", "y", "--front", "z", "--landmarks",
                        testing::SharedDataPath("makehuman/default.mhskel")});
}

std::string Smpl() {
  return SegmentedOnce("smpl", {"--mesh", testing::SharedDataPath("bodies/smpl_man_tpose.obj"),
                                "--up", "y", "--front", "z"});
}

// The limb links: [proximal, distal] joints.
const std::vector<std::array<int, 2>> kLimbLinks = {
    {kRightShoulderJoint, kRightElbowJoint}, {kLeftShoulderJoint, kLeftElbowJoint},
    {kRightElbowJoint, kRightWristJoint},    {kLeftElbowJoint, kLeftWristJoint},
    {kRightHipJoint, kRightKneeJoint},       {kLeftHipJoint, kLeftKneeJoint},
    {kRightKneeJoint, kRightAnkleJoint},     {kLeftKneeJoint, kLeftAnkleJoint}};

void ExpectLimbsOfTheBody(const std::string& body, const ControlPointSeries& data) {
  const ScanJoints scan = FindScanJoints(ReadMannequinDirectory(body));
  for (const auto& [a, b] : kLimbLinks) {
    const double own = (scan.centroid[a] - scan.centroid[b]).norm();
    const bool thigh = a == kRightHipJoint || a == kLeftHipJoint;
    double worst = 0.0;
    for (int f = 0; f < data.StepCount(); ++f) {
      worst = std::max(worst, std::abs((data.At(f, a + 1) - data.At(f, b + 1)).norm() - own));
    }
    EXPECT_LE(worst, thigh ? kThighTolerance : kLinkTolerance)
        << kJoints[a].name << "-" << kJoints[b].name << " of " << body << ": body " << own << " m";
  }
}

// The planted ankles' drift measured on target.dat itself over the stances the report names.
void ExpectFeetPlanted(const nlohmann::json& feet, const ControlPointSeries& data) {
  for (int side = 0; side < kSideCount; ++side) {
    const char* name = side == 0 ? "right" : "left";
    const double source = feet["source"][std::string("skating_") + name].get<double>();
    const int ankle = kAnkleJoints[side] + 1;
    EXPECT_GE(feet["stances"][name].size(), 2u) << name;
    double worst = 0.0;
    for (const auto& stance : feet["stances"][name]) {
      const int begin = stance[0].get<int>(), end = stance[1].get<int>();
      for (int f = begin; f < end; ++f) {
        worst = std::max(worst, (data.At(f, ankle) - data.At(begin, ankle)).head<2>().norm());
      }
    }
    EXPECT_LE(worst, std::max(kDriftBar, source + kDriftOverSource)) << name << " ankle";
    EXPECT_NEAR(worst, feet["after"][std::string("skating_") + name].get<double>(), 1e-6);
  }
}

void ExpectRetargetedInItsOwnShape(const std::string& body, const std::string& tag) {
  const std::string bvh = testing::SharedDataPath("cmu/131_01.bvh");
  const std::string out = testing::TempDir("retarget_" + tag) + "/out";
  const auto r = RunCli({"retarget", "--mocap", bvh, "--map", "cmu", "--mannequin", body, "--out",
                         out, "--frames", kFrames});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* file : {"source_model.yaml", "target_model.yaml", "motion.angles", "target.dat",
                           "target.dat.meta", "aligned/right_foot.seg", "animation.glb"}) {
    EXPECT_TRUE(fs::exists(fs::path(out) / file)) << file;
  }
  const std::string angles = ReadTextFile(out + "/motion.angles");
  EXPECT_NE(angles.find("# dofs: global_tz"), std::string::npos);
  EXPECT_NE(angles.find("# rate: 120"), std::string::npos);
  const ControlPointSeries data = ReadDataFile(out + "/target.dat");
  EXPECT_EQ(data.StepCount(), 300);
  EXPECT_EQ(data.source, MotionSource::kDh);
  const nlohmann::json report = ReadJson(out + "/report.json");
  for (const char* key : {"units", "ik", "root_scale", "feet", "alignment", "calibration"}) {
    EXPECT_TRUE(report.contains(key)) << key;
  }
  EXPECT_GT(report["root_scale"]["scale"].get<double>(), 0.8);
  EXPECT_LT(report["root_scale"]["scale"].get<double>(), 1.25);
  ExpectLimbsOfTheBody(body, data);
  ExpectFeetPlanted(report["feet"], data);
  // align --no-scale of the body to target.dat's first frame, as a user would run it.
  const auto align =
      RunCli({"align", "--mannequin", body, "--targets", out + "/target.dat", "--no-scale", "--out",
              out + "/realigned", "--report", out + "/align.json"});
  ASSERT_EQ(align.exit_code, 0) << align.err;
  EXPECT_LE(ReadJson(out + "/align.json")["rms"].get<double>(), kAlignRms);
  EXPECT_LE(report["alignment"]["rms"].get<double>(), kAlignRms);
}

TEST(RetargetCommand, CmuOntoMakeHumanKeepsItsShapeWithFeetPlanted) {
  MANNEQUIN_REQUIRE_SHARED_DATA(testing::SharedDataPath("makehuman/base.obj"));
  MANNEQUIN_REQUIRE_SHARED_DATA(testing::SharedDataPath("cmu/131_01.bvh"));
  ExpectRetargetedInItsOwnShape(MakeHuman(), "makehuman");
}

TEST(RetargetCommand, CmuOntoSmplKeepsItsShapeWithFeetPlanted) {
  MANNEQUIN_REQUIRE_SHARED_DATA(testing::SharedDataPath("bodies/smpl_man_tpose.obj"));
  MANNEQUIN_REQUIRE_SHARED_DATA(testing::SharedDataPath("cmu/131_01.bvh"));
  ExpectRetargetedInItsOwnShape(Smpl(), "smpl");
}

// The motion part alone: a history that exists drives a calibrated model; its dofs must match.
TEST(RetargetCommand, AnglesAloneDriveTheTargetModel) {
  const std::string root = testing::TempDir("retarget_angles");
  const std::string model = testing::FixturePath("dh/full_body.yaml");
  const auto r = RunCli({"retarget", "--angles", testing::FixturePath("dh/walking.angles"),
                         "--model", model, "--source-model", model, "--out", root + "/t.dat"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ControlPointSeries data = ReadDataFile(root + "/t.dat");
  EXPECT_EQ(data.StepCount(), 201);
  EXPECT_EQ(data.point_count, kControlPointCount);
  EXPECT_DOUBLE_EQ(data.rate_hz, 100.0);
  // A history of another model: exit 2 naming the file, nothing written.
  const std::string wrong = root + "/wrong.angles";
  std::ofstream(wrong) << "# dofs: a b c\n0 0 0\n";
  const auto bad =
      RunCli({"retarget", "--angles", wrong, "--model", model, "--out", root + "/w.dat"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("wrong.angles"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(root + "/w.dat"));
}

// A body that is not segmented: exit 2 naming the folder and the missing segments, nothing
// written.
TEST(RetargetCommand, UnsegmentedBodyExitsTwoWritingNothing) {
  const std::string bvh = testing::SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string root = testing::TempDir("retarget_unsegmented");
  fs::create_directories(root + "/body");
  fs::copy_file(testing::FixturePath("mannequin/torso.seg"), root + "/body/torso.seg");
  const auto r = RunCli({"retarget", "--mocap", bvh, "--map", "cmu", "--mannequin", root + "/body",
                         "--out", root + "/out", "--frames", "0:10"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(root + "/body"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("pelvis"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root + "/out"));
}

}  // namespace
}  // namespace mannequin
