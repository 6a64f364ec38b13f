// mannequin calibrate --model TEMPLATE.yaml (--mannequin DIR | --targets FILE [--map MAP]
// [--frames A:B]) --out MODEL.yaml --report R.json [--max-rms M] [--max-error M]: DH link
// lengths and the posture of every frame from a scan's edge centroids or from mocap joint
// centres (SPEC 6.4, calib/link_lengths.h); exit 1 when a gate is exceeded.
#include "workflows/calibrate.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "calib/option_fields.h"
#include "core/quality_gate.h"
#include "io/cli_values.h"
#include "kinematics/calibration_settings_fields.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {
namespace {

// The request the flags fill; --frames is parsed after (a range of the targets).
struct CalibrateCli {
  CalibrateRequest request;
  FrameSelection frames;
};

// The solve's flags, from the registrations: over the model file's settings and the solve's
// defaults.
void AddSolveFlags(CLI::App* cmd, CalibrateRequest& r) {
  AddOverrideFlag(cmd, CalibrationSettingFields(), "stature", r.settings,
                  {.more = "; overrides the model file"});
  AddOverrideFlag(cmd, CalibrationSettingFields(), "symmetry_weight", r.settings,
                  {.more = "; overrides the model file"});
  AddOverrideFlag(cmd, LinkLengthOptionFields(), "loss", r.options,
                  {.more = " (default: none for one frame, cauchy for several)"});
  AddOverrideFlag(cmd, LinkLengthOptionFields(), "loss_scale", r.options, ShowingDefault());
  AddOverrideFlag(cmd, LinkLengthOptionFields(), "fixed_origin", r.options);
  AddOverrideFlag(cmd, LinkLengthOptionFields(), "neutral", r.options);
}

void PrintSummary(const LinkLengthResult& result, const QualityGate& gate,
                  const QualityGateResult& verdict) {
  std::cerr << "mannequin: calibrate: " << result.lengths.size() << " lengths, "
            << result.frames.size() << (result.frames.size() == 1 ? " frame" : " frames")
            << ", joint RMS " << result.rms * 1000.0 << " mm, max " << result.max * 1000.0
            << " mm, " << result.unobservable.size() << " unobservable parameters, "
            << result.solver.iterations << " iterations\n";
  if (!verdict.passed) {
    std::cerr << "mannequin: calibrate: quality gate failed:";
    if (verdict.rms_failed) std::cerr << " rms " << result.rms << " m > " << *gate.max_rms;
    for (const GateFailure& joint : verdict.failed) {
      std::cerr << "; " << CalibrateGateFailureText(joint);
    }
    std::cerr << "\n";
  }
}

}  // namespace

void AddCalibrateCommand(CLI::App& root, const std::string& name, int& exit_code) {
  const auto [cmd, cli] = AddCommand<CalibrateCli>(
      root, name,
      "DH link lengths and posture from a scan's edge centroids or mocap joint centres "
      "(SPEC 6.4): calibrated model YAML and a report with residuals, posture, standard "
      "deviations and what is unobservable; exit 1 when a gate is exceeded");
  CalibrateRequest& r = cli->request;
  AddRequiredFile(cmd, cli::kModel, r.model, "DH template (YAML with a calibration: section)");
  cmd->add_option(cli::kMannequin, r.mannequin, "Mannequin directory (<segment>.seg files)")
      ->check(ExistingDirectoryCheck());
  cmd->add_option(cli::kTargets, r.targets,
                  "Joint centres instead of a scan: animation data file, or mocap with --map")
      ->check(ExistingFileCheck());
  cmd->add_option(cli::kMap, r.map,
                  std::string(kMapHelp) + "; --targets is then a BVH, TRC or C3D file");
  AddOptionFlag(cmd, FrameSelectionFields(), "frames", cli->frames,
                {" of --targets (default all): lengths shared, a posture per frame"});
  AddOptionFlag(cmd, CalibrateRunFields(), "motion_frames", r, ShowingDefault());
  cmd->add_option(cli::kOut, r.out, "Calibrated model YAML to write")->required();
  cmd->add_option(cli::kReport, r.report, "Report JSON to write")->required();
  cmd->add_option("--markdown", r.markdown, "Also write a Markdown summary");
  AddOptionFlag(cmd, QualityGateFields(), "max_rms", r.gate, {.more = " (e.g. 10mm)"});
  AddOptionFlag(cmd, QualityGateFields(), "max_error", r.gate, {.more = " (e.g. 20mm)"});
  AddSolveFlags(cmd, r);
  OnRun(cmd, cli, exit_code, [](CalibrateCli& o) {
    CalibrateRequest request = o.request;
    if (o.frames.Given()) request.frames = o.frames.Range();
    const CalibrateResult result = RunCalibrate(request, StderrLog());
    PrintSummary(result.fit, request.gate, result.gate);
    return result.gate.passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
