// libFuzzer target: the batch manifest reader must throw mannequin::Error on bad input and
// never crash or hang; a manifest it accepts must also plan (or fail with Error).
#include <cstddef>
#include <cstdint>
#include <string>

#include "batch/plan.h"
#include "core/error.h"
#include "io/batch/manifest_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  try {
    const auto manifest = mannequin::ParseManifest(
        "fuzz.yaml", std::string(reinterpret_cast<const char*>(data), size), "/base");
    (void)mannequin::PlanBatch(manifest);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
