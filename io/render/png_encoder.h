#pragma once
// PNG encoding with libpng (Debian libpng-dev). Why not cv::imencode: OpenCV's imgcodecs drags
// ~100 shared libraries (GDAL, GDCM, OpenEXR, ...) into every process that links it, ~0.15 s of
// CPU at each start; libpng needs only zlib. Output: 8-bit,
// non-interlaced, each row filtered with the PNG filter libpng's heuristic picks (least sum of
// absolute values, the PNG specification's section 12.8), deflated at zlib level 3.

#include <cstddef>
#include <cstdint>
#include <string>

#include "io/render/image.h"

namespace mannequin {

// Rows of 8-bit pixels in memory (an Image, or a view into another library's picture).
struct PixelRows {
  const std::uint8_t* data = nullptr;  // the first byte of the first row
  int width = 0;                       // pixels
  int height = 0;                      // pixels
  int channels = 3;                    // 1 grey, 3 BGR or 4 BGRA
  std::size_t stride = 0;              // bytes from one row to the next, >= width * channels
};

// PNG bytes of grey, BGR or BGRA rows. Throws Error for an empty picture, another channel
// count or a stride shorter than a row.
std::string EncodePng(const PixelRows& pixels);
std::string EncodePng(const Image& image);

}  // namespace mannequin
