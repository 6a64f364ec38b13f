#include "io/render/png_encoder.h"

#include <png.h>

#include <csetjmp>
#include <vector>

#include "core/error.h"

namespace mannequin {
namespace {

// Level 3: on a contact sheet, 113 kB in ~17 ms against level 6's 97 kB in ~28 ms and
// cv::imencode's 266 kB in ~9 ms (bench/README.md, "Batch").
constexpr int kDeflateLevel = 3;

void AppendToString(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}
void NoFlush(png_structp) {}

// libpng reports errors by longjmp to the setjmp in Encode; the message is kept for the Error.
void KeepMessage(png_structp png, png_const_charp message) {
  auto* kept = static_cast<std::string*>(png_get_error_ptr(png));
  *kept = message != nullptr ? message : "unknown libpng error";
  png_longjmp(png, 1);
}
void IgnoreWarning(png_structp, png_const_charp) {}

// The libpng calls, with nothing that has a destructor between setjmp and a longjmp from it:
// rows are handed over as pointers prepared by the caller. False (and `message`) on error.
bool Encode(const std::vector<png_bytep>& rows, int width, int height, int color_type, bool bgr,
            std::string& out, std::string& message) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &message, KeepMessage, IgnoreWarning);
  if (png == nullptr) {
    message = "libpng could not start";
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    if (message.empty()) message = "libpng could not start";
    return false;
  }
  png_set_write_fn(png, &out, AppendToString, NoFlush);
  png_set_compression_level(png, kDeflateLevel);
  // Every filter type per row, chosen by libpng's heuristic (least sum of |signed byte|, the
  // PNG specification's section 12.8).
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_ALL_FILTERS);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 8,
               color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_BASE, PNG_FILTER_TYPE_BASE);
  png_write_info(png, info);
  if (bgr) png_set_bgr(png);  // OpenCV holds BGR(A); PNG stores RGB(A)
  png_write_image(png, const_cast<png_bytepp>(rows.data()));
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string EncodePng(const PixelRows& image) {
  const int channels = image.channels;
  if (image.data == nullptr || image.width <= 0 || image.height <= 0 ||
      (channels != 1 && channels != 3 && channels != 4) ||
      image.stride < static_cast<std::size_t>(image.width) * channels) {
    throw Error(ErrorLocation{"", 0, "png"},
                "can only encode a non-empty 8-bit grey, BGR or BGRA image");
  }
  const int color_type = channels == 1   ? PNG_COLOR_TYPE_GRAY
                         : channels == 3 ? PNG_COLOR_TYPE_RGB
                                         : PNG_COLOR_TYPE_RGB_ALPHA;
  // Row pointers into the image itself (views that are not continuous included): no copy.
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y)
    rows[y] = const_cast<png_bytep>(image.data + static_cast<std::size_t>(y) * image.stride);
  std::string out;
  std::string message;
  if (!Encode(rows, image.width, image.height, color_type, channels > 1, out, message)) {
    throw Error(ErrorLocation{"", 0, "png"}, "libpng: " + message);
  }
  return out;
}

std::string EncodePng(const Image& image) {
  return EncodePng(PixelRows{image.data(), image.width(), image.height(), 3, image.stride()});
}

}  // namespace mannequin
