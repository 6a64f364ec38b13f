// libFuzzer target: the C3D reader must throw mannequin::Error on bad input and never crash,
// hang, read out of bounds or allocate for counts the data cannot hold.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "io/mocap/c3d_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // Read in place (a copy per execution cost a fresh allocation of the whole input).
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  try {
    const auto recording = mannequin::ParseC3d("fuzz.c3d", bytes, nullptr, &warnings);
    // What the reader hands on is whole: one position and one flag per frame and label.
    const std::size_t n = static_cast<std::size_t>(recording.frame_count) * recording.labels.size();
    if (recording.positions.size() != n || recording.missing.size() != n) __builtin_trap();
  } catch (const mannequin::Error&) {
  }
  return 0;
}
