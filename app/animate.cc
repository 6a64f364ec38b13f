// mannequin animate --mannequin DIR | --control FILE --data DATA --out OUT [--format ...]: every
// node moved rigidly with its group's three-point frame (SPEC 6.2), written in a layout of
// io/mesh/animation_export.h; the workflow is workflows/animate.h.
#include "workflows/animate.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "io/mesh/animation_export_fields.h"
#include "retarget/option_fields.h"
#include "workflows/animate_fields.h"
#include "workflows/floor_fields.h"

namespace mannequin::app {
namespace {

// What was written: parts, frames, rate, files; the node rates' files when asked for.
void PrintAnimation(const AnimateRequest& request, const AnimateResult& r) {
  if (r.rates) {
    std::cout << "node velocities" << (request.accelerations ? " and accelerations" : "") << " at "
              << r.rate_hz << " Hz: " << r.rates->files.size() << " file(s), " << r.rates->bytes
              << " bytes\n";
  }
  std::cout << "animated " << r.part_count << " parts (" << r.node_count << " nodes) over "
            << r.animation.steps << " frames (data frames " << r.first_frame << ".." << r.last_frame
            << " at " << r.rate_hz << " Hz: " << (r.last_frame - r.first_frame + 1) / r.rate_hz
            << " s): " << r.animation.files.size() << " file(s), " << r.animation.bytes << " bytes";
  if (r.animation.files.size() == 1) std::cout << ": " << r.animation.files[0];
  std::cout << "\n" << FloorShiftText(r.floor);
}

}  // namespace

void AddAnimateCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    AnimateRequest request;
    FrameSelection frames;                        // --frames, --frame, --rest-frame
    AnimationExportOptions output;                // --format, --layout
    OptionOverrides<AnimationOptions> animation;  // --stride, over the control file's
    OptionOverrides<NodeRateOptions> rates;       // --fps over the data's, --accelerations
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "Move every mesh node rigidly with its group's three-point frame (SPEC 6.2) and write "
      "segment files per frame, an OBJ or PLY sequence, or one animated .glb (+Y up, metres, "
      "the data's frame rate)");
  AnimateRequest& r = options->request;
  cmd->add_option(cli::kMannequin, r.mannequin, "Directory with the 15 <segment>.seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option("--control", r.control,
                  "Legacy control file (SPEC 4.2): segment list, transform, "
                  "stride (a segment-less one needs --mannequin)")
      ->check(ExistingFileCheck());
  AddRequiredFile(cmd, cli::kData, r.data,
                  "Animation data file (SPEC 4.3), 24 control points; its rate from DATA.meta");
  cmd->add_option(cli::kOut, r.out,
                  "Output directory (gltf: also a .glb path; default OUT/mannequin.glb)")
      ->required();
  AddOptionFlag(cmd, AnimationExportOptionFields(), "format", options->output, ShowingDefault());
  AddFrameFlags(cmd, options->frames,
                " of the data; the first defines the local coordinates unless "
                "--rest-frame says otherwise");
  AddRestFrameFlag(cmd, options->frames, "the first frame used, SPEC 6.2");
  AddOverrideFlag(cmd, AnimationOptionFields(), "stride", options->animation,
                  {" (default: the control file's, or 1)"});
  AddOverrideFlag(cmd, NodeRateOptionFields(), "fps", options->rates,
                  {" (default: the data's own rate, DATA.meta)"});
  AddOptionFlag(cmd, AnimationExportOptionFields(), "layout", options->output, ShowingDefault());
  AddOptionFlag(cmd, FloorFields<AnimateRequest>(), "floor", r, ShowingDefault());
  cmd->add_flag_callback(
      "--blender-script",
      [] {
        std::cout << BlenderSceneCommand();
        throw CLI::Success();
      },
      "Print the command that makes the .glb a Blender cloth scene (scripts/blender/) and exit");
  RetireFlag(cmd, "--first", "--frames A:B");
  RetireFlag(cmd, "--last", "--frames A:B (B exclusive)");
  cmd->add_option(cli::kPatches, r.patches,
                  "Directory of patch .seg files (each follows its own control points)")
      ->check(ExistingDirectoryCheck());
  AddOptionFlag(cmd, AnimateSwitchFields(), "velocities", r);
  AddOverrideFlag(cmd, NodeRateOptionFields(), "accelerations", options->rates);
  OnRun(cmd, options, exit_code, [](Options& o) {
    AnimateRequest& request = o.request;
    request.format = o.output.format;
    request.layout = o.output.gltf_layout;
    request.frames = o.frames.Range();
    if (o.animation.IsGiven("stride")) request.stride = o.animation.values.stride;
    if (o.rates.IsGiven("fps")) request.fps = o.rates.values.fps;
    request.accelerations = o.rates.values.accelerations;
    request.rest_frame = o.frames.RestFrame();
    PrintAnimation(request, RunAnimate(request, StderrLog()));
    return 0;
  });
}

}  // namespace mannequin::app
