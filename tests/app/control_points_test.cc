// `mannequin control-points --from mocap|dh` (issue 6): data files from the real mocap files
// with the shipped maps, gap policies with statistics, the DH path equal to `fk --out`.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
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
  for (const Case& c : {Case{"btk/PiG_Calibration-FlatFoot-One.c3d", "vicon_plugin_gait.yaml", 1},
                        Case{"btk/PiG_Motion-FlatFoot-Full.c3d", "vicon_plugin_gait.yaml", 315},
                        Case{"btk/PiG_Calibration-FlatFoot-One.c3d", "plugin_gait_markers.yaml", 1},
                        Case{"btk/PiG_Motion-FlatFoot-Full.c3d", "plugin_gait_markers.yaml", 315},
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
  std::string map = ReadText(MapPath("vicon_plugin_gait.yaml"));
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

// One map for the static and the walking trial: the walk, converted with the map the static
// trial uses, faces its walking direction (+x in scan axes) with its left at +y.
TEST(ControlPointsCli, TheWalkFacesItsWalkingDirection) {
  const std::string data = SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const std::string dir = testing::TempDir("control_points_walk");
  for (const char* map : {"vicon_plugin_gait.yaml", "plugin_gait_markers.yaml"}) {
    const std::string out = dir + "/walk.dat";
    const auto result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map",
                                MapPath(map), "--out", out});
    ASSERT_EQ(result.exit_code, 0) << result.err;
    EXPECT_EQ(result.err.find("warning"), std::string::npos) << result.err;
    EXPECT_NE(result.out.find("axes: up +z"), std::string::npos) << result.out;
    const ControlPointSeries series = ReadDataFile(out);
    const int last = series.StepCount() - 1;
    auto mid_hip = [&](int step) { return 0.5 * (series.At(step, 9) + series.At(step, 10)); };
    const Eigen::Vector3d travel = mid_hip(last) - mid_hip(0);
    // More than 2 m forward; sideways drift under 5 degrees of it.
    EXPECT_GT(travel.x(), 2.0) << map;
    EXPECT_LT(std::abs(travel.y()), std::tan(5.0 * std::numbers::pi / 180.0) * travel.x()) << map;
    for (int step = 0; step <= last; ++step) {
      ASSERT_GT(series.At(step, 10).y(), series.At(step, 9).y()) << map << " step " << step;
    }
  }
}

// Coincident hip centres give no heading: exit 2 naming the points.
TEST(ControlPointsCli, DegenerateHeadingExitsTwoNamingThePoints) {
  const std::string data = SharedDataPath("btk/PiG_Calibration-FlatFoot-One.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const std::string dir = testing::TempDir("control_points_degenerate");
  std::string map = ReadText(MapPath("vicon_plugin_gait.yaml"));
  map.replace(map.find("left_hip: LFEP"), 14, "left_hip: RFEP");
  const std::string path = dir + "/coincident_hips.yaml";
  std::ofstream(path) << map;
  const auto result = RunCli({"control-points", "--from", "mocap", "--mocap", data, "--map", path,
                              "--out", dir + "/x.dat"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("degenerate"), std::string::npos) << result.err;
  EXPECT_NE(result.err.find("right_hip (RFEP) -> left_hip (RFEP)"), std::string::npos)
      << result.err;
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

// Real-data fits (issue 12): the fixture mannequin aligned straight from the mocap files with
// the shipped maps and no flag beyond --mannequin --targets --map --out --report (scaling and
// the floor are the default for mocap). Thresholds are the (OpenSim's scaling best
// practice: RMS < 1 cm, max < 2 cm), not this file's numbers: observed on 2026-12-15 PiG
// static rms 1.0 mm / max 2.2 mm, walk frame 0 0.8 / 1.6, CMU 1.5 / 4.0, OpenSim TRC 0.8 / 1.9.
// The stance sole stands on the capture's floor within 2 mm. docs/real_data.md explains the
// numbers and what limits them.
constexpr const char* kWalkMap = "vicon_plugin_gait.yaml";  // one map for every PiG trial

TEST(ControlPointsCli, RealDataFitsOfTheFixtureMannequin) {
  struct Case {
    const char* data;
    const char* map;
    double max_rms_m;
    double max_error_m;
  };
  const std::string dir = testing::TempDir("real_fits");
  for (const Case& c :
       {Case{"btk/PiG_Calibration-FlatFoot-One.c3d", "vicon_plugin_gait.yaml", 0.005, 0.010},
        Case{"btk/PiG_Motion-FlatFoot-Full.c3d", kWalkMap, 0.010, 0.020},
        Case{"cmu/131_01.bvh", "cmu_bvh.yaml", 0.010, 0.020},
        Case{"opensim/subject01_static.trc", "opensim_trc.yaml", 0.010, 0.020}}) {
    const std::string data = SharedDataPath(c.data);
    MANNEQUIN_REQUIRE_SHARED_DATA(data);
    const std::string report = dir + "/report.json";
    const auto result =
        RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", data, "--map",
                MapPath(c.map), "--out", dir + "/aligned", "--report", report});
    ASSERT_EQ(result.exit_code, 0) << c.data << ": " << result.err;
    EXPECT_NE(result.out.find("scales: torso length"), std::string::npos) << result.out;
    const auto json = nlohmann::json::parse(ReadText(report));
    EXPECT_EQ(json["target_kind"], "mocap");
    EXPECT_LE(json["rms"].get<double>(), c.max_rms_m) << c.data;
    for (const auto& joint : json["joints"]) {
      EXPECT_LE(joint["error"].get<double>(), c.max_error_m) << c.data << " " << joint["name"];
    }
    // Every group reports its scale per axis; the torso's width is fitted apart from its length.
    const auto& torso = json["groups"][0];
    EXPECT_EQ(torso["scales_fitted"].size(), 3u) << torso;
    EXPECT_TRUE(json["floor"]["used"].get<bool>()) << c.data;
    const std::string stance = json["floor"]["stance_foot"];
    EXPECT_LT(std::abs(json["floor"]["sole_height"][stance].get<double>()), 0.002) << c.data;
  }
}

// Scaling by default for every mocap target: a data file written by control-points --from
// mocap says `source: mocap` (and its floor) in its sidecar, so align fits it as the --map
// route does (same rms and scales, feet on the floor); --no-scale still wins; a DH data file
// (fk) keeps s = 1.
TEST(ControlPointsCli, MocapDataFilesAreScaledByDefaultDhDataIsNot) {
  const std::string c3d = SharedDataPath("btk/PiG_Calibration-FlatFoot-One.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(c3d);
  const std::string dir = testing::TempDir("mocap_data_scaled");
  const std::string map = MapPath("vicon_plugin_gait.yaml");
  ASSERT_EQ(RunCli({"control-points", "--from", "mocap", "--input", c3d, "--map", map, "--out",
                    dir + "/pig.dat"})
                .exit_code,
            0);
  const std::string meta = ReadText(dir + "/pig.dat.meta");
  EXPECT_NE(meta.find("source: mocap"), std::string::npos) << meta;
  EXPECT_NE(meta.find("floor_z: 0"), std::string::npos) << meta;  // C3D: the lab floor
  auto align = [&](const std::string& targets, std::vector<std::string> extra) {
    std::vector<std::string> args = {"align",          "--mannequin", FixturePath("mannequin"),
                                     "--targets",      targets,       "--out",
                                     dir + "/aligned", "--report",    dir + "/r.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto run = RunCli(args);
    EXPECT_EQ(run.exit_code, 0) << run.err;
    return nlohmann::json::parse(ReadText(dir + "/r.json"));
  };
  const auto via_map = align(c3d, {"--map", map});
  const auto via_data = align(dir + "/pig.dat", {});
  EXPECT_EQ(via_data["target_kind"], "data");
  EXPECT_EQ(via_data["target_source"], "mocap");
  EXPECT_TRUE(via_data["solver"]["scale_segments"].get<bool>());
  EXPECT_TRUE(via_data["floor"]["used"].get<bool>());
  // The same frame through either route: the same fit (the data file rounds to 1e-9 m).
  EXPECT_NEAR(via_data["rms"].get<double>(), via_map["rms"].get<double>(), 1e-5);
  EXPECT_LE(via_data["rms"].get<double>(), 0.005);  // issue 12's static bar
  const auto unscaled = align(dir + "/pig.dat", {"--no-scale"});
  EXPECT_FALSE(unscaled["solver"]["scale_segments"].get<bool>());
  EXPECT_GT(unscaled["rms"].get<double>(), 0.005);

  ASSERT_EQ(RunCli({"fk", "--model", FixturePath("dh/full_body.yaml"), "--angles",
                    FixturePath("dh/walking.angles"), "--out", dir + "/walk.dat"})
                .exit_code,
            0);
  EXPECT_NE(ReadText(dir + "/walk.dat.meta").find("source: dh"), std::string::npos);
  const auto dh = align(dir + "/walk.dat", {});
  EXPECT_EQ(dh["target_source"], "dh");
  EXPECT_FALSE(dh["solver"]["scale_segments"].get<bool>());
  EXPECT_FALSE(dh["floor"]["used"].get<bool>());
}

// --frame K fits another frame of the walk; beyond the trial exits 2 naming the flag.
TEST(ControlPointsCli, AlignFrameOfTheWalk) {
  const std::string data = SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const std::string dir = testing::TempDir("align_frame");
  auto run = [&](const std::string& frame) {
    return RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", data, "--map",
                   MapPath(kWalkMap), "--frame", frame, "--out", dir + "/aligned", "--report",
                   dir + "/report.json"});
  };
  const auto ok = run("100");
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto json = nlohmann::json::parse(ReadText(dir + "/report.json"));
  EXPECT_EQ(json["frame"].get<int>(), 100);
  EXPECT_LE(json["rms"].get<double>(), 0.010);
  const auto beyond = run("315");
  EXPECT_EQ(beyond.exit_code, 2);
  EXPECT_NE(beyond.err.find("--frame"), std::string::npos) << beyond.err;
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
  EXPECT_LE(nlohmann::json::parse(ReadText(report))["rms"].get<double>(), 0.005);
  // --no-scale keeps the scan's proportions: the rigid fit is far worse (issue 12: 24.7 mm).
  result = RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", data, "--map",
                   MapPath("vicon_plugin_gait.yaml"), "--no-scale", "--out", dir + "/rigid",
                   "--report", dir + "/rigid.json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto rigid = nlohmann::json::parse(ReadText(dir + "/rigid.json"));
  EXPECT_GT(rigid["rms"].get<double>(), 0.015);
  EXPECT_EQ(rigid["groups"][0]["scale"].get<double>(), 1.0);
  result = RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", data, "--map",
                   MapPath("cmu_bvh.yaml"), "--out", dir + "/x", "--report", dir + "/x.json"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("bvh"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace mannequin
