#pragma once
// PNG encoding with zlib. Why not cv::imencode: OpenCV's imgcodecs drags ~100 shared libraries
// (GDAL, GDCM, OpenEXR, ...) into every process that links it, ~0.15 s of CPU at each start;
// zlib is already loaded by OpenCV core. Output: 8-bit, non-interlaced, one IDAT chunk, each
// row filtered with the PNG filter that minimises its sum of absolute values (the heuristic of
// the PNG specification, section 12.8), deflated at zlib level 3.

#include <opencv2/core.hpp>
#include <string>

namespace mannequin {

// PNG bytes of a CV_8UC1 (grey), CV_8UC3 (BGR) or CV_8UC4 (BGRA) image. Throws Error for an
// empty image or another type.
std::string EncodePng(const cv::Mat& image);

}  // namespace mannequin
