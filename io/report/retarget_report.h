// Output of `mannequin retarget` (SPEC 6.8, 6.9): report.json with the ik residuals, the root
// scale, foot skating and floor penetration before and after planting, and the target
// alignment residual; every length in metres, angles in degrees, times in seconds.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "calib/alignment.h"
#include "calib/inverse_kinematics.h"
#include "calib/link_lengths.h"
#include "retarget/retarget_feet.h"
#include "retarget/retarget_root.h"

namespace mannequin {

struct RetargetReportInput {
  std::string mocap, map, mannequin, model;  // the inputs, as the user named them
  bool plant_feet = true;
  int frames = 0;
  double rate_hz = 0.0;
  const LinkLengthResult* source_calibration = nullptr;
  const LinkLengthResult* target_calibration = nullptr;
  const IkResult* ik = nullptr;
  const DhModel* source_model = nullptr;       // the model the ik solved (its DOF names, limits)
  std::string source_model_path, angles_path;  // where the model and the history went
  std::vector<std::string> neutral_dofs;  // DOFs the target holds neutral: unseen by the source
  RootScale root;
  const RetargetedFeet* feet = nullptr;
  const AlignmentResult* alignment = nullptr;
  std::vector<std::pair<std::string, double>> stage_seconds;
};

// {"units": {"length": "m", "angle": "deg", "time": "s", "rate": "Hz"}, "inputs": {...},
//  "frames", "rate_hz",
//  "calibration": {"source": {"rms", "max", "frames", "lengths": {name: m}},
//                  "target": {...}},
//  "ik": the ik report (io/report/ik_report.h: "rms", "max", "p99", "joints", "twist",
//         "dofs", "at_limits", "singular_frames", "per_frame", "solver", ...) plus
//         "dofs_set_neutral": [names],
//  "root_scale": {"source_hip_height", "target_hip_height", "scale"},
//  "feet": {"planted", "floor_z", "floor_from_capture", "target_ankle_floor_z": [r, l],
//           "stances": {"right": [[begin, end], ...], "left": [...]},
//           "source" | "before" | "after": {"skating", "skating_right", "skating_left",
//                                           "floor_penetration", "stances"},
//           "frames_resolved"},
//  "alignment": the align report (SPEC 7 keys: "joints", "rms", "max", "solver", ...),
//  "time_s": {stage: seconds, ..., "total"}}
std::string RetargetReportJson(const RetargetReportInput& input);

}  // namespace mannequin
