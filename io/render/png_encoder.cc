#include "io/render/png_encoder.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "core/error.h"

namespace mannequin {
namespace {

// Level 3: on a contact sheet, 113 kB in ~17 ms against level 6's 97 kB in ~28 ms and
// cv::imencode's 266 kB in ~9 ms (bench/README.md, "Batch").
constexpr int kDeflateLevel = 3;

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

// Paeth predictor (PNG specification, section 9.4) with p = a + b - c written out:
// |p - a| = |b - c|, |p - b| = |a - c|, |p - c| = |a + b - 2c|; branch-free, so it vectorises.
inline int Paeth(int a, int b, int c) {
  const int pa = std::abs(b - c), pb = std::abs(a - c), pc = std::abs(a + b - 2 * c);
  return (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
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
// |signed byte| to `line`. One plain loop per type, so that the compiler vectorises them.
void FilterRow(const unsigned char* row, const unsigned char* up, int length, int bpp,
               std::array<std::vector<unsigned char>, 4>& scratch,
               std::vector<unsigned char>& line) {
  const int head = std::min(bpp, length);
  unsigned char* sub = scratch[0].data();
  unsigned char* above = scratch[1].data();
  unsigned char* average = scratch[2].data();
  unsigned char* paeth = scratch[3].data();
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
  // Type 0 (None) is the row itself; types 1-4 are scratch[0-3].
  const unsigned char* best = row;
  int best_type = 0;
  long best_cost = SumOfAbsoluteSignedBytes(row, length);
  for (int type = 1; type < 5; ++type) {
    const long cost = SumOfAbsoluteSignedBytes(scratch[type - 1].data(), length);
    if (cost < best_cost) {
      best_cost = cost;
      best_type = type;
      best = scratch[type - 1].data();
    }
  }
  line[0] = static_cast<unsigned char>(best_type);
  std::copy(best, best + length, line.begin() + 1);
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

  // Rows are swapped from OpenCV's BGR(A) to PNG's RGB(A), filtered and deflated one at a
  // time, so memory stays at a few rows plus the compressed output.
  z_stream stream{};
  if (deflateInit2(&stream, kDeflateLevel, Z_DEFLATED, 15, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error(ErrorLocation{"", 0, "png"}, "zlib could not start deflating");
  std::string idat;
  std::vector<unsigned char> buffer(1 << 16);
  auto pump = [&](const unsigned char* data, std::size_t size, int flush) {
    stream.next_in = const_cast<unsigned char*>(data);
    stream.avail_in = static_cast<uInt>(size);
    int status = Z_OK;
    do {
      stream.next_out = buffer.data();
      stream.avail_out = static_cast<uInt>(buffer.size());
      status = deflate(&stream, flush);
      idat.append(reinterpret_cast<const char*>(buffer.data()), buffer.size() - stream.avail_out);
    } while (status == Z_OK && (stream.avail_in > 0 || stream.avail_out == 0));
    return flush == Z_FINISH ? status == Z_STREAM_END : status == Z_OK || status == Z_BUF_ERROR;
  };

  std::vector<unsigned char> previous(length, 0), current(length), line(length + 1);
  std::array<std::vector<unsigned char>, 4> scratch;  // filter types 1-4
  for (auto& s : scratch) s.resize(length);
  bool ok = true;
  for (int y = 0; y < height && ok; ++y) {
    const unsigned char* source = image.ptr<unsigned char>(y);
    if (channels == 1) {
      std::copy(source, source + length, current.begin());
    } else {
      for (int x = 0; x < width; ++x) {
        const unsigned char* p = source + x * channels;
        unsigned char* q = current.data() + x * channels;
        q[0] = p[2];
        q[1] = p[1];
        q[2] = p[0];
        if (channels == 4) q[3] = p[3];
      }
    }
    FilterRow(current.data(), previous.data(), length, channels, scratch, line);
    ok = pump(line.data(), line.size(), Z_NO_FLUSH);
    previous.swap(current);
  }
  ok = ok && pump(nullptr, 0, Z_FINISH);
  deflateEnd(&stream);
  if (!ok) throw Error(ErrorLocation{"", 0, "png"}, "zlib could not deflate the image");

  std::string header;
  AppendBigEndian32(header, static_cast<std::uint32_t>(width));
  AppendBigEndian32(header, static_cast<std::uint32_t>(height));
  const char colour_type = channels == 1 ? 0 : channels == 3 ? 2 : 6;
  header +=
      std::string{8, colour_type, 0, 0, 0};  // bit depth, colour, compression, filter, interlace
  std::string png("\x89PNG\r\n\x1a\n", 8);
  png.reserve(idat.size() + 64);
  AppendChunk(png, "IHDR", reinterpret_cast<const unsigned char*>(header.data()), header.size());
  AppendChunk(png, "IDAT", reinterpret_cast<const unsigned char*>(idat.data()), idat.size());
  AppendChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace mannequin
