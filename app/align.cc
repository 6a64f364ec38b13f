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
#include "calib/option_fields.h"
#include "core/error.h"
#include "core/quality_gate.h"
#include "io/cli_values.h"
#include "io/report/align_report.h"

namespace mannequin::app {
namespace {

// The request the flags fill, and --no-scale (scale_segments = false, checked against
// --scale-segments after parsing).
struct AlignCli {
  AlignRequest request;
  bool no_scale = false;
  FrameSelection frames;  // --frame
};

void AddFitFlags(CLI::App* cmd, AlignCli& cli) {
  OptionOverrides<AlignOptions>& given = cli.request.options;
  AddOverrideFlag(cmd, AlignOptionFields(), "scale_segments", given,
                  {.more = "; the default for mocap"});
  cmd->add_flag(cli::kNoScale, cli.no_scale, "Keep the scan's proportions (s = 1), also for mocap");
  AddOverrideFlag(cmd, AlignOptionFields(), "floor_height", given);
  AddOverrideFlag(cmd, AlignOptionFields(), "loss", given);
  AddOverrideFlag(cmd, AlignOptionFields(), "loss_scale", given);
}

// --no-scale over --scale-segments: they contradict each other.
AlignRequest RequestOf(AlignCli& cli) {
  AlignRequest request = cli.request;
  if (cli.no_scale && request.options.IsGiven("scale_segments")) {
    throw Error(ErrorLocation{"", 0, cli::kNoScale}, "contradicts --scale-segments");
  }
  if (cli.no_scale) request.options.Give("scale_segments").scale_segments = false;
  if (cli.frames.Given()) request.frame = cli.frames.Range();
  return request;
}

}  // namespace

void AddAlignCommand(CLI::App& root, const std::string& name, int& exit_code) {
  const auto [cmd, cli] = AddCommand<AlignCli>(
      root, name,
      "Fit a mannequin to one frame of a motion (Ceres, SPEC 6.5): aligned segment files, "
      "residual report, JUnit/Markdown; exit 1 when a gate is exceeded");
  AlignRequest& r = cli->request;
  AddRequiredDirectory(cmd, cli::kMannequin, r.mannequin, "Folder of the 15 <segment>.seg files");
  cmd->add_option(cli::kMap, r.map,
                  std::string(kMapHelp) +
                      "; --targets is then a BVH, TRC or C3D file (another person: scaled)");
  AddRequiredFile(cmd, cli::kTargets, r.targets,
                  "Animation data file (its DATA.meta source: mocap is scaled, dh keeps s = 1), "
                  "or mocap with --map");
  cmd->add_option(cli::kOut, r.out, "Folder for the aligned <segment>.seg files")->required();
  cmd->add_option(cli::kReport, r.report, "Report JSON (SPEC 7)")->required();
  cmd->add_option(cli::kJunit, r.junit, "JUnit XML, one testcase per joint");
  cmd->add_option("--markdown", r.markdown, "Markdown table of the residuals");
  AddOptionFlag(cmd, FrameSelectionFields(), "frame", cli->frames, {" to fit (default 0)"});
  AddOptionFlag(cmd, QualityGateFields(), "max_rms", r.gate,
                {.more = " of the final fit (10mm, 0.01m, 1cm)"});
  AddOptionFlag(cmd, QualityGateFields(), "max_error", r.gate,
                {.more = " in the final fit (10mm, 0.01m, 1cm)"});
  AddFitFlags(cmd, *cli);
  cmd->add_option(cli::kConfig, r.config,
                  "Alignment YAML (default: align.yaml beside the mannequin, if present)")
      ->check(ExistingFileCheck());
  OnRun(cmd, cli, exit_code, [](AlignCli& o) {
    const AlignRequest request = RequestOf(o);
    const AlignResult run = RunAlign(request, StderrLog());
    std::cout << AlignSummaryText(run.fit);
    if (!run.gate.passed) std::cerr << AlignGateFailureText(run.fit, request.gate, run.gate);
    return run.gate.passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
