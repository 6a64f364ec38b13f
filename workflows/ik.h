// `mannequin ik` (SPEC 6.8, 7): a motion's control points (mocap through a joint map, or an
// animation data file) as a joint-angle history of a subject's DH model
// (calib/inverse_kinematics.h), with a report and a quality gate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/inverse_kinematics.h"
#include "core/frame_range.h"
#include "io/report/ik_report.h"
#include "workflows/workflow.h"

namespace mannequin {

struct IkRequest {
  std::string model;    // the subject's DH model (calibrated to the motion's subject)
  std::string targets;  // animation data file, or mocap (BVH, TRC, C3D) with `map`
  std::string map;      // joint map: a path or a shipped map's name; "" for a data file
  std::optional<FrameRange> frames;  // frames of `targets` (default all)
  std::string out;                   // joint-angle history to write (`# dofs:`, `# rate:`)
  std::string report;                // report JSON to write ("" none)
  QualityGate gate;                  // --max-rms, --max-error (m)
  IkOptions options;                 // solver settings (its progress is set here on a terminal)
  bool progress = true;              // a progress bar on a terminal
};

struct IkWorkflowResult {
  IkResult ik;
  QualityGateResult gate;
  double rate_hz = 0.0;  // the history's rate (the motion's; 0 when unknown)
  double p99 = 0.0;      // 99th percentile of the joint errors (m)
};

// Reads the model and the targets, solves, writes the history and the report. Throws Error
// (exit 2) naming the file and field on bad input (no frame with all 14 joints, limits that
// exclude the neutral posture) before anything is written; a failed gate is
// `gate.passed == false` (exit 1).
IkWorkflowResult RunIk(const IkRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> IkOutputs(const IkRequest& request);

}  // namespace mannequin
