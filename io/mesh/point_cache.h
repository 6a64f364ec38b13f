// PC2 point caches (Blender's "Mesh Cache" modifier, 3ds Max's Point Cache, Houdini, Maya via
// plug-ins): the positions (or any per-point vector) of a fixed set of points per frame.
//
// Layout (little-endian, no padding):
//   char    signature[12]  "POINTCACHE2\0"
//   int32   version        1
//   int32   points         points per frame
//   float32 start_frame    first frame's number (our frame index)
//   float32 sample_rate    frames between samples (1 = every frame)
//   int32   samples        frame count
//   then samples x points x (float32 x, y, z)   frame-major, the points in a fixed order
// The vectors are written as they are (scan axes, metres / m/s / m/s^2 here); a viewer that
// wants glTF-style +Y up must rotate the object, the cache does not.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

namespace mannequin {

inline constexpr char kPc2Signature[12] = "POINTCACHE2";

struct Pc2Header {
  std::int32_t points = 0;
  float start_frame = 0.0f;
  float sample_rate = 1.0f;
  std::int32_t samples = 0;
};

// Streams a PC2 file frame by frame (a 118k-node scan over 1000 frames is 1.4 GB: it is never
// held in memory). Written to a temporary file beside `path` and renamed by Finish(), so an
// unfinished cache never replaces an earlier one.
class Pc2Writer {
 public:
  Pc2Writer(std::string path, const Pc2Header& header);
  ~Pc2Writer();  // removes the temporary file when Finish() was not reached
  Pc2Writer(const Pc2Writer&) = delete;
  Pc2Writer& operator=(const Pc2Writer&) = delete;

  // One frame: header.points columns. Throws Error on a wrong size or a write failure.
  void AppendFrame(const Eigen::Matrix3Xd& points);
  // Checks that `samples` frames were written, closes and renames. Throws Error otherwise.
  void Finish();
  const std::string& path() const { return path_; }

 private:
  std::string path_, temporary_;
  Pc2Header header_;
  int written_ = 0;
  bool finished_ = false;
  std::ofstream out_;
  std::vector<float> buffer_;
};

// A whole cache in memory (tests, small files). Throws Error naming the file on a bad
// signature, version, a size that disagrees with the header, or non-finite values.
struct Pc2Cache {
  Pc2Header header;
  std::vector<Eigen::Matrix3Xf> frames;
};
Pc2Cache ReadPc2File(const std::string& path);

}  // namespace mannequin
