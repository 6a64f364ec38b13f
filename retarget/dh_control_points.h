// Control points of a DH model for every step of a joint-angle history (SPEC 6.3): the
// model's forward kinematics per step, control points converted to scan axes (or kept in
// model axes), as a ControlPointSeries ready for an animation data file (SPEC 4.3).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "body/control_points.h"
#include "core/frame_range.h"
#include "kinematics/dh_model.h"
#include "kinematics/joint_angle_history.h"

namespace mannequin {

enum class DhPointSelection {
  kAll,      // the 24 control points of SPEC 3 in order; a missing one is an error
  kDefined,  // the SPEC 3 control points the model defines, in SPEC 3 order
};

struct DhControlPointOptions {
  bool scan_axes = true;                             // false keeps the model's axes
  DhPointSelection points = DhPointSelection::kAll;  // which control points, in which order
  FrameRange frames;                                 // history steps used (SPEC 7.1, from 0)
  int stride = 1;                                    // use every stride-th step of the range
  // Called now and then with (steps done, steps to do), e.g. for a progress bar; may be empty.
  std::function<void(int, int)> progress;

  void Check() const;  // throws Error on a non-positive stride
};

struct DhControlPointResult {
  std::vector<std::string> names;  // control point names, in series order
  std::vector<int> steps;          // history step (from 0) of each series step
  ControlPointSeries series;
};

// The series' rate is the history's divided by the stride. Throws Error when the history does
// not fit the model (DOF count), the step range lies
// outside the history, or (kAll) the model lacks one of the 24 control points (the error
// names the model file's control_points line).
DhControlPointResult DhControlPoints(const DhModel& model, const JointAngleHistory& history,
                                     const DhControlPointOptions& options = {});

}  // namespace mannequin
