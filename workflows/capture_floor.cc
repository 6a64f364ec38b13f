#include "workflows/capture_floor.h"

#include <algorithm>
#include <limits>

#include "core/error.h"

namespace mannequin {

double CaptureFloorHeight(const MocapRecording& recording,
                          const Eigen::Matrix3d& scan_from_source) {
  if (recording.format != "bvh") return (scan_from_source * Eigen::Vector3d::Zero()).z();
  double lowest = std::numeric_limits<double>::infinity();
  for (int f = 0; f < recording.frame_count; ++f) {
    for (int l = 0; l < recording.LabelCount(); ++l) {
      if (!recording.IsMissing(f, l)) {
        lowest = std::min(lowest, (scan_from_source * recording.At(f, l)).z());
      }
    }
  }
  if (!(lowest < std::numeric_limits<double>::infinity())) {
    throw Error(ErrorLocation{recording.source, 0, "floor"},
                "no joint position in any frame, so the floor height is unknown");
  }
  return lowest;
}

}  // namespace mannequin
