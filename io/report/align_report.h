// Output of `mannequin align`: the report JSON (SPEC 7 keys plus initial residuals, fitted
// rotations in degrees per group and offsets), a JUnit XML with one testcase per joint for CI,
// and a Markdown table. Also the quality gate (--max-rms, --max-error) they all show.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/alignment.h"
#include "core/quality_gate.h"

namespace mannequin {

// Joints with weight 0 take no part in the fit and are never gated.
// failed: each gated joint over max_error, by name, in kJoints order (no frame: one is fitted).
QualityGateResult EvaluateAlignGate(const AlignmentResult& result, const QualityGate& gate);

struct AlignReportInput {
  const AlignmentResult* result = nullptr;
  AlignOptions options;  // what the solve used (loss, weights, scale_segments)
  QualityGate gate;
  std::string mannequin;  // paths as the user gave them
  std::string targets;
  std::vector<std::string> warnings;      // the targets reader's, once each (reported as given)
  int frame = 0;                          // the frame fitted (from 0)
  std::string target_kind = "data";       // "mocap" (through a joint map) or "data" (a data file)
  std::string target_source = "unknown";  // "mocap", "dh" or "unknown" (a data file's sidecar)
};

// {"units": "m", "angle_units": "deg", "mannequin", "targets", "joints": [{"name", "target",
//  "fitted", "residual", "error", "centroid", "centroid_error", "offset_joint", "weight",
//  "initial_error"}], "rms", "max", "rms_non_offset", "max_non_offset", "initial": {"rms",
//  "max", "rms_non_offset", "max_non_offset"}, "offsets": {"neck": [f, l, v], ...},
//  "offsets_frame", "groups": [{"name", "rotation_deg", "angle_deg", "twist_deg", "scale",
//  "scales": {"length"|"width"|...: s}, "scales_fitted": [axis names]}], "frame",
//  "target_kind", "target_source", "floor": {"used", "height", "foot_height_scale", "sole_height":
//  {"right_foot", "left_foot"}, "lowest_sole_z": {...}}, "solver": {"iterations", "initial_cost",
//  "final_cost", "termination", "time_s", "message", "loss", "loss_scale", "scale_segments"},
//  "gate": {"max_rms", "max_error", "passed", "failed_joints"}, "warnings": [...]}
std::string AlignReportJson(const AlignReportInput& input);
// <testsuites><testsuite name="mannequin align"> one <testcase> per joint (failed when its
// error exceeds max_error, skipped when its weight is 0) and one for the RMS when max_rms
// is set.
std::string AlignJunitXml(const AlignReportInput& input);
std::string AlignMarkdown(const AlignReportInput& input);

// What `align` prints when done: "align: rms ... mm, max ..." then the scale factors of every
// group and the feet against the floor, one line each.
std::string AlignSummaryText(const AlignmentResult& result);
// "mannequin: align: quality gate failed: ..." naming the RMS and every joint over the gate.
std::string AlignGateFailureText(const AlignmentResult& result, const QualityGate& limits,
                                 const QualityGateResult& gate);

}  // namespace mannequin
