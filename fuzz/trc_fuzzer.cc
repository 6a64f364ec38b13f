// libFuzzer target: the TRC reader must throw mannequin::Error on bad input and never crash,
// hang, read out of bounds or allocate for counts the data cannot hold.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/mocap/trc_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto recording = mannequin::ParseTrc("fuzz.trc", text);
    (void)recording;
  } catch (const mannequin::Error&) {
  }
  return 0;
}
