#include "io/report/segment_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "body/edge_loops.h"
#include "core/angle_units.h"

namespace mannequin {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

}  // namespace

std::string SegmentReportJson(const SegmentInputs& inputs, const Segmentation& result) {
  nlohmann::json segments = nlohmann::json::array();
  for (int s = 0; s < kSegmentCount; ++s) {
    const Mesh& mesh = result.segments[s].mesh;
    nlohmann::json loops = nlohmann::json::array();
    for (const EdgeLoop& loop : FindEdgeLoops(mesh).loops) {
      loops.push_back({{"nodes", loop.nodes.size()},
                       {"length", loop.length},
                       {"centroid", Vec(loop.centroid)}});
    }
    segments.push_back({{"name", std::string(kSegmentNames[s])},
                        {"nodes", mesh.nodes.size()},
                        {"polygons", mesh.polygons.size()},
                        {"loops", loops}});
  }
  nlohmann::json joints = nlohmann::json::array();
  for (const JointCut& j : result.joints) {
    nlohmann::json others = nlohmann::json::array();
    for (const auto& o : j.others)
      others.push_back({{"centroid", Vec(o.centroid)}, {"length", o.length}});
    joints.push_back({{"name", j.name},
                      {"landmark", Vec(j.landmark)},
                      {"centroid", Vec(j.centroid)},
                      {"distance", j.distance},
                      {"landmark_depth", j.landmark_depth},
                      {"attempt", j.attempt},
                      {"offset", Vec(j.centroid - j.landmark)},
                      {"length", j.length},
                      {"loop_nodes", j.loop_nodes},
                      {"closed", j.closed},
                      {"enclosed", j.enclosed},
                      {"normal", Vec(j.normal)},
                      {"max_plane_distance", j.max_plane_distance},
                      {"other_loops", others}});
  }
  nlohmann::json holes = nlohmann::json::array();
  for (const HoleReport& h : result.holes) {
    holes.push_back({{"centroid", Vec(h.centroid)},
                     {"length", h.length},
                     {"nodes", h.nodes},
                     {"segment", h.segment},
                     {"capped", h.capped}});
  }
  nlohmann::json out = {{"units", "m"},
                        {"mesh",
                         {{"path", inputs.mesh_path},
                          {"group", inputs.group},
                          {"input_units", inputs.units},
                          {"up", inputs.up},
                          {"front", inputs.front},
                          {"nodes", inputs.input_nodes},
                          {"polygons", inputs.input_polygons}}},
                        {"landmarks", {{"path", inputs.landmarks_path}}},
                        {"notes", inputs.notes},
                        {"arm_rotation_deg",
                         {{"right", result.arm_rotation_rad[0] * kDegreesPerRadian},
                          {"left", result.arm_rotation_rad[1] * kDegreesPerRadian}}},
                        {"leg_rotation_deg",
                         {{"right", result.leg_rotation_rad[0] * kDegreesPerRadian},
                          {"left", result.leg_rotation_rad[1] * kDegreesPerRadian}}},
                        {"segments", segments},
                        {"joints", joints},
                        {"holes", holes},
                        {"snapped_nodes", result.snapped_nodes},
                        {"warnings", result.warnings}};
  if (result.head_top) out["landmarks"]["head_top"] = Vec(*result.head_top);
  return out.dump(2) + "\n";
}

std::string SegmentSummary(const Segmentation& result) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %8s %8s %8s %6s %6s  %s\n", "joint", "dist_mm",
                "depth_mm", "len_mm", "nodes", "closed", "other loops");
  out += line;
  for (const JointCut& j : result.joints) {
    std::snprintf(line, sizeof line, "%-16s %8.1f %8.1f %8.1f %6d %6s  %zu\n", j.name.c_str(),
                  1e3 * j.distance, 1e3 * j.landmark_depth, 1e3 * j.length, j.loop_nodes,
                  j.closed ? "yes" : "NO", j.others.size());
    out += line;
  }
  std::snprintf(line, sizeof line,
                "arms rotated: right %.1f deg, left %.1f deg; legs rotated: right %.1f deg, "
                "left %.1f deg; holes: %zu\n",
                result.arm_rotation_rad[0] * kDegreesPerRadian,
                result.arm_rotation_rad[1] * kDegreesPerRadian,
                result.leg_rotation_rad[0] * kDegreesPerRadian,
                result.leg_rotation_rad[1] * kDegreesPerRadian, result.holes.size());
  out += line;
  return out;
}

std::vector<std::string> OpenJointEdges(const Segmentation& result) {
  std::vector<std::string> open;
  for (const JointCut& j : result.joints) {
    if (!j.closed) open.push_back(j.name);
  }
  return open;
}

}  // namespace mannequin
