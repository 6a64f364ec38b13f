// `mannequin animate` end to end on the synthetic mannequin written to a temporary folder.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "body/synth_mannequin.h"
#include "io/legacy/control_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "tests/app/turning_mannequin.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

using Inputs = testing::TurningMannequin;
Inputs WriteInputs(const std::string& tag, int steps) {
  return testing::WriteTurningMannequin(tag, steps, 0.1);
}

TEST(AnimateCommand, WritesOneGlb) {
  const Inputs in = WriteInputs("cli_animate_glb", 6);
  const auto r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                         in.root + "/out", "--format", "gltf", "--fps", "30"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(in.root + "/out/mannequin.glb"));
  EXPECT_NE(r.out.find("6 frames (data frames 0..5 at 30 Hz"), std::string::npos) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;  // no progress bar when stderr is not a terminal
}

TEST(AnimateCommand, SegmentFoldersWithStrideAndPatches) {
  const Inputs in = WriteInputs("cli_animate_seg", 7);
  // A patch that follows the right lower arm: a copy of the right hand file.
  const std::string patches = in.root + "/patches";
  fs::create_directories(patches);
  fs::copy_file(in.mannequin + "/right_hand.seg", patches + "/right_wrist_sphere.seg");
  const auto r =
      RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", in.root + "/out",
              "--format", "seg", "--stride", "3", "--patches", patches});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Folders carry the data frame's own index (SPEC 7.1): frames 0, 3, 6.
  for (const char* step : {"frame_0000", "frame_0003", "frame_0006"}) {
    EXPECT_TRUE(fs::exists(in.root + "/out/" + step + "/torso.seg")) << step;
    EXPECT_TRUE(fs::exists(in.root + "/out/" + step + "/right_wrist_sphere.seg")) << step;
  }
  EXPECT_FALSE(fs::exists(in.root + "/out/frame_0001"));
  // The patch rides exactly like the hand it copies (data frames 0, 3, 6).
  const BodySegment hand = ReadSegmentFile(in.root + "/out/frame_0006/right_hand.seg");
  const BodySegment patch = ReadSegmentFile(in.root + "/out/frame_0006/right_wrist_sphere.seg");
  ASSERT_EQ(hand.mesh.nodes.size(), patch.mesh.nodes.size());
  for (std::size_t i = 0; i < hand.mesh.nodes.size(); ++i)
    EXPECT_EQ(hand.mesh.nodes[i], patch.mesh.nodes[i]);
}

// A mannequin aligned to frame 0 animated over a later range: --rest-frame 0 poses frame 4
// exactly as the whole run does; without it frame 3 (the first used) is the rest posture, as
// SPEC 6.2 says, so frame 3 comes out unmoved.
TEST(AnimateCommand, RestFrameNamesTheFrameTheMannequinIsPosedIn) {
  const Inputs in = WriteInputs("cli_animate_rest", 6);
  const auto run = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args = {"animate", "--mannequin", in.mannequin, "--data", in.data,
                                     "--out",   out,           "--format",   "seg"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = RunCli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  };
  run(in.root + "/all", {});
  run(in.root + "/rest0", {"--frames", "3:6", "--rest-frame", "0"});
  run(in.root + "/first", {"--frames", "3:6"});
  const auto nodes = [&](const std::string& dir, const char* frame) {
    return ReadSegmentFile(in.root + "/" + dir + "/" + frame + "/right_hand.seg").mesh.nodes;
  };
  EXPECT_EQ(nodes("rest0", "frame_0004"), nodes("all", "frame_0004"));
  EXPECT_EQ(nodes("first", "frame_0003"), nodes("all", "frame_0000"));
  EXPECT_NE(nodes("first", "frame_0004"), nodes("all", "frame_0004"));
  const auto bad = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                           in.root + "/bad", "--rest-frame", "6"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--rest-frame: frame 6 is beyond the data"), std::string::npos) << bad.err;
}

TEST(AnimateCommand, ObjAndPlySequences) {
  const Inputs in = WriteInputs("cli_animate_seq", 3);
  for (const std::string format : {"obj", "ply"}) {
    const auto r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                           in.root + "/" + format, "--format", format});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(fs::exists(in.root + "/" + format + "/frame_0002." + format)) << format;
  }
}

TEST(AnimateCommand, DegenerateFrameNamesGroupAndStep) {
  Inputs in = WriteInputs("cli_animate_degenerate", 3);
  ControlPointSeries data = ReadDataFile(in.data);
  // Step 2: the left upper leg's offset point on its hip-knee line.
  data.At(2, 22) = 0.5 * (data.At(2, 10) + data.At(2, 12));
  WriteDataFile(in.data, data);
  const auto r = RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                         in.root + "/out", "--format", "obj"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("left_upper_leg"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("time step 2"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(in.root + "/out/frame_0000.obj"));  // nothing written
}

TEST(AnimateCommand, TooFewControlPointColumnsIsAnError) {
  Inputs in = WriteInputs("cli_animate_columns", 2);
  ControlPointSeries data = ReadDataFile(in.data);
  ControlPointSeries short_data;
  short_data.point_count = 20;
  for (int s = 0; s < data.StepCount(); ++s) {
    std::vector<Eigen::Vector3d> points;
    for (int i = 1; i <= 20; ++i) points.push_back(data.At(s, i));
    short_data.AppendStep(points);
  }
  WriteDataFile(in.data, short_data);
  const auto r = RunCli(
      {"animate", "--mannequin", in.mannequin, "--data", in.data, "--out", in.root + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("control point 2"), std::string::npos) << r.err;  // 21..24
  EXPECT_NE(r.err.find("20 control points"), std::string::npos) << r.err;
}

TEST(AnimateCommand, ControlFileGivesSegmentsTransformAndStride) {
  const Inputs in = WriteInputs("cli_animate_control", 5);
  AnimationControl control;
  control.segment_count = 2;
  control.control_point_count = kControlPointCount;
  control.time_steps = 5;
  control.stride = 2;
  control.world_from_segment.translation = Eigen::Vector3d(0, 0, 0.5);  // applied before animating
  control.segment_files = {"mannequin/torso.seg", "mannequin/head.seg"};
  const std::string path = in.root + "/walk.ctl";
  WriteControlFile(path, control);
  // --floor keep: the heights as the control file's transform leaves them (by default the
  // lowest part would stand on z = 0, tests/app/floor_test.cc).
  auto r = RunCli({"animate", "--control", path, "--data", in.data, "--out", in.root + "/out",
                   "--format", "seg", "--floor", "keep"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(in.root + "/out/frame_0004/head.seg"));  // frames 0, 2, 4
  EXPECT_FALSE(fs::exists(in.root + "/out/frame_0003"));
  EXPECT_FALSE(fs::exists(in.root + "/out/frame_0000/pelvis.seg"));
  // Step 0 is the transformed input itself.
  const BodySegment original = ReadSegmentFile(in.mannequin + "/head.seg");
  const BodySegment moved = ReadSegmentFile(in.root + "/out/frame_0000/head.seg");
  ASSERT_EQ(original.mesh.nodes.size(), moved.mesh.nodes.size());
  EXPECT_NEAR((moved.mesh.nodes[0] - original.mesh.nodes[0] - Eigen::Vector3d(0, 0, 0.5)).norm(), 0,
              1e-8);
  control.time_steps = 4;  // disagrees with the data
  WriteControlFile(path, control);
  r = RunCli({"animate", "--control", path, "--data", in.data, "--out", in.root + "/out2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("time steps"), std::string::npos) << r.err;
}

TEST(AnimateCommand, BadFormatAndFpsAreUsageErrors) {
  const Inputs in = WriteInputs("cli_animate_usage", 2);
  EXPECT_EQ(RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                    in.root + "/out", "--format", "fbx"})
                .exit_code,
            2);
  EXPECT_EQ(RunCli({"animate", "--mannequin", in.mannequin, "--data", in.data, "--out",
                    in.root + "/out", "--fps", "0"})
                .exit_code,
            2);
}

}  // namespace
}  // namespace mannequin
