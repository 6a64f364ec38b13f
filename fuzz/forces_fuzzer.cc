// libFuzzer target: the nodal forces file (io/contact/nodal_forces_file.h), text and binary (an
// input starting with the binary magic), must throw mannequin::Error on bad input and never
// crash, hang or read out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "core/error.h"
#include "io/contact/nodal_forces_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // 15 small segments numbered 1..n (n = 2 + segment index) and a 3-frame motion.
  static const std::vector<mannequin::BodySegment> segments = [] {
    std::vector<mannequin::BodySegment> out(mannequin::kSegmentCount);
    for (int s = 0; s < mannequin::kSegmentCount; ++s)
      out[s].mesh.nodes.assign(2 + s, Eigen::Vector3d::Zero());
    return out;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (text.starts_with(mannequin::kBinaryForcesMagic)) {
      const auto forces = mannequin::ParseNodalForcesBinary("fuzz.forces", text, segments, 3);
      (void)mannequin::FormatNodalForcesBinary(forces, segments, 4);
    } else {
      const auto forces = mannequin::ParseNodalForces("fuzz.forces", text, segments, 3);
      (void)mannequin::FormatNodalForces(forces, segments);
    }
  } catch (const mannequin::Error&) {
  }
  return 0;
}
