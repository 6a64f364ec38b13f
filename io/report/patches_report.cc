#include "io/report/patches_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace mannequin {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

// Smallest ratio of a fitted axis to the axis SPEC 6.6's rule gave (1 = not shrunk).
double Shrink(const JointPatch& p) {
  double ratio = 1.0;
  for (int k = 0; k < 3; ++k) {
    if (p.sized_axes[k] > 0.0) ratio = std::min(ratio, p.axes[k] / p.sized_axes[k]);
  }
  return ratio;
}

const char* ShapeName(PatchShape shape) {
  return shape == PatchShape::kSphere ? "sphere" : "ellipsoid";
}

}  // namespace

std::string PatchesJson(const PatchesReportInput& input) {
  nlohmann::json patches = nlohmann::json::array();
  int spheres = 0, ellipsoids = 0, shrunk = 0;
  for (const JointPatch& p : input.patches) {
    if (Shrink(p) < 1.0) ++shrunk;
    (p.shape == PatchShape::kSphere ? spheres : ellipsoids)++;
    const Eigen::Matrix3d& r = p.segment.world_from_file.linear;
    patches.push_back(
        {{"name", p.name},
         {"file", p.name + ".seg"},
         {"joint", std::string(kJoints[p.joint].name)},
         {"group", std::string(kGroups[p.group].name)},
         {"shape", ShapeName(p.shape)},
         {"centre", Vec(p.centre)},
         {"axes", Vec(p.axes)},
         {"sized_axes", Vec(p.sized_axes)},
         {"shrink", Shrink(p)},
         {"rule_centre", Vec(p.rule_centre)},
         {"gap_fill", p.gap_fill < 0.0 ? nlohmann::json(nullptr) : nlohmann::json(p.gap_fill)},
         {"frame",
          {Vec(r.row(0).transpose()), Vec(r.row(1).transpose()), Vec(r.row(2).transpose())}},
         {"control_points", p.segment.control_points},
         {"nodes", p.segment.mesh.nodes.size()},
         {"polygons", p.segment.mesh.polygons.size()}});
  }
  const PatchOptions& o = input.options;
  nlohmann::json root = {
      {"units", "m"},
      {"mannequin", input.mannequin},
      {"out", input.out},
      {"options",
       {{"resolution", o.resolution},
        {"pelvis_torso_vertical_ratio", o.pelvis_torso_vertical_ratio},
        {"hip_vertical_ratio", o.hip_vertical_ratio},
        {"hip_medial_shift", o.hip_medial_shift},
        {"wrists_and_ankles", o.wrists_and_ankles},
        {"keep_under_skin", o.keep_under_skin},
        {"skin_tolerance", o.skin_tolerance},
        {"place_through_motion", o.place_through_motion}}},
      {"counts", {{"spheres", spheres}, {"ellipsoids", ellipsoids}}},
      {"shrunk", shrunk},
      {"fitted_to", input.data.empty()
                        ? nlohmann::json(nullptr)
                        : nlohmann::json{{"data", input.data}, {"frames", input.data_frames}}},
      {"patches", patches}};
  return root.dump(2) + "\n";
}

std::string PatchesTable(const PatchesReportInput& input) {
  std::string out =
      std::to_string(input.patches.size()) + " patches from " + input.mannequin +
      (input.data.empty() ? std::string()
                          : ", under the skin through the " + std::to_string(input.data_frames) +
                                " frames of " + input.data) +
      " (axes are full lengths along the patch frame; metres)\n";
  char line[256];
  std::snprintf(line, sizeof line, "  %-38s %-9s %-16s %9s %9s %9s   %9s %9s %9s %8s %8s  %s\n",
                "patch", "shape", "follows", "axis 1", "axis 2", "axis 3", "centre x", "y", "z",
                "moved mm", "gap fill", "shrunk to (smallest axis ratio, to stay under the skin)");
  out += line;
  for (const JointPatch& p : input.patches) {
    const double shrink = Shrink(p);
    std::snprintf(
        line, sizeof line,
        "  %-38s %-9s %-16s %9.4f %9.4f %9.4f   %9.4f %9.4f %9.4f %8.1f %8s  %s\n", p.name.c_str(),
        ShapeName(p.shape), std::string(kGroups[p.group].name).c_str(), p.axes.x(), p.axes.y(),
        p.axes.z(), p.centre.x(), p.centre.y(), p.centre.z(),
        1000.0 * (p.centre - p.rule_centre).norm(),
        p.gap_fill < 0.0
            ? "-"
            : (std::to_string(static_cast<int>(std::lround(100.0 * p.gap_fill))) + "%").c_str(),
        shrink < 1.0 ? (std::to_string(static_cast<int>(std::lround(100.0 * shrink))) + "%").c_str()
                     : "");
    out += line;
  }
  return out;
}

}  // namespace mannequin
