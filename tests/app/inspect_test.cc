// `mannequin inspect FILE [--json] [--frame K]` (issue 6): exact JSON keys on the real files,
// positions in the file's own units and axes, and bad input exiting 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::RunCli;
using testing::SharedDataPath;

TEST(InspectCli, PlugInGaitCalibrationJson) {
  const std::string path = SharedDataPath("btk/PiG_Calibration-FlatFoot-One.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  const auto result = RunCli({"inspect", path, "--json", "--frame", "0"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  for (const char* key : {"format", "frames", "rate", "units", "labels", "missing", "frame"}) {
    EXPECT_TRUE(json.contains(key)) << key;
  }
  EXPECT_EQ(json["format"], "c3d");
  EXPECT_EQ(json["frames"], 1);
  EXPECT_DOUBLE_EQ(json["rate"].get<double>(), 100.0);
  EXPECT_EQ(json["units"], "mm");
  ASSERT_EQ(json["labels"].size(), 138u);
  EXPECT_EQ(json["labels"][0], "LFHD");
  EXPECT_EQ(json["missing"]["RFEP"], 0);
  EXPECT_EQ(json["frame"]["index"], 0);
  // File units (mm) and axes, as decoded independently.
  const auto rfep = json["frame"]["points"]["RFEP"];
  ASSERT_EQ(rfep.size(), 3u);
  EXPECT_NEAR(rfep[0].get<double>(), -107.712471, 1e-4);
  EXPECT_NEAR(rfep[2].get<double>(), 926.117432, 1e-4);
}

TEST(InspectCli, WalkingTrialMissingCountsAndNullPoints) {
  const std::string path = SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  const auto result = RunCli({"inspect", path, "--json", "--frame", "314"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["frames"], 315);
  EXPECT_EQ(json["missing"]["LFHD"], 30);
  EXPECT_EQ(json["missing"]["RGroundReactionForce"], 261);
  int nulls = 0;
  for (const auto& [label, point] : json["frame"]["points"].items()) nulls += point.is_null();
  EXPECT_GT(nulls, 0);  // the kinetic outputs are missing at the last frame
  EXPECT_FALSE(json["frame"]["points"]["RFEP"].is_null());
}

TEST(InspectCli, BvhAndTrcText) {
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  const std::string trc = SharedDataPath("opensim/subject01_walk1.trc");
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  MANNEQUIN_REQUIRE_SHARED_DATA(trc);
  auto result = RunCli({"inspect", bvh, "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["format"], "bvh");
  EXPECT_EQ(json["frames"], 994);
  EXPECT_NEAR(json["rate"].get<double>(), 120.0, 0.01);
  EXPECT_EQ(json["units"], "");  // BVH declares none (a joint map or --units does)
  EXPECT_FALSE(json.contains("frame"));
  result = RunCli({"inspect", trc});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_NE(result.out.find("frames  151"), std::string::npos) << result.out;
  EXPECT_NE(result.out.find("R.ASIS"), std::string::npos);
}

TEST(InspectCli, BadInputExitsTwoNamingTheFile) {
  const std::string garbage = testing::FixturePath("malformed/trc/garbage_cell.trc");
  auto result = RunCli({"inspect", garbage});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("garbage_cell.trc"), std::string::npos) << result.err;
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  result = RunCli({"inspect", bvh, "--frame", "994"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("994"), std::string::npos) << result.err;
}

// Debian assimp-testmodels' Boxing_Toes declares 3069 frames and holds 3070: it loads, with
// one warning on stderr and the same in the JSON's "warnings".
TEST(InspectCli, BoxingToesLoadsWithAWarning) {
  const std::string path = "/usr/share/assimp/models/BVH/Boxing_Toes.bvh";
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  const auto result = RunCli({"inspect", path, "--json"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const auto json = nlohmann::json::parse(result.out);
  EXPECT_EQ(json["frames"], 3069);
  ASSERT_EQ(json["warnings"].size(), 1u);
  const std::string warning = json["warnings"][0];
  EXPECT_NE(warning.find("Frames: 3069 but holds 3070"), std::string::npos) << warning;
  EXPECT_EQ(result.err, "mannequin: warning: " + warning + "\n");
}

// A Frame Time of 0 needs --fps; with it the file loads at that rate.
TEST(InspectCli, ZeroFrameTimeNeedsFps) {
  const std::string path = testing::FixturePath("malformed/bvh/zero_frame_time.bvh");
  auto result = RunCli({"inspect", path, "--json"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--fps"), std::string::npos) << result.err;
  result = RunCli({"inspect", path, "--json", "--fps", "30"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(result.out)["rate"].get<double>(), 30.0);
}

// A directory where a file is expected: "is a directory", with the option the user typed.
TEST(InspectCli, DirectoryIsNamedWithTheOptionTyped) {
  const std::string folder = testing::TempDir("cli_directory");
  auto result = RunCli({"inspect", folder});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("is a directory"), std::string::npos) << result.err;
  result = RunCli({"control-points", "--from", "mocap", "--mocap", folder, "--map",
                   testing::MapPath("cmu_bvh.yaml"), "--out", folder + "/x.dat"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--mocap: '" + folder + "' is a directory"), std::string::npos)
      << result.err;
  result = RunCli({"align", "--mannequin", testing::FixturePath("mannequin"), "--targets", folder,
                   "--map", testing::MapPath("cmu_bvh.yaml"), "--out", folder + "/o", "--report",
                   folder + "/r.json"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--targets: '" + folder + "' is a directory"), std::string::npos)
      << result.err;
  // torques used CLI11's own check ("File is actually a directory").
  result = RunCli({"torques", "--mannequin", testing::FixturePath("mannequin"), "--forces", folder,
                   "--data", testing::FixturePath("mannequin/control_points.dat"), "--out",
                   folder + "/t.json"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--forces: '" + folder + "' is a directory"), std::string::npos)
      << result.err;
  // --map takes a path or a shipped map's name; a directory is neither.
  result = RunCli({"control-points", "--from", "mocap", "--mocap",
                   testing::FixturePath("mannequin/control_points.dat"), "--map", folder, "--out",
                   folder + "/x.dat"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("--map: '" + folder + "' is a directory"), std::string::npos)
      << result.err;
  // batch's manifest is positional: the check names it as --help does ("manifest").
  result = RunCli({"batch", folder});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find("manifest: '" + folder + "' is a directory"), std::string::npos)
      << result.err;
}

}  // namespace
}  // namespace mannequin
