// Feet on the floor by default (issue 28): every animated output of a motion stands on z = 0
// (glTF y = 0, where viewers and Blender draw the ground): the capture's floor when the data's
// sidecar states one, the lowest sole over the motion otherwise; `--floor keep` leaves the
// data's heights. The glb's scene extras state the rate, frames and the shift.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "body/body_model.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/obj.h"
#include "tests/app/turning_mannequin.h"
#include "tests/support/glb_poses.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::RunCli;
const std::vector<std::string> kFeet = {"right_foot", "left_foot"};
// glTF stores float32: ~1e-7 m at the body's size.
constexpr double kFloatTolerance = 1e-5;
// The bar for real captures: the lowest sole over the motion within 5 mm of the ground.
constexpr double kOnTheGround = 0.005;

// The lowest foot node of the mannequin directory (the turning motion keeps heights).
double LowestSoleOf(const std::string& mannequin) {
  const MannequinSegments segments = ReadMannequinDirectory(mannequin);
  double lowest = 1e300;
  for (const std::string& foot : kFeet)
    for (const Eigen::Vector3d& p : segments[*SegmentIndex(foot)].WorldMesh().nodes)
      lowest = std::min(lowest, p.z());
  return lowest;
}

TEST(AnimateFloor, FeetOnTheGroundByDefaultAndTheExtrasSaySo) {
  const auto in = testing::WriteTurningMannequin("floor_default", 6, 0.1);
  const double own = LowestSoleOf(in.mannequin);
  const std::string glb = in.root + "/default.glb", kept = in.root + "/kept.glb";
  auto r = RunCli(
      {"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", glb, "--fps", "30"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("floor: lowest sole, shifted"), std::string::npos) << r.out;
  const tinygltf::Model model = testing::LoadGlb(glb);
  EXPECT_NEAR(testing::LowestYOverClip(model, kFeet), 0.0, kFloatTolerance);
  ASSERT_EQ(model.scenes.size(), 1u);
  const tinygltf::Value& extras = model.scenes[0].extras.Get("mannequin");
  ASSERT_TRUE(extras.IsObject());
  EXPECT_EQ(extras.Get("rate_hz").GetNumberAsDouble(), 30.0);
  EXPECT_EQ(extras.Get("first_frame").GetNumberAsInt(), 0);
  EXPECT_EQ(extras.Get("frame_count").GetNumberAsInt(), 6);
  EXPECT_EQ(extras.Get("floor").Get("from").Get<std::string>(), "lowest sole");
  EXPECT_NEAR(extras.Get("floor").Get("shift_m").GetNumberAsDouble(), -own, 1e-9);

  r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", kept, "--floor",
              "keep"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(testing::LowestYOverClip(testing::LoadGlb(kept), kFeet), own, kFloatTolerance);

  // The OBJ sequence stands on the same floor (6 decimals in the file).
  r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", in.root + "/obj",
              "--format", "obj", "--frame", "3"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Mesh frame = ReadObjFile(in.root + "/obj/frame_0003.obj");
  double lowest = 1e300;
  for (const Eigen::Vector3d& p : frame.nodes) lowest = std::min(lowest, p.z());
  EXPECT_NEAR(lowest, 0.0, 2e-6);
}

// A capture's floor (the sidecar's floor_z, as control-points --from mocap writes it) is the
// ground while the soles stay above it; the lowest sole is when they go below it.
TEST(AnimateFloor, TheCapturesFloorIsTheGroundUnlessTheSolesGoBelowIt) {
  const auto in = testing::WriteTurningMannequin("floor_capture", 4, 0.1);
  ControlPointSeries data = ReadDataFile(in.data);
  data.source = MotionSource::kMocap;
  data.floor_z = LowestSoleOf(in.mannequin) - 0.03;  // the soles 3 cm above the lab floor
  WriteDataFile(in.data, data);
  const std::string glb = in.root + "/capture.glb";
  const auto r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", glb});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("floor: capture floor"), std::string::npos) << r.out;
  const tinygltf::Model model = testing::LoadGlb(glb);
  EXPECT_NEAR(testing::LowestYOverClip(model, kFeet), 0.03, kFloatTolerance);
  EXPECT_EQ(model.scenes[0].extras.Get("mannequin").Get("floor").Get("from").Get<std::string>(),
            "capture floor");

  data.floor_z = LowestSoleOf(in.mannequin) + 0.02;  // the soles 2 cm below it
  WriteDataFile(in.data, data);
  const auto below =
      RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", glb});
  ASSERT_EQ(below.exit_code, 0) << below.err;
  EXPECT_NE(below.out.find("floor: lowest sole (the soles reach 20"), std::string::npos)
      << below.out;
  EXPECT_NEAR(testing::LowestYOverClip(testing::LoadGlb(glb), kFeet), 0.0, kFloatTolerance);
}

// Real captures through the default pipeline (control-points, align, animate): the fixture
// mannequin on the capture's floor, a CMU BVH walk and a Plug-in Gait C3D walk (2 s each).
TEST(AnimateFloor, RealWalksStandOnTheGround) {
  struct Case {
    const char* file;
    const char* map;
    const char* frames;
  };
  const std::string dir = testing::TempDir("floor_walks");
  for (const Case& c :
       {Case{"cmu/131_01.bvh", "cmu_bvh.yaml", "0:240"},
        Case{"btk/PiG_Motion-FlatFoot-Full.c3d", "vicon_plugin_gait.yaml", "0:200"}}) {
    SCOPED_TRACE(c.file);
    const std::string file = testing::SharedDataPath(c.file);
    MANNEQUIN_REQUIRE_SHARED_DATA(file);
    auto r = RunCli({"control-points", "--from", "mocap", "--mocap", file, "--map",
                     testing::MapPath(c.map), "--frames", c.frames, "--out", dir + "/walk.dat"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = RunCli({"align", "--mannequin", testing::FixturePath("mannequin"), "--targets",
                dir + "/walk.dat", "--out", dir + "/aligned", "--report", dir + "/align.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    r = RunCli({"animate", "--mannequin", dir + "/aligned", "--data", dir + "/walk.dat", "--out",
                dir + "/walk.glb"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const double lowest = testing::LowestYOverClip(testing::LoadGlb(dir + "/walk.glb"), kFeet);
    std::printf("%s: lowest sole over the motion at y = %.4f m\n", c.file, lowest);
    EXPECT_NEAR(lowest, 0.0, kOnTheGround) << r.out;
  }
}

}  // namespace
}  // namespace mannequin
