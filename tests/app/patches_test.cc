// `mannequin patches` on the committed fixture mannequin.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "body/edge_loops.h"
#include "io/legacy/segment_file.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

TEST(PatchesCommand, WritesClosedPatchesAndAReport) {
  const std::string root = testing::TempDir("cli_patches");
  const std::string out = root + "/patches", report = root + "/patches.json";
  const auto r = RunCli({"patches", "--mannequin", testing::FixturePath("mannequin"), "--out", out,
                         "--report", report, "--resolution", "12"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("patch_right_hip"), std::string::npos) << r.out;  // the table
  int files = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    ++files;
    const BodySegment seg = ReadSegmentFile(entry.path().string());
    EXPECT_EQ(FindEdgeLoops(seg.mesh).loops.size(), 0u) << entry.path();
    EXPECT_EQ(seg.mesh.nodes.size(), 2u + 5u * 12u) << entry.path();
  }
  EXPECT_EQ(files, 16);  // 12 spheres + 4 ellipsoids
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(report));
  EXPECT_EQ(j["units"], "m");
  EXPECT_EQ(j["counts"]["spheres"], 12);
  EXPECT_EQ(j["counts"]["ellipsoids"], 4);
  EXPECT_EQ(j["patches"].size(), 16u);
  // The right elbow sphere following the lower arm: fixture elbow edge radius 0.038, centre
  // at the elbow; its file carries the lower arm's control points and places it by t.
  bool found = false;
  for (const auto& p : j["patches"]) {
    if (p["name"] != "patch_right_elbow_right_lower_arm") continue;
    found = true;
    EXPECT_EQ(p["shape"], "sphere");
    EXPECT_NEAR(p["axes"][0].get<double>(), 0.076, 1e-7);
    EXPECT_NEAR(p["centre"][1].get<double>(), -0.461847, 1e-8);
    EXPECT_EQ(p["control_points"], nlohmann::json::array({5, 7, 19}));
    const BodySegment seg = ReadSegmentFile(out + "/" + p["file"].get<std::string>());
    EXPECT_EQ(seg.control_points, (std::array<int, 3>{5, 7, 19}));
    EXPECT_NEAR(seg.world_from_file_translation.y(), -0.461847, 1e-8);
  }
  EXPECT_TRUE(found);
}

TEST(PatchesCommand, BadInputExitsTwo) {
  const std::string root = testing::TempDir("cli_patches_bad");
  auto r = RunCli({"patches", "--mannequin", testing::FixturePath("mannequin"), "--out",
                   root + "/p", "--resolution", "7"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("resolution"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root + "/p"));
  r = RunCli({"patches", "--mannequin", root, "--out", root + "/p"});  // no segment files
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing segment files"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mannequin
