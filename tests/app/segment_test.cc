// CLI tests of `mannequin segment`: the synthetic fixture mannequin welded into one OBJ and cut
// again (synthetic ground truth), the MakeHuman base mesh with its default skeleton (real
// data, SPEC 7 example flags), and malformed inputs (exit 2 with a clear message).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "body/edge_loops.h"
#include "body/segmentation.h"
#include "body/synth_mannequin.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/obj.h"
#include "io/text_reader.h"
#include "tests/app/segment_checks.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectSharedLoops;
using ::mannequin::testing::FixturePath;
using ::mannequin::testing::ReadJson;
using ::mannequin::testing::RunCli;
using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;
using ::mannequin::testing::Vec;

// The 15 synthetic segments as one OBJ, nodes with identical coordinates merged.
std::string WriteWeldedSynthetic(const std::string& dir) {
  const Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  const std::string path = dir + "/body.obj";
  WriteObjFile(path, body);
  return path;
}

TEST(SegmentCli, SyntheticMannequinReproducesItsEdgeCentroids) {
  const std::string dir = TempDir("segment_synth");
  const std::string obj = WriteWeldedSynthetic(dir);
  const auto r = RunCli({"segment", "--mesh", obj, "--landmarks",
                         FixturePath("landmarks/synthetic_true_centres.yaml"), "--out",
                         dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  EXPECT_EQ(report["units"], "m");
  const SyntheticMannequin synth = GenerateSyntheticMannequin();
  for (int j = 0; j < kJointCount; ++j) {
    // Same planes through the same points as the generator: 1 mm is the brief's bar.
    EXPECT_LE((Vec(report["joints"][j]["centroid"]) - synth.joints.edge_centroids[j]).norm(), 1e-3)
        << kJoints[j].name;
  }
  EXPECT_TRUE(report["warnings"].empty()) << report["warnings"].dump();
  ExpectSharedLoops(dir + "/out", report);
}

TEST(SegmentCli, MakeHumanBaseMeshWithDefaultSkeleton) {
  const std::string obj = SharedDataPath("makehuman/base.obj");
  const std::string skel = SharedDataPath("makehuman/default.mhskel");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(skel);
  const std::string dir = TempDir("segment_mh");
  const auto r = RunCli({"segment", "--mesh", obj, "--group", "body", "--units", "dm", "--up", "y",
                         "--front", "z", "--landmarks", skel, "--out", dir + "/out", "--report",
                         dir + "/report.json", "--png", dir + "/segmented.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The picture: a PNG of the default render size (IHDR width and height, big-endian).
  std::ifstream png(dir + "/segmented.png", std::ios::binary);
  unsigned char header[24] = {};
  png.read(reinterpret_cast<char*>(header), sizeof header);
  ASSERT_TRUE(png.good());
  EXPECT_EQ(std::string(reinterpret_cast<char*>(header) + 1, 3), "PNG");
  const auto be32 = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  EXPECT_EQ(be32(16), 1200);
  EXPECT_EQ(be32(20), 800);
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  for (const auto& s : report["segments"]) EXPECT_GT(s["polygons"].get<int>(), 100) << s["name"];
  ExpectSharedLoops(dir + "/out", report);
  // Round joints: edge centroid within 3 cm of the skeleton's joint centre. Hips and spine
  // joints (neck, pelvis_torso) are offset by design (SPEC 3); their offsets are reported.
  for (const auto& joint : report["joints"]) {
    const std::string name = joint["name"];
    const double distance = joint["distance"];
    if (name == "neck" || name == "pelvis_torso" || name == "right_hip" || name == "left_hip") {
      EXPECT_TRUE(joint.contains("offset"));
      EXPECT_LT(distance, 0.10) << name;
      continue;
    }
    EXPECT_LE(distance, 0.03) << name;
  }
  // The A-pose arms were raised by about 45 degrees.
  EXPECT_NEAR(report["arm_rotation_deg"]["left"].get<double>(), 46.7, 2.0);
  EXPECT_NEAR(report["arm_rotation_deg"]["right"].get<double>(), -46.7, 2.0);
}

TEST(SegmentCli, MalformedInputsExitTwoWithAMessage) {
  const std::string dir = TempDir("segment_bad");
  const std::string obj = WriteWeldedSynthetic(dir);
  // Landmarks missing a joint.
  std::string text = ReadTextFile(FixturePath("landmarks/synthetic_true_centres.yaml"));
  text.erase(text.find("  left_knee"),
             text.find('\n', text.find("  left_knee")) + 1 - text.find("  left_knee"));
  std::ofstream(dir + "/missing.yaml") << text;
  auto r = RunCli(
      {"segment", "--mesh", obj, "--landmarks", dir + "/missing.yaml", "--out", dir + "/o1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("left_knee"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o1"));
  // A plane that misses the mesh (neck landmark far above the head).
  std::string high = ReadTextFile(FixturePath("landmarks/synthetic_true_centres.yaml"));
  high.replace(high.find("neck: [0, 0, 1.5]"), 17, "neck: [0, 0, 9.5]");
  std::ofstream(dir + "/high.yaml") << high;
  r = RunCli({"segment", "--mesh", obj, "--landmarks", dir + "/high.yaml", "--out", dir + "/o2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not meet the mesh"), std::string::npos) << r.err;
  // Bad axes and units.
  r = RunCli({"segment", "--mesh", obj, "--up", "z", "--front", "z", "--landmarks",
              FixturePath("landmarks/synthetic_true_centres.yaml"), "--out", dir + "/o3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different axes"), std::string::npos) << r.err;
  r = RunCli({"segment", "--mesh", obj, "--units", "inch", "--landmarks",
              FixturePath("landmarks/synthetic_true_centres.yaml"), "--out", dir + "/o4"});
  EXPECT_EQ(r.exit_code, 2);
  // Unknown landmarks format.
  std::ofstream(dir + "/l.txt") << "x";
  r = RunCli({"segment", "--mesh", obj, "--landmarks", dir + "/l.txt", "--out", dir + "/o5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected landmarks as"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mannequin
