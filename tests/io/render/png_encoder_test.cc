// The zlib PNG encoder, checked against an independent decoder (OpenCV imgcodecs / libpng).
#include "io/render/png_encoder.h"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/error.h"

namespace mannequin {
namespace {

// The rows of an OpenCV picture, as EncodePng reads them.
PixelRows RowsOf(const cv::Mat& image) {
  return PixelRows{image.data, image.cols, image.rows, image.channels(), image.step};
}

cv::Mat Decode(const std::string& png) {
  const std::vector<unsigned char> bytes(png.begin(), png.end());
  return cv::imdecode(bytes, cv::IMREAD_UNCHANGED);
}

// Noise exercises every filter type; the drawing is what the renderer makes (flat colours,
// antialiased edges, text).
cv::Mat NoiseAndDrawing(int rows, int cols, int type) {
  cv::Mat image(rows, cols, type);
  cv::RNG rng(7);
  rng.fill(image, cv::RNG::UNIFORM, 0, 256);
  cv::rectangle(image, cv::Rect(cols / 4, rows / 4, cols / 2, rows / 2), cv::Scalar::all(230),
                cv::FILLED);
  cv::circle(image, cv::Point(cols / 2, rows / 2), std::min(rows, cols) / 5,
             cv::Scalar(20, 120, 220, 128), 2, cv::LINE_AA);
  cv::putText(image, "mannequin", cv::Point(2, rows - 3), cv::FONT_HERSHEY_SIMPLEX, 0.4,
              cv::Scalar(40, 40, 40, 255), 1, cv::LINE_AA);
  return image;
}

TEST(EncodePng, RoundTripsGreyBgrAndBgraExactly) {
  for (const int type : {CV_8UC1, CV_8UC3, CV_8UC4}) {
    for (const cv::Size size : {cv::Size(1, 1), cv::Size(7, 3), cv::Size(160, 90)}) {
      const cv::Mat image = NoiseAndDrawing(size.height, size.width, type);
      const cv::Mat back = Decode(EncodePng(RowsOf(image)));
      ASSERT_FALSE(back.empty()) << "type " << type << " size " << size;
      ASSERT_EQ(back.type(), type);
      ASSERT_EQ(back.size(), image.size());
      EXPECT_EQ(cv::norm(back, image, cv::NORM_INF), 0) << "type " << type << " size " << size;
    }
  }
}

TEST(EncodePng, KeepsOpenCvChannelOrderAndNonContinuousViews) {
  cv::Mat big(40, 60, CV_8UC3, cv::Scalar(255, 0, 0));  // pure blue in BGR
  const cv::Mat view = big(cv::Rect(5, 5, 20, 10));     // rows are not contiguous
  const cv::Mat back = Decode(EncodePng(RowsOf(view)));
  ASSERT_EQ(back.size(), view.size());
  EXPECT_EQ(back.at<cv::Vec3b>(3, 3), cv::Vec3b(255, 0, 0));
}

TEST(EncodePng, StartsWithTheSignatureAndHeader) {
  const std::string png = EncodePng(Image(3, 2, Bgr{}));
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(static_cast<unsigned char>(png[19]), 3u);  // width 3, big-endian
  EXPECT_EQ(static_cast<unsigned char>(png[23]), 2u);  // height 2
  EXPECT_EQ(png[24], 8);                               // bit depth
  EXPECT_EQ(png[25], 2);                               // colour type RGB
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
}

// A rendered picture (mostly flat background) must compress about as well as libpng does:
// within 1.5x of cv::imencode's default, so switching encoders did not bloat the outputs.
TEST(EncodePng, CompressesARenderedPictureLikeLibpng) {
  cv::Mat sheet(600, 1200, CV_8UC3, cv::Scalar(250, 250, 250));
  for (int i = 0; i < 6; ++i) {
    cv::ellipse(sheet, cv::Point(100 + 200 * i, 300), cv::Size(40, 200), 10.0 * i, 0, 360,
                cv::Scalar(180, 140 + 10 * i, 90), cv::FILLED, cv::LINE_AA);
    cv::putText(sheet, "step " + std::to_string(i), cv::Point(60 + 200 * i, 560),
                cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  }
  std::vector<unsigned char> reference;
  ASSERT_TRUE(cv::imencode(".png", sheet, reference));
  const std::string ours = EncodePng(RowsOf(sheet));
  EXPECT_LT(static_cast<double>(ours.size()), 1.5 * static_cast<double>(reference.size()))
      << "ours " << ours.size() << " bytes, libpng " << reference.size();
  EXPECT_EQ(cv::norm(Decode(ours), sheet, cv::NORM_INF), 0);
}

TEST(EncodePng, RefusesEmptyPicturesOtherChannelCountsAndShortRows) {
  EXPECT_THROW(EncodePng(Image()), Error);
  EXPECT_THROW(EncodePng(RowsOf(cv::Mat())), Error);
  EXPECT_THROW(EncodePng(RowsOf(cv::Mat(4, 4, CV_8UC2, cv::Scalar::all(0)))), Error);
  const std::vector<std::uint8_t> pixels(4 * 4 * 3);
  EXPECT_THROW(EncodePng(PixelRows{pixels.data(), 4, 4, 3, 11}), Error);  // a row is 12 bytes
  EXPECT_NO_THROW(EncodePng(PixelRows{pixels.data(), 4, 4, 3, 12}));
}

TEST(EncodePng, AnImageIsItsBgrRows) {
  Image image(5, 2, Bgr{255, 0, 0});  // pure blue
  image.at(1, 4) = Bgr{0, 0, 255};    // one red pixel
  const cv::Mat back = Decode(EncodePng(image));
  ASSERT_EQ(back.size(), cv::Size(5, 2));
  EXPECT_EQ(back.at<cv::Vec3b>(0, 0), cv::Vec3b(255, 0, 0));
  EXPECT_EQ(back.at<cv::Vec3b>(1, 4), cv::Vec3b(0, 0, 255));
}

}  // namespace
}  // namespace mannequin
