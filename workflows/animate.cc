#include "workflows/animate.h"

#include <filesystem>

#include "core/error.h"
#include "io/legacy/control_file.h"
#include "io/legacy/data_file.h"
#include "io/mesh/node_rates_export.h"
#include "retarget/animator.h"
#include "retarget/node_rates.h"
#include "workflows/animation_parts.h"
#include "workflows/animator_frames.h"

namespace mannequin {
namespace {

// The parts of the mannequin folder, or of the control file (whose counts must match the
// data's; its stride is the default).
AnimationParts LoadParts(const AnimateRequest& request, const ControlPointSeries& data,
                         AnimationOptions& animation) {
  if (request.control.empty()) return LoadAnimationParts(request.mannequin, request.patches);
  const AnimationControl control = ReadControlFile(request.control);
  if (control.control_point_count != data.point_count || control.time_steps != data.StepCount())
    throw Error(ErrorLocation{request.control, 1, "counts"},
                "says " + std::to_string(control.control_point_count) + " control points x " +
                    std::to_string(control.time_steps) + " time steps, but " + request.data +
                    " has " + std::to_string(data.point_count) + " x " +
                    std::to_string(data.StepCount()));
  if (!request.stride) animation.stride = control.stride;
  return LoadControlParts(request.control, request.mannequin, request.patches);
}

// Velocities use the data's own time step (1/fps), not the stride.
AnimationExportSummary WriteRates(const AnimateRequest& request, const RigidAnimator& animator,
                                  const ControlPointSeries& data, const AnimationParts& parts,
                                  double rate_hz) {
  NodeRateOptions rate_options;
  rate_options.fps = rate_hz;
  rate_options.accelerations = request.accelerations;
  const NodeRates rates(animator, data, rate_options);
  NodeRatesExportOptions rates_export;
  rates_export.format = request.format;
  return WriteNodeRates(request.out, AnimatorFrames(animator), NodeRatesFrames(rates),
                        parts.segments, rates_export);
}

}  // namespace

AnimateResult RunAnimate(const AnimateRequest& request, const WorkflowLog& log) {
  if (request.control.empty() && request.mannequin.empty())
    throw Error(ErrorLocation{"", 0, "--mannequin"}, "needed (or --control)");
  AnimationExportOptions export_options;
  export_options.format = request.format;
  export_options.gltf_layout = request.layout;
  AnimationOptions animation;
  animation.frames = request.frames;
  if (request.stride) animation.stride = *request.stride;
  ControlPointSeries data = ReadDataFile(request.data);
  SetRestStep(animation, request.rest_frame, data.StepCount());
  export_options.rate_hz = MotionRate(request.fps, data, request.data, log);
  export_options.Check();
  AnimationParts parts = LoadParts(request, data, animation);
  RigidAnimator animator = [&] {
    try {
      export_options.floor = ChooseFloorShift(parts, data, animation, request.floor);
      ApplyFloorShift(export_options.floor, parts, data);
      return RigidAnimator(ToAnimatedParts(parts), data, animation);
    } catch (const Error& e) {
      throw Error(request.data + ": " + e.what());
    }
  }();
  AnimateResult result;
  result.animation =
      WriteAnimation(request.out, AnimatorFrames(animator), parts.segments, export_options);
  if (request.velocities || request.accelerations)
    result.rates = WriteRates(request, animator, data, parts, export_options.rate_hz);
  result.floor = export_options.floor;
  result.rate_hz = export_options.rate_hz;
  result.part_count = animator.PartCount();
  result.node_count = animator.NodeCount();
  result.first_frame = animator.DataStep(0);
  result.last_frame = animator.DataStep(animator.StepCount() - 1);
  return result;
}

std::vector<WorkflowOutput> AnimateOutputs(const AnimateRequest& request) {
  const bool gltf = request.format == AnimationFormat::kGltf;
  std::vector<WorkflowOutput> outputs = {
      {"animation", gltf ? AnimationGlbPath(request.out) : request.out}};
  if (request.velocities || request.accelerations) {
    const std::string folder =
        gltf ? std::filesystem::path(AnimationGlbPath(request.out)).parent_path().string()
             : request.out;
    outputs.push_back({"node rates", folder});
  }
  return NonEmptyOutputs(outputs);
}

std::string BlenderSceneCommand() {
  return std::string("blender -b --python ") + MANNEQUIN_SOURCE_DIR +
         "/scripts/blender/mannequin_scene.py -- OUT/mannequin.glb [--out SCENE.blend]"
         " [--generate tube|sheet | --garment G.obj] [--frames A:B] (docs/cloth.md)\n";
}

}  // namespace mannequin
