// `mannequin render` end to end: one step, a contact sheet, a residual chart, usage errors.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "body/synth_mannequin.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/render/mannequin_render.h"
#include "tests/app/turning_mannequin.h"
#include "tests/support/opencv_image.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

using Inputs = testing::TurningMannequin;
Inputs WriteInputs(const std::string& tag, int steps) {
  return testing::WriteTurningMannequin(tag, steps, 0.2);
}

void ExpectPng(const std::string& path, int width, int height) {
  const cv::Mat image = cv::imread(path);
  ASSERT_FALSE(image.empty()) << path;
  EXPECT_EQ(image.cols, width) << path;
  EXPECT_EQ(image.rows, height) << path;
}

TEST(RenderCommand, OneStepAndAContactSheet) {
  const Inputs in = WriteInputs("cli_render", 8);
  auto r = RunCli({"render", "--mannequin", in.mannequin, "--data", in.data, "--frame", "3",
                   "--out", in.root + "/step3.png", "--width", "640", "--height", "360"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectPng(in.root + "/step3.png", 640, 360);
  r = RunCli({"render", "--mannequin", in.mannequin, "--data", in.data, "--sheet", "6", "--out",
              in.root + "/sheet.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectPng(in.root + "/sheet.png", 1200, 800);
  r = RunCli({"render", "--mannequin", in.mannequin, "--out", in.root + "/rest.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectPng(in.root + "/rest.png", 1200, 800);
}

// Share of the joint-marker pixels in the columns [begin_x, end_x) of `image` with a body pixel
// (not background, marker or the dot's rim) within `radius` px.
double MarkerShareOnTheBody(const cv::Mat& image, int begin_x, int end_x, int radius) {
  int markers = 0, on_body = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = begin_x; x < end_x; ++x) {
      if (image.at<cv::Vec3b>(y, x) != testing::Vec3bOf(kJointMarkerBgr)) continue;
      ++markers;
      bool near = false;
      for (int v = std::max(0, y - radius); v <= std::min(image.rows - 1, y + radius) && !near; ++v)
        for (int u = std::max(0, x - radius); u <= std::min(image.cols - 1, x + radius); ++u) {
          const cv::Vec3b c = image.at<cv::Vec3b>(v, u);
          if (c != testing::Vec3bOf(kBackgroundBgr) && c != testing::Vec3bOf(kJointMarkerBgr) &&
              c != testing::Vec3bOf(kJointRimBgr) && c != testing::Vec3bOf(kTargetMarkerBgr))
            near = true;
        }
      on_body += near;
    }
  }
  return markers == 0 ? 0.0 : double(on_body) / markers;
}

TEST(RenderCommand, OneFrameOfAWalkIsPosedFromTheAlignedFrame) {
  // The mannequin stands in frame 0's posture and walks 0.5 m a frame: `--frame 6` must draw
  // the body where frame 6's joint centres are (the bug drew it in frame 0's place, the dots
  // 3 m ahead), and `--rest-frame` names another aligned frame.
  const Inputs in = WriteInputs("cli_render_walk", 1);
  ControlPointSeries walk;
  walk.point_count = kControlPointCount;
  constexpr double kMetresPerFrame = 0.5;
  for (int s = 0; s < 8; ++s) {
    std::vector<Eigen::Vector3d> points;
    for (const auto& p : in.neutral)
      points.push_back(p + Eigen::Vector3d(kMetresPerFrame * s, 0, 0));
    walk.AppendStep(points);
  }
  const std::string data = in.root + "/straight_walk.dat";
  WriteDataFile(data, walk);
  constexpr int kOnTheBody = 8;  // pixels: marker radius 5, rim 1, and 2 of slack
  // 800 px wide: the front view is columns 0..319, the side view 320..639, then the legend
  // strip (with a dot of its own). Walking along +x shows in the side view only.
  constexpr int kSideX = 320, kLegendX = 640;
  constexpr double kAllMarkers = 1.0;
  for (const std::string frame : {"0", "6"}) {
    const std::string png = in.root + "/frame" + frame + ".png";
    const auto r = RunCli({"render", "--mannequin", in.mannequin, "--data", data, "--frame", frame,
                           "--out", png, "--width", "800", "--height", "400"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(MarkerShareOnTheBody(cv::imread(png), 0, kLegendX, kOnTheBody), kAllMarkers)
        << "frame " << frame;
  }
  // As if the mannequin had been aligned to frame 6: the body stays 3 m behind frame 6's dots.
  const std::string png = in.root + "/rest6.png";
  auto r = RunCli({"render", "--mannequin", in.mannequin, "--data", data, "--frame", "6",
                   "--rest-frame", "6", "--out", png, "--width", "800", "--height", "400"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  constexpr double kFewMarkers = 0.1;
  EXPECT_LT(MarkerShareOnTheBody(cv::imread(png), kSideX, kLegendX, kOnTheBody), kFewMarkers);
  r = RunCli({"render", "--mannequin", in.mannequin, "--data", data, "--frame", "6", "--rest-frame",
              "8", "--out", png});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--rest-frame: frame 8 is beyond the data"), std::string::npos) << r.err;
}

TEST(RenderCommand, ResidualChartFromAnAlignmentReport) {
  const Inputs in = WriteInputs("cli_render_residuals", 1);
  const std::string report = in.root + "/align.json";
  std::ofstream(report) << R"({"units": "m", "joints": [{"name": "neck", "error": 0.004},
      {"name": "left_hip", "error": 0.011}], "rms": 0.008, "max": 0.011})";
  const auto r = RunCli({"render", "--residuals", report, "--out", in.root + "/residuals.png",
                         "--width", "800", "--height", "300"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectPng(in.root + "/residuals.png", 800, 300);
  std::ofstream(report) << R"({"joints": "none"})";
  const auto bad = RunCli({"render", "--residuals", report, "--out", in.root + "/bad.png"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("joints"), std::string::npos) << bad.err;
}

TEST(RenderCommand, StepOutsideTheDataAndMissingOutputAreUsageErrors) {
  const Inputs in = WriteInputs("cli_render_usage", 2);
  auto r = RunCli({"render", "--mannequin", in.mannequin, "--data", in.data, "--frame", "5",
                   "--out", in.root + "/x.png"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("frame 5"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(in.root + "/x.png"));
  r = RunCli({"render", "--mannequin", in.mannequin});
  EXPECT_EQ(r.exit_code, 2);
  r = RunCli({"render", "--mannequin", in.mannequin, "--out", in.root + "/y.png", "--video",
              in.root + "/v.gif"});
  EXPECT_EQ(r.exit_code, 2);
}

// A video that cannot be written (its folder would have to be made under a regular file) is
// a one-line error and exit 2 (it was a std::filesystem_error ending in std::terminate), and
// nothing is left behind.
TEST(RenderCommand, FailingVideoWriteExitsTwo) {
  const Inputs in = WriteInputs("cli_render_video_fail", 3);
  const std::string blocker = in.root + "/not_a_folder";
  std::ofstream(blocker) << "x";
  auto entries = [&] {
    return std::distance(fs::directory_iterator(in.root), fs::directory_iterator());
  };
  const auto before = entries();
  const auto r = RunCli({"render", "--mannequin", in.mannequin, "--data", in.data, "--fps", "25",
                         "--video", blocker + "/walk.avi"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("walk.avi"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(entries(), before);
}

}  // namespace
}  // namespace mannequin
