// The pictures io/render draws and writes: 8-bit BGR pixels, rows packed. A type of our own
// (not cv::Mat) so that the CLI does not link OpenCV: the drawing that needs OpenCV is in a
// plugin loaded by the first render (draw_plugin.h), PNGs go through libpng (png_encoder.h) and
// video through the video plugin (video_plugin.h).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

namespace mannequin {

// One pixel, in OpenCV's channel order (blue, green, red), 0..255.
struct Bgr {
  std::uint8_t b = 0;
  std::uint8_t g = 0;
  std::uint8_t r = 0;
  friend constexpr bool operator==(const Bgr&, const Bgr&) = default;
};
static_assert(sizeof(Bgr) == 3, "pixels are packed: an image row is 3 * width bytes");

struct ImageSize {
  int width = 0;   // pixels
  int height = 0;  // pixels
  friend constexpr bool operator==(const ImageSize&, const ImageSize&) = default;
};

class Image {
 public:
  Image() = default;
  Image(int width, int height, Bgr fill)
      : size_{width, height}, pixels_(static_cast<std::size_t>(width) * height, fill) {}

  int width() const { return size_.width; }
  int height() const { return size_.height; }
  ImageSize size() const { return size_; }
  bool empty() const { return pixels_.empty(); }
  // Bytes from one row to the next.
  std::size_t stride() const { return 3 * static_cast<std::size_t>(size_.width); }

  Bgr* row(int y) { return pixels_.data() + static_cast<std::size_t>(y) * size_.width; }
  const Bgr* row(int y) const { return pixels_.data() + static_cast<std::size_t>(y) * size_.width; }
  Bgr& at(int y, int x) { return row(y)[x]; }
  const Bgr& at(int y, int x) const { return row(y)[x]; }
  // The first byte of the first row (blue of pixel (0, 0)).
  std::uint8_t* data() { return reinterpret_cast<std::uint8_t*>(pixels_.data()); }
  const std::uint8_t* data() const { return reinterpret_cast<const std::uint8_t*>(pixels_.data()); }

  // Copies `tile` with its top-left corner at (x, y); the tile must lie inside this image.
  void Paste(const Image& tile, int x, int y) {
    for (int v = 0; v < tile.height(); ++v) std::memcpy(row(y + v) + x, tile.row(v), tile.stride());
  }

 private:
  ImageSize size_;
  std::vector<Bgr> pixels_;
};

}  // namespace mannequin
