// libFuzzer target: the alignment options YAML (io/config/align_options_file.h) must throw
// mannequin::Error on bad input and never crash or hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/config/align_options_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)mannequin::ParseAlignOptionsFile("fuzz.yaml", text);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
