// mannequin calibrate --model TEMPLATE.yaml (--mannequin DIR | --targets FILE [--map MAP]
// [--frames A:B]) --out MODEL.yaml --report R.json [--max-rms M] [--max-error M]: DH link
// lengths and the posture of every frame from a scan's edge centroids or from mocap joint
// centres (SPEC 6.4, calib/link_lengths.h); exit 1 when a gate is exceeded.
#include <iostream>
#include <map>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "calib/link_lengths.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/cli_values.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/mocap_file.h"
#include "io/model/dh_model_file.h"
#include "io/report/calibrate_report.h"

namespace mannequin::app {
namespace {

struct CalibrateCliOptions {
  std::string model, mannequin, targets, map, frames, out, report, markdown, loss;
  std::string max_rms, max_error;
  std::optional<double> stature, symmetry_weight;
  double loss_scale = 0.02;
  bool fixed_origin = false;
  bool neutral = false;
};

// The scan's edge centroids (one frame).
CalibrationTargets LoadScanTargets(const CalibrateCliOptions& cli) {
  const MannequinSegments segments = ReadMannequinDirectory(cli.mannequin);
  try {
    return TargetsOfScan(
        FindScanJoints(std::vector<BodySegment>(segments.begin(), segments.end())));
  } catch (const Error& e) {
    throw Error(ErrorLocation{cli.mannequin, 0, "mannequin"}, e.problem());
  }
}

// Joint centres of the --frames range: mocap through the joint map (a joint whose labels are
// missing in a frame is left out of that frame), or an animation data file.
CalibrationTargets LoadJointTargets(const CalibrateCliOptions& cli) {
  const FrameRange range = cli.frames.empty() ? FrameRange::All() : ParseFrameRange(cli.frames);
  ControlPointSeries series;
  std::vector<int> numbers;
  std::vector<std::uint8_t> missing;
  if (!cli.map.empty()) {
    const MocapRecording recording = ReadMocapFile(cli.targets);
    const MocapJointMap map = JointMapFor(ResolveMap(cli.map), recording, {});
    const FrameRange::Resolved frames = range.Resolve(recording.frame_count);
    for (int f = frames.begin; f < frames.end; ++f) numbers.push_back(f);
    MocapControlPoints points = ComputeMocapControlPoints(recording, map, numbers);
    series = std::move(points.series);
    numbers = points.source_frames;
    missing = std::move(points.missing);
  } else {
    const ControlPointSeries all = ReadDataFile(cli.targets);
    const FrameRange::Resolved frames = range.Resolve(all.StepCount());
    series.point_count = all.point_count;
    for (int f = frames.begin; f < frames.end; ++f) {
      numbers.push_back(f);
      for (int n = 1; n <= all.point_count; ++n) series.points.push_back(all.At(f, n));
    }
  }
  try {
    return TargetsOfSeries(series, numbers, missing);
  } catch (const Error& e) {
    throw Error(ErrorLocation{cli.targets, 0, e.where().field}, e.problem());
  }
}

// Defaults, then the flags. Several mocap frames default to a Cauchy loss: a noisy frame
// then weighs less than the rest.
LinkLengthOptions LoadCalibrateOptions(const CalibrateCliOptions& cli, int frames) {
  LinkLengthOptions solve;
  solve.loss.kind = LossFlag(cli.loss, frames > 1 ? RobustLoss::kCauchy : RobustLoss::kNone);
  solve.loss.scale = cli.loss_scale;
  solve.fit_translation = !cli.fixed_origin;
  solve.fit_posture = !cli.neutral;
  try {
    solve.Check();
  } catch (const Error& e) {
    throw Error(ErrorLocation{"", 0, "options"}, e.problem());
  }
  return solve;
}

void CheckSources(const CalibrateCliOptions& cli) {
  if (cli.mannequin.empty() == cli.targets.empty()) {
    throw Error(ErrorLocation{"", 0, "--mannequin/--targets"},
                "give exactly one of --mannequin DIR (a scan) or --targets FILE (joint centres)");
  }
  if (!cli.mannequin.empty() && (!cli.map.empty() || !cli.frames.empty())) {
    throw Error(ErrorLocation{"", 0, cli.map.empty() ? "--frames" : "--map"},
                "only with --targets (a scan is one frame)");
  }
}

void PrintSummary(const LinkLengthResult& result, const CalibrateGate& gate) {
  std::cerr << "mannequin: calibrate: " << result.lengths.size() << " lengths, "
            << result.frames.size() << (result.frames.size() == 1 ? " frame" : " frames")
            << ", joint RMS " << result.rms * 1000.0 << " mm, max " << result.max * 1000.0
            << " mm, " << result.unobservable.size() << " unobservable parameters, "
            << result.solver.iterations << " iterations\n";
  const CalibrateGateResult verdict = EvaluateCalibrateGate(result, gate);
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
    CheckSources(o);
    CalibrateGate gate;
    if (!o.max_rms.empty()) gate.max_rms = ParseResidualGate(o.max_rms, "--max-rms");
    if (!o.max_error.empty()) gate.max_error = ParseResidualGate(o.max_error, "--max-error");
    const DhModel model = ReadDhModelFile(o.model);
    if (!model.calibration) {
      throw Error(ErrorLocation{o.model, 0, "calibration"},
                  "the template has no calibration: section (which d/a are free)");
    }
    DhCalibrationSettings settings = *model.calibration;
    if (o.stature) settings.stature = *o.stature;
    if (o.symmetry_weight) settings.symmetry_weight = *o.symmetry_weight;

    const CalibrationTargets targets = o.targets.empty() ? LoadScanTargets(o) : LoadJointTargets(o);
    // The Winter priors are ratios of the subject's stature: a scan measures its own, the
    // model file's `stature` is the template's subject (--stature overrides both).
    if (!o.stature && settings.stature && targets.stature) {
      std::cerr << "note: the Winter ratio priors use the scan's stature " << *targets.stature
                << " m (the template's is " << *settings.stature << " m; --stature sets it)\n";
      settings.stature = *targets.stature;
    }
    const LinkLengthOptions solve =
        LoadCalibrateOptions(o, static_cast<int>(targets.frames.size()));
    const LinkLengthResult result = CalibrateLinkLengths(model, settings, targets, solve);

    const CalibrateReportInputs inputs{o.model, o.mannequin, o.out, o.targets, o.map};
    WriteDhModelFile(o.out, result.calibrated);
    WriteStringAtomically(o.report,
                          CalibrateReportJson(result, inputs, solve.correlation_threshold, gate));
    if (!o.markdown.empty()) {
      WriteStringAtomically(o.markdown, CalibrateReportMarkdown(result, inputs));
    }
    PrintSummary(result, gate);
    return EvaluateCalibrateGate(result, gate).passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
