#include "io/legacy/mannequin_directory.h"

#include <filesystem>
#include <string>

#include "core/error.h"
#include "io/legacy/segment_file.h"

namespace mannequin {

std::string MannequinSegmentPath(const std::string& directory, int segment_index) {
  return (std::filesystem::path(directory) / (std::string(kSegmentNames[segment_index]) + ".seg"))
      .string();
}

MannequinSegments ReadMannequinDirectory(const std::string& directory) {
  if (!std::filesystem::is_directory(directory)) {
    throw Error(ErrorLocation{directory, 0, "mannequin"},
                "not a directory (expected a folder of <segment>.seg files)");
  }
  std::string missing;
  for (int s = 0; s < kSegmentCount; ++s) {
    if (!std::filesystem::exists(MannequinSegmentPath(directory, s))) {
      missing += (missing.empty() ? "" : ", ") + std::string(kSegmentNames[s]) + ".seg";
    }
  }
  if (!missing.empty()) {
    throw Error(ErrorLocation{directory, 0, "mannequin"}, "missing segment files: " + missing);
  }
  MannequinSegments segments;
  for (int s = 0; s < kSegmentCount; ++s) {
    segments[s] = ReadSegmentFile(MannequinSegmentPath(directory, s));
  }
  return segments;
}

void WriteMannequinDirectory(const std::string& directory, const MannequinSegments& segments) {
  std::filesystem::create_directories(directory);
  for (int s = 0; s < kSegmentCount; ++s) {
    WriteSegmentFile(MannequinSegmentPath(directory, s), segments[s]);
  }
}

}  // namespace mannequin
