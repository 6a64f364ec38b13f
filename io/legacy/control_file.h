// Legacy animation control file (SPEC 4.2): counts, stride, the rigid transform applied to
// every segment before animating, and (this project's extension) the segment-file list.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/rigid_transform.h"

namespace mannequin {

struct AnimationControl {
  int segment_count = 0;        // segment files animated (including patches)
  int control_point_count = 0;  // control points per time step of the data file
  int time_steps = 0;           // time steps of the data file
  int stride = 1;               // use every stride-th time step
  // Applied to every segment before animating: p_in_world = linear * p + translation (the
  // file's matrix is taken as written, so it may scale).
  ScaledTransform<double> world_from_segment;
  // Segment-file paths as written in the file (relative to the control file's folder, unless
  // absolute): empty when the file leaves them implicit, else exactly segment_count entries.
  std::vector<std::string> segment_files;

  // The time steps (0-based) the stride selects: 0, stride, 2 stride, ... < time_steps.
  std::vector<int> UsedSteps() const;
};

// Reads a control file. Throws Error{file, line, field} for wrong counts, non-numbers,
// NaN/Inf, a stride outside 1..time_steps, a segment list of the wrong length or with a path
// listed twice.
AnimationControl ReadControlFile(const std::string& path);
AnimationControl ParseControlFile(const std::string& name, std::string text);

// The segment files of `control` read from `control_path`, resolved against its folder.
std::vector<std::string> ResolveSegmentFiles(const std::string& control_path,
                                             const AnimationControl& control);

// Counts in the legacy columns (5, 5, 6, 4), matrix and translation as shortest round-trip
// decimals, then the segment list (if any), one path per line.
std::string FormatControlFile(const AnimationControl& control);
void WriteControlFile(const std::string& path, const AnimationControl& control);

}  // namespace mannequin
