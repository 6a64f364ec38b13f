// libFuzzer target: the joint-angle history reader (SPEC 4.4) must throw mannequin::Error on
// bad input and never crash or hang, with and without a model to check the columns against.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"

namespace {

const mannequin::DhModel& Model() {
  static const mannequin::DhModel model = mannequin::ParseDhModel("fuzz_model.yaml", R"(dofs:
  - {name: tz, type: prismatic, d: 0, a: 0, alpha: 1.5707963267948966, theta: 0}
  - {name: hip, type: revolute, d: 0, a: 0.4, alpha: 0, theta: 0}
  - {name: knee, type: revolute, d: 0, a: 0.4, alpha: 0, theta: 0}
)");
  return model;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const mannequin::DhModel* model :
       {&Model(), static_cast<const mannequin::DhModel*>(nullptr)}) {
    try {
      const auto history = mannequin::ParseJointAngleHistory("fuzz.angles", text, model);
      (void)mannequin::FormatJointAngleHistory(history);
    } catch (const mannequin::Error&) {
    }
  }
  return 0;
}
