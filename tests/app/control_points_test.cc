// `mannequin control-points --from mocap|dh` (issue 6): data files from the real mocap files
// with the shipped maps, gap policies with statistics, the DH path equal to `fk --out`.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/legacy/data_file.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::FixturePath;
using testing::MapPath;
using testing::RunCli;
using testing::SharedDataPath;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

int LineCount(const std::string& path) {
  std::ifstream in(path);
  int n = 0;
  for (std::string line; std::getline(in, line);) n += line.empty() ? 0 : 1;
  return n;
}

TEST(ControlPointsCli, FromEveryRealFileWithItsShippedMap) {
  struct Case {
    const char* data;
    const char* map;
    int steps;
  };
  const std::string dir = testing::TempDir("control_points");
  for (const Case& c :
       {Case{"btk/PiG_Calibration-FlatFoot-One.c3d", "vicon_plugin_gait.yaml", 1},
        Case{"btk/PiG_Motion-FlatFoot-Full.c3d", "vicon_plugin_gait_walk.yaml", 315},
        Case{"cmu/131_01.bvh", "cmu_bvh.yaml", 994},
        Case{"opensim/subject01_walk1.trc", "opensim_trc.yaml", 151}}) {
    const std::string data = SharedDataPath(c.data);
    MANNEQUIN_REQUIRE_SHARED_DATA(data);
    const std::string out = dir + "/out.dat";
    const auto result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map",
                                MapPath(c.map), "--out", out});
    ASSERT_EQ(result.exit_code, 0) << c.data << ": " << result.err;
    // Gap statistics are printed in every run (the used points of these files have none).
    EXPECT_NE(result.out.find("gaps: "), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("0 missing samples"), std::string::npos) << result.out;
    EXPECT_EQ(LineCount(out), c.steps) << c.data;
    std::istringstream first_line(ReadText(out));
    int values = 0;
    std::string line;
    std::getline(first_line, line);
    std::istringstream numbers(line);
    for (double v; numbers >> v;) ++values;
    EXPECT_EQ(values, 72) << c.data;
  }
}

// A map that reads the head marker LFHD, missing in 30 frames of the walking trial.
std::string MapWithHeadMarker(const std::string& dir) {
  std::string map = ReadText(MapPath("vicon_plugin_gait_walk.yaml"));
  const std::string neck = "neck: {mean: [C7, CLAV]}";
  map.replace(map.find(neck), neck.size(), "neck: {mean: [C7, CLAV, LFHD]}");
  const std::string path = dir + "/head.yaml";
  std::ofstream(path) << map;
  return path;
}

TEST(ControlPointsCli, GapPoliciesOnTheRealWalkingTrial) {
  const std::string data = SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const std::string dir = testing::TempDir("control_points_gaps");
  const std::string map = MapWithHeadMarker(dir);
  const std::string out = dir + "/out.dat";
  // Default: fail, naming the point and its frame ranges, writing nothing.
  auto result =
      RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map", map, "--out", out});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("'LFHD' frames "), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // drop: the 30 frames go, the statistics say so.
  result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map", map, "--gaps",
                   "drop", "--out", out});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("30 missing samples"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("dropped 30 frames"), std::string::npos) << result.out;
  EXPECT_EQ(LineCount(out), 285);
  // fill:N with N shorter than the longest gap fails naming it; a long enough N fills all.
  result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map", map, "--gaps",
                   "fill:1", "--out", dir + "/short.dat"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("LFHD"), std::string::npos) << result.err;
  result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map", map, "--gaps",
                   "fill:30", "--out", out});
  if (result.exit_code == 0) {
    EXPECT_NE(result.out.find("filled"), std::string::npos) << result.out;
    EXPECT_EQ(LineCount(out), 315);
  } else {
    // A gap touching the first or last frame cannot be interpolated: named in the message.
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.err.find("first/last frame"), std::string::npos) << result.err;
  }
  result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map", map, "--gaps",
                   "sometimes", "--out", out});
  EXPECT_EQ(result.exit_code, 2);
}

TEST(ControlPointsCli, FromDhEqualsFk) {
  const std::string dir = testing::TempDir("control_points_dh");
  const std::string model = FixturePath("dh/full_body.yaml");
  const std::string angles = FixturePath("dh/walking.angles");
  auto result = RunCli({"control-points", "--from", "dh", "--model", model, "--angles", angles,
                        "--out", dir + "/cp.dat"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  result = RunCli({"fk", "--model", model, "--angles", angles, "--out", dir + "/fk.dat"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_EQ(ReadText(dir + "/cp.dat"), ReadText(dir + "/fk.dat"));
  EXPECT_GT(LineCount(dir + "/cp.dat"), 1);
  result = RunCli({"control-points", "--from", "dh", "--model", model, "--out", dir + "/x.dat"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--angles"), std::string::npos) << result.err;
}

// Real-data fits (issue 6): the fixture mannequin aligned with --scale-segments to the first
// frame of the Plug-in Gait calibration trial and of CMU 131_01, through the animation data
// file that control-points writes (`align --map` is not wired yet). Observed on 2026-12-14:
// PiG rms 7.4 mm, max 18.7 mm (shoulders); CMU rms 5.4 mm, max 13.8 mm (right shoulder).
// Tolerances: +-2 mm on the rms and a 25 mm ceiling on the max leave room for solver
// changes but not for a wrong fit (without --scale-segments the rms is 24.7 mm and
// 31.0 mm; a mirroring axes declaration is rejected by the map reader).
// docs/real_data.md explains what limits them.
TEST(ControlPointsCli, RealDataFitsOfTheFixtureMannequin) {
  struct Case {
    const char* data;
    const char* map;
    double rms_m;
    double limb_m;  // knees and ankles: the scaled legs fit almost exactly
  };
  const std::string dir = testing::TempDir("real_fits");
  for (const Case& c :
       {Case{"btk/PiG_Calibration-FlatFoot-One.c3d", "vicon_plugin_gait.yaml", 0.0074, 0.003},
        Case{"cmu/131_01.bvh", "cmu_bvh.yaml", 0.0054, 0.003}}) {
    const std::string data = SharedDataPath(c.data);
    MANNEQUIN_REQUIRE_SHARED_DATA(data);
    const std::string targets = dir + "/targets.dat";
    auto result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map",
                          MapPath(c.map), "--frames", "0:1", "--out", targets});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    const std::string report = dir + "/report.json";
    result = RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", targets,
                     "--scale-segments", "--out", dir + "/aligned", "--report", report});
    ASSERT_EQ(result.exit_code, 0) << c.data << ": " << result.err;
    const auto json = nlohmann::json::parse(ReadText(report));
    EXPECT_NEAR(json["rms"].get<double>(), c.rms_m, 0.002) << c.data;
    EXPECT_LT(json["max"].get<double>(), 0.025) << c.data;
    for (const auto& joint : json["joints"]) {
      const std::string name = joint["name"];
      if (name.find("knee") != std::string::npos || name.find("ankle") != std::string::npos) {
        EXPECT_LT(joint["error"].get<double>(), c.limb_m) << c.data << " " << name;
      }
    }
  }
}

// `align --map`: the mocap file straight in, the same fit as through the data file.
TEST(ControlPointsCli, AlignTakesMocapWithAMap) {
  const std::string data = SharedDataPath("btk/PiG_Calibration-FlatFoot-One.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const std::string dir = testing::TempDir("align_map");
  const std::string report = dir + "/report.json";
  auto result = RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", data,
                        "--map", MapPath("vicon_plugin_gait.yaml"), "--scale-segments", "--out",
                        dir + "/aligned", "--report", report});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NEAR(nlohmann::json::parse(ReadText(report))["rms"].get<double>(), 0.0074, 0.002);
  result = RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", data, "--map",
                   MapPath("cmu_bvh.yaml"), "--out", dir + "/x", "--report", dir + "/x.json"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("bvh"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace mannequin
