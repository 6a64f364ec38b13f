// libFuzzer target: the one `axes:` / `units:` block parser (io/yaml/axes_block.h) must throw
// mannequin::Error on bad input and never crash; an accepted block is a right-handed signed
// permutation that the printer writes and the parser reads back to the same frame.
#include <Eigen/LU>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "io/yaml/axes_block.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const mannequin::YamlReader reader("fuzz.yaml");
  try {
    const YAML::Node root = reader.Load(std::string(reinterpret_cast<const char*>(data), size));
    if (!root.IsMap()) return 0;
    if (root["units"]) (void)mannequin::ParseUnitsName(reader, root["units"]);
    if (!root["axes"]) return 0;
    const Eigen::Matrix3d m = mannequin::ParseAxesBlock(reader, root["axes"]);
    if (m.determinant() != 1.0) std::abort();
    const std::string text = "axes: " + mannequin::AxesBlockText(m) + "\n";
    if (mannequin::ParseAxesBlock(reader, reader.Load(text)["axes"]) != m) std::abort();
  } catch (const mannequin::Error&) {
  }
  return 0;
}
