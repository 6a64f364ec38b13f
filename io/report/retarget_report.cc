#include "io/report/retarget_report.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "io/report/align_report.h"
#include "io/report/ik_report.h"

namespace mannequin {
namespace {

using nlohmann::json;

json CalibrationJson(const LinkLengthResult& fit) {
  json lengths = json::object();
  for (const FittedLength& l : fit.lengths) lengths[l.name] = l.fitted;
  return {{"rms", fit.rms}, {"max", fit.max}, {"frames", fit.frames.size()}, {"lengths", lengths}};
}

json FiguresJson(const FootFigures& f) {
  return {{"skating", f.skating},
          {"skating_right", f.skating_per_foot[0]},
          {"skating_left", f.skating_per_foot[1]},
          {"floor_penetration", f.floor_penetration},
          {"stances", f.stance_count}};
}

json FeetJson(const RetargetedFeet& feet, bool planted) {
  json stances = json::object();
  for (int side = 0; side < kSideCount; ++side) {
    json list = json::array();
    for (const Stance& s : feet.stances.stances[side]) list.push_back({s.begin, s.end});
    stances[side == 0 ? "right" : "left"] = list;
  }
  return {{"planted", planted},
          {"floor_z", feet.floor_z},
          {"floor_from_capture", feet.floor_from_capture},
          {"target_ankle_floor_z", feet.target_ankle_floor_z},
          {"stances", stances},
          {"source", FiguresJson(feet.source)},
          {"before", FiguresJson(feet.before)},
          {"after", FiguresJson(feet.after)},
          {"frames_resolved", feet.plant.frames_resolved}};
}

}  // namespace

std::string RetargetReportJson(const RetargetReportInput& input) {
  json report = {{"units", {{"length", "m"}, {"angle", "deg"}, {"time", "s"}, {"rate", "Hz"}}},
                 {"inputs",
                  {{"mocap", input.mocap},
                   {"map", input.map},
                   {"mannequin", input.mannequin},
                   {"model", input.model}}},
                 {"frames", input.frames},
                 {"rate_hz", input.rate_hz}};
  json calibration = json::object();
  if (input.source_calibration) calibration["source"] = CalibrationJson(*input.source_calibration);
  if (input.target_calibration) calibration["target"] = CalibrationJson(*input.target_calibration);
  report["calibration"] = calibration;
  if (input.ik && input.source_model) {
    IkReportInputs ik{input.source_model_path, input.mocap, input.map, input.angles_path,
                      input.rate_hz};
    report["ik"] = json::parse(IkReportJson(*input.ik, *input.source_model, ik));
    report["ik"]["dofs_set_neutral"] = input.neutral_dofs;
  }
  report["root_scale"] = {{"source_hip_height", input.root.source_hip_height},
                          {"target_hip_height", input.root.target_hip_height},
                          {"scale", input.root.scale}};
  if (input.feet) report["feet"] = FeetJson(*input.feet, input.plant_feet);
  if (input.alignment) {
    AlignReportInput align{input.alignment, {}, {}, input.mannequin, "target.dat", {}};
    align.options.scale_segments = false;
    align.target_source = "dh";
    report["alignment"] = json::parse(AlignReportJson(align));
  }
  json times = json::object();
  double total = 0.0;
  for (const auto& [stage, seconds] : input.stage_seconds) {
    times[stage] = seconds;
    total += seconds;
  }
  times["total"] = total;
  report["time_s"] = times;
  return report.dump(2) + "\n";
}

}  // namespace mannequin
