// CLI tests of `mannequin segment` on bodies made at test time from the shared SMPL body, as the
// bodies it has not seen differ from it: in centimetres or millimetres without --units, with a
// rig's hip joints higher above the crotch, a jointed mannequin of separate pieces and an open
// shell.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "body/patches.h"
#include "body/segmentation.h"
#include "io/mesh/obj.h"
#include "io/text_reader.h"
#include "tests/app/segment_checks.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectSharedLoops;
using ::mannequin::testing::ReadJson;
using ::mannequin::testing::RunCli;
using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;
using ::mannequin::testing::Vec;

// Mirror image in the median plane (scan y).
Eigen::Vector3d Mirrored(Eigen::Vector3d p) {
  p.y() = -p.y();
  return p;
}

// An OBJ from many tools is in centimetres or millimetres: without --units, segment takes the
// unit that makes the body's height a stature, says so, and cuts the same mannequin as from
// metres (the report and the segment files are in metres).
TEST(SegmentCli, SmplInCentimetresOrMillimetresWithoutUnitsIsReadFromItsHeight) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const std::string dir = TempDir("segment_smpl_units");
  auto r = RunCli({"segment", "--mesh", obj, "--up", "y", "--front", "z", "--out", dir + "/m",
                   "--report", dir + "/m.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json metres = ReadJson(dir + "/m.json");
  EXPECT_EQ(metres["mesh"]["input_units"], "m");
  for (const auto& [units, scale] : {std::pair{"cm", 100.0}, std::pair{"mm", 1000.0}}) {
    Mesh mesh = ReadObjFile(obj);
    for (auto& p : mesh.nodes) p *= scale;
    const std::string path = dir + "/smpl_" + units + ".obj";
    WriteObjFile(path, mesh);
    r = RunCli({"segment", "--mesh", path, "--up", "y", "--front", "z", "--out", dir + "/" + units,
                "--report", dir + "/" + units + ".json"});
    ASSERT_EQ(r.exit_code, 0) << units << ": " << r.err;
    EXPECT_NE(r.err.find(std::string("units: ") + units + ", from the mesh's height"),
              std::string::npos)
        << r.err;
    const nlohmann::json report = ReadJson(dir + "/" + units + ".json");
    EXPECT_EQ(report["mesh"]["input_units"], units);
    ASSERT_EQ(report["segments"].size(), 15u);
    for (int j = 0; j < kJointCount; ++j) {
      // The OBJ keeps 6 decimals: in mm that is exact, in cm 1e-8 m; 1 mm is far above both.
      EXPECT_LE(
          (Vec(report["joints"][j]["centroid"]) - Vec(metres["joints"][j]["centroid"])).norm(),
          1e-3)
          << units << " " << kJoints[j].name;
    }
  }
  // --units still wins: the cm file read as metres is a 179 m body, refused with the flags named.
  r = RunCli({"segment", "--mesh", dir + "/smpl_cm.obj", "--units", "m", "--up", "y", "--front",
              "z", "--out", dir + "/wrong"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("179 m tall in units m along up y"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("give --units, --up, --height H"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/wrong"));
}

// A rig's hip joints may lie higher above the crotch than SPEC 3's 45-degree hip plane allows
// (here SMPL's own estimate raised 5 cm, to about 0.53 of the stature, the anthropometric hip
// height; a coarse mesh whose polygons bridge the crotch lower down does the same): the
// 45-degree plane then meets the other leg. segment refuses that loop and inclines the plane
// more steeply, so each hip is one closed loop near its joint, mirrored left and right.
TEST(SegmentCli, HipsHighAboveTheCrotchAreCutWithASteeperPlane) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const std::string dir = TempDir("segment_smpl_high_hips");
  auto r = RunCli(
      {"landmarks", "--mesh", obj, "--up", "y", "--front", "z", "--out", dir + "/auto.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The file is in the mesh's axes (+Y up): raise the hips' second coordinate.
  constexpr double kRaise = 0.05;  // m
  std::string text = ReadTextFile(dir + "/auto.yaml");
  const std::regex hip(R"((  (right|left)_hip: \[)([^,]+), ([^,]+), ([^\]]+)\])");
  std::string raised;
  auto begin = std::sregex_iterator(text.begin(), text.end(), hip);
  std::size_t last = 0;
  int found = 0;
  for (auto it = begin; it != std::sregex_iterator(); ++it, ++found) {
    const std::smatch& m = *it;
    raised += text.substr(last, m.position() - last);
    raised += m[1].str() + m[3].str() + ", " + std::to_string(std::stod(m[4].str()) + kRaise) +
              ", " + m[5].str() + "]";
    last = m.position() + m.length();
  }
  raised += text.substr(last);
  ASSERT_EQ(found, 2) << text;
  std::ofstream(dir + "/high_hips.yaml") << raised;
  r = RunCli({"segment", "--mesh", obj, "--landmarks", dir + "/high_hips.yaml", "--out",
              dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("inclined"), std::string::npos) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  ExpectSharedLoops(dir + "/out", report);
  const double stature = 1.791;  // the mesh's height
  // The issue's 6 cm for hips, from the (raised) hip landmark; a loop a hip can have.
  constexpr double kHipTolerance = 0.06;
  for (int j : kHipJoints) {
    const nlohmann::json& joint = report["joints"][j];
    EXPECT_LE(joint["distance"].get<double>(), kHipTolerance) << kJoints[j].name;
    EXPECT_LE(joint["length"].get<double>(), kMaxLoopLengthPerStature[j] * stature)
        << kJoints[j].name;
  }
  // Mirrored: SMPL's template is nearly symmetric (1.5 cm as for its A-pose).
  EXPECT_LE((Vec(report["joints"][kHipJoints[0]]["centroid"]) -
             Mirrored(Vec(report["joints"][kHipJoints[1]]["centroid"])))
                .norm(),
            0.015);
}

// A jointed mannequin of 15 separate closed pieces (an artist's wooden figure) is no body
// surface: a clear refusal, nothing written.
TEST(SegmentCli, JointedMannequinOfSeparatePiecesIsRefused) {
  const std::string dir = TempDir("segment_jointed");
  Mesh all;
  auto add = [&](const Eigen::Vector3d& centre, const Eigen::Vector3d& semi_axes) {
    const Mesh piece = EllipsoidMesh(semi_axes, 16);
    const int offset = static_cast<int>(all.nodes.size());
    for (const auto& p : piece.nodes) all.nodes.push_back(p + centre);
    for (Polygon p : piece.polygons) {
      for (int& n : p.nodes) n += offset;
      all.polygons.push_back(p);
    }
  };
  // Scan axes (x front, y left, z up), metres, arms out in a T-pose, small gaps at the joints.
  add({0, 0, 1.65}, {0.09, 0.08, 0.11});  // head
  add({0, 0, 1.30}, {0.11, 0.17, 0.20});  // torso
  add({0, 0, 0.98}, {0.10, 0.16, 0.10});  // pelvis
  for (double s : {-1.0, 1.0}) {
    add({0, s * 0.34, 1.43}, {0.045, 0.13, 0.045});    // upper arm
    add({0, s * 0.60, 1.43}, {0.035, 0.12, 0.035});    // lower arm
    add({0, s * 0.80, 1.43}, {0.02, 0.07, 0.04});      // hand
    add({0, s * 0.09, 0.68}, {0.07, 0.07, 0.19});      // upper leg
    add({0, s * 0.09, 0.29}, {0.05, 0.05, 0.17});      // lower leg
    add({0.06, s * 0.09, 0.04}, {0.12, 0.04, 0.035});  // foot
  }
  all.NumberNodesSequentially();
  WriteObjFile(dir + "/jointed.obj", all);
  const auto r = RunCli({"segment", "--mesh", dir + "/jointed.obj", "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("15 separate parts"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line (issue 25)
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

// One side of a scan: SMPL's front half (the polygons in front of its mean frontal coordinate)
// is an open shell, not a body surface with small holes: a clear refusal, nothing written.
TEST(SegmentCli, OpenShellOfABodyIsRefused) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const std::string dir = TempDir("segment_open_shell");
  Mesh mesh = ReadObjFile(obj);
  double mean_front = 0.0;  // file z is SMPL's front
  for (const auto& p : mesh.nodes) mean_front += p.z();
  mean_front /= static_cast<double>(mesh.nodes.size());
  std::vector<Polygon> front;
  for (const Polygon& p : mesh.polygons) {
    bool in_front = true;
    for (int k = 0; k < p.size; ++k) in_front &= mesh.nodes[p.nodes[k]].z() > mean_front;
    if (in_front) front.push_back(p);
  }
  mesh.polygons = front;
  WriteObjFile(dir + "/front.obj", mesh);
  const auto r = RunCli({"segment", "--mesh", dir + "/front.obj", "--up", "y", "--front", "z",
                         "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no closed body surface"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line (issue 25)
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

}  // namespace
}  // namespace mannequin
