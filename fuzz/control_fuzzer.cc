// libFuzzer target: the animation control file (SPEC 4.2) must throw mannequin::Error on bad
// input and never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/legacy/control_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto parsed = mannequin::ParseControlFile("fuzz.ctl", text);
    (void)mannequin::FormatControlFile(parsed);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
