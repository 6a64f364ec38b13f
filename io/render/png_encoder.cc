#include "io/render/png_encoder.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <vector>

#include "core/error.h"

namespace mannequin {
namespace {

void AppendBigEndian32(std::string& out, std::uint32_t v) {
  out.push_back(static_cast<char>(v >> 24));
  out.push_back(static_cast<char>(v >> 16));
  out.push_back(static_cast<char>(v >> 8));
  out.push_back(static_cast<char>(v));
}

// Chunk = length, type, data, CRC-32 over type and data (PNG specification, section 5.3).
void AppendChunk(std::string& out, const char type[4], const unsigned char* data,
                 std::size_t size) {
  AppendBigEndian32(out, static_cast<std::uint32_t>(size));
  const std::size_t type_at = out.size();
  out.append(type, 4);
  if (size > 0) out.append(reinterpret_cast<const char*>(data), size);
  const auto* crc_from = reinterpret_cast<const Bytef*>(out.data() + type_at);
  AppendBigEndian32(out,
                    static_cast<std::uint32_t>(crc32(0L, crc_from, static_cast<uInt>(size + 4))));
}

// Paeth predictor (PNG specification, section 9.4).
unsigned char Paeth(int a, int b, int c) {
  const int p = a + b - c;
  const int pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<unsigned char>(a);
  if (pb <= pc) return static_cast<unsigned char>(b);
  return static_cast<unsigned char>(c);
}

long SumOfAbsoluteSignedBytes(const unsigned char* f, int length) {
  long cost = 0;
  for (int i = 0; i < length; ++i)
    cost += std::abs(static_cast<int>(static_cast<signed char>(f[i])));
  return cost;
}

// Filters `row` (the one above is `up`, all zeros for the first) with each of the five filter
// types (PNG specification, section 9.2; a is the byte `bpp` to the left, b the one above, c
// above-left) and appends the filter byte and the row of the one with the least sum of
// |signed byte|. One plain loop per type, so the compiler vectorises all but Paeth.
void AppendFilteredRow(std::vector<unsigned char>& out, const unsigned char* row,
                       const unsigned char* up, int length, int bpp,
                       std::array<std::vector<unsigned char>, 5>& scratch) {
  const int head = std::min(bpp, length);
  unsigned char* none = scratch[0].data();
  unsigned char* sub = scratch[1].data();
  unsigned char* above = scratch[2].data();
  unsigned char* average = scratch[3].data();
  unsigned char* paeth = scratch[4].data();
  for (int i = 0; i < length; ++i) none[i] = row[i];
  for (int i = 0; i < head; ++i) sub[i] = row[i];
  for (int i = head; i < length; ++i) sub[i] = static_cast<unsigned char>(row[i] - row[i - bpp]);
  for (int i = 0; i < length; ++i) above[i] = static_cast<unsigned char>(row[i] - up[i]);
  for (int i = 0; i < head; ++i) average[i] = static_cast<unsigned char>(row[i] - (up[i] >> 1));
  for (int i = head; i < length; ++i) {
    average[i] = static_cast<unsigned char>(row[i] - ((row[i - bpp] + up[i]) >> 1));
  }
  for (int i = 0; i < head; ++i) paeth[i] = static_cast<unsigned char>(row[i] - up[i]);
  for (int i = head; i < length; ++i) {
    paeth[i] = static_cast<unsigned char>(row[i] - Paeth(row[i - bpp], up[i], up[i - bpp]));
  }
  long best_cost = std::numeric_limits<long>::max();
  int best = 0;
  for (int type = 0; type < 5; ++type) {
    const long cost = SumOfAbsoluteSignedBytes(scratch[type].data(), length);
    if (cost < best_cost) {
      best_cost = cost;
      best = type;
    }
  }
  out.push_back(static_cast<unsigned char>(best));
  out.insert(out.end(), scratch[best].begin(), scratch[best].begin() + length);
}

}  // namespace

std::string EncodePng(const cv::Mat& image) {
  if (image.empty() || image.depth() != CV_8U ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4)) {
    throw Error(ErrorLocation{"", 0, "png"},
                "can only encode a non-empty 8-bit grey, BGR or BGRA image");
  }
  const int width = image.cols, height = image.rows, channels = image.channels();
  const int length = width * channels;  // bytes per row without the filter byte

  // PNG stores RGB(A): swap OpenCV's BGR(A) one row at a time.
  std::vector<unsigned char> raw;
  raw.reserve(static_cast<std::size_t>(height) * (length + 1));
  std::vector<unsigned char> previous(length, 0), current(length);
  std::array<std::vector<unsigned char>, 5> scratch;
  for (auto& s : scratch) s.resize(length);
  for (int y = 0; y < height; ++y) {
    const unsigned char* source = image.ptr<unsigned char>(y);
    for (int x = 0; x < width; ++x) {
      const unsigned char* p = source + x * channels;
      unsigned char* q = current.data() + x * channels;
      if (channels == 1) {
        q[0] = p[0];
      } else {
        q[0] = p[2];
        q[1] = p[1];
        q[2] = p[0];
        if (channels == 4) q[3] = p[3];
      }
    }
    AppendFilteredRow(raw, current.data(), previous.data(), length, channels, scratch);
    previous.swap(current);
  }

  uLongf deflated_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<unsigned char> deflated(deflated_size);
  if (compress2(deflated.data(), &deflated_size, raw.data(), static_cast<uLong>(raw.size()),
                Z_DEFAULT_COMPRESSION) != Z_OK) {
    throw Error(ErrorLocation{"", 0, "png"}, "zlib could not deflate the image");
  }

  std::string png("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  AppendBigEndian32(header, static_cast<std::uint32_t>(width));
  AppendBigEndian32(header, static_cast<std::uint32_t>(height));
  const char colour_type = channels == 1 ? 0 : channels == 3 ? 2 : 6;
  header +=
      std::string{8, colour_type, 0, 0, 0};  // bit depth, colour, compression, filter, interlace
  AppendChunk(png, "IHDR", reinterpret_cast<const unsigned char*>(header.data()), header.size());
  AppendChunk(png, "IDAT", deflated.data(), deflated_size);
  AppendChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace mannequin
