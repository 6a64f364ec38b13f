// The render plugin (io/render/draw_plugin.h) draws exactly as the OpenCV calls its table names.
#include "io/render/draw_plugin.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <vector>

#include "tests/support/opencv_image.h"

namespace mannequin {
namespace {

using testing::ToMat;

constexpr int kWidth = 96;
constexpr int kHeight = 64;
constexpr Bgr kPaper{250, 245, 240};
constexpr Bgr kInk{20, 120, 220};

cv::Mat Paper() { return cv::Mat(kHeight, kWidth, CV_8UC3, cv::Scalar(250, 245, 240)); }
const cv::Scalar kInkScalar(20, 120, 220);

// Pixels that differ between what the plugin drew and what OpenCV drew.
int Differences(const Image& ours, const cv::Mat& opencv) {
  cv::Mat diff;
  cv::absdiff(ToMat(ours), opencv, diff);
  return cv::countNonZero(diff.reshape(1));
}

TEST(DrawPlugin, EveryEntryDrawsAsItsOpenCvCall) {
  const DrawPlugin& draw = LoadDrawPlugin();
  EXPECT_EQ(draw.version, kDrawPluginVersion);
  {
    Image ours(kWidth, kHeight, kPaper);
    cv::Mat theirs = Paper();
    draw.line(ours, {3, 5}, {90, 60}, kInk, 2, Stroke::kSmooth);
    cv::line(theirs, {3, 5}, {90, 60}, kInkScalar, 2, cv::LINE_AA);
    draw.line(ours, {80, 2}, {10, 50}, kInk, 1, Stroke::kSharp);
    cv::line(theirs, {80, 2}, {10, 50}, kInkScalar, 1, cv::LINE_8);
    EXPECT_EQ(Differences(ours, theirs), 0);
  }
  {
    Image ours(kWidth, kHeight, kPaper);
    cv::Mat theirs = Paper();
    draw.circle(ours, {30, 30}, 9, kInk, kFilled, Stroke::kSharp);
    cv::circle(theirs, {30, 30}, 9, kInkScalar, cv::FILLED, cv::LINE_8);
    draw.circle(ours, {70, 30}, 12, kInk, 2, Stroke::kSmooth);
    cv::circle(theirs, {70, 30}, 12, kInkScalar, 2, cv::LINE_AA);
    EXPECT_EQ(Differences(ours, theirs), 0);
  }
  {
    Image ours(kWidth, kHeight, kPaper);
    cv::Mat theirs = Paper();
    draw.rectangle(ours, {4, 4}, {40, 30}, kInk, kFilled);
    cv::rectangle(theirs, cv::Point(4, 4), cv::Point(40, 30), kInkScalar, cv::FILLED);
    DrawRectangle(ours, 50, 10, 30, 20, kInk, 1);
    cv::rectangle(theirs, cv::Rect(50, 10, 30, 20), kInkScalar, 1);
    DrawRectangle(ours, 60, 40, 0, 20, kInk, 1);  // empty: nothing, as cv::Rect
    cv::rectangle(theirs, cv::Rect(60, 40, 0, 20), kInkScalar, 1);
    EXPECT_EQ(Differences(ours, theirs), 0);
  }
  {
    Image ours(kWidth, kHeight, kPaper);
    cv::Mat theirs = Paper();
    draw.tilted_cross(ours, {20, 20}, 16, kInk, 2);
    cv::drawMarker(theirs, {20, 20}, kInkScalar, cv::MARKER_TILTED_CROSS, 16, 2, cv::LINE_8);
    const std::vector<PixelPoint> points{{40, 60}, {55, 10}, {70, 50}, {94, 5}};
    draw.polyline(ours, points.data(), static_cast<int>(points.size()), kInk, 2, Stroke::kSmooth);
    const std::vector<cv::Point> cv_points{{40, 60}, {55, 10}, {70, 50}, {94, 5}};
    cv::polylines(theirs, cv_points, false, kInkScalar, 2, cv::LINE_AA);
    EXPECT_EQ(Differences(ours, theirs), 0);
  }
  {
    Image ours(kWidth, kHeight, kPaper);
    cv::Mat theirs = Paper();
    draw.text(ours, "step 12", {4, 40}, 0.55, kInk);
    cv::putText(theirs, "step 12", {4, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.55, kInkScalar, 1,
                cv::LINE_AA);
    EXPECT_EQ(Differences(ours, theirs), 0);
    int baseline = 0;
    EXPECT_EQ(
        draw.text_width("right_upper_arm", 0.45),
        cv::getTextSize("right_upper_arm", cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width);
  }
}

}  // namespace
}  // namespace mannequin
