// Output of `mannequin calibrate`: the report JSON (SPEC 7 style keys) and a Markdown summary.
#pragma once

#include <string>

#include "calib/link_lengths.h"

namespace mannequin {

// What the report says about where its inputs came from.
struct CalibrateReportInputs {
  std::string model;      // template path
  std::string mannequin;  // mannequin directory
  std::string out;        // calibrated model path
};

// {"units": "m", "joints": [{"name", "centroid", "target", "fitted", "residual", "error",
//   "offset_joint", "weight"}], "rms", "max",
//  "lengths": [{"name", "dof", "parameter", "template", "fitted", "closed_form",
//   "closed_form_difference", "std_dev" (null when unobservable), "observable"}],
//  "correlated": [{"first", "second", "correlation"}], "correlation_threshold",
//  "unobservable": [names], "offsets": {"neck": [x, y, z], ...},
//  "global": {"rotation_deg": [..], "translation": [..]},
//  "priors": [{"kind", "what", "weight", "residual"}],
//  "solver": {"iterations", "initial_cost", "final_cost", "termination", "message", "time_s",
//   "residuals", "parameters"}}
std::string CalibrateReportJson(const LinkLengthResult& result, const CalibrateReportInputs& inputs,
                                double correlation_threshold);
std::string CalibrateReportMarkdown(const LinkLengthResult& result,
                                    const CalibrateReportInputs& inputs);

}  // namespace mannequin
