// mannequin ik --model SUBJECT.yaml --targets FILE [--map MAP] [--frames A:B] --out H.angles
// --report R.json [--max-rms L] [--max-error L]: a motion as a joint-angle history of the
// subject's DH model (SPEC 6.8, workflows/ik.h); exit 1 when a gate is exceeded.
#include "workflows/ik.h"

#include <cstdio>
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

namespace mannequin::app {
namespace {

// The request the flags fill; the frame flags are parsed after.
struct IkCli {
  IkRequest request;
  FrameSelection frames;
};

void PrintSummary(const IkRequest& request, const IkWorkflowResult& r) {
  char line[256];
  std::snprintf(line, sizeof line,
                "mannequin: ik: %zu frames, joint RMS %.2f mm, p99 %.2f mm, max %.2f mm, "
                "twist RMS %.2f deg, %d not converged, %.0f frames/s\n",
                r.ik.frames.size(), r.ik.rms * 1e3, r.p99 * 1e3, r.ik.max * 1e3, r.ik.twist_rms_deg,
                r.ik.frames_not_converged,
                r.ik.solver.time_s > 0 ? r.ik.frames.size() / r.ik.solver.time_s : 0.0);
  std::cerr << line << "wrote " << request.out << "\n";
  if (!r.gate.passed) {
    std::cerr << "mannequin: ik: quality gate failed:";
    if (r.gate.rms_failed) std::cerr << " rms " << r.ik.rms << " m > " << *request.gate.max_rms;
    for (const GateFailure& joint : r.gate.failed) std::cerr << "; " << IkGateFailureText(joint);
    std::cerr << "\n";
  }
}

}  // namespace

void AddIkCommand(CLI::App& root, const std::string& name, int& exit_code) {
  const auto [cmd, cli] = AddCommand<IkCli>(
      root, name,
      "A motion as a joint-angle history of a subject's DH model (SPEC 6.8): every DOF per "
      "frame fitted to the 14 joint centres and each group's twist, within the model's limits; "
      "exit 1 when a gate is exceeded");
  IkRequest& r = cli->request;
  AddRequiredFile(cmd, cli::kModel, r.model,
                  "The subject's DH model (calibrate --targets of the same motion)");
  AddRequiredFile(cmd, cli::kTargets, r.targets,
                  "Animation data file, or mocap (BVH, TRC, C3D) with --map");
  cmd->add_option(cli::kMap, r.map, std::string(kMapHelp) + "; --targets is then mocap");
  AddFrameFlags(cmd, cli->frames, " of --targets");
  cmd->add_option(cli::kOut, r.out, "Joint-angle history to write (# dofs:, # rate:)")->required();
  cmd->add_option(cli::kReport, r.report, "Report JSON to write")->required();
  AddOptionFlag(cmd, QualityGateFields(), "max_rms", r.gate, {.more = " over all frames (10mm)"});
  AddOptionFlag(cmd, QualityGateFields(), "max_error", r.gate, {.more = " (25mm)"});
  AddOptionFlag(cmd, IkOptionFields(), "loss", r.options, ShowingDefault());
  AddOptionFlag(cmd, IkOptionFields(), "loss_scale", r.options, ShowingDefault());
  OnRun(cmd, cli, exit_code, [](IkCli& o) {
    IkRequest request = o.request;
    request.frames = o.frames.Range();
    const IkWorkflowResult result = RunIk(request, StderrLog());
    PrintSummary(request, result);
    return result.gate.passed ? 0 : 1;
  });
}

}  // namespace mannequin::app
