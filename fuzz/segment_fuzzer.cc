// libFuzzer target: the legacy body segment reader must throw mannequin::Error on bad input
// and never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/legacy/segment_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto seg = mannequin::ParseSegmentFile(
        "fuzz.seg", std::string(reinterpret_cast<const char*>(data), size));
    (void)mannequin::FormatSegmentFile(seg);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
