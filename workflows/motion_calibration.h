// Calibration of a motion's subject over a whole motion (calibrate --targets, retarget):
// lengths shared over an evenly spread subset of the frames, postures started from ik's.
//
// A posture fit started at the neutral posture lets a limb fall into another IK branch in a
// frame far from neutral (an elbow bent backwards, a hip turned half round), so the postures
// jump and the solve does not converge. Hence three steps:
//   1. a short calibration on the first kShortCalibrationFrames complete frames (a walk's
//      first frames are close to standing, the neutral start finds them; not bounded by the
//      joint limits, see CalibrateFromNeutral);
//   2. ik (calib/inverse_kinematics.h) over every frame of the range with that model, each
//      frame started from the last: continuous postures;
//   3. the calibration over at most max_frames complete frames evenly spread over the range
//      (all 14 joints present), each frame's posture started from ik's.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "body/control_points.h"
#include "calib/link_lengths.h"

namespace mannequin {

// Frames of the short calibration that gives ik its model (step 1).
inline constexpr int kShortCalibrationFrames = 5;

// Default for max_frames: enough frames to share the lengths over a gait cycle's postures,
// few enough for 1,000-frame motions in a few seconds. The bounded solve's time grows with the
// frames (CMU 131_01, limits on: 40 frames 7.2 s, 60 frames 11.1 s on one core) while every
// length of the 40-frame fit lies within 1 mm of the 60-frame one (CMU; Plug-in Gait and
// OpenSim walks converge alike, RMS within 0.13 mm).
inline constexpr int kMotionCalibrationFrames = 40;

// `count` step indices of the series holding all 14 joint centres, evenly spread (the first
// and the last complete step included; all complete steps when fewer). Throws Error naming
// `file` when no step holds all 14.
std::vector<int> EvenlySpreadCompleteSteps(const ControlPointSeries& series,
                                           const std::vector<std::uint8_t>& missing, int count,
                                           const std::string& file);

// Steps 1-3 above over the steps of `series` (labelled source_frames, `missing` as in
// TargetsOfSeries). `options` are the final solve's (start_postures is set here). One
// complete step or fewer than kShortCalibrationFrames + 1: the plain calibration of all steps.
// Errors name `file`.
LinkLengthResult CalibrateOverMotion(const DhModel& model, const DhCalibrationSettings& settings,
                                     const ControlPointSeries& series,
                                     const std::vector<int>& source_frames,
                                     const std::vector<std::uint8_t>& missing,
                                     LinkLengthOptions options, int max_frames,
                                     const std::string& file);

// CalibrateLinkLengths with the posture fit not bounded by the model's joint limits, which
// the calibrated model keeps: for a fit started from the T-pose (a scan's posture, the short
// calibration of step 1), whose straight limbs would stop at a bound on the wrong side of a
// knee or an elbow (MakeHuman's scan 15 mm RMS with them, the Plug-in Gait walk 62 mm).
LinkLengthResult CalibrateFromNeutral(const DhModel& model, const DhCalibrationSettings& settings,
                                      const CalibrationTargets& targets,
                                      const LinkLengthOptions& options = {});

}  // namespace mannequin
