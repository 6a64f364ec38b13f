// Frame selection shared by every command that takes frames (SPEC 7.1): frames count from 0,
// a range is [begin, end) with either side open, one frame is the range [k, k + 1).
#pragma once

#include <optional>
#include <string>

#include "core/error.h"

namespace mannequin {

struct FrameRange {
  std::optional<int> begin;  // first frame used (inclusive); open: frame 0
  std::optional<int> end;    // one past the last frame used (exclusive); open: the last frame

  static FrameRange All() { return {}; }
  static FrameRange Single(int k) { return {k, k + 1}; }
  bool IsAll() const { return !begin && !end; }

  // The concrete [first, last + 1) of a motion of `frame_count` frames. Throws Error naming
  // `flag` when the range is empty or reaches beyond the motion.
  struct Resolved {
    int begin = 0;
    int end = 0;
    int count() const { return end - begin; }
  };
  Resolved Resolve(int frame_count, const std::string& flag = "--frames") const {
    const int b = begin.value_or(0);
    const int e = end.value_or(frame_count);
    const std::string motion = "the motion has " + std::to_string(frame_count) + " frames (0.." +
                               std::to_string(frame_count - 1) + ")";
    if (b < 0 || e < 0) throw Error(ErrorLocation{"", 0, flag}, "frames count from 0");
    if (b >= frame_count) {
      throw Error(ErrorLocation{"", 0, flag},
                  "first frame " + std::to_string(b) + " is beyond the motion: " + motion);
    }
    if (e > frame_count) {
      throw Error(ErrorLocation{"", 0, flag},
                  "end " + std::to_string(e) + " is beyond the motion: " + motion);
    }
    if (e <= b) {
      throw Error(ErrorLocation{"", 0, flag},
                  "the range " + std::to_string(b) + ":" + std::to_string(e) + " holds no frame");
    }
    return {b, e};
  }
};

}  // namespace mannequin
