// libFuzzer target: the landmarks readers (io/landmarks/landmarks_file.h) must throw
// mannequin::Error on bad input and never crash or hang. The first byte picks the reader:
// landmarks YAML, joint map YAML, or a MakeHuman skeleton (JSON) over a small base mesh.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/landmarks/landmarks_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  static const std::vector<Eigen::Vector3d> vertices(40, Eigen::Vector3d(0.1, 0.2, 0.3));
  static const mannequin::JointNameMap map =
      mannequin::ParseJointNameMap("built-in", std::string(mannequin::kMakeHumanDefaultJointMap));
  try {
    switch (data[0] % 3) {
      case 0:
        (void)mannequin::ParseLandmarksYaml("fuzz.yaml", text);
        break;
      case 1:
        (void)mannequin::ParseJointNameMap("fuzz.yaml", text);
        break;
      default:
        (void)mannequin::ParseMakeHumanSkeleton("fuzz.mhskel", text, vertices, map);
        break;
    }
  } catch (const mannequin::Error&) {
  }
  return 0;
}
