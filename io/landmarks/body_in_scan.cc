#include "io/landmarks/body_in_scan.h"

#include <cstdio>
#include <limits>
#include <optional>

#include "body/auto_landmarks.h"
#include "core/error.h"
#include "io/landmarks/landmarks_file.h"
#include "io/landmarks/rig_maps.h"
#include "io/mesh/body_mesh.h"

namespace mannequin {
namespace {

// Stature range of a standing body whose units are inferred (m, then cm, mm, dm): wide enough
// for children and tall adults, narrow enough that two units never both fit (factor 10 apart).
constexpr double kInferredStatureMin = 0.5, kInferredStatureMax = 2.5;  // m

// The units that make the mesh's extent along `up` a standing body's stature, when nothing
// states them (no --units, landmarks file or format): metres when its height in metres is
// plausible, else the first of cm, mm, dm that puts it in [kInferredStatureMin,
// kInferredStatureMax]; unset when none does (the height check of what follows says why).
std::optional<std::string> UnitsFromHeight(const Mesh& mesh, const std::string& up,
                                           const std::string& front, double* height_in_units) {
  const InputFrame axes = MakeInputFrame("m", up, front, ErrorLocation{"", 0, "--up/--front"});
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : mesh.nodes) {
    const double z = axes.ToScan(p).z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  const double height = hi - lo;
  *height_in_units = height;
  if (!(height > 0.0)) return std::nullopt;
  if (height >= kInferredStatureMin && height <= kInferredStatureMax) return "m";
  for (const char* units : {"cm", "mm", "dm"}) {
    const double metres = height * MetresPerUnit(units);
    if (metres >= kInferredStatureMin && metres <= kInferredStatureMax) return units;
  }
  return std::nullopt;
}

}  // namespace

BodyInScan LoadBodyInScan(const BodyInScanRequest& request) {
  const std::optional<JointNameMap> map =
      request.joint_map.empty() ? std::nullopt : std::optional(ReadJointNameMap(request.joint_map));
  LoadedMesh loaded = LoadBodyMesh(request.mesh, BodyMeshOptions{request.group});
  // Landmarks: the file given, else the mesh's own skin, else (below) the mesh's shape.
  const bool estimate = request.landmarks == kEstimateLandmarks;
  const std::optional<LandmarkSource> found =
      estimate ? std::nullopt : LandmarksForMesh(request.landmarks, request.mesh, loaded, map);
  const LandmarkSource source = found.value_or(LandmarkSource{});
  BodyInScan out;
  out.landmarks_path = request.landmarks.empty() || estimate ? request.mesh : request.landmarks;
  out.frame = ChooseMeshFrame(request.frame, loaded.frame, found ? &source : nullptr);
  // Units nobody stated: from the body's height (an OBJ from many tools is in cm or mm).
  if (request.frame.units.empty() && !(found && source.units) && !loaded.frame.units) {
    double height = 0.0;
    const std::optional<std::string> units =
        UnitsFromHeight(loaded.mesh, out.frame.up, out.frame.front, &height);
    if (units && *units != out.frame.units) {
      char note[200];
      std::snprintf(note, sizeof note,
                    "units: %s, from the mesh's height of %.4g units along %s (a standing body "
                    "is %.1f-%.1f m tall; --units overrides)",
                    units->c_str(), height, out.frame.up.c_str(), kInferredStatureMin,
                    kInferredStatureMax);
      out.frame.units = *units;
      out.frame.notes.push_back(note);
    }
  }
  const ChosenFrame& frame = out.frame;
  const InputFrame mesh_frame =
      MakeInputFrame(frame.units, frame.up, frame.front, ErrorLocation{"", 0, "--up/--front"});
  // Landmarks: in the frame their file declares, else in the mesh's.
  const InputFrame landmark_frame = MakeInputFrame(
      source.units.value_or(frame.units), source.up.value_or(frame.up),
      source.front.value_or(frame.front), ErrorLocation{out.landmarks_path, 0, "landmarks"});

  out.input_nodes = static_cast<int>(loaded.mesh.nodes.size());
  out.input_polygons = static_cast<int>(loaded.mesh.polygons.size());
  for (const auto& n : loaded.notes) out.notes.push_back(n);
  for (const auto& n : source.notes) out.notes.push_back(n);
  for (const auto& n : frame.notes) out.notes.push_back(n);
  for (const auto& w : frame.warnings) out.notes.push_back("warning: " + w);
  for (auto& p : loaded.mesh.nodes) p = mesh_frame.ToScan(p);
  out.mesh = std::move(loaded.mesh);
  if (!found) {
    const AutoLandmarks estimated = EstimateLandmarks(out.mesh);
    out.landmarks = estimated.landmarks;
    out.notes.push_back(estimate ? std::string(kEstimateNote) +
                                       " joint centres estimated from the mesh's shape (a skin, "
                                       "if any, is not used)"
                                 : "no --landmarks and no skin: joint centres estimated from "
                                   "the mesh's shape");
    for (const auto& n : estimated.notes) out.notes.push_back(n);
  } else {
    out.landmarks = ToScan(source, landmark_frame);
  }
  return out;
}

}  // namespace mannequin
