// libFuzzer target: the joint-centres sidecar YAML (io/config/joint_centres_file.h) must throw
// mannequin::Error on bad input and never crash or hang.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/config/joint_centres_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)mannequin::ParseJointCentresFile("fuzz.yaml", text);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
