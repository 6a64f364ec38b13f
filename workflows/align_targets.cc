#include "workflows/align_targets.h"

#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/map_lookup.h"
#include "io/mocap/mocap_file.h"
#include "workflows/capture_floor.h"

namespace mannequin {
namespace {

AlignTargets MocapTargets(const std::string& targets, const std::string& map_path,
                          const FrameRange& frame, std::vector<std::string>& reader_warnings) {
  const MocapRecording recording = ReadMocapFile(targets, {}, &reader_warnings);
  const MocapJointMap map = JointMapFor(map_path, recording, {}, &reader_warnings);
  if (recording.frame_count < 1) {
    throw Error(ErrorLocation{targets, 0, "frames"}, "the file holds no frame");
  }
  AlignTargets out;
  out.frame = frame.Resolve(recording.frame_count, "--frame").begin;
  const MocapControlPoints points = ComputeMocapControlPoints(recording, map, {out.frame});
  for (int n = 1; n <= kControlPointCount; ++n) {
    if (points.IsMissing(0, n)) {
      throw Error(ErrorLocation{targets, 0, std::string(ControlPointName(n))},
                  "control point missing in frame " + std::to_string(out.frame) +
                      " (a label it reads is missing)");
    }
  }
  out.joints = JointTargetsFromSeries(points.series, 0);
  out.mocap = true;
  out.source = MotionSource::kMocap;
  out.orientation_warnings = points.orientation.warnings;
  // The vertical and heading found from this trial's data (the map's axes only check them).
  out.floor_height = CaptureFloorHeight(
      recording, points.orientation.scan_from_source * SourceMetresPerUnit(map, recording));
  return out;
}

AlignTargets DataFileTargets(const std::string& targets, const FrameRange& frame) {
  const ControlPointSeries series = ReadDataFile(targets);
  AlignTargets out;
  out.frame = frame.Resolve(series.StepCount(), "--frame").begin;
  try {
    out.joints = JointTargetsFromSeries(series, out.frame);
  } catch (const Error& e) {
    throw Error(ErrorLocation{targets, out.frame + 1, "control points"}, e.problem());
  }
  // The sidecar's provenance: control-points --from mocap fits like the --map route (scaled,
  // on the capture's floor); dh or unstated keeps the scan's proportions.
  out.source = series.source;
  out.mocap = series.source == MotionSource::kMocap;
  if (out.mocap) out.floor_height = series.floor_z;
  return out;
}

}  // namespace

AlignTargets ReadAlignTargets(const std::string& targets, const std::string& map_path,
                              const FrameRange& frame, std::vector<std::string>& reader_warnings) {
  return map_path.empty() ? DataFileTargets(targets, frame)
                          : MocapTargets(targets, map_path, frame, reader_warnings);
}

}  // namespace mannequin
