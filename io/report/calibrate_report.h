// Output of `mannequin calibrate`: the report JSON (SPEC 7 style keys) and a Markdown summary.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/link_lengths.h"

namespace mannequin {

// What the report says about where its inputs came from.
struct CalibrateReportInputs {
  std::string model;      // template path
  std::string mannequin;  // mannequin directory ("" with targets)
  std::string out;        // calibrated model path
  std::string targets;    // mocap or animation data file ("" for a scan)
  std::string map;        // joint map ("" without)
};

// The quality gate (--max-rms, --max-error; metres) and its outcome.
struct CalibrateGate {
  std::optional<double> max_rms, max_error;
};
struct CalibrateGateResult {
  bool passed = true;
  bool rms_failed = false;
  std::vector<std::string> failed;  // "frame 3 right_wrist 0.031 m" (frame only with several)
};
CalibrateGateResult EvaluateCalibrateGate(const LinkLengthResult& result,
                                          const CalibrateGate& gate);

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
                                double correlation_threshold, const CalibrateGate& gate = {});
std::string CalibrateReportMarkdown(const LinkLengthResult& result,
                                    const CalibrateReportInputs& inputs);

}  // namespace mannequin
