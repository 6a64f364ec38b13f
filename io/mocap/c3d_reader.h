// C3D motion files (c3d.org), read in the project: the 512-byte header, the parameter
// section (groups and parameters with type and dimensions) and the 3-D point data. Intel,
// DEC (VAX floats) and MIPS/SGI (big-endian) processor types; integer storage (POINT:SCALE > 0)
// and real storage (POINT:SCALE < 0); POINT:LABELS, LABELS2..., RATE, UNITS, FRAMES,
// DATA_START; a negative residual word marks a missing point, and so does a non-finite
// coordinate (one warning per point naming its frames); analog samples are skipped. With one
// subject, the prefix it declares in SUBJECTS:LABEL_PREFIXES ("Name:") is dropped from the
// labels.
// Every read is bounds-checked: a corrupt file gives an Error, never an out-of-range read.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "retarget/mocap_recording.h"

namespace mannequin {

enum class C3dProcessor { kIntel = 1, kDec = 2, kMips = 3 };

// One parameter as stored: type -1 char, 1 byte, 2 int16, 4 float; raw data in file order.
struct C3dParameter {
  std::string group;
  std::string name;
  int type = 0;
  std::vector<int> dimensions;
  std::vector<std::uint8_t> data;
};

// What the reader found besides the points (for tests and `inspect`).
struct C3dDetails {
  C3dProcessor processor = C3dProcessor::kIntel;
  bool real_storage = false;       // float point data (POINT:SCALE < 0)
  double scale = 1.0;              // |POINT:SCALE|; multiplies integer coordinates
  int analog_words_per_frame = 0;  // analog samples skipped in every frame
  int header_first_frame = 0;      // header words 4 and 5 (16-bit)
  int header_last_frame = 0;
  std::map<std::string, C3dParameter> parameters;  // key "GROUP:NAME", upper case
};

// A header frame range that disagrees with the parameter section (POINT:FRAMES, or
// TRIAL:ACTUAL_START/END_FIELD) is a warning appended to `warnings` when not null; the
// parameters are read.
MocapRecording ReadC3dFile(const std::string& path, C3dDetails* details = nullptr,
                           std::vector<std::string>* warnings = nullptr);
MocapRecording ParseC3d(const std::string& name, std::string_view bytes,
                        C3dDetails* details = nullptr,
                        std::vector<std::string>* warnings = nullptr);

}  // namespace mannequin
