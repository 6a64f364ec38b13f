// libFuzzer target: the DH model YAML reader (SPEC 5) must throw mannequin::Error on bad
// input and never crash or hang; whatever it accepts must write, read back and evaluate.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "io/model/dh_model_file.h"
#include "kinematics/forward_kinematics.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  mannequin::DhModel model;
  try {
    model = mannequin::ParseDhModel("fuzz.yaml",
                                    std::string(reinterpret_cast<const char*>(data), size));
  } catch (const mannequin::Error&) {
    return 0;
  }
  // An accepted model round-trips through the writer and runs forward kinematics.
  const mannequin::DhModel back = mannequin::ParseDhModel("back.yaml", FormatDhModel(model));
  if (back.DofCount() != model.DofCount()) std::abort();
  const auto frames = mannequin::DofFrames(model, std::vector<double>(model.DofCount(), 0.0));
  for (const auto& p : model.control_points) {
    (void)mannequin::ControlPointInScan(model, frames.data(), p);
  }
  return 0;
}
