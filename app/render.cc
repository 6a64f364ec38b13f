// mannequin render --mannequin DIR [--data DATA] [--frame K | --frames A:B] [--sheet N]
//   --out PNG [--width W --height H] [--patches DIR] [--targets DATA]
//   [--video V.mp4|V.webm [--fps F] [--stride K]] [--residuals REPORT.json]
//   [--torques T.json] [--rest-frame R]
// PNG previews (front and side views) of one frame, a contact sheet of N frames, a video of
// every (stride-th) frame at the data's rate, and a residual bar chart of an alignment report.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "app/command.h"
#include "app/commands.h"
#include "app/conventions.h"
#include "app/file_options.h"
#include "batch/cli_flags.h"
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
    FrameFlags frames;
    int sheet = 0;
    int stride = 1;
    RestFrameFlag rest;  // data frame the mannequin's meshes are posed in (default 0)
    double fps = 0.0;
    std::string floor = "auto";
    RenderOptions render;
  };
  const auto [cmd, options] = AddCommand<Options>(
      root, cli::kRenderCommand,
      "PNG previews (front and side views), contact sheets, videos and residual bar charts");
  cmd->add_option(cli::kMannequin, options->mannequin, "Directory with the 15 <segment>.seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option(cli::kData, options->data, "Animation data file: pose the mannequin by it")
      ->check(ExistingFileCheck());
  options->frames.AddTo(cmd,
                        " of the data: --frame is the PNG's frame (default: the first); "
                        "--frames limits the sheet and the video");
  options->rest.AddTo(cmd, "0, the frame `align` fits by default");
  cmd->add_option(cli::kSheet, options->sheet, "Contact sheet of N evenly spaced frames");
  RetireFlag(cmd, "--step", "--frame K");
  cmd->add_option(cli::kOut, options->out, "PNG to write (the view, sheet or residual chart)");
  cmd->add_option("--width", options->render.width, "Image width, pixels")->capture_default_str();
  cmd->add_option("--height", options->render.height, "Image height, pixels")
      ->capture_default_str();
  cmd->add_option("--floor", options->floor,
                  "With --data: auto stands the motion on z = 0 as animate does (the capture's "
                  "floor, else the lowest sole); keep: the data's heights")
      ->check(CLI::IsMember({"auto", "keep"}))
      ->capture_default_str();
  cmd->add_option(cli::kPatches, options->patches, "Directory of patch .seg files")
      ->check(ExistingDirectoryCheck());
  cmd->add_option(cli::kTargets, options->targets,
                  "Data file of alignment targets (joint centres 1-14) drawn as crosses")
      ->check(ExistingFileCheck());
  cmd->add_option("--video", options->video,
                  "Video of every stride-th frame: .mp4 (H.264) or .webm (VP9), which browsers "
                  "play; .avi (Motion JPEG)");
  cmd->add_option("--fps", options->fps,
                  "Frames per second of the data (default: the data's own rate, DATA.meta); the "
                  "video plays at fps / stride, in real time")
      ->check(CLI::PositiveNumber);
  cmd->add_option(cli::kStride, options->stride, "Video: use every K-th frame")
      ->capture_default_str();
  cmd->add_option(cli::kResiduals, options->residuals,
                  "Alignment report JSON: bar chart of joints[].error (to --out, or to "
                  "<out>_residuals.png when a mannequin is rendered too)")
      ->check(ExistingFileCheck());
  cmd->add_option("--torques", options->torques,
                  "Torques JSON of `mannequin torques`: line chart of the clothing's torques over "
                  "the motion (to --out, or to <out>_torques.png when a mannequin is rendered too)")
      ->check(ExistingFileCheck());
  OnRun(cmd, options, exit_code, [](Options& o) {
    o.render.Check();
    if (o.mannequin.empty() && o.residuals.empty() && o.torques.empty())
      throw Error(ErrorLocation{"", 0, "--mannequin"},
                  "needed (unless only --residuals or --torques is given)");
    if (o.out.empty() && o.video.empty())
      throw Error(ErrorLocation{"", 0, "--out"}, "needed (or --video)");
    if (!o.video.empty()) {
      const std::string extension = std::filesystem::path(o.video).extension().string();
      if (extension != ".mp4" && extension != ".webm" && extension != ".avi")
        throw Error(ErrorLocation{o.video, 0, "--video"},
                    "expected a .mp4, .webm or .avi file name");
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
      AnimationParts parts = LoadAnimationParts(o.mannequin, o.patches);
      std::optional<ControlPointSeries> data, targets;
      if (!o.data.empty()) data = ReadDataFile(o.data);
      if (!o.targets.empty()) targets = ReadDataFile(o.targets);
      const ControlPointSeries* data_ptr = data ? &*data : nullptr;
      const ControlPointSeries* targets_ptr = targets ? &*targets : nullptr;
      if (o.sheet < 0) throw Error(ErrorLocation{"", 0, "--sheet"}, "must be 1 or more");
      if (data_ptr == nullptr && (!o.frames.frame.empty() || !o.frames.frames.empty()))
        throw Error(ErrorLocation{"", 0, o.frames.frame.empty() ? "--frames" : "--frame"},
                    "needs --data (the mannequin alone has one pose)");
      AnimationOptions range;
      range.frames = o.frames.Range();
      // The meshes stay in the aligned frame's posture whatever frames are drawn, so every
      // drawn frame is posed from it (not from the first drawn frame).
      if (data_ptr != nullptr) o.rest.ApplyTo(range, data_ptr->StepCount(), 0);
      if (data) {
        // The same floor as animate's outputs of this motion, whatever frames are drawn.
        const FloorShift floor = ChooseFloorShift(parts, *data, range, ParseFloorMode(o.floor));
        ApplyFloorShift(floor, parts, *data);
        if (targets)  // drawn against the same ground
          for (Eigen::Vector3d& p : targets->points) p.z() += floor.shift_z;
      }
      const PosedSceneMaker maker(parts, data_ptr, range, targets_ptr);
      const auto frame_text = [&maker](const std::vector<int>& used) {
        std::string text;
        for (int k : used) text += (text.empty() ? "" : ", ") + std::to_string(maker.DataStep(k));
        return text;
      };

      if (!o.out.empty()) {
        if (o.sheet > 0) {
          const int n = std::min(o.sheet, maker.StepCount());
          std::vector<std::unique_ptr<PosedScene>> posed;
          std::vector<RenderScene> scenes;
          std::vector<int> used;
          for (int i = 0; i < n; ++i) {
            const int k =
                n == 1
                    ? 0
                    : static_cast<int>(std::lround(double(i) * (maker.StepCount() - 1) / (n - 1)));
            posed.push_back(maker.Scene(k));
            scenes.push_back(posed.back()->scene);
            used.push_back(k);
          }
          WritePng(o.out, RenderContactSheet(scenes, o.render));
          written.push_back(o.out + " (frames " + frame_text(used) + ")");
        } else {
          WritePng(o.out, RenderScene8(maker.Scene(0)->scene, o.render));
          written.push_back(o.out + (data_ptr ? " (frame " + frame_text({0}) + ")" : ""));
        }
      }

      if (!o.video.empty()) {
        AnimationOptions stride = range;
        stride.stride = o.stride;
        const PosedSceneMaker video_maker(parts, data_ptr, stride, targets_ptr);
        // Real time: the data's rate divided by the stride.
        const double video_fps =
            data_ptr ? OutputRate(o.fps, data_ptr->rate_hz, o.data) / o.stride : 25.0;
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
            cv::Size(o.render.width, o.render.height), video_fps);
        progress.Finish();
        std::ostringstream what;
        what << o.video << " (" << VideoCodecName(o.video) << ", " << count << " frames "
             << video_maker.DataStep(0) << ".." << video_maker.DataStep(count - 1) << " at "
             << video_fps << " fps: " << count / video_fps << " s)";
        written.push_back(what.str());
      }
    }
    for (const auto& path : written) std::cout << "wrote " << path << "\n";
    return 0;
  });
}

}  // namespace mannequin::app
