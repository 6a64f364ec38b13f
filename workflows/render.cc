#include "workflows/render.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <sstream>

#include "batch/cli_outputs.h"
#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/progress.h"
#include "io/render/torques_chart.h"
#include "workflows/animation_parts.h"
#include "workflows/posed_scene.h"

namespace mannequin {
namespace {

// Where a chart goes: --out when it is drawn alone, else beside --out (or the video).
std::string ChartPath(const RenderRequest& request, bool alone, const char* suffix) {
  if (alone && !request.out.empty()) return request.out;
  return cli::BesideOutput(request.out.empty() ? request.video : request.out, suffix);
}

std::string ResidualChartPath(const RenderRequest& request) {
  return ChartPath(request, request.mannequin.empty(), cli::kResidualChartSuffix);
}

std::string TorqueChartPath(const RenderRequest& request) {
  return ChartPath(request, request.mannequin.empty() && request.residuals.empty(),
                   cli::kTorqueChartSuffix);
}

void CheckRequest(const RenderRequest& request) {
  request.render.Check();
  if (request.mannequin.empty() && request.residuals.empty() && request.torques.empty())
    throw Error(ErrorLocation{"", 0, "--mannequin"},
                "needed (unless only --residuals or --torques is given)");
  if (request.out.empty() && request.video.empty())
    throw Error(ErrorLocation{"", 0, "--out"}, "needed (or --video)");
  if (!request.video.empty()) {
    const std::string extension = std::filesystem::path(request.video).extension().string();
    if (extension != ".mp4" && extension != ".webm" && extension != ".avi")
      throw Error(ErrorLocation{request.video, 0, "--video"},
                  "expected a .mp4, .webm or .avi file name");
  }
}

// The motion and the targets read, both stood on the floor animate's outputs of it use.
struct PosedInputs {
  AnimationParts parts;
  std::optional<ControlPointSeries> data, targets;
  AnimationOptions range;
};

PosedInputs ReadPosedInputs(const RenderRequest& request) {
  PosedInputs in;
  in.parts = LoadAnimationParts(request.mannequin, request.patches);
  if (!request.data.empty()) in.data = ReadDataFile(request.data);
  if (!request.targets.empty()) in.targets = ReadDataFile(request.targets);
  if (request.sheet < 0) throw Error(ErrorLocation{"", 0, "--sheet"}, "must be 1 or more");
  in.range.frames = request.frames;
  if (!in.data) return in;
  // The meshes stay in the aligned frame's posture whatever frames are drawn, so every drawn
  // frame is posed from it (not from the first drawn frame).
  SetRestStep(in.range, request.rest_frame, in.data->StepCount());
  // The same floor as animate's outputs of this motion, whatever frames are drawn.
  const FloorShift floor = ChooseFloorShift(in.parts, *in.data, in.range, request.floor);
  ApplyFloorShift(floor, in.parts, *in.data);
  if (in.targets)  // drawn against the same ground
    for (Eigen::Vector3d& p : in.targets->points) p.z() += floor.shift_z;
  return in;
}

const ControlPointSeries* Pointer(const std::optional<ControlPointSeries>& series) {
  return series ? &*series : nullptr;
}

// "0, 40, 80": the data frames of used steps.
std::string FrameText(const PosedSceneMaker& maker, const std::vector<int>& used) {
  std::string text;
  for (int k : used) text += (text.empty() ? "" : ", ") + std::to_string(maker.DataStep(k));
  return text;
}

// A contact sheet of `sheet` evenly spaced steps.
std::string WriteSheet(const RenderRequest& request, const PosedSceneMaker& maker) {
  const int n = std::min(request.sheet, maker.StepCount());
  std::vector<std::unique_ptr<PosedScene>> posed;
  std::vector<RenderScene> scenes;
  std::vector<int> used;
  for (int i = 0; i < n; ++i) {
    const int k =
        n == 1 ? 0 : static_cast<int>(std::lround(double(i) * (maker.StepCount() - 1) / (n - 1)));
    posed.push_back(maker.Scene(k));
    scenes.push_back(posed.back()->scene);
    used.push_back(k);
  }
  WritePng(request.out, RenderContactSheet(scenes, request.render));
  return request.out + " (frames " + FrameText(maker, used) + ")";
}

// One scale for every frame of a video, from up to 20 evenly spaced steps.
double VideoScale(const PosedSceneMaker& maker, const RenderOptions& render) {
  std::vector<std::unique_ptr<PosedScene>> sample;
  std::vector<RenderScene> sample_scenes;
  const int count = maker.StepCount();
  const int samples = std::min(count, 20);
  for (int i = 0; i < samples; ++i) {
    sample.push_back(maker.Scene(samples == 1 ? 0 : i * (count - 1) / (samples - 1)));
    sample_scenes.push_back(sample.back()->scene);
  }
  return FitScale(sample_scenes, render);
}

std::string WriteMannequinVideo(const RenderRequest& request, const PosedInputs& in,
                                const WorkflowLog& log) {
  AnimationOptions stride = in.range;
  stride.stride = request.stride;
  const PosedSceneMaker maker(in.parts, Pointer(in.data), stride, Pointer(in.targets));
  // Real time: the data's rate divided by the stride.
  const double fps =
      in.data ? MotionRate(request.fps, *in.data, request.data, log) / request.stride : 25.0;
  RenderOptions frame_options = request.render;
  frame_options.pixels_per_metre = VideoScale(maker, request.render);
  const int count = maker.StepCount();
  ProgressBar progress("rendering video", count);
  WriteVideo(
      request.video, count,
      [&](int k) {
        progress.Update(k + 1);
        return RenderScene8(maker.Scene(k)->scene, frame_options);
      },
      ImageSize{request.render.width, request.render.height}, fps);
  progress.Finish();
  std::ostringstream what;
  what << request.video << " (" << VideoCodecName(request.video) << ", " << count << " frames "
       << maker.DataStep(0) << ".." << maker.DataStep(count - 1) << " at " << fps
       << " fps: " << count / fps << " s)";
  return what.str();
}

void RenderMannequin(const RenderRequest& request, const WorkflowLog& log,
                     std::vector<std::string>& written) {
  const PosedInputs in = ReadPosedInputs(request);
  const PosedSceneMaker maker(in.parts, Pointer(in.data), in.range, Pointer(in.targets));
  if (!request.out.empty() && request.sheet > 0) {
    written.push_back(WriteSheet(request, maker));
  } else if (!request.out.empty()) {
    WritePng(request.out, RenderScene8(maker.Scene(0)->scene, request.render));
    written.push_back(request.out + (in.data ? " (frame " + FrameText(maker, {0}) + ")" : ""));
  }
  if (!request.video.empty()) written.push_back(WriteMannequinVideo(request, in, log));
}

}  // namespace

RenderResult RunRender(const RenderRequest& request, const WorkflowLog& log) {
  CheckRequest(request);
  RenderResult result;
  // The residual chart is read and drawn first, as before (its errors come first); its PNG
  // (~17 ms of CPU at 1200 x 800) is encoded and written on another thread while the mannequin
  // renders: the demo's render step ends its critical path. A future of std::async waits in
  // its destructor, so the chart is written whatever the mannequin's rendering throws.
  std::future<void> chart_written;
  if (!request.residuals.empty()) {
    const std::string path = ResidualChartPath(request);
    const ResidualChart chart = ReadResidualReport(request.residuals);
    chart_written =
        std::async(std::launch::async,
                   [path, image = RenderResidualChart(chart, request.render.width,
                                                      std::max(request.render.height, 120))] {
                     WritePng(path, image);
                   });
    result.written.push_back(path);
  }
  if (!request.torques.empty()) {
    const std::string path = TorqueChartPath(request);
    const TorqueChartData chart = ReadTorqueChartData(request.torques);
    WritePng(path, RenderTorqueChart(chart, std::max(request.render.width, 320),
                                     std::max(request.render.height, 200)));
    result.written.push_back(path);
  }
  if (!request.mannequin.empty()) RenderMannequin(request, log, result.written);
  if (chart_written.valid()) chart_written.get();  // rethrows what writing the chart threw
  return result;
}

std::vector<WorkflowOutput> RenderOutputs(const RenderRequest& request) {
  std::vector<WorkflowOutput> outputs;
  if (!request.residuals.empty()) outputs.push_back({"residual chart", ResidualChartPath(request)});
  if (!request.torques.empty()) outputs.push_back({"torque chart", TorqueChartPath(request)});
  if (!request.mannequin.empty()) {
    outputs.push_back({request.sheet > 0 ? "contact sheet" : "view", request.out});
    outputs.push_back({"video", request.video});
  }
  return NonEmptyOutputs(outputs);
}

}  // namespace mannequin
