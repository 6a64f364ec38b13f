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
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "body/patch_option_fields.h"
#include "retarget/option_fields.h"
#include "workflows/run_switch_fields.h"

namespace mannequin::app {

void AddPatchesCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    PatchesRequest request;
    FrameSelection frames;   // --frames, --frame, --rest-frame
    AnimationOptions every;  // --stride
    JsonOutput json;         // --json
  };
  const auto [cmd, options] =
      AddCommand<Options>(root, name,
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
  AddFrameFlags(cmd, options->frames,
                " of the data (as given to animate; the first is the mannequin's "
                "posture unless --rest-frame says otherwise)");
  AddRestFrameFlag(cmd, options->frames, "the first frame used, SPEC 6.2");
  AddOptionFlag(cmd, AnimationOptionFields(), "stride", options->every,
                ShowingDefault(" of the data in the fit (faster; frames in between are not "
                               "checked)"));
  const auto& fields = PatchOptionFields();
  for (const char* field : {"resolution", "pelvis_torso_vertical_ratio", "hip_vertical_ratio",
                            "hip_medial_shift", "skin_tolerance"}) {
    AddOptionFlag(cmd, fields, field, r.patches, ShowingDefault());
  }
  for (const char* field : {"no_skin_fit", "no_placement", "wrists_and_ankles"}) {
    AddOptionFlag(cmd, fields, field, r.patches);
  }
  AddOptionFlag(cmd, JsonOutputFields(), "json", options->json,
                {" (the report) instead of the table"});
  OnRun(cmd, options, exit_code, [](Options& o) {
    PatchesRequest& request = o.request;
    if (o.frames.Given()) request.frames = o.frames.Range();
    request.rest_frame = o.frames.RestFrame();
    request.stride = o.every.stride;
    const PatchesResult result = RunPatches(request, StderrLog());
    std::cout << (o.json.json ? PatchesJson(result) : PatchesTable(result));
    return 0;
  });
}

}  // namespace mannequin::app
