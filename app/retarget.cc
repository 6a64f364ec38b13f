// mannequin retarget --mocap FILE --map MAP --mannequin DIR --out OUT [--model TEMPLATE.yaml]
// [--frames A:B] [--feet planted|free]: a motion onto another body in its own shape (SPEC 6.9,
// workflows/retarget.h); or --angles H --model TARGET.yaml [--source-model SUBJECT.yaml]
// --out DATA for the motion part alone.
#include "workflows/retarget.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"

namespace mannequin::app {
namespace {

// The request the flags fill; the frame flags are parsed after.
struct RetargetCli {
  RetargetRequest request;
  FrameSelection frames;
};

void PrintSummary(const RetargetResult& r, const RetargetRequest& request) {
  const auto mm = [](double m) { return m * 1000.0; };
  if (r.whole_chain) {
    std::cout << "retarget: ik rms " << mm(r.ik.rms) << " mm, max " << mm(r.ik.max) << " mm over "
              << r.motion.StepCount() << " frames; target alignment rms "
              << mm(r.alignment.final.rms) << " mm, max " << mm(r.alignment.final.max) << " mm\n";
  }
  const RetargetedFeet& f = r.feet;
  std::cout << "root scale " << r.root.scale << " (hip height " << r.root.target_hip_height
            << " m / " << r.root.source_hip_height << " m); "
            << f.stances.stances[0].size() + f.stances.stances[1].size()
            << " stances; foot skating source " << mm(f.source.skating) << " mm, before "
            << mm(f.before.skating) << " mm, after " << mm(f.after.skating)
            << " mm; floor penetration before " << mm(f.before.floor_penetration) << " mm, after "
            << mm(f.after.floor_penetration) << " mm\n";
  double total = 0.0;
  for (const auto& [stage, seconds] : r.stage_seconds) total += seconds;
  std::cout << "wrote " << request.out << " (" << total << " s)\n";
}

}  // namespace

void AddRetargetCommand(CLI::App& root, const std::string& name, int& exit_code) {
  const auto [cmd, cli] = AddCommand<RetargetCli>(
      root, name,
      "A motion onto another body in its own shape (SPEC 6.9): calibrate the motion's subject "
      "and the body from one DH template, ik, root scaled by hip height, planted feet, align "
      "without scaling, animate; or --angles H --model TARGET.yaml for the motion part alone");
  RetargetRequest& r = cli->request;
  cmd->add_option(cli::kMocap, r.mocap, "Motion capture (BVH, TRC, C3D) with --map")
      ->check(ExistingFileCheck());
  cmd->add_option(cli::kMap, r.map, kMapHelp);
  cmd->add_option(cli::kMannequin, r.mannequin, "The target body: its 15 <segment>.seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option(cli::kModel, r.model,
                  "DH template (default: the shipped full-body template); with --angles the "
                  "target's calibrated model")
      ->check(ExistingFileCheck());
  cmd->add_option(cli::kOut, r.out,
                  "Output folder (source_model.yaml, target_model.yaml, motion.angles, target.dat, "
                  "aligned/, animation.glb, report.json); with --angles the data file")
      ->required();
  AddFrameFlags(cmd, cli->frames, " of the motion");
  AddOptionFlag(cmd, RetargetOptionFields(), "feet", r.options, ShowingDefault());
  cmd->add_option(cli::kAngles, r.angles,
                  "The motion part alone: a joint-angle history of the motion's subject")
      ->check(ExistingFileCheck());
  cmd->add_option("--source-model", r.source_model,
                  "With --angles: the subject's calibrated model (root scale and stances)")
      ->check(ExistingFileCheck());
  OnRun(cmd, cli, exit_code, [](RetargetCli& o) {
    RetargetRequest request = o.request;
    request.frames = o.frames.Range();
    const RetargetResult result = RunRetarget(request, StderrLog());
    PrintSummary(result, request);
    return 0;
  });
}

}  // namespace mannequin::app
