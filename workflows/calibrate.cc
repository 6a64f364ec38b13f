#include "workflows/calibrate.h"

#include <sstream>

#include "calib/option_fields.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/model/dh_model_file.h"
#include "kinematics/calibration_settings_fields.h"
#include "workflows/motion_calibration.h"
#include "workflows/motion_targets.h"
#include "workflows/shipped_data.h"

namespace mannequin {
namespace {

void CheckSources(const CalibrateRequest& request) {
  if (request.mannequin.empty() == request.targets.empty()) {
    throw Error(ErrorLocation{"", 0, "--mannequin/--targets"},
                "give exactly one of --mannequin DIR (a scan) or --targets FILE (joint centres)");
  }
  if (!request.mannequin.empty() && (!request.map.empty() || request.frames)) {
    throw Error(ErrorLocation{"", 0, request.map.empty() ? "--frames" : "--map"},
                "only with --targets (a scan is one frame)");
  }
}

// The scan's edge centroids (one frame).
CalibrationTargets LoadScanTargets(const std::string& mannequin) {
  const MannequinSegments segments = ReadMannequinDirectory(mannequin);
  try {
    return TargetsOfScan(
        FindScanJoints(std::vector<BodySegment>(segments.begin(), segments.end())));
  } catch (const Error& e) {
    throw Error(ErrorLocation{mannequin, 0, "mannequin"}, e.problem());
  }
}

// The template's calibration settings with the request's overrides.
DhCalibrationSettings SettingsOf(const DhModel& model, const CalibrateRequest& request) {
  if (!model.calibration) {
    throw Error(ErrorLocation{request.model, 0, "calibration"},
                "the template has no calibration: section (which d/a are free)");
  }
  DhCalibrationSettings settings = *model.calibration;
  request.settings.ApplyTo(CalibrationSettingFields(), settings);
  return settings;
}

// Defaults, then the request. Several mocap frames default to a Cauchy loss: a noisy frame
// then weighs less than the rest.
LinkLengthOptions SolveOptionsOf(const CalibrateRequest& request, int frames) {
  LinkLengthOptions solve;
  solve.loss.kind = frames > 1 ? RobustLoss::kCauchy : RobustLoss::kNone;
  request.options.ApplyTo(LinkLengthOptionFields(), solve);
  try {
    solve.Check();
  } catch (const Error& e) {
    throw Error(ErrorLocation{"", 0, "options"}, e.problem());
  }
  return solve;
}

}  // namespace

CalibrateResult RunCalibrate(const CalibrateRequest& request, const WorkflowLog& log) {
  CheckSources(request);
  const DhModel model = ReadDhModelFile(request.model);
  DhCalibrationSettings settings = SettingsOf(model, request);
  CalibrateResult out;
  if (!request.targets.empty()) {
    const MotionControlPoints motion =
        ReadMotionControlPoints(request.targets, request.map.empty() ? "" : ResolveMap(request.map),
                                request.frames.value_or(FrameRange::All()));
    out.options = SolveOptionsOf(request, motion.series.StepCount());
    out.fit =
        CalibrateOverMotion(model, settings, motion.series, motion.source_frames, motion.missing,
                            out.options, request.motion_frames, request.targets);
    if (static_cast<int>(out.fit.frames.size()) < motion.series.StepCount()) {
      log.Note("calibrated over " + std::to_string(out.fit.frames.size()) + " of " +
               std::to_string(motion.series.StepCount()) +
               " frames, evenly spread, postures started from ik (the report lists them)");
    }
  } else {
    const CalibrationTargets targets = LoadScanTargets(request.mannequin);
    // The Winter priors are ratios of the subject's stature: a scan measures its own, the
    // model file's `stature` is the template's subject (--stature overrides both).
    if (!request.settings.IsGiven("stature") && settings.stature && targets.stature) {
      std::ostringstream note;
      note << "the Winter ratio priors use the scan's stature " << *targets.stature
           << " m (the template's is " << *settings.stature << " m; --stature sets it)";
      log.Note(note.str());
      settings.stature = *targets.stature;
    }
    out.options = SolveOptionsOf(request, static_cast<int>(targets.frames.size()));
    out.fit = CalibrateFromNeutral(model, settings, targets, out.options);
  }

  const CalibrateReportInputs inputs{request.model, request.mannequin, request.out, request.targets,
                                     request.map};
  WriteDhModelFile(request.out, out.fit.calibrated);
  WriteStringAtomically(
      request.report,
      CalibrateReportJson(out.fit, inputs, out.options.correlation_threshold, request.gate));
  if (!request.markdown.empty()) {
    WriteStringAtomically(request.markdown, CalibrateReportMarkdown(out.fit, inputs));
  }
  out.gate = EvaluateCalibrateGate(out.fit, request.gate);
  return out;
}

std::vector<WorkflowOutput> CalibrateOutputs(const CalibrateRequest& request) {
  return NonEmptyOutputs(
      {{"model", request.out}, {"report", request.report}, {"markdown", request.markdown}});
}

}  // namespace mannequin
