// mannequin patches --mannequin DIR --out DIR [--report R.json] [--resolution N]
//   [--data DATA [--frames A:B | --frame K] [--stride K]]: sphere and ellipsoid patches over
// the joint gaps (SPEC 6.6), one legacy segment file per patch; with --data, sized to stay
// under the skin in every frame of that motion (the one `animate --patches` then plays).
#include "body/patches.h"

#include <filesystem>
#include <iostream>
#include <optional>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
#include "io/atomic_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "io/report/patches_report.h"
#include "retarget/group_motion.h"

namespace mannequin::app {

void AddPatchesCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string mannequin, out, report, data;
    FrameRangeFlags frames;
    RestFrameFlag rest;
    AnimationOptions animation;
    PatchOptions patches;
    bool json = false;
  };
  const auto [cmd, options] =
      AddCommand<Options>(root, cli::kPatchesCommand,
                          "Sphere and ellipsoid patches over the joint gaps (SPEC 6.6), written as "
                          "patch_<joint>[_<group>].seg segment files placed by their R and t");
  AddRequiredDirectory(cmd, cli::kMannequin, options->mannequin,
                       "Folder of the 15 <segment>.seg files");
  cmd->add_option(cli::kOut, options->out, "Output folder for the patch files")->required();
  cmd->add_option(cli::kReport, options->report, "Write the patch sizes as JSON to this file");
  cmd->add_option(cli::kData, options->data,
                  "Animation data file the mannequin is aligned to: size the patches to stay "
                  "under the skin in every frame of it (as `animate --data` plays it), not "
                  "only in the mannequin's own posture")
      ->check(ExistingFileCheck());
  options->frames.AddTo(cmd,
                        " of the data (as given to animate; the first is the mannequin's "
                        "posture unless --rest-frame says otherwise)");
  options->rest.AddTo(cmd, "the first frame used, SPEC 6.2");
  cmd->add_option(cli::kStride, options->animation.stride,
                  "Fit against every K-th frame only (faster; frames in between are not checked)")
      ->capture_default_str();
  cmd->add_option("--resolution", options->patches.resolution,
                  "Nodes around each patch's equator (even, >= 4)")
      ->capture_default_str();
  cmd->add_option("--pelvis-torso-vertical-ratio", options->patches.pelvis_torso_vertical_ratio,
                  "pelvis_torso vertical axis / its minor axis (0.5-1)")
      ->capture_default_str();
  cmd->add_option("--hip-vertical-ratio", options->patches.hip_vertical_ratio,
                  "Hip vertical axis / pelvis vertical span (1.5-2)")
      ->capture_default_str();
  cmd->add_option("--hip-medial-shift", options->patches.hip_medial_shift,
                  "Hip patch move towards the median plane, fraction of its lateral semi-axis")
      ->capture_default_str();
  cmd->add_option("--skin-tolerance", options->patches.skin_tolerance,
                  "How far (m) a patch node may stand out of its two segments; patches shrink "
                  "until none does, in any posture of the joint")
      ->capture_default_str();
  cmd->add_flag("!--no-skin-fit", options->patches.keep_under_skin,
                "Keep SPEC 6.6's sizes even where a patch stands out of the skin");
  cmd->add_flag("!--no-placement", options->patches.place_through_motion,
                "With --data, keep SPEC 6.6's patch centres (only shrink the patches) instead "
                "of placing each where it fills most of its joint's gap");
  cmd->add_flag("--wrists-and-ankles", options->patches.wrists_and_ankles,
                "Also a sphere at each wrist and ankle");
  cmd->add_flag("--json", options->json, "Print the report JSON instead of the table");
  OnRun(cmd, options, exit_code, [](Options& o) {
    const MannequinSegments segments = ReadMannequinDirectory(o.mannequin);
    if (o.data.empty() && (!o.frames.frame.empty() || !o.frames.frames.empty() ||
                           o.animation.stride != 1 || o.rest.frame >= 0))
      throw Error(ErrorLocation{"", 0, "--frames"}, "needs --data (the motion to fit against)");
    std::optional<GroupMotion> motion;
    if (!o.data.empty()) {
      o.animation.frames = o.frames.Range();
      const ControlPointSeries data = ReadDataFile(o.data);
      o.rest.ApplyTo(o.animation, data.StepCount());
      motion = GroupMotionOf(data, o.animation);
    }
    PatchesReportInput report{
        o.mannequin, o.out,
        o.patches,   GeneratePatches(segments, o.patches, nullptr, motion ? &*motion : nullptr),
        o.data,      motion ? static_cast<int>(motion->world_from_rest.size()) : 0};
    std::filesystem::create_directories(o.out);
    for (const JointPatch& p : report.patches) {
      WriteSegmentFile((std::filesystem::path(o.out) / (p.name + ".seg")).string(), p.segment);
    }
    if (!o.report.empty()) WriteStringAtomically(o.report, PatchesJson(report));
    std::cout << (o.json ? PatchesJson(report) : PatchesTable(report));
    return 0;
  });
}

}  // namespace mannequin::app
