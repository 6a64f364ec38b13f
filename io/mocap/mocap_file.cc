#include "io/mocap/mocap_file.h"

#include <cctype>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "core/units.h"
#include "io/mocap/bvh_reader.h"
#include "io/mocap/c3d_reader.h"
#include "io/mocap/trc_reader.h"
#include "io/text_reader.h"

namespace mannequin {

void MocapReadOptions::Check() const {
  if (const auto problem = units.empty() ? std::nullopt : LengthUnitProblem(units)) {
    throw Error(ErrorLocation{"", 0, "units"}, *problem);
  }
  if (!(rate_hz >= 0.0) || !std::isfinite(rate_hz)) {
    throw Error(ErrorLocation{"", 0, "--fps"}, "must be a positive frame rate in Hz");
  }
}

std::string MocapFormatOf(const std::string& path, const std::string& head) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".bvh" || ext == ".trc" || ext == ".c3d") return ext.substr(1);
  if (head.size() >= 2 && static_cast<unsigned char>(head[1]) == 0x50) return "c3d";
  if (head.rfind("HIERARCHY", 0) == 0) return "bvh";
  if (head.rfind("PathFileType", 0) == 0) return "trc";
  throw Error(ErrorLocation{path, 0, "format"},
              "not a BVH, TRC or C3D file (expected extension .bvh, .trc or .c3d)");
}

MocapRecording ReadMocapFile(const std::string& path, const MocapReadOptions& options,
                             std::vector<std::string>* warnings) {
  options.Check();
  std::string bytes = ReadTextFile(path);
  const std::string format = MocapFormatOf(path, bytes.substr(0, 16));
  MocapRecording recording;
  if (format == "c3d") {
    recording = ParseC3d(path, bytes, nullptr, warnings);
  } else if (format == "trc") {
    recording = ParseTrc(path, std::move(bytes), warnings);
  } else {
    BvhReadOptions bvh;
    bvh.units = options.units;
    bvh.metres_per_unit = options.units.empty() ? 0.0 : *MetresPerLengthUnit(options.units);
    bvh.rate_hz = options.rate_hz;
    return ParseBvh(path, bytes, bvh, warnings);
  }
  if (options.rate_hz > 0.0) recording.rate_hz = options.rate_hz;
  return recording;
}

}  // namespace mannequin
