// Values typed on the command line, parsed once for every command (SPEC 7.1): frame ranges,
// single frames and lengths with a unit suffix. Errors name the flag the user typed.
#pragma once

#include <string>
#include <string_view>

#include "core/frame_range.h"

namespace mannequin {

// "A:B", "A:", ":B" or ":" (A inclusive, B exclusive, frames from 0). A lone "K" is refused
// with a hint to use --frame K, so that a range is never mistaken for a single frame.
FrameRange ParseFrameRange(std::string_view text, const std::string& flag = "--frames");

// A frame index >= 0, as given to --frame K.
FrameRange ParseSingleFrame(std::string_view text, const std::string& flag = "--frame");

// A length in metres from "0.01", "0.01m", "10mm", "1cm", "1.5 dm". A bare number is metres.
double ParseLength(std::string_view text, const std::string& flag);

// A length as typed: its metres, and whether a unit was written ("10mm") or not ("0.01"), with
// the text trimmed (a check of bare numbers names it: core/option_registry.h check_bare).
struct TypedLength {
  double metres = 0.0;
  bool has_unit = false;
  std::string text;
};
TypedLength ParseTypedLength(std::string_view text, const std::string& flag);

// "I/N" (0 <= I < N) of --shard: shard I of N.
struct Shard {
  int index = 0;
  int count = 1;
};
Shard ParseShard(std::string_view text, const std::string& flag = "--shard");

}  // namespace mannequin
