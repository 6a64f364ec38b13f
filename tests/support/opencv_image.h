// io/render's pictures as OpenCV sees them, for the tests that decode what we write with
// imgcodecs/videoio and compare it with what we drew (header only: only those tests link OpenCV).
#pragma once

#include <opencv2/core.hpp>

#include "io/render/image.h"

namespace mannequin::testing {

// A copy of `image` as a CV_8UC3 (BGR) matrix.
inline cv::Mat ToMat(const Image& image) {
  return cv::Mat(image.height(), image.width(), CV_8UC3, const_cast<std::uint8_t*>(image.data()),
                 image.stride())
      .clone();
}

inline cv::Vec3b Vec3bOf(Bgr colour) { return {colour.b, colour.g, colour.r}; }

}  // namespace mannequin::testing
