// The joint targets `align` fits to (SPEC 6.5), read from one frame of a motion: mocap through
// a joint map (metres, scan axes; another person than the scan, on the capture's floor), or a
// line of an animation data file (SPEC 4.3).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/alignment.h"
#include "core/frame_range.h"

namespace mannequin {

struct AlignTargets {
  JointTargets joints{};
  int frame = 0;                                 // the frame read (from 0)
  bool mocap = false;                            // another person than the scan
  MotionSource source = MotionSource::kUnknown;  // what the target file says produced it
  std::optional<double> floor_height;            // the capture's floor (scan axes, m); mocap only
  // What finding the trial's vertical and heading noticed (mocap only), each as found.
  std::vector<std::string> orientation_warnings;
};

// `frame` of `targets`: a BVH, TRC or C3D file through the joint map `map_path` when it is not
// empty (a control point missing in that frame is an Error naming it), else an animation data
// file. The mocap reader's warnings are appended to `reader_warnings` as soon as the file is
// read, so that they are there even when the targets then fail.
AlignTargets ReadAlignTargets(const std::string& targets, const std::string& map_path,
                              const FrameRange& frame, std::vector<std::string>& reader_warnings);

}  // namespace mannequin
