#include "io/report/clearance_report.h"

#include <nlohmann/json.hpp>

#include "body/body_model.h"

namespace mannequin {
namespace {

using Json = nlohmann::ordered_json;

Json OptionalNumber(const std::optional<double>& value) {
  return value ? Json(*value) : Json(nullptr);
}

Json FrameJson(const FrameClearance& frame) {
  Json segments = Json::object();
  for (std::size_t s = 0; s < frame.segments.size() && s < kSegmentNames.size(); ++s) {
    const SegmentClearance& c = frame.segments[s];
    segments[std::string(kSegmentNames[s])] = {
        {"vertices", c.vertices}, {"min", OptionalNumber(c.min)}, {"mean", OptionalNumber(c.mean)},
        {"contact", c.contact},   {"inside", c.inside},           {"deepest", c.deepest}};
  }
  return {{"frame", frame.frame},
          {"inside", frame.inside},
          {"deepest", frame.deepest},
          {"segments", segments}};
}

}  // namespace

std::string ClearanceJson(const ClearanceReport& report) {
  Json frames = Json::array();
  for (const FrameClearance& frame : report.frames) frames.push_back(FrameJson(frame));
  const Json json = {{"units", "m"},
                     {"contact_distance", report.contact_distance},
                     {"garment_vertices", report.garment_vertices},
                     {"axes", report.axes},
                     {"floor", {{"shift_m", report.floor_shift_m}, {"from", report.floor_from}}},
                     {"frames", frames}};
  return json.dump(1) + "\n";
}

}  // namespace mannequin
