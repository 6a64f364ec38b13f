// mannequin patches --mannequin DIR --out DIR [--report R.json] [--resolution N]
//   [--data DATA [--frames A:B | --frame K] [--stride K]]: sphere and ellipsoid patches over
// the joint gaps (SPEC 6.6), one legacy segment file per patch; with --data, sized to stay
// under the skin in every frame of that motion (the one `animate --patches` then plays).
// The workflow is workflows/patches.h.
#include "workflows/patches.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"

namespace mannequin::app {

void AddPatchesCommand(CLI::App& root, int& exit_code) {
  struct Options {
    PatchesRequest request;
    FrameRangeFlags frames;
    RestFrameFlag rest;
    bool json = false;
  };
  const auto [cmd, options] =
      AddCommand<Options>(root, cli::kPatchesCommand,
                          "Sphere and ellipsoid patches over the joint gaps (SPEC 6.6), written as "
                          "patch_<joint>[_<group>].seg segment files placed by their R and t");
  PatchesRequest& r = options->request;
  AddRequiredDirectory(cmd, cli::kMannequin, r.mannequin, "Folder of the 15 <segment>.seg files");
  cmd->add_option(cli::kOut, r.out, "Output folder for the patch files")->required();
  cmd->add_option(cli::kReport, r.report, "Write the patch sizes as JSON to this file");
  cmd->add_option(cli::kData, r.data,
                  "Animation data file the mannequin is aligned to: size the patches to stay "
                  "under the skin in every frame of it (as `animate --data` plays it), not "
                  "only in the mannequin's own posture")
      ->check(ExistingFileCheck());
  options->frames.AddTo(cmd,
                        " of the data (as given to animate; the first is the mannequin's "
                        "posture unless --rest-frame says otherwise)");
  options->rest.AddTo(cmd, "the first frame used, SPEC 6.2");
  cmd->add_option(cli::kStride, r.stride,
                  "Fit against every K-th frame only (faster; frames in between are not checked)")
      ->capture_default_str();
  cmd->add_option("--resolution", r.patches.resolution,
                  "Nodes around each patch's equator (even, >= 4)")
      ->capture_default_str();
  cmd->add_option("--pelvis-torso-vertical-ratio", r.patches.pelvis_torso_vertical_ratio,
                  "pelvis_torso vertical axis / its minor axis (0.5-1)")
      ->capture_default_str();
  cmd->add_option("--hip-vertical-ratio", r.patches.hip_vertical_ratio,
                  "Hip vertical axis / pelvis vertical span (1.5-2)")
      ->capture_default_str();
  cmd->add_option("--hip-medial-shift", r.patches.hip_medial_shift,
                  "Hip patch move towards the median plane, fraction of its lateral semi-axis")
      ->capture_default_str();
  cmd->add_option("--skin-tolerance", r.patches.skin_tolerance,
                  "How far (m) a patch node may stand out of its two segments; patches shrink "
                  "until none does, in any posture of the joint")
      ->capture_default_str();
  cmd->add_flag("!--no-skin-fit", r.patches.keep_under_skin,
                "Keep SPEC 6.6's sizes even where a patch stands out of the skin");
  cmd->add_flag("!--no-placement", r.patches.place_through_motion,
                "With --data, keep SPEC 6.6's patch centres (only shrink the patches) instead "
                "of placing each where it fills most of its joint's gap");
  cmd->add_flag("--wrists-and-ankles", r.patches.wrists_and_ankles,
                "Also a sphere at each wrist and ankle");
  cmd->add_flag("--json", options->json, "Print the report JSON instead of the table");
  OnRun(cmd, options, exit_code, [](Options& o) {
    PatchesRequest& request = o.request;
    if (!o.frames.frame.empty() || !o.frames.frames.empty()) request.frames = o.frames.Range();
    if (o.rest.frame >= 0) request.rest_frame = o.rest.frame;
    const PatchesResult result = RunPatches(request, StderrLog());
    std::cout << (o.json ? PatchesJson(result) : PatchesTable(result));
    return 0;
  });
}

}  // namespace mannequin::app
