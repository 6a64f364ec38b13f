// Output of `mannequin ik` (SPEC 6.8, 7): the report JSON and the quality gate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/inverse_kinematics.h"
#include "core/quality_gate.h"
#include "kinematics/dh_model.h"

namespace mannequin {

// What the report says about where its inputs came from.
struct IkReportInputs {
  std::string model;     // subject model path
  std::string targets;   // mocap or animation data file
  std::string map;       // joint map ("" without)
  std::string out;       // history written
  double rate_hz = 0.0;  // the history's rate (0: unknown)
};

// The quality gate (core/quality_gate.h; --max-rms over all frames and joints, --max-error of
// any joint in any frame): failed holds each joint over it once, at its worst frame.
QualityGateResult EvaluateIkGate(const IkResult& result, const QualityGate& gate);
// "right_wrist 0.0310 m at frame 12": the report's gate.failed and the command's message.
std::string IkGateFailureText(const GateFailure& failure);

// The 99th percentile (m) of every present joint's error over every frame.
double JointErrorPercentile(const IkResult& result, double fraction);

// {"units": "m", "angle_units": "deg", "model", "targets", "map", "out", "rate_hz",
//  "frames": N, "first_frame", "last_frame",
//  "rms", "max", "p99" (joint errors, m), "twist_rms_deg",
//  "joints": [{"name", "rms", "max", "max_frame", "frames"}],
//  "twist": [{"group", "offset_deg", "rms_deg", "max_deg", "frames"}], "twist_offset_fitted",
//  "dofs": [{"name", "type", "unit" ("rad"|"m"), "max_step" (unit), "max_step_deg" (revolute),
//    "max_step_frame", "frames_at_limit", "frames_held_by_prior", "moves_nothing",
//    "min", "max" (limits, when the model has them)}],
//  "at_limits": [DOF names at a limit in some frame], "moves_nothing": [DOF names],
//  "held_by_prior_throughout": [DOF names the targets pin in fewer than half the frames: the
//    model's redundancy for this motion, decided by the prior],
//  "singular_frames": [{"frame", "dofs": [names the prior held in that frame]}]: the frames
//    that lose more directions than the motion's median frame (a singular pose: a limb
//    straight, a point missing); DOFs that move nothing or are held throughout left out,
//  "per_frame": [{"frame", "rms", "max", "twist_deg": {group: deg}, "iterations",
//    "termination"}],
//  "gate": {"max_rms", "max_error", "passed", "failed": [..]},
//  "solver": {"iterations", "initial_cost", "final_cost", "termination", "message", "time_s",
//    "frames_per_s", "frames_not_converged", "residuals", "parameters"}}
std::string IkReportJson(const IkResult& result, const DhModel& model, const IkReportInputs& inputs,
                         const QualityGate& gate = {});

}  // namespace mannequin
