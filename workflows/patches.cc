#include "workflows/patches.h"

#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "retarget/group_motion.h"
#include "workflows/animation_parts.h"

namespace mannequin {
namespace {

// The group motions of the request's data over the frames it uses; unset without data.
std::optional<GroupMotion> MotionToFit(const PatchesRequest& request) {
  if (request.data.empty()) {
    if (request.frames || request.stride != 1 || request.rest_frame)
      throw Error(ErrorLocation{"", 0, "--frames"}, "needs --data (the motion to fit against)");
    return std::nullopt;
  }
  AnimationOptions animation;
  animation.stride = request.stride;
  animation.frames = request.frames.value_or(FrameRange::All());
  const ControlPointSeries data = ReadDataFile(request.data);
  SetRestStep(animation, request.rest_frame, data.StepCount());
  return GroupMotionOf(data, animation);
}

}  // namespace

PatchesResult RunPatches(const PatchesRequest& request, const WorkflowLog&) {
  const MannequinSegments segments = ReadMannequinDirectory(request.mannequin);
  const std::optional<GroupMotion> motion = MotionToFit(request);
  PatchesResult result{
      request.mannequin,
      request.out,
      request.patches,
      GeneratePatches(segments, request.patches, nullptr, motion ? &*motion : nullptr),
      request.data,
      motion ? static_cast<int>(motion->world_from_rest.size()) : 0};
  std::filesystem::create_directories(request.out);
  for (const JointPatch& p : result.patches) {
    WriteSegmentFile((std::filesystem::path(request.out) / (p.name + ".seg")).string(), p.segment);
  }
  if (!request.report.empty()) WriteStringAtomically(request.report, PatchesJson(result));
  return result;
}

std::vector<WorkflowOutput> PatchesOutputs(const PatchesRequest& request) {
  return NonEmptyOutputs({{"patches", request.out}, {"report", request.report}});
}

}  // namespace mannequin
