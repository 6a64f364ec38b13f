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
#include "batch/cli_flags.h"
#include "io/cli_values.h"

namespace mannequin::app {
namespace {

struct CalibrateCliOptions {
  std::string model, mannequin, targets, map, frames, out, report, markdown, loss;
  std::string max_rms, max_error;
  std::optional<double> stature, symmetry_weight;
  double loss_scale = 0.02;
  bool fixed_origin = false;
  bool neutral = false;
  int motion_frames = kMotionCalibrationFrames;
};

void PrintSummary(const LinkLengthResult& result, const CalibrateGate& gate,
                  const CalibrateGateResult& verdict) {
  std::cerr << "mannequin: calibrate: " << result.lengths.size() << " lengths, "
            << result.frames.size() << (result.frames.size() == 1 ? " frame" : " frames")
            << ", joint RMS " << result.rms * 1000.0 << " mm, max " << result.max * 1000.0
            << " mm, " << result.unobservable.size() << " unobservable parameters, "
            << result.solver.iterations << " iterations\n";
  if (!verdict.passed) {
    std::cerr << "mannequin: calibrate: quality gate failed:";
    if (verdict.rms_failed) std::cerr << " rms " << result.rms << " m > " << *gate.max_rms;
    for (const std::string& joint : verdict.failed) std::cerr << "; " << joint;
    std::cerr << "\n";
  }
}

}  // namespace

void AddCalibrateCommand(CLI::App& root, int& exit_code) {
  const auto [cmd, cli] = AddCommand<CalibrateCliOptions>(
      root, cli::kCalibrateCommand,
      "DH link lengths and posture from a scan's edge centroids or mocap joint centres "
      "(SPEC 6.4): calibrated model YAML and a report with residuals, posture, standard "
      "deviations and what is unobservable; exit 1 when a gate is exceeded");
  AddRequiredFile(cmd, cli::kModel, cli->model, "DH template (YAML with a calibration: section)");
  cmd->add_option(cli::kMannequin, cli->mannequin, "Mannequin directory (<segment>.seg files)")
      ->check(ExistingDirectoryCheck());
  cmd->add_option(cli::kTargets, cli->targets,
                  "Joint centres instead of a scan: animation data file, or mocap with --map")
      ->check(ExistingFileCheck());
  cmd->add_option(cli::kMap, cli->map,
                  std::string(kMapHelp) + "; --targets is then a BVH, TRC or C3D file");
  cmd->add_option("--frames", cli->frames,
                  "Frames A:B of --targets (from 0, B exclusive; default all): lengths shared, "
                  "a posture per frame");
  cmd->add_option("--motion-frames", cli->motion_frames,
                  "A longer range is calibrated over this many evenly spread frames holding all "
                  "14 joints, postures started from ik's")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option(cli::kOut, cli->out, "Calibrated model YAML to write")->required();
  cmd->add_option(cli::kReport, cli->report, "Report JSON to write")->required();
  cmd->add_option("--markdown", cli->markdown, "Also write a Markdown summary");
  cmd->add_option(cli::kMaxRms, cli->max_rms, "Gate: largest joint RMS (e.g. 10mm)");
  cmd->add_option(cli::kMaxError, cli->max_error, "Gate: largest error of any joint (e.g. 20mm)");
  cmd->add_option(cli::kStature, cli->stature,
                  "Stature H (m): enables the Winter ratio priors (overrides the model file)");
  cmd->add_option("--symmetry-weight", cli->symmetry_weight,
                  "Weight (1/m) of the left/right ties (overrides the model file)");
  cmd->add_option("--loss", cli->loss,
                  "Robust loss on joint residuals: none, huber, cauchy (default: none for one "
                  "frame, cauchy for several)");
  cmd->add_option("--loss-scale", cli->loss_scale, "Robust loss scale (m)")->capture_default_str();
  cmd->add_flag("--fixed-origin", cli->fixed_origin,
                "The scan stands on z = 0 at the model base: fit no global translation, so the "
                "global chain's height is observable");
  cmd->add_flag("--neutral", cli->neutral,
                "Take every frame as the neutral posture (q = 0) instead of fitting it");
  OnRun(cmd, cli, exit_code, [](CalibrateCliOptions& o) {
    CalibrateRequest request;
    request.model = o.model;
    request.mannequin = o.mannequin;
    request.targets = o.targets;
    request.map = o.map;
    request.out = o.out;
    request.report = o.report;
    request.markdown = o.markdown;
    if (!o.frames.empty()) request.frames = ParseFrameRange(o.frames);
    if (!o.max_rms.empty()) request.gate.max_rms = ParseResidualGate(o.max_rms, "--max-rms");
    if (!o.max_error.empty()) {
      request.gate.max_error = ParseResidualGate(o.max_error, "--max-error");
    }
    request.stature = o.stature;
    request.symmetry_weight = o.symmetry_weight;
    if (!o.loss.empty()) request.loss = LossFlag(o.loss, RobustLoss::kNone);
    request.loss_scale = o.loss_scale;
    request.fixed_origin = o.fixed_origin;
    request.neutral = o.neutral;
    request.motion_frames = o.motion_frames;
    const CalibrateResult result = RunCalibrate(request, StderrLog());
    PrintSummary(result.fit, request.gate, result.gate);
    return result.gate.passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
