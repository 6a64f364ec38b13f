// `mannequin patches` on the committed fixture mannequin.
#include "body/patches.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "body/edge_loops.h"
#include "body/skin_surface.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "io/text_reader.h"
#include "retarget/animator.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

// How far a patch node may stand out of its two segments (PatchOptions::skin_tolerance) plus
// the measuring slack of a polygonal surface (the patch is fitted on the neutral posture and
// posed by fitted three-point frames, which are rigid to ~0.1 mm).
constexpr double kSkinTolerance = 0.005;
constexpr double kPoseSlack = 0.001;

// The joint a patch file stem names: patch_<joint>[_<group>] (longest matching joint name).
int JointOfPatch(const std::string& stem) {
  int best = -1;
  std::size_t best_length = 0;
  for (int j = 0; j < kJointCount; ++j) {
    const std::string prefix = "patch_" + std::string(kJoints[j].name);
    const bool match =
        stem.rfind(prefix, 0) == 0 && (stem.size() == prefix.size() || stem[prefix.size()] == '_');
    if (match && prefix.size() > best_length) {
      best = j;
      best_length = prefix.size();
    }
  }
  return best;
}

struct WorstStandOut {
  double mm = 0.0;             // over all steps checked
  double first_step_mm = 0.0;  // at the step the mannequin is aligned to (the patches' pose)
  std::string where;           // patch and data step
  int steps = 0;               // steps checked
};

// Poses the mannequin and its patches by every `stride`-th step of `data` (the rigid animator,
// SPEC 6.2) and measures how far each patch stands out of its joint's two posed segments.
WorstStandOut StandOutThroughMotion(const std::string& mannequin, const std::string& patches,
                                    const std::string& data, int stride) {
  const MannequinSegments segments = ReadMannequinDirectory(mannequin);
  std::vector<BodySegment> patch_files;
  std::vector<std::string> stems;
  for (const auto& entry : fs::directory_iterator(patches)) {
    patch_files.push_back(ReadSegmentFile(entry.path().string()));
    stems.push_back(entry.path().stem().string());
  }
  std::vector<Mesh> world;  // segments, then patches
  std::vector<AnimatedPart> parts;
  for (const BodySegment& s : segments) world.push_back(s.WorldMesh());
  for (const BodySegment& p : patch_files) world.push_back(p.WorldMesh());
  for (std::size_t i = 0; i < world.size(); ++i) {
    const BodySegment& s = i < segments.size() ? segments[i] : patch_files[i - segments.size()];
    parts.push_back({"part" + std::to_string(i), s.control_points, world[i].nodes});
  }
  AnimationOptions options;
  options.stride = stride;
  const RigidAnimator animator(parts, ReadDataFile(data), options);
  WorstStandOut worst;
  Eigen::Matrix3Xd posed;
  for (int k = 0; k < animator.StepCount(); ++k) {
    animator.Pose(k, posed);
    std::vector<Mesh> meshes = world;
    for (std::size_t i = 0; i < meshes.size(); ++i) {
      for (int n = 0; n < animator.PartNodeCount(i); ++n)
        meshes[i].nodes[n] = posed.col(animator.PartNodeBegin(i) + n);
    }
    std::array<ClosedSkin, kSegmentCount> solids;
    for (int s = 0; s < kSegmentCount; ++s) solids[s] = CloseSkin(meshes[s]);
    for (std::size_t p = 0; p < patch_files.size(); ++p) {
      const int joint = JointOfPatch(stems[p]);
      EXPECT_GE(joint, 0) << stems[p];
      if (joint < 0) continue;
      const int part = static_cast<int>(segments.size() + p);
      const Eigen::Vector3d centre =
          animator.WorldFromRest(part, k) * patch_files[p].world_from_file.translation;
      const StandOut out = MeasureStandOut(meshes[part].nodes, centre,
                                           solids[*SegmentIndex(kJoints[joint].proximal_segment)],
                                           solids[*SegmentIndex(kJoints[joint].distal_segment)]);
      if (k == 0) worst.first_step_mm = std::max(worst.first_step_mm, 1000.0 * out.max);
      if (1000.0 * out.max > worst.mm) {
        worst.mm = 1000.0 * out.max;
        worst.where = stems[p] + " at data step " + std::to_string(animator.DataStep(k));
      }
    }
    ++worst.steps;
  }
  return worst;
}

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
    EXPECT_NEAR(seg.world_from_file.translation.y(), -0.461847, 1e-8);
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

// The fixture mannequin aligned to the DH walk: no patch node stands out of its two segments
// by more than the tolerance, in the neutral posture (step 0) or any 10th step of the walk.
TEST(PatchesCommand, StayUnderTheSkinOfTheFixtureThroughTheDhWalk) {
  const std::string root = testing::TempDir("cli_patches_skin_fixture");
  const std::string data = root + "/walking.dat", aligned = root + "/aligned";
  ASSERT_EQ(RunCli({"fk", "--model", testing::FixturePath("dh/full_body.yaml"), "--angles",
                    testing::FixturePath("dh/walking.angles"), "--out", data})
                .exit_code,
            0);
  ASSERT_EQ(RunCli({"align", "--mannequin", testing::FixturePath("mannequin"), "--targets", data,
                    "--out", aligned, "--report", root + "/align.json"})
                .exit_code,
            0);
  const auto r = RunCli({"patches", "--mannequin", aligned, "--out", root + "/patches"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const WorstStandOut worst = StandOutThroughMotion(aligned, root + "/patches", data, 10);
  EXPECT_GT(worst.steps, 10);
  EXPECT_LE(worst.mm, 1000.0 * (kSkinTolerance + kPoseSlack)) << worst.where;
}

// The MakeHuman body (docs/real_body.md) aligned to the Plug-in Gait walk (the case of issue
// 13, whose hip ellipsoids stood out of the front of the thighs): within the tolerance at the
// aligned frame, a bounded stand-out over every 15th frame of the walk (see below), far less
// than SPEC 6.6's unfitted sizes, and the report says which patches had to shrink.
TEST(PatchesCommand, StayUnderTheSkinOfMakeHumanThroughThePlugInGaitWalk) {
  const std::string mesh = testing::SharedDataPath("makehuman/base.obj");
  const std::string skeleton = testing::SharedDataPath("makehuman/default.mhskel");
  const std::string c3d = testing::SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(mesh);
  MANNEQUIN_REQUIRE_SHARED_DATA(c3d);
  const std::string root = testing::TempDir("cli_patches_skin_makehuman");
  const std::string body = root + "/mh", data = root + "/pig.dat", aligned = root + "/aligned";
  auto r = RunCli({"segment", "--mesh", mesh, "--group", "body", "--units", "dm", "--up", "y",
                   "--front", "z", "--landmarks", skeleton, "--out", body});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"control-points", "--from", "mocap", "--mocap", c3d, "--map",
              testing::MapPath("vicon_plugin_gait.yaml"), "--out", data});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"align", "--mannequin", body, "--targets", data, "--out", aligned, "--report",
              root + "/align.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = root + "/patches.json";
  r = RunCli({"patches", "--mannequin", aligned, "--out", root + "/patches", "--report", report});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const WorstStandOut worst = StandOutThroughMotion(aligned, root + "/patches", data, 15);
  EXPECT_GT(worst.steps, 20);
  EXPECT_LE(worst.first_step_mm, 1000.0 * (kSkinTolerance + kPoseSlack));
  // Over the walk the shoulders and hips turn about joint centres 1-4 cm from their edge
  // centroids, so the inscribed ball about the centroid is not kept exactly: measured 21.3 mm
  // (right shoulder), against 5x that and more for SPEC 6.6's unfitted sizes.
  constexpr double kWalkBoundMm = 25.0;
  EXPECT_LE(worst.mm, kWalkBoundMm) << worst.where;
  r = RunCli({"patches", "--mannequin", aligned, "--no-skin-fit", "--out", root + "/unfitted"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const WorstStandOut unfitted = StandOutThroughMotion(aligned, root + "/unfitted", data, 15);
  std::printf("stand-out: fitted %.1f mm (%s; %.1f mm at step 0), unfitted %.1f mm (%s)\n",
              worst.mm, worst.where.c_str(), worst.first_step_mm, unfitted.mm,
              unfitted.where.c_str());
  EXPECT_GT(unfitted.mm, 3.0 * worst.mm);
  // The hips had to shrink on this body; the report says by how much.
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(report));
  bool hip_shrunk = false;
  for (const auto& p : j["patches"]) {
    if (p["name"] == "patch_right_hip") hip_shrunk = p["shrink"].get<double>() < 1.0;
  }
  EXPECT_TRUE(hip_shrunk) << r.out;
}

}  // namespace
}  // namespace mannequin
