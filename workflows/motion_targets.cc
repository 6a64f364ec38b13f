#include "workflows/motion_targets.h"

#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/map_lookup.h"
#include "io/mocap/mocap_file.h"
#include "retarget/mocap_control_points.h"

namespace mannequin {

MotionControlPoints ReadMotionControlPoints(const std::string& targets, const std::string& map_path,
                                            const FrameRange& frames) {
  MotionControlPoints out;
  if (!map_path.empty()) {
    const MocapRecording recording = ReadMocapFile(targets);
    const MocapJointMap map = JointMapFor(map_path, recording, {});
    const FrameRange::Resolved range = frames.Resolve(recording.frame_count);
    std::vector<int> numbers;
    for (int f = range.begin; f < range.end; ++f) numbers.push_back(f);
    MocapControlPoints points = ComputeMocapControlPoints(recording, map, numbers);
    out.series = std::move(points.series);
    out.series.rate_hz = recording.rate_hz;  // the motion's rate travels with it (SPEC 7.1)
    out.source_frames = std::move(points.source_frames);
    out.missing = std::move(points.missing);
    return out;
  }
  const ControlPointSeries all = ReadDataFile(targets);
  const FrameRange::Resolved range = frames.Resolve(all.StepCount());
  out.series.point_count = all.point_count;
  out.series.rate_hz = all.rate_hz;
  out.series.source = all.source;
  out.series.floor_z = all.floor_z;
  for (int f = range.begin; f < range.end; ++f) {
    out.source_frames.push_back(f);
    for (int n = 1; n <= all.point_count; ++n) out.series.points.push_back(all.At(f, n));
  }
  return out;
}

CalibrationTargets ReadCalibrationTargets(const std::string& targets, const std::string& map_path,
                                          const FrameRange& frames) {
  const MotionControlPoints points = ReadMotionControlPoints(targets, map_path, frames);
  try {
    return TargetsOfSeries(points.series, points.source_frames, points.missing);
  } catch (const Error& e) {
    throw Error(ErrorLocation{targets, 0, e.where().field}, e.problem());
  }
}

}  // namespace mannequin
