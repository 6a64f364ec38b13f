// Output of `mannequin calibrate`: the report JSON (SPEC 7 style keys) and a Markdown summary.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/link_lengths.h"
#include "core/quality_gate.h"

namespace mannequin {

// What the report says about where its inputs came from.
struct CalibrateReportInputs {
  std::string model;      // template path
  std::string mannequin;  // mannequin directory ("" with targets)
  std::string out;        // calibrated model path
  std::string targets;    // mocap or animation data file ("" for a scan)
  std::string map;        // joint map ("" without)
};

// The quality gate (core/quality_gate.h; --max-rms over the fit, --max-error of any gated
// joint in any frame): failed holds the joint's source frame only when the fit has several.
QualityGateResult EvaluateCalibrateGate(const LinkLengthResult& result, const QualityGate& gate);
// "frame 3 right_wrist 0.031 m" ("right_wrist 0.031 m" without a frame): the report's
// gate.failed and the command's message.
std::string CalibrateGateFailureText(const GateFailure& failure);

// {"units": "m", "angle_units": "deg", "joints" (frame 0): [{"name", "centroid", "target",
// "fitted", "residual", "error",
//   "offset_joint", "weight"}], "rms", "max",
//  "lengths": [{"name", "dof", "parameter", "template", "fitted", "closed_form",
//   "closed_form_difference", "std_dev" (null when unobservable), "observable"}],
//  "correlated": [{"first", "second", "correlation"}], "correlation_threshold",
//  "unobservable": [names], "offsets": {"neck": [x, y, z], ...},
//  "global": {"rotation_deg": [..], "translation": [..]} (frame 0),
//  "posture": {"<dof>": degrees, ...} (frame 0), "posture_from_prior": [dof names],
//  "frames": [{"frame", "rms", "max", "global", "posture", "joints"}],
//  "gate": {"max_rms", "max_error", "passed", "failed": [..]},
//  "priors": [{"kind", "what", "weight", "residual"}],
//  "solver": {"iterations", "initial_cost", "final_cost", "termination", "message", "time_s",
//   "residuals", "parameters"}}
std::string CalibrateReportJson(const LinkLengthResult& result, const CalibrateReportInputs& inputs,
                                double correlation_threshold, const QualityGate& gate = {});
std::string CalibrateReportMarkdown(const LinkLengthResult& result,
                                    const CalibrateReportInputs& inputs);

}  // namespace mannequin
