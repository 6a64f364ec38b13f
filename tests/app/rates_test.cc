// Rates travel with the data (SPEC 7.1): the capture rate of CMU (BVH, 120 Hz), Plug-in Gait
// (C3D, 100 Hz) and OpenSim (TRC, 60 Hz) goes from control-points into the data file's
// sidecar and on to the glTF clip and the video, without --fps; --fps only overrides.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstring>
#include <filesystem>
#include <opencv2/videoio.hpp>

#include "io/legacy/data_file.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::FixturePath;
using ::testing::HasSubstr;
using testing::RunCli;
using testing::SharedDataPath;

tinygltf::Model LoadGlb(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  return model;
}

// Seconds of the clip's last keyframe (the max of the shared time accessor).
double ClipEnd(const tinygltf::Model& model) {
  const auto& animation = model.animations.at(0);
  return model.accessors.at(animation.samplers.at(0).input).maxValues.at(0);
}

TEST(Rates, CaptureRateSurvivesToTheGltfClipAndTheVideo) {
  struct Case {
    const char* file;
    const char* map;
    double rate_hz;
    int frames;
  };
  const std::string dir = testing::TempDir("rates");
  for (const Case& c : {Case{"cmu/131_01.bvh", "cmu", 120, 994},
                        Case{"btk/PiG_Motion-FlatFoot-Full.c3d", "plugin-gait", 100, 315},
                        Case{"opensim/subject01_walk1.trc", "opensim", 60, 151}}) {
    const std::string mocap = SharedDataPath(c.file);
    MANNEQUIN_REQUIRE_SHARED_DATA(mocap);
    const std::string data = dir + "/motion.dat";
    auto r = RunCli({"control-points", "--from", "mocap", "--mocap", mocap, "--map", c.map,
                     "--gaps", "fill:20", "--out", data});
    ASSERT_EQ(r.exit_code, 0) << c.file << ": " << r.err;
    const ControlPointSeries series = ReadDataFile(data);
    EXPECT_NEAR(series.rate_hz, c.rate_hz, 0.01) << c.file;  // BVH: 1 / 0.008333 s
    ASSERT_EQ(series.StepCount(), c.frames) << c.file;

    // The mannequin aligned to the first frame, then the whole motion as one clip.
    r = RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", data,
                "--scale-segments", "--out", dir + "/aligned", "--report", dir + "/align.json"});
    ASSERT_EQ(r.exit_code, 0) << c.file << ": " << r.err;
    const std::string glb = dir + "/motion.glb";
    r = RunCli({"animate", "--mannequin", dir + "/aligned", "--data", data, "--out", glb});
    ASSERT_EQ(r.exit_code, 0) << c.file << ": " << r.err;
    // Keyframe k at k / rate: the clip spans the capture, frames / rate, within one frame.
    const double end = ClipEnd(LoadGlb(glb));
    EXPECT_NEAR(end, (c.frames - 1) / series.rate_hz, 1e-4) << c.file;
    EXPECT_NEAR(end, c.frames / c.rate_hz, 1.0 / c.rate_hz + 1e-4) << c.file;

    // The video plays at the capture rate (a short range keeps the test quick), or at the
    // rate divided by the stride, so that it always lasts as long as the capture.
    const std::string video = dir + "/motion.mp4";
    r = RunCli({"render", "--mannequin", dir + "/aligned", "--data", data, "--frames", "0:12",
                "--video", video, "--width", "160", "--height", "120"});
    ASSERT_EQ(r.exit_code, 0) << c.file << ": " << r.err;
    EXPECT_THAT(r.out, HasSubstr("H.264"));
    cv::VideoCapture capture(video);
    ASSERT_TRUE(capture.isOpened()) << video;
    EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), c.rate_hz, 0.01) << c.file;
    r = RunCli({"render", "--mannequin", dir + "/aligned", "--data", data, "--frames", "0:12",
                "--stride", "2", "--video", video, "--width", "160", "--height", "120"});
    ASSERT_EQ(r.exit_code, 0) << c.file << ": " << r.err;
    EXPECT_NEAR(cv::VideoCapture(video).get(cv::CAP_PROP_FPS), c.rate_hz / 2, 0.01) << c.file;
  }
}

TEST(Rates, DhHistoryRateGoesToTheClipAndFpsOverridesIt) {
  const std::string dir = testing::TempDir("rates_dh");
  const std::string data = dir + "/walk.dat";
  auto r = RunCli({"fk", "--model", FixturePath("dh/full_body.yaml"), "--angles",
                   FixturePath("dh/walking.angles"), "--out", data, "--stride", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("50 Hz"));  // 100 Hz history, every second frame
  EXPECT_EQ(ReadDataFile(data).rate_hz, 50);
  const std::string glb = dir + "/walk.glb";
  r = RunCli({"animate", "--mannequin", FixturePath("mannequin"), "--data", data, "--out", glb});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(ClipEnd(LoadGlb(glb)), 100 / 50.0, 1e-5);  // 101 frames: 2 s
  r = RunCli({"animate", "--mannequin", FixturePath("mannequin"), "--data", data, "--out", glb,
              "--fps", "25"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(ClipEnd(LoadGlb(glb)), 100 / 25.0, 1e-5);
  // A legacy data file without its sidecar: a note names the assumption.
  fs::remove(data + ".meta");
  r = RunCli({"animate", "--mannequin", FixturePath("mannequin"), "--data", data, "--out", glb});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("states no frame rate"));
}

}  // namespace
}  // namespace mannequin
