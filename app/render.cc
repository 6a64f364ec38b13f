// mannequin render --mannequin DIR [--data DATA] [--step K | --sheet N] --out PNG
//   [--width W --height H] [--patches DIR] [--targets DATA] [--video V [--fps F] [--stride K]]
//   [--residuals REPORT.json] [--torques T.json]
// PNG previews (front and side views) of one step, a contact sheet of N steps, a video of
// every (stride-th) step, and a residual bar chart of an alignment report.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>

#include "app/commands.h"
#include "app/file_options.h"
#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/mesh/animation_export.h"
#include "io/progress.h"
#include "io/render/mannequin_render.h"
#include "io/render/posed_scene.h"
#include "io/render/torques_chart.h"

namespace mannequin::app {

void AddRenderCommand(CLI::App& root, int& exit_code) {
  struct Options {
    std::string mannequin, data, out, video, residuals, patches, targets, torques;
    int step = 0;
    int sheet = 0;
    int stride = 1;
    double fps = 25.0;
    RenderOptions render;
  };
  auto options = std::make_shared<Options>();
  CLI::App* cmd = root.add_subcommand(
      "render",
      "PNG previews (front and side views), contact sheets, videos and residual bar charts");
  cmd->add_option("--mannequin", options->mannequin, "Directory with the 15 <segment>.seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option("--data", options->data, "Animation data file: pose the mannequin by it")
      ->check(ExistingFileCheck());
  auto* step = cmd->add_option("--step", options->step, "Data time step to render (0-based)")
                   ->capture_default_str();
  cmd->add_option("--sheet", options->sheet, "Contact sheet of N evenly spaced steps")
      ->excludes(step);
  cmd->add_option("--out", options->out, "PNG to write (the view, sheet or residual chart)");
  cmd->add_option("--width", options->render.width, "Image width, pixels")->capture_default_str();
  cmd->add_option("--height", options->render.height, "Image height, pixels")
      ->capture_default_str();
  cmd->add_option("--patches", options->patches, "Directory of patch .seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option("--targets", options->targets,
                  "Data file of alignment targets (joint centres 1-14) drawn as crosses")
      ->check(ExistingFileCheck());
  cmd->add_option("--video", options->video, "Video of every stride-th step (.mp4 or .avi)");
  cmd->add_option("--fps", options->fps, "Video frames per second")->capture_default_str();
  cmd->add_option("--stride", options->stride, "Video: use every K-th step")->capture_default_str();
  cmd->add_option("--residuals", options->residuals,
                  "Alignment report JSON: bar chart of joints[].error (to --out, or to "
                  "<out>_residuals.png when a mannequin is rendered too)")
      ->check(ExistingFileCheck());
  cmd->add_option("--torques", options->torques,
                  "Torques JSON of `mannequin torques`: line chart of the clothing's torques over "
                  "the motion (to --out, or to <out>_torques.png when a mannequin is rendered too)")
      ->check(ExistingFileCheck());
  cmd->callback([options, &exit_code] {
    Options& o = *options;
    o.render.Check();
    if (o.mannequin.empty() && o.residuals.empty() && o.torques.empty())
      throw Error(ErrorLocation{"", 0, "--mannequin"},
                  "needed (unless only --residuals or --torques is given)");
    if (o.out.empty() && o.video.empty())
      throw Error(ErrorLocation{"", 0, "--out"}, "needed (or --video)");
    if (!o.video.empty()) {
      const std::string extension = std::filesystem::path(o.video).extension().string();
      if (extension != ".mp4" && extension != ".avi")
        throw Error(ErrorLocation{o.video, 0, "--video"}, "expected a .mp4 or .avi file name");
    }
    std::vector<std::string> written;

    if (!o.residuals.empty()) {
      std::string path = o.out;
      if (!o.mannequin.empty() || path.empty()) {
        const std::filesystem::path base(o.out.empty() ? o.video : o.out);
        path = (base.parent_path() / (base.stem().string() + "_residuals.png")).string();
      }
      const ResidualChart chart = ReadResidualReport(o.residuals);
      WritePng(path, RenderResidualChart(chart, o.render.width, std::max(o.render.height, 120)));
      written.push_back(path);
    }

    if (!o.torques.empty()) {
      std::string path = o.out;
      if (!o.mannequin.empty() || !o.residuals.empty() || path.empty()) {
        const std::filesystem::path base(o.out.empty() ? o.video : o.out);
        path = (base.parent_path() / (base.stem().string() + "_torques.png")).string();
      }
      const TorqueChartData chart = ReadTorqueChartData(o.torques);
      WritePng(path, RenderTorqueChart(chart, std::max(o.render.width, 320),
                                       std::max(o.render.height, 200)));
      written.push_back(path);
    }

    if (!o.mannequin.empty()) {
      const AnimationParts parts = LoadAnimationParts(o.mannequin, o.patches);
      std::optional<ControlPointSeries> data, targets;
      if (!o.data.empty()) data = ReadDataFile(o.data);
      if (!o.targets.empty()) targets = ReadDataFile(o.targets);
      const ControlPointSeries* data_ptr = data ? &*data : nullptr;
      const ControlPointSeries* targets_ptr = targets ? &*targets : nullptr;
      if (o.sheet < 0) throw Error(ErrorLocation{"", 0, "--sheet"}, "must be 1 or more");
      const PosedSceneMaker maker(parts, data_ptr, {}, targets_ptr);
      if (o.step < 0 || o.step >= maker.StepCount())
        throw Error(ErrorLocation{o.data, 0, "--step"},
                    "step " + std::to_string(o.step) + " is not among the " +
                        std::to_string(maker.StepCount()) + " time steps (0-based)");

      if (!o.out.empty()) {
        if (o.sheet > 0) {
          const int n = std::min(o.sheet, maker.StepCount());
          std::vector<std::unique_ptr<PosedScene>> posed;
          std::vector<RenderScene> scenes;
          for (int i = 0; i < n; ++i) {
            const int k =
                n == 1
                    ? 0
                    : static_cast<int>(std::lround(double(i) * (maker.StepCount() - 1) / (n - 1)));
            posed.push_back(maker.Scene(k));
            scenes.push_back(posed.back()->scene);
          }
          WritePng(o.out, RenderContactSheet(scenes, o.render));
        } else {
          WritePng(o.out, RenderScene8(maker.Scene(o.step)->scene, o.render));
        }
        written.push_back(o.out);
      }

      if (!o.video.empty()) {
        AnimationOptions stride;
        stride.stride = o.stride;
        const PosedSceneMaker video_maker(parts, data_ptr, stride, targets_ptr);
        // One scale for every frame, from up to 20 evenly spaced steps.
        std::vector<std::unique_ptr<PosedScene>> sample;
        std::vector<RenderScene> sample_scenes;
        const int count = video_maker.StepCount();
        const int samples = std::min(count, 20);
        for (int i = 0; i < samples; ++i) {
          sample.push_back(video_maker.Scene(samples == 1 ? 0 : i * (count - 1) / (samples - 1)));
          sample_scenes.push_back(sample.back()->scene);
        }
        RenderOptions frame_options = o.render;
        frame_options.pixels_per_metre = FitScale(sample_scenes, o.render);
        ProgressBar progress("rendering video", count);
        WriteVideo(
            o.video, count,
            [&](int k) {
              progress.Update(k + 1);
              return RenderScene8(video_maker.Scene(k)->scene, frame_options);
            },
            cv::Size(o.render.width, o.render.height), o.fps);
        progress.Finish();
        written.push_back(o.video);
      }
    }
    for (const auto& path : written) std::cout << "wrote " << path << "\n";
    exit_code = 0;
  });
}

}  // namespace mannequin::app
