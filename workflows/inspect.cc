#include "workflows/inspect.h"

#include "core/error.h"
#include "io/mocap/map_lookup.h"
#include "workflows/shipped_data.h"

namespace mannequin {

InspectResult RunInspect(const InspectRequest& request, const WorkflowLog& log) {
  InspectResult result;
  result.recording = ReadMocapFile(request.file, request.read, &result.warnings);
  if (!request.map.empty())
    result.map = JointMapFor(ResolveMap(request.map), result.recording, {}, &result.warnings);
  log.Warnings(result.warnings);
  if (!request.frames) return result;
  const FrameRange::Resolved range = [&] {
    try {
      return request.frames->Resolve(result.recording.frame_count, request.frames_flag);
    } catch (const Error& e) {
      throw Error(request.file + ": " + e.what());
    }
  }();
  for (int f = range.begin; f < range.end; ++f) result.frames.push_back(f);
  return result;
}

}  // namespace mannequin
