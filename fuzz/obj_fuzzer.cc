// libFuzzer target: the OBJ mesh reader (with and without a group) must throw mannequin::Error on
// bad input and never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "body/edge_loops.h"
#include "core/error.h"
#include "io/mesh/obj.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // The first byte picks whether to read a named group, so group selection is fuzzed too.
  const std::string group = size > 0 && (data[0] & 1) ? "body" : "";
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto parsed = mannequin::ParseObj("fuzz.obj", text, group);
    (void)mannequin::FindEdgeLoops(parsed);
    (void)mannequin::FormatObj(parsed);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
