// mannequin align --mannequin DIR --targets FILE [--map MAP.yaml] --out DIR --report R.json
// [--frame K] [--junit J.xml] [--markdown M.md] [--max-rms M] [--max-error M]
// [--scale-segments | --no-scale] [--floor Z] [--loss none|huber|cauchy] [--loss-scale S]
// [--config C.yaml]: fits the mannequin to one frame of a motion (SPEC 6.5) and gates on the
// residuals (exit 1).
//
// Scaling and floor by target kind (docs/real_data.md): mocap is another person than the
// scan, so the per-axis scale factors are fitted and the feet put on the capture's floor
// (io/mocap/capture_floor.h). Mocap is a file read through --map, or an animation data file
// whose sidecar says `source: mocap` (control-points --from mocap writes it, with the floor
// as `floor_z`); a data file of DH FK (`source: dh`, fk and control-points --from dh) or of
// unstated source is the scan's own model: s = 1, no floor. --scale-segments, --no-scale and
// --floor override.
#include <filesystem>
#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "calib/alignment.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/cli_values.h"
#include "io/config/align_options_file.h"
#include "io/config/align_targets.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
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
  std::string frame = "0";      // --frame K
  std::string max_rms;          // --max-rms, a length (10mm)
  std::string max_error;        // --max-error
  std::string floor;            // --floor Z, a length
  bool scale_segments = false;  // --scale-segments: force scaling on
  bool no_scale = false;        // --no-scale: force it off
};

// The targets of --frame (io/config/align_targets.h); the reader's and the orientation's
// warnings go to stderr and to `warnings` (the report's).
AlignTargets LoadAlignTargets(const AlignCliOptions& cli, std::vector<std::string>& warnings) {
  const FrameRange frame = ParseSingleFrame(cli.frame, "--frame");
  AlignTargets out;
  try {
    out = ReadAlignTargets(cli.targets, ResolveMap(cli.map), frame, warnings);
  } catch (const Error&) {
    PrintWarnings(warnings);
    throw;
  }
  PrintWarnings(warnings);
  for (const std::string& w : out.orientation_warnings) {
    std::cerr << "warning: " << cli.map << ": " << w << "\n";
    warnings.push_back(cli.map + ": " + w);
  }
  return out;
}

// Defaults, then the YAML (--config, or align.yaml beside the mannequin), then the flags.
AlignOptions LoadAlignOptions(const AlignCliOptions& cli, const AlignTargets& targets) {
  AlignOptions options;
  // Another person than the scan: scale and stand on the floor by default.
  options.scale_segments = targets.mocap;
  options.floor_height = targets.floor_height;
  const std::string beside = AlignOptionsPathBesideMannequin(cli.mannequin);
  if (!cli.config.empty()) {
    options = ReadAlignOptionsFile(cli.config, options);
  } else if (std::filesystem::exists(beside)) {
    options = ReadAlignOptionsFile(beside, options);
  }
  if (cli.scale_segments && cli.no_scale) {
    throw Error(ErrorLocation{"", 0, "--no-scale"}, "contradicts --scale-segments");
  }
  if (cli.scale_segments) options.scale_segments = true;
  if (cli.no_scale) options.scale_segments = false;
  if (!cli.floor.empty()) options.floor_height = ParseLength(cli.floor, "--floor");
  options.loss.kind = LossFlag(cli.loss, options.loss.kind);
  if (cli.loss_scale) options.loss.scale = *cli.loss_scale;
  try {
    options.Check();
  } catch (const Error& e) {
    throw Error(ErrorLocation{"", 0, "options"}, e.problem());
  }
  return options;
}

std::optional<double> GateOf(const std::string& text, const char* flag) {
  if (text.empty()) return std::nullopt;
  return ParseResidualGate(text, flag);
}

// One line per group with its scale factors per axis, and the feet against the floor.
void PrintScalesAndFloor(const AlignmentResult& result) {
  std::cout << "scales:";
  for (int g = 0; g < kGroupCount; ++g) {
    const GroupFit& fit = result.groups[g];
    std::cout << " " << kGroups[g].name << " " << fit.scale_axis_names[0] << " "
              << fit.scale_axes[0];
    if (fit.scale_fitted[1]) {
      std::cout << " " << fit.scale_axis_names[1] << " " << fit.scale_axes[1] << " "
                << fit.scale_axis_names[2] << " " << fit.scale_axes[2];
    }
    std::cout << (g + 1 < kGroupCount ? ";" : "\n");
  }
  const FloorFit& floor = result.floor;
  if (floor.measured && floor.used) {
    std::cout << "floor: z " << floor.floor_height << " m, sole height right "
              << floor.sole_height[0] * 1000.0 << " mm, left " << floor.sole_height[1] * 1000.0
              << " mm, foot height scale " << floor.foot_height_scale << "\n";
  } else if (floor.measured) {
    std::cout << "floor: not fitted; lowest sole z right " << floor.lowest_sole_z[0] << " m, left "
              << floor.lowest_sole_z[1] << " m\n";
  }
}

}  // namespace

void AddAlignCommand(CLI::App& root, int& exit_code) {
  const auto [cmd, cli] = AddCommand<AlignCliOptions>(
      root, cli::kAlignCommand,
      "Fit a mannequin to one frame of a motion (Ceres, SPEC 6.5): aligned segment files, "
      "residual report, JUnit/Markdown; exit 1 when a gate is exceeded");
  AddRequiredDirectory(cmd, cli::kMannequin, cli->mannequin,
                       "Folder of the 15 <segment>.seg files");
  cmd->add_option(cli::kMap, cli->map,
                  std::string(kMapHelp) +
                      "; --targets is then a BVH, TRC or C3D file (another person: scaled)");
  AddRequiredFile(cmd, cli::kTargets, cli->targets,
                  "Animation data file (its DATA.meta source: mocap is scaled, dh keeps s = 1), "
                  "or mocap with --map");
  cmd->add_option(cli::kOut, cli->out, "Folder for the aligned <segment>.seg files")->required();
  cmd->add_option(cli::kReport, cli->report, "Report JSON (SPEC 7)")->required();
  cmd->add_option(cli::kJunit, cli->junit, "JUnit XML, one testcase per joint");
  cmd->add_option("--markdown", cli->markdown, "Markdown table of the residuals");
  cmd->add_option("--frame", cli->frame, "Frame to fit (from 0; default 0)");
  cmd->add_option(cli::kMaxRms, cli->max_rms, "Gate: largest final RMS (10mm, 0.01m, 1cm)");
  cmd->add_option(cli::kMaxError, cli->max_error,
                  "Gate: largest final error of any joint (10mm, 0.01m, 1cm)");
  cmd->add_flag("--scale-segments", cli->scale_segments,
                "Fit per-axis scale factors per group (prior 1); the default for mocap");
  cmd->add_flag("--no-scale", cli->no_scale, "Keep the scan's proportions (s = 1), also for mocap");
  cmd->add_option("--floor", cli->floor,
                  "Floor height (scan z, a length) the soles stand on; --map decides it from "
                  "the file type");
  cmd->add_option("--loss", cli->loss, "Robust loss: none, huber or cauchy");
  cmd->add_option("--loss-scale", cli->loss_scale, "Scale of the robust loss (m)");
  cmd->add_option("--config", cli->config,
                  "Alignment YAML (default: align.yaml beside the mannequin, if present)")
      ->check(ExistingFileCheck());
  OnRun(cmd, cli, exit_code, [](AlignCliOptions& o) {
    const AlignGate gate_limits{GateOf(o.max_rms, "--max-rms"), GateOf(o.max_error, "--max-error")};
    std::vector<std::string> warnings;
    const AlignTargets targets = LoadAlignTargets(o, warnings);
    const AlignOptions options = LoadAlignOptions(o, targets);
    const MannequinSegments segments = ReadMannequinDirectory(o.mannequin);
    ScanJoints scan;
    try {
      ScanJointOptions scan_options;
      scan_options.up = options.scan_from_body.col(2);
      scan = FindScanJoints(segments, scan_options);
    } catch (const Error& e) {
      throw Error(ErrorLocation{o.mannequin, 0, "mannequin"}, e.problem());
    }
    AlignmentResult result;
    try {
      result = Align(scan, targets.joints, options);
      PrintWarnings(result.warnings);
    } catch (const Error& e) {
      // Degenerate targets (coincident joints) are bad input of that frame.
      if (e.problem().rfind("targets:", 0) != 0) throw;
      throw Error(ErrorLocation{o.targets, 0, "frame " + std::to_string(targets.frame)},
                  e.problem());
    }

    WriteMannequinDirectory(o.out, ApplyAlignment(segments, result));
    AlignReportInput report{&result, options, gate_limits, o.mannequin, o.targets, warnings};
    report.frame = targets.frame;
    report.target_kind = o.map.empty() ? "data" : "mocap";
    report.target_source = std::string(MotionSourceName(targets.source));
    WriteStringAtomically(o.report, AlignReportJson(report));
    if (!o.junit.empty()) WriteStringAtomically(o.junit, AlignJunitXml(report));
    if (!o.markdown.empty()) WriteStringAtomically(o.markdown, AlignMarkdown(report));

    const AlignGateResult gate = EvaluateAlignGate(result, report.gate);
    std::cout << "align: rms " << result.final.rms * 1000.0 << " mm, max "
              << result.final.max * 1000.0 << " mm (initial rms " << result.initial.rms * 1000.0
              << " mm), " << result.solver.iterations << " iterations, "
              << result.solver.termination << "\n";
    PrintScalesAndFloor(result);
    if (!gate.passed) {
      std::cerr << "mannequin: align: quality gate failed:";
      if (gate.rms_failed) {
        std::cerr << " rms " << result.final.rms << " m > " << *gate_limits.max_rms << " m";
      }
      for (int j : gate.failed_joints) {
        std::cerr << " " << kJoints[j].name << " " << result.final.joints[j].error << " m";
      }
      std::cerr << "\n";
    }
    return gate.passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
