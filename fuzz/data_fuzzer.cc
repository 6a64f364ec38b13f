// libFuzzer target: the animation data file (SPEC 4.3) and its sidecar (docs/
// animation_data.md) must throw mannequin::Error on bad input and never crash, hang or read
// out of bounds.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/error.h"
#include "io/legacy/data_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto parsed = mannequin::ParseDataFile("fuzz.dat", text);
    (void)mannequin::FormatDataFile(parsed);
  } catch (const mannequin::Error&) {
  }
  try {
    mannequin::ControlPointSeries series;
    series.point_count = 1;
    series.AppendStep({Eigen::Vector3d::Zero()});
    mannequin::ParseDataFileSidecar("fuzz.dat.meta", text, series);
    (void)mannequin::FormatDataFileSidecar(series);
  } catch (const mannequin::Error&) {
  }
  return 0;
}
