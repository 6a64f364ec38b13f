// libFuzzer target: the BVH reader must throw mannequin::Error on bad input and never crash,
// hang, read out of bounds or allocate for counts the data cannot hold; `--map auto` on what it
// reads gives a map or an Error.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/mocap/auto_map.h"
#include "io/mocap/bvh_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Read in place (a copy per execution cost a fresh allocation of the whole input).
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  try {
    const auto recording = mannequin::ParseBvh("fuzz.bvh", text, {}, &warnings);
    // What the reader hands on is whole: one position and one flag per frame and label.
    const std::size_t n = static_cast<std::size_t>(recording.frame_count) * recording.labels.size();
    if (recording.positions.size() != n || recording.missing.size() != n) __builtin_trap();
    if (recording.parents.size() != recording.labels.size()) __builtin_trap();
    // `--map auto` on whatever hierarchy the reader accepted: a map or an Error, and the map
    // evaluates on the first frame.
    if (recording.frame_count > 0) {
      const auto map = mannequin::AutoJointMap(mannequin::SliceFrames(recording, 0, 1));
      (void)mannequin::ComputeMocapControlPoints(mannequin::SliceFrames(recording, 0, 1), map, {0});
    }
  } catch (const mannequin::Error&) {
  }
  return 0;
}
