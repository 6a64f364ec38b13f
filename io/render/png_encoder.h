#pragma once
// PNG encoding with libpng (Debian libpng-dev). Why not cv::imencode: OpenCV's imgcodecs drags
// ~100 shared libraries (GDAL, GDCM, OpenEXR, ...) into every process that links it, ~0.15 s of
// CPU at each start; libpng needs only zlib, which OpenCV core loads anyway. Output: 8-bit,
// non-interlaced, each row filtered with the PNG filter libpng's heuristic picks (least sum of
// absolute values, the PNG specification's section 12.8), deflated at zlib level 3.

#include <opencv2/core.hpp>
#include <string>

namespace mannequin {

// PNG bytes of a CV_8UC1 (grey), CV_8UC3 (BGR) or CV_8UC4 (BGRA) image. Throws Error for an
// empty image or another type.
std::string EncodePng(const cv::Mat& image);

}  // namespace mannequin
