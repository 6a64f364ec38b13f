// libFuzzer target: the PLY mesh reader (ascii and binary) must throw mannequin::Error on bad
// input and never crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "body/edge_loops.h"
#include "core/error.h"
#include "io/mesh/ply.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto parsed = mannequin::ParsePly("fuzz.ply", text);
    (void)mannequin::FindEdgeLoops(parsed);
    (void)mannequin::FormatPly(parsed);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
