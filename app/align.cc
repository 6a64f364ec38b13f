// mannequin align --mannequin DIR --targets FILE --out DIR --report R.json [--junit J.xml]
// [--markdown M.md] [--max-rms M] [--max-error M] [--scale-segments] [--loss none|huber|cauchy]
// [--loss-scale S] [--config C.yaml]: fits the mannequin to the first frame of a motion
// (SPEC 6.5) and gates on the residuals (exit 1).
#include <filesystem>
#include <iostream>

#include "app/commands.h"
#include "app/conventions.h"
#include "calib/alignment.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/config/align_options_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/mocap_file.h"
#include "io/report/align_report.h"

namespace mannequin::app {
namespace {

struct AlignCliOptions {
  std::string mannequin;
  std::string targets;
  std::string map;  // joint map: --targets is then a BVH, TRC or C3D file
  std::string out;
  std::string report;
  std::string junit;
  std::string markdown;
  std::string config;
  std::string loss;
  std::optional<double> loss_scale;
  std::optional<double> max_rms;
  std::optional<double> max_error;
  bool scale_segments = false;
};

// The joint targets of the first frame. All target sources go through here: today an
// animation data file (SPEC 4.3, its first line); mocap files with a joint map plug in here.
JointTargets LoadAlignTargets(const AlignCliOptions& cli) {
  if (!cli.map.empty()) {
    // Mocap: the first frame through the joint map (metres, scan axes); a point missing in
    // that frame is an error naming it.
    const MocapJointMap map = ReadJointMap(ResolveMap(cli.map));
    const MocapRecording recording = ReadMocapFile(cli.targets);
    if (recording.frame_count < 1) {
      throw Error(ErrorLocation{cli.targets, 0, "frames"}, "the file holds no frame");
    }
    const MocapControlPoints points = ComputeMocapControlPoints(recording, map, {0});
    for (int n = 1; n <= kControlPointCount; ++n) {
      if (points.IsMissing(0, n)) {
        throw Error(ErrorLocation{cli.targets, 0, std::string(ControlPointName(n))},
                    "control point missing in the first frame (a label it reads is missing)");
      }
    }
    return JointTargetsFromSeries(points.series, 0);
  }
  const ControlPointSeries series = ReadDataFile(cli.targets);
  try {
    return JointTargetsFromSeries(series, 0);
  } catch (const Error& e) {
    throw Error(ErrorLocation{cli.targets, 1, "control points"}, e.problem());
  }
}

// Defaults, then the YAML (--config, or align.yaml beside the mannequin), then the flags.
AlignOptions LoadAlignOptions(const AlignCliOptions& cli) {
  AlignOptions options;
  const std::string beside = AlignOptionsPathBesideMannequin(cli.mannequin);
  if (!cli.config.empty()) {
    options = ReadAlignOptionsFile(cli.config, options);
  } else if (std::filesystem::exists(beside)) {
    options = ReadAlignOptionsFile(beside, options);
  }
  if (cli.scale_segments) options.scale_segments = true;
  if (!cli.loss.empty()) {
    const auto loss = RobustLossFromName(cli.loss);
    if (!loss) {
      throw Error(ErrorLocation{"", 0, "--loss"},
                  "expected none, huber or cauchy, found '" + cli.loss + "'");
    }
    options.loss = *loss;
  }
  if (cli.loss_scale) options.loss_scale = *cli.loss_scale;
  try {
    options.Check();
  } catch (const Error& e) {
    throw Error(ErrorLocation{"", 0, "options"}, e.problem());
  }
  return options;
}

void CheckThreshold(const std::optional<double>& value, const char* flag) {
  if (value && !(std::isfinite(*value) && *value >= 0.0)) {
    throw Error(ErrorLocation{"", 0, flag}, "expected a distance >= 0 in metres");
  }
}

}  // namespace

void AddAlignCommand(CLI::App& root, int& exit_code) {
  auto cli = std::make_shared<AlignCliOptions>();
  CLI::App* cmd = root.add_subcommand(
      "align",
      "Fit a mannequin to the first frame of a motion (Ceres, SPEC 6.5): aligned segment "
      "files, residual report, JUnit/Markdown; exit 1 when a gate is exceeded");
  cmd->add_option("--mannequin", cli->mannequin, "Folder of the 15 <segment>.seg files")
      ->required();
  cmd->add_option("--map", cli->map,
                  "Joint map YAML: --targets is a BVH, TRC or C3D file (its first frame)");
  cmd->add_option("--targets", cli->targets,
                  "Animation data file (its first line is used), or mocap with --map")
      ->required();
  cmd->add_option("--out", cli->out, "Folder for the aligned <segment>.seg files")->required();
  cmd->add_option("--report", cli->report, "Report JSON (SPEC 7)")->required();
  cmd->add_option("--junit", cli->junit, "JUnit XML, one testcase per joint");
  cmd->add_option("--markdown", cli->markdown, "Markdown table of the residuals");
  cmd->add_option("--max-rms", cli->max_rms, "Gate: largest final RMS (m)");
  cmd->add_option("--max-error", cli->max_error, "Gate: largest final error of any joint (m)");
  cmd->add_flag("--scale-segments", cli->scale_segments,
                "Fit a length scale per group (prior 1): retarget to other proportions");
  cmd->add_option("--loss", cli->loss, "Robust loss: none, huber or cauchy");
  cmd->add_option("--loss-scale", cli->loss_scale, "Scale of the robust loss (m)");
  cmd->add_option("--config", cli->config,
                  "Alignment YAML (default: align.yaml beside the mannequin, if present)");
  cmd->callback([cli, &exit_code] {
    CheckThreshold(cli->max_rms, "--max-rms");
    CheckThreshold(cli->max_error, "--max-error");
    const AlignOptions options = LoadAlignOptions(*cli);
    const MannequinSegments segments = ReadMannequinDirectory(cli->mannequin);
    ScanJoints scan;
    try {
      scan = FindScanJoints(segments);
    } catch (const Error& e) {
      throw Error(ErrorLocation{cli->mannequin, 0, "mannequin"}, e.problem());
    }
    const JointTargets targets = LoadAlignTargets(*cli);
    const AlignmentResult result = Align(scan, targets, options);

    WriteMannequinDirectory(cli->out, ApplyAlignment(segments, result));
    AlignReportInput report{&result, options, AlignGate{cli->max_rms, cli->max_error},
                            cli->mannequin, cli->targets};
    WriteStringAtomically(cli->report, AlignReportJson(report));
    if (!cli->junit.empty()) WriteStringAtomically(cli->junit, AlignJunitXml(report));
    if (!cli->markdown.empty()) WriteStringAtomically(cli->markdown, AlignMarkdown(report));

    const AlignGateResult gate = EvaluateAlignGate(result, report.gate);
    std::cout << "align: rms " << result.final.rms * 1000.0 << " mm, max "
              << result.final.max * 1000.0 << " mm (initial rms " << result.initial.rms * 1000.0
              << " mm), " << result.solver.iterations << " iterations, "
              << result.solver.termination << "\n";
    if (!gate.passed) {
      std::cerr << "mannequin: align: quality gate failed:";
      if (gate.rms_failed) std::cerr << " rms " << result.final.rms << " m > " << *cli->max_rms;
      for (int j : gate.failed_joints) {
        std::cerr << " " << kJoints[j].name << " " << result.final.joints[j].error << " m";
      }
      std::cerr << "\n";
    }
    exit_code = gate.passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
