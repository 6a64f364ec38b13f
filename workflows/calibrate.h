// `mannequin calibrate`: DH link lengths and the posture of every frame (SPEC 6.4,
// calib/link_lengths.h) from a scan's edge centroids (a mannequin directory) or from joint
// centres over frames of a motion; the calibrated model, a report and a quality gate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "calib/link_lengths.h"
#include "calib/loss_and_priors.h"
#include "core/frame_range.h"
#include "core/option_registry.h"
#include "io/report/calibrate_report.h"
#include "kinematics/dh_model.h"
#include "workflows/motion_calibration.h"
#include "workflows/workflow.h"

namespace mannequin {

struct CalibrateRequest {
  std::string model;      // DH template (YAML with a calibration: section)
  std::string mannequin;  // a scan: mannequin directory; exactly one of this and `targets`
  std::string targets;    // joint centres: animation data file, or mocap with `map`
  std::string map;        // joint map: a path or a shipped map's name; "" for a data file
  std::optional<FrameRange> frames;  // frames of `targets` (default all); not with a scan
  std::string out;                   // calibrated model YAML to write
  std::string report;                // report JSON to write
  std::string markdown;              // Markdown summary to write ("" none)
  QualityGate gate;                  // --max-rms, --max-error
  // Over the model file's calibration: section (kinematics/calibration_settings_fields.h):
  // stature (m, Winter priors), symmetry_weight (1/m).
  OptionOverrides<DhCalibrationSettings> settings;
  // Over the solve's defaults (calib/option_fields.h): loss (unset: none for one frame,
  // Cauchy for several), loss_scale (m), fixed_origin (fit no global translation: the scan
  // stands on z = 0), neutral (every frame neutral, q = 0, instead of fitted).
  OptionOverrides<LinkLengthOptions> options;
  // A motion of more frames is calibrated over this many evenly spread complete frames,
  // postures started from ik's (workflows/motion_calibration.h).
  int motion_frames = kMotionCalibrationFrames;
};

struct CalibrateResult {
  LinkLengthResult fit;
  LinkLengthOptions options;  // what the solve used
  QualityGateResult gate;
};

// Reads the template and the targets, solves, writes the model and the report(s). Throws
// Error (exit 2) on bad input; a failed gate is `gate.passed == false` (exit 1).
CalibrateResult RunCalibrate(const CalibrateRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> CalibrateOutputs(const CalibrateRequest& request);

}  // namespace mannequin
