#include "retarget/mocap_recording.h"

#include <algorithm>

namespace mannequin {

MocapRecording SliceFrames(const MocapRecording& recording, int first, int last) {
  assert(0 <= first && first <= last && last <= recording.frame_count);
  MocapRecording out = recording;
  const std::size_t n = recording.labels.size();
  const auto begin = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(first) * n);
  const auto end = static_cast<std::ptrdiff_t>(static_cast<std::size_t>(last) * n);
  out.frame_count = last - first;
  out.first_frame_number = recording.first_frame_number + first;
  out.positions.assign(recording.positions.begin() + begin, recording.positions.begin() + end);
  out.missing.assign(recording.missing.begin() + begin, recording.missing.begin() + end);
  if (recording.HasOrientations()) {
    out.orientations.assign(recording.orientations.begin() + begin,
                            recording.orientations.begin() + end);
  }
  return out;
}

}  // namespace mannequin
