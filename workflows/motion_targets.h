// The control points of a motion over a frame range, from whatever file the user names:
// mocap (BVH, TRC, C3D) through a joint map, or an animation data file (SPEC 4.3). Shared by
// the commands that fit to many frames (calibrate --targets, ik).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "body/control_points.h"
#include "calib/link_lengths.h"
#include "core/frame_range.h"

namespace mannequin {

struct MotionControlPoints {
  ControlPointSeries series;          // the range's frames, the file's control points
  std::vector<int> source_frames;     // the file's frame number of each series step
  std::vector<std::uint8_t> missing;  // series layout, 1 = missing in that frame; empty: none
};

// `frames` of `targets`: through the joint map `map_path` when it is not empty (a joint whose
// labels are missing in a frame is marked missing there), else an animation data file.
MotionControlPoints ReadMotionControlPoints(const std::string& targets, const std::string& map_path,
                                            const FrameRange& frames);

// The joint centres of `frames` of `targets` as calibration targets; errors name the file.
CalibrationTargets ReadCalibrationTargets(const std::string& targets, const std::string& map_path,
                                          const FrameRange& frames);

}  // namespace mannequin
