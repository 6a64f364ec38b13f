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
#include "tests/app/turning_mannequin.h"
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
