// libFuzzer target: the joint-map YAML reader must throw mannequin::Error on bad input (YAML
// errors, unknown keys, cycles, bad axes) and never crash or recurse without bound.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/mocap/joint_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto map = mannequin::ParseJointMap(
        "fuzz.yaml", std::string(reinterpret_cast<const char*>(data), size));
    (void)map;
  } catch (const mannequin::Error&) {
  }
  return 0;
}
