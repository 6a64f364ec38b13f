// CLI tests of `mannequin segment` inputs (issue 13): a rigged glTF body from one command
// (landmarks from its skin, axes from its skeleton, seams welded), then align + animate with
// the CMU walk to the end; the rig map override; an unknown rig; axes flags that contradict
// the skeleton; a mesh without skin or landmarks; the MakeHuman Collada export; a Collada file
// that crashes libassimp.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "tests/app/segment_checks.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectAlignsAndWalksTheCmuWalk;
using ::mannequin::testing::ExpectSharedLoops;
using ::mannequin::testing::MapPath;
using ::mannequin::testing::ReadJson;
using ::mannequin::testing::RunCli;
using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;
using ::mannequin::testing::Vec;

const std::string kModels = "/usr/share/assimp/models/";  // Debian assimp-testmodels

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

// Issue 13's bar: edge centroid within 3 cm of the skeleton's joint (round joints), 6 cm for
// neck, pelvis_torso and hips (offset by design, SPEC 3).
double Tolerance(const std::string& joint) {
  if (joint == "neck" || joint == "pelvis_torso" || Contains(joint, "hip")) return 0.06;
  return 0.03;
}

TEST(SegmentInputsCli, RiggedGlbBodyFromOneCommandThenWalks) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string dir = TempDir("segment_glb");
  const auto r = RunCli({"segment", "--mesh", glb, "--out", dir + "/out", "--report",
                         dir + "/report.json", "--png", dir + "/segmented.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // What was decided without flags, each said once.
  EXPECT_TRUE(Contains(r.err, "rig map rigify_metarig")) << r.err;
  EXPECT_TRUE(Contains(r.err, "up y, front x from the skeleton")) << r.err;
  EXPECT_TRUE(Contains(r.err, "welded")) << r.err;
  EXPECT_FALSE(Contains(r.err, "warning: --up")) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  ExpectSharedLoops(dir + "/out", report);
  for (const auto& joint : report["joints"]) {
    const std::string name = joint["name"];
    const double distance = joint["distance"];
    if (Contains(name, "shoulder")) {
      // This rig's upper_arm.head lies 2.2 cm under the skin, 6.3 cm above the arm's axis: the
      // cut there found its loop 6.0 cm from it (issue 13), and segment now cuts at the centre
      // estimated from the body's shape instead, saying so (workflows/segment.cc); the loop's
      // centroid is then 0.3 cm from that centre (measured 2026-12-24).
      EXPECT_TRUE(Contains(r.err, name + ": the skin's joint lies 2.2 cm under the skin")) << r.err;
    }
    EXPECT_LE(distance, Tolerance(name)) << name;
  }
  EXPECT_TRUE(std::filesystem::exists(dir + "/segmented.png"));

  // The CMU walk to its last frame: control points, align, animate.
  const auto cp = RunCli({"control-points", "--from", "mocap", "--mocap", bvh, "--map",
                          MapPath("cmu_bvh.yaml"), "--out", dir + "/cmu.dat"});
  ASSERT_EQ(cp.exit_code, 0) << cp.err;
  const auto align = RunCli({"align", "--mannequin", dir + "/out", "--targets", dir + "/cmu.dat",
                             "--out", dir + "/aligned", "--report", dir + "/align.json"});
  ASSERT_EQ(align.exit_code, 0) << align.err;
  const auto animate = RunCli({"animate", "--mannequin", dir + "/aligned", "--data",
                               dir + "/cmu.dat", "--out", dir + "/anim", "--format", "gltf"});
  ASSERT_EQ(animate.exit_code, 0) << animate.err;
  EXPECT_TRUE(Contains(animate.out, "over 994 frames")) << animate.out;
}

TEST(SegmentInputsCli, JointMapOverridesTheRigChoice) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  const std::string dir = TempDir("segment_glb_map");
  const auto ok = RunCli({"segment", "--mesh", glb, "--joint-map",
                          MapPath("rigs/rigify_metarig.yaml"), "--out", dir + "/out"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_TRUE(Contains(ok.err, "--joint-map")) << ok.err;
  // The MakeHuman map names joints this rig does not have: exit 2, naming the joint.
  const auto bad = RunCli({"segment", "--mesh", glb, "--joint-map",
                           MapPath("rigs/makehuman_default.yaml"), "--out", dir + "/bad"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, "no joint node 'neck01.head'")) << bad.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad"));
}

TEST(SegmentInputsCli, FlagsContradictingTheSkeletonAreAWarningNamingBoth) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  const std::string dir = TempDir("segment_glb_flags");
  // The glTF convention (+Z front) is wrong for this file, which faces +X.
  const auto r =
      RunCli({"segment", "--mesh", glb, "--up", "y", "--front", "z", "--out", dir + "/out"});
  EXPECT_TRUE(Contains(r.err, "warning: --up y --front z contradict the skeleton")) << r.err;
  EXPECT_TRUE(Contains(r.err, "up y, front x")) << r.err;
}

TEST(SegmentInputsCli, UnknownRigExitsTwoListingItsJoints) {
  const std::string fbx = kModels + "FBX/animation_with_skeleton.fbx";
  MANNEQUIN_REQUIRE_SHARED_DATA(fbx);
  const std::string dir = TempDir("segment_unknown_rig");
  const auto r = RunCli({"segment", "--mesh", fbx, "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "no built-in rig map fits")) << r.err;
  EXPECT_TRUE(Contains(r.err, "Bone.001")) << r.err;
  EXPECT_TRUE(Contains(r.err, "--joint-map")) << r.err;
  EXPECT_TRUE(Contains(r.err, "--landmarks auto")) << r.err;
}

// `--landmarks auto` estimates the joints from the shape even when the mesh has a skin (an
// unknown rig, or a skeleton placed badly); without the skeleton the axes are the format's
// or the flags'.
TEST(SegmentInputsCli, LandmarksAutoIgnoresTheSkin) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  const std::string dir = TempDir("segment_glb_auto");
  const auto r = RunCli({"segment", "--mesh", glb, "--landmarks", "auto", "--front", "x", "--out",
                         dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "--landmarks auto: joint centres estimated from the mesh's shape"))
      << r.err;
  EXPECT_FALSE(Contains(r.err, "rig map")) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  ExpectSharedLoops(dir + "/out", report);
  EXPECT_EQ(report["landmarks"]["path"], glb);
  // The estimated neck lies at the neck's base, where the rig's spine.004 head is (5 mm measured;
  // the narrowest neck section, used before, was 5.8 cm above it).
  const auto rig =
      RunCli({"segment", "--mesh", glb, "--out", dir + "/rig", "--report", dir + "/rig.json"});
  ASSERT_EQ(rig.exit_code, 0) << rig.err;
  constexpr double kNeckNearTheRig = 0.02;  // m
  const nlohmann::json rig_report = ReadJson(dir + "/rig.json");
  EXPECT_LE((Vec(report["joints"][kNeckJoint]["centroid"]) -
             Vec(rig_report["joints"][kNeckJoint]["landmark"]))
                .norm(),
            kNeckNearTheRig);
  // A word that is not `auto` and no file: exit 2 naming both.
  const auto bad =
      RunCli({"segment", "--mesh", glb, "--landmarks", dir + "/none.yaml", "--out", dir + "/bad"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_TRUE(Contains(bad.err, "does not exist (expected a file or 'auto')")) << bad.err;
}

TEST(SegmentInputsCli, MakeHumanColladaWithoutSkin) {
  const std::string zae = kModels + "Collada/human.zae";
  MANNEQUIN_REQUIRE_SHARED_DATA(zae);
  const std::string dir = TempDir("segment_zae");
  const auto r =
      RunCli({"segment", "--mesh", zae, "--out", dir + "/out", "--report", dir + "/report.json"});
  // human.zae has no skin: segment estimates the landmarks from the mesh's shape and says so.
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "estimated from the mesh's shape")) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  ExpectSharedLoops(dir + "/out", report);
  ExpectAlignsAndWalksTheCmuWalk(dir);
}

TEST(SegmentInputsCli, MalformedMeshFilesExitTwo) {
  const std::string dir = TempDir("segment_bad_mesh");
  for (const char* name : {"junk.glb", "junk.gltf", "junk.fbx", "junk.dae"}) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "not a mesh\n";
    const auto r = RunCli({"segment", "--mesh", path, "--out", dir + "/out"});
    EXPECT_EQ(r.exit_code, 2) << name;
    EXPECT_TRUE(Contains(r.err, path)) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

// A Collada scene of 200,000 nested <node>s: Debian's libassimp 5.2 reads nodes recursively and
// overflows its stack (SIGSEGV) from a few thousand levels on (8 MB stack; 200,000 still crash
// with 64 MB). The import runs in a child process: one line naming the file, exit 2, no output.
TEST(SegmentInputsCli, ColladaThatCrashesAssimpIsAnErrorNamingTheFile) {
  const std::string dir = TempDir("segment_assimp_crash");
  const std::string dae = dir + "/deep_nodes.dae";
  {
    std::ofstream out(dae);
    out << "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/"
           "COLLADASchema\" version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">";
    constexpr int kDepth = 200000;
    for (int i = 0; i < kDepth; ++i) out << "<node>";
    for (int i = 0; i < kDepth; ++i) out << "</node>";
    out << "</visual_scene></library_visual_scenes><scene><instance_visual_scene url=\"#s\"/>"
           "</scene></COLLADA>\n";
  }
  const auto r = RunCli({"segment", "--mesh", dae, "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, dae + ": cannot read with Assimp: libassimp crashed")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

}  // namespace
}  // namespace mannequin
