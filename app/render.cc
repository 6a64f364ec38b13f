// mannequin render --mannequin DIR [--data DATA] [--frame K | --frames A:B] [--sheet N]
//   --out PNG [--width W --height H] [--patches DIR] [--targets DATA]
//   [--video V.mp4|V.webm [--fps F] [--stride K]] [--residuals REPORT.json]
//   [--torques T.json] [--rest-frame R]
// PNG previews (front and side views) of one frame, a contact sheet of N frames, a video of
// every (stride-th) frame at the data's rate, and a residual bar chart of an alignment report.
#include "workflows/render.h"

#include <iostream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "app/option_flags.h"
#include "batch/cli_flags.h"
#include "core/error.h"
#include "io/render/render_option_fields.h"
#include "retarget/option_fields.h"
#include "workflows/floor_fields.h"
#include "workflows/render_fields.h"

namespace mannequin::app {

void AddRenderCommand(CLI::App& root, const std::string& name, int& exit_code) {
  struct Options {
    RenderRequest request;
    FrameSelection frames;                   // --frame, --frames, --rest-frame (default 0)
    AnimationOptions video;                  // --stride
    OptionOverrides<NodeRateOptions> rates;  // --fps over the data's
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, name,
      "PNG previews (front and side views), contact sheets, videos and residual bar charts");
  RenderRequest& r = options->request;
  cmd->add_option(cli::kMannequin, r.mannequin, "Directory with the 15 <segment>.seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option(cli::kData, r.data, "Animation data file: pose the mannequin by it")
      ->check(ExistingFileCheck());
  AddFrameFlags(cmd, options->frames,
                " of the data: --frame is the PNG's frame (default: the first); "
                "--frames limits the sheet and the video");
  AddRestFrameFlag(cmd, options->frames, "0, the frame `align` fits by default");
  AddOptionFlag(cmd, RenderSwitchFields(), "sheet", r);
  RetireFlag(cmd, "--step", "--frame K");
  cmd->add_option(cli::kOut, r.out, "PNG to write (the view, sheet or residual chart)");
  AddOptionFlag(cmd, RenderOptionFields(), "width", r.render, ShowingDefault());
  AddOptionFlag(cmd, RenderOptionFields(), "height", r.render, ShowingDefault());
  AddOptionFlag(cmd, FloorFields<RenderRequest>(), "floor", r,
                ShowingDefault(" (with --data, as animate does)"));
  cmd->add_option(cli::kPatches, r.patches, "Directory of patch .seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option(cli::kTargets, r.targets,
                  "Data file of alignment targets (joint centres 1-14) drawn as crosses")
      ->check(ExistingFileCheck());
  cmd->add_option("--video", r.video,
                  "Video of every stride-th frame: .mp4 (H.264) or .webm (VP9), which browsers "
                  "play; .avi (Motion JPEG)");
  AddOverrideFlag(cmd, NodeRateOptionFields(), "fps", options->rates,
                  {" (default: the data's own rate, DATA.meta); the video plays at fps / stride, "
                   "in real time"});
  AddOptionFlag(cmd, AnimationOptionFields(), "stride", options->video,
                ShowingDefault(" of the video"));
  cmd->add_option(cli::kResiduals, r.residuals,
                  "Alignment report JSON: bar chart of joints[].error (to --out, or to "
                  "<out>_residuals.png when a mannequin is rendered too)")
      ->check(ExistingFileCheck());
  cmd->add_option("--torques", r.torques,
                  "Torques JSON of `mannequin torques`: line chart of the clothing's torques over "
                  "the motion (to --out, or to <out>_torques.png when a mannequin is rendered too)")
      ->check(ExistingFileCheck());
  OnRun(cmd, options, exit_code, [](Options& o) {
    RenderRequest& request = o.request;
    request.frames = o.frames.Range();
    request.stride = o.video.stride;
    if (o.rates.IsGiven("fps")) request.fps = o.rates.values.fps;
    request.rest_frame = o.frames.RestFrame().value_or(request.rest_frame);
    if (!request.mannequin.empty() && request.data.empty() && o.frames.Given())
      throw Error(ErrorLocation{"", 0, o.frames.Flag()},
                  "needs --data (the mannequin alone has one pose)");
    for (const auto& path : RunRender(request, StderrLog()).written)
      std::cout << "wrote " << path << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
