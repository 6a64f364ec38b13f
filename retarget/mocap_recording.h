// A motion-capture recording as the readers deliver it (BVH joints, TRC markers, C3D points):
// labels and per-frame positions in the file's own units and axes, with a missing flag per
// point. No file knowledge lives here; io/mocap fills it, retarget code consumes it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cassert>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mannequin {

struct MocapRecording {
  std::string format;               // "bvh", "trc" or "c3d"
  std::string source;               // path (or name) the recording was read from
  int frame_count = 0;              // frames held (frame 0 is the first)
  double rate_hz = 0.0;             // frames per second (0 when the file does not say)
  std::string units;                // length unit as the file declares it ("mm", "m"; "" unknown)
  double metres_per_unit = 0.0;     // scale from file units to metres; 0 when unknown
  int first_frame_number = 1;       // the file's own number of frame 0 (C3D header), for messages
  std::vector<std::string> labels;  // point / joint names, in file order
  // Frame-major: frame f, label l at f * labels.size() + l. File units and axes.
  std::vector<Eigen::Vector3d> positions;
  std::vector<std::uint8_t> missing;  // same layout; 1 = point missing in that frame
  // BVH only (else empty): world_from_joint rotation per frame and joint, same layout.
  std::vector<Eigen::Quaterniond> orientations;
  // BVH only (else empty): each label's parent label (-1 for a root), from the hierarchy.
  std::vector<int> parents;
  // C3D only: subject measurements of the PROCESSING group by upper-case name
  // (e.g. LEFTKNEEWIDTH), lengths in the file's units.
  std::map<std::string, double> subject_parameters;

  int LabelCount() const { return static_cast<int>(labels.size()); }
  std::size_t Index(int frame, int label) const {
    assert(frame >= 0 && frame < frame_count && label >= 0 && label < LabelCount());
    return static_cast<std::size_t>(frame) * labels.size() + static_cast<std::size_t>(label);
  }
  const Eigen::Vector3d& At(int frame, int label) const { return positions[Index(frame, label)]; }
  bool IsMissing(int frame, int label) const { return missing[Index(frame, label)] != 0; }
  bool HasOrientations() const { return !orientations.empty(); }

  std::optional<int> LabelIndex(std::string_view name) const {
    for (int i = 0; i < LabelCount(); ++i) {
      if (labels[i] == name) return i;
    }
    return std::nullopt;
  }
  // Frames in which `label` is missing.
  int MissingFrameCount(int label) const {
    int count = 0;
    for (int f = 0; f < frame_count; ++f) count += IsMissing(f, label) ? 1 : 0;
    return count;
  }
  // Allocates frame_count x labels storage (positions zero, nothing missing).
  void Allocate(int frames) {
    frame_count = frames;
    const std::size_t n = static_cast<std::size_t>(frames) * labels.size();
    positions.assign(n, Eigen::Vector3d::Zero());
    missing.assign(n, 0);
  }
};

// Frames [first, last) of a recording (0-based, last exclusive), with every label.
MocapRecording SliceFrames(const MocapRecording& recording, int first, int last);

}  // namespace mannequin
