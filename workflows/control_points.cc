#include "workflows/control_points.h"

#include "core/error.h"
#include "io/legacy/data_file.h"
#include "io/mocap/auto_map.h"
#include "io/mocap/joint_map.h"
#include "io/mocap/map_lookup.h"
#include "io/mocap/map_table.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/report/inspect_report.h"
#include "retarget/dh_control_points.h"
#include "workflows/capture_floor.h"
#include "workflows/shipped_data.h"

namespace mannequin {
namespace {

// The same path as `mannequin fk --out` (io/model + retarget/dh_control_points): all 24
// control points in scan axes, every stride-th step.
ControlPointsResult FromDh(const ControlPointsRequest& request) {
  if (request.model.empty() || request.angles.empty()) {
    throw Error(ErrorLocation{"", 0, "--from dh"}, "needs --model M.yaml and --angles H");
  }
  DhControlPointOptions fk;
  fk.stride = request.stride;
  fk.frames = request.frames;
  fk.points = DhPointSelection::kAll;
  fk.Check();
  const DhModel model = ReadDhModelFile(request.model);
  const JointAngleHistory history = ReadJointAngleHistory(request.angles, model);
  DhControlPointResult points = DhControlPoints(model, history, fk);
  WriteDataFile(request.out, points.series);
  return {std::move(points.series), std::move(points.steps), request.angles, "", "", "", {}};
}

ControlPointsResult FromMocap(const ControlPointsRequest& request, const WorkflowLog& log) {
  if (request.mocap.empty() || request.map.empty()) {
    throw Error(ErrorLocation{"", 0, "--from mocap"}, "needs --input FILE and --map MAP.yaml");
  }
  MocapConversionOptions conversion;
  conversion.gaps = request.gaps;
  conversion.first_frame = request.frames.begin.value_or(0);
  conversion.last_frame = request.frames.end.value_or(-1);
  conversion.stride = request.stride;
  conversion.Check();
  const std::string map_path = ResolveMap(request.map);  // a bad --map is told before the file
  std::vector<std::string> warnings;
  const MocapRecording recording = ReadMocapFile(request.mocap, request.read, &warnings);
  const MocapJointMap map = JointMapFor(map_path, recording, {}, &warnings);
  log.Warnings(warnings);
  ControlPointsResult result;
  result.input = request.mocap;
  if (request.map == kAutoMapName) result.map_table = MapTableText(map, recording);
  MocapConversion converted = ConvertMocap(recording, map, conversion);
  result.orientation_warnings = converted.points.orientation.warnings;
  // The sidecar says "mocap" (align then scales) and where the capture's floor is.
  converted.points.series.floor_z =
      CaptureFloorHeight(recording, converted.points.orientation.scan_from_source *
                                        SourceMetresPerUnit(map, recording));
  WriteDataFile(request.out, converted.points.series);
  result.orientation_text = MocapOrientationText(converted.points.orientation);
  result.gap_text = GapStatisticsText(recording, converted.gaps);
  result.series = std::move(converted.points.series);
  result.source_frames = std::move(converted.points.source_frames);
  return result;
}

}  // namespace

ControlPointsResult RunControlPoints(const ControlPointsRequest& request, const WorkflowLog& log) {
  return request.from == ControlPointSource::kDh ? FromDh(request) : FromMocap(request, log);
}

std::vector<WorkflowOutput> ControlPointsOutputs(const ControlPointsRequest& request) {
  if (request.out.empty()) return {};
  return {{"data", request.out}, {"data sidecar", DataFileSidecarPath(request.out)}};
}

}  // namespace mannequin
