// mannequin align --mannequin DIR --targets FILE [--map MAP.yaml] --out DIR --report R.json
// [--frame K] [--junit J.xml] [--markdown M.md] [--max-rms M] [--max-error M]
// [--scale-segments | --no-scale] [--floor Z] [--loss none|huber|cauchy] [--loss-scale S]
// [--config C.yaml]: fits the mannequin to one frame of a motion (SPEC 6.5) and gates on the
// residuals (exit 1). What it decides (scaling and floor by target kind): workflows/align.h.
#include "workflows/align.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "calib/align_option_fields.h"
#include "core/error.h"
#include "io/cli_values.h"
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

std::optional<double> GateOf(const std::string& text, const char* flag) {
  if (text.empty()) return std::nullopt;
  return ParseResidualGate(text, flag);
}

// The flags as a request: lengths and gates parsed, the scale flags checked against each
// other.
AlignRequest RequestOf(const AlignCliOptions& o) {
  AlignRequest request;
  request.mannequin = o.mannequin;
  request.targets = o.targets;
  request.map = o.map;
  request.frame = ParseSingleFrame(o.frame, "--frame");
  request.out = o.out;
  request.report = o.report;
  request.junit = o.junit;
  request.markdown = o.markdown;
  request.config = o.config;
  request.gate = {GateOf(o.max_rms, "--max-rms"), GateOf(o.max_error, "--max-error")};
  if (o.scale_segments && o.no_scale) {
    throw Error(ErrorLocation{"", 0, "--no-scale"}, "contradicts --scale-segments");
  }
  if (o.scale_segments) request.scale_segments = true;
  if (o.no_scale) request.scale_segments = false;
  if (!o.floor.empty()) request.floor_height = ParseLength(o.floor, "--floor");
  if (!o.loss.empty()) request.loss = LossFlag(o.loss, RobustLoss::kNone);
  request.loss_scale = o.loss_scale;
  return request;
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
  AddOptionFlag(cmd, AlignOptionFields(), "scale_segments", cli->scale_segments,
                "; the default for mocap");
  cmd->add_flag("--no-scale", cli->no_scale, "Keep the scan's proportions (s = 1), also for mocap");
  cmd->add_option("--floor", cli->floor,
                  "Floor height (scan z, a length) the soles stand on; --map decides it from "
                  "the file type");
  AddOptionFlag(cmd, AlignOptionFields(), "loss", cli->loss);
  AddOptionFlag(cmd, AlignOptionFields(), "loss_scale", cli->loss_scale);
  cmd->add_option("--config", cli->config,
                  "Alignment YAML (default: align.yaml beside the mannequin, if present)")
      ->check(ExistingFileCheck());
  OnRun(cmd, cli, exit_code, [](AlignCliOptions& o) {
    const AlignRequest request = RequestOf(o);
    const AlignResult run = RunAlign(request, StderrLog());
    std::cout << AlignSummaryText(run.fit);
    if (!run.gate.passed) std::cerr << AlignGateFailureText(run.fit, request.gate, run.gate);
    return run.gate.passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
