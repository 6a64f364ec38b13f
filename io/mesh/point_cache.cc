#include "io/mesh/point_cache.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

static_assert(std::endian::native == std::endian::little, "PC2 is little-endian");

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

template <typename T>
T Get(const std::string& data, std::size_t at) {
  T value;
  std::memcpy(&value, data.data() + at, sizeof(T));
  return value;
}

}  // namespace

Pc2Writer::Pc2Writer(std::string path, const Pc2Header& header)
    : path_(std::move(path)), header_(header) {
  if (header_.points < 0 || header_.samples < 0)
    throw Error(ErrorLocation{path_, 0, "header"}, "negative point or sample count");
  const std::filesystem::path target(path_);
  if (target.has_parent_path()) std::filesystem::create_directories(target.parent_path());
  temporary_ = path_ + ".partial";
  out_.open(temporary_, std::ios::binary | std::ios::trunc);
  if (!out_) throw Error(ErrorLocation{path_, 0, ""}, "cannot open for writing");
  std::string head(kPc2Signature, 12);
  Put<std::int32_t>(head, 1);
  Put<std::int32_t>(head, header_.points);
  Put<float>(head, header_.start_frame);
  Put<float>(head, header_.sample_rate);
  Put<std::int32_t>(head, header_.samples);
  out_.write(head.data(), static_cast<std::streamsize>(head.size()));
  buffer_.resize(3 * static_cast<std::size_t>(header_.points));
}

Pc2Writer::~Pc2Writer() {
  if (finished_) return;
  out_.close();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void Pc2Writer::AppendFrame(const Eigen::Matrix3Xd& points) {
  if (points.cols() != header_.points)
    throw Error(ErrorLocation{path_, 0, "frame " + std::to_string(written_)},
                "has " + std::to_string(points.cols()) + " points, the cache " +
                    std::to_string(header_.points));
  if (written_ >= header_.samples)
    throw Error(ErrorLocation{path_, 0, "frames"},
                "more frames than the header's " + std::to_string(header_.samples));
  const double* in = points.data();
  for (std::size_t i = 0; i < buffer_.size(); ++i) buffer_[i] = static_cast<float>(in[i]);
  out_.write(reinterpret_cast<const char*>(buffer_.data()),
             static_cast<std::streamsize>(buffer_.size() * sizeof(float)));
  if (!out_) throw Error(ErrorLocation{path_, 0, ""}, "write failed (disk full?)");
  ++written_;
}

void Pc2Writer::Finish() {
  if (written_ != header_.samples)
    throw Error(ErrorLocation{path_, 0, "frames"}, "wrote " + std::to_string(written_) +
                                                       " frames, the header says " +
                                                       std::to_string(header_.samples));
  out_.flush();
  out_.close();
  if (!out_) throw Error(ErrorLocation{path_, 0, ""}, "write failed (disk full?)");
  std::filesystem::rename(temporary_, path_);
  finished_ = true;
}

Pc2Cache ReadPc2File(const std::string& path) {
  const std::string data = ReadTextFile(path);
  constexpr std::size_t kHeader = 32;
  if (data.size() < kHeader || std::memcmp(data.data(), kPc2Signature, 12) != 0)
    throw Error(ErrorLocation{path, 0, "signature"}, "not a PC2 point cache (POINTCACHE2)");
  if (Get<std::int32_t>(data, 12) != 1)
    throw Error(ErrorLocation{path, 0, "version"}, "expected version 1");
  Pc2Cache cache;
  cache.header.points = Get<std::int32_t>(data, 16);
  cache.header.start_frame = Get<float>(data, 20);
  cache.header.sample_rate = Get<float>(data, 24);
  cache.header.samples = Get<std::int32_t>(data, 28);
  if (cache.header.points < 0 || cache.header.samples < 0)
    throw Error(ErrorLocation{path, 0, "header"}, "negative point or sample count");
  const std::size_t frame_bytes = 12 * static_cast<std::size_t>(cache.header.points);
  if (data.size() != kHeader + frame_bytes * static_cast<std::size_t>(cache.header.samples))
    throw Error(ErrorLocation{path, 0, "size"}, "file size disagrees with the header's counts");
  for (int k = 0; k < cache.header.samples; ++k) {
    Eigen::Matrix3Xf frame(3, cache.header.points);
    std::memcpy(frame.data(), data.data() + kHeader + k * frame_bytes, frame_bytes);
    if (!frame.allFinite())
      throw Error(ErrorLocation{path, 0, "frame " + std::to_string(k)}, "non-finite value");
    cache.frames.push_back(std::move(frame));
  }
  return cache;
}

}  // namespace mannequin
