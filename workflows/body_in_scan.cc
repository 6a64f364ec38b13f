#include "workflows/body_in_scan.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "body/auto_landmarks.h"
#include "body/body_size.h"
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

// The landmarks of a body scaled by `scale` about the origin (plane normals keep their
// direction).
void ScaleLandmarks(double scale, JointLandmarks& landmarks) {
  if (scale == 1.0) return;
  for (auto& c : landmarks.centres) {
    if (c) *c *= scale;
  }
  if (landmarks.head_top) *landmarks.head_top *= scale;
  for (auto& d : landmarks.back_offsets) {
    if (d) *d *= scale;
  }
}

// The one size rule on the body in scan axes and metres (before any --height/--scale): the
// factor to apply (1 without them); a warning outside the usual statures; an Error outside the
// plausible ones unless the request says what the body is.
double CheckSize(const BodyInScanRequest& request, const Mesh& mesh, ChosenFrame& frame) {
  const ErrorLocation where{request.mesh, 0, "height"};
  if (request.height && request.scale) {
    throw Error(where, "--height and --scale both say how big the body is: give one");
  }
  const double measured = HeightAlongZ(mesh);
  if (!(measured > 0.0)) throw Error(where, "the body has no height along its up axis");
  const double scale = request.height ? *request.height / measured : request.scale.value_or(1.0);
  if (!(scale > 0.0) || !std::isfinite(scale)) {
    throw Error(where, "--height and --scale must be positive");
  }
  const double stature = measured * scale;
  char line[400];
  const StatureRule rule;
  switch (JudgeStature(stature, rule)) {
    case StatureVerdict::kUsual:
      break;
    case StatureVerdict::kUnusual:
      std::snprintf(line, sizeof line,
                    "the body is %.3g m tall (units %s, up %s); adults are %.1f-%.1f m", stature,
                    frame.units.c_str(), frame.up.c_str(), rule.usual_min, rule.usual_max);
      frame.warnings.push_back(line);
      break;
    case StatureVerdict::kImplausible:
      if (request.height || request.scale) break;  // the user said what the body is
      std::snprintf(line, sizeof line,
                    "the body is %.3g m tall in units %s along up %s; a body %.1f-%.1f m tall "
                    "is expected: give --units, --up, --height H (its stature) or --scale S",
                    stature, frame.units.c_str(), frame.up.c_str(), rule.plausible_min,
                    rule.plausible_max);
      throw Error(where, line);
  }
  if (scale != 1.0) {
    std::snprintf(line, sizeof line, "size: scaled by %.6g to a stature of %.4g m (%s)", scale,
                  stature, request.height ? "--height" : "--scale");
    frame.notes.push_back(line);
  }
  return scale;
}

// EstimateLandmarks, its refusal carrying the axes warnings: a body read in the wrong axes (its
// feet and face disagreeing, the defaults deciding) is refused there, and the warnings that say
// why are notes a refusal never prints.
AutoLandmarks EstimateLandmarksSayingTheAxesWarnings(const Mesh& mesh, const ChosenFrame& frame) {
  try {
    return EstimateLandmarks(mesh);
  } catch (const Error& e) {
    if (frame.warnings.empty()) throw;
    std::string why = e.problem();
    for (const auto& w : frame.warnings) why += "; warning: " + w;
    throw Error(e.where(), why);
  }
}

}  // namespace

BodyInScan LoadBodyInScan(const BodyInScanRequest& request) {
  const std::optional<JointNameMap> map =
      request.joint_map.empty() ? std::nullopt : std::optional(ReadJointNameMap(request.joint_map));
  BodyMeshOptions mesh_options;
  mesh_options.group = request.group;
  mesh_options.part = request.part;
  LoadedMesh loaded = LoadBodyMesh(request.mesh, mesh_options);
  // Landmarks: the file given, else the mesh's own skin, else (below) the mesh's shape.
  const bool estimate = request.landmarks == kEstimateLandmarks;
  const std::optional<LandmarkSource> found =
      estimate ? std::nullopt : LandmarksForMesh(request.landmarks, request.mesh, loaded, map);
  const LandmarkSource source = found.value_or(LandmarkSource{});
  BodyInScan out;
  out.landmarks_path = request.landmarks.empty() || estimate ? request.mesh : request.landmarks;
  std::string shape_why;
  const std::optional<ShapeAxes> shape = AxesFromShape(loaded.mesh, &shape_why);
  out.frame = ChooseMeshFrame(request.frame, loaded.frame, found ? &source : nullptr,
                              shape ? &*shape : nullptr);
  if (!shape) {
    out.frame.notes.push_back("axes: the body's shape does not tell them (" + shape_why + ")");
  }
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
  for (auto& p : loaded.mesh.nodes) p = mesh_frame.ToScan(p);
  out.mesh = std::move(loaded.mesh);
  const double scale = CheckSize(request, out.mesh, out.frame);
  out.scale = scale;
  if (scale != 1.0) {
    for (auto& p : out.mesh.nodes) p *= scale;
  }
  for (const auto& n : loaded.notes) out.notes.push_back(n);
  for (const auto& n : source.notes) out.notes.push_back(n);
  for (const auto& n : frame.notes) out.notes.push_back(n);
  for (const auto& w : frame.warnings) out.notes.push_back("warning: " + w);
  if (!found) {
    const AutoLandmarks estimated = EstimateLandmarksSayingTheAxesWarnings(out.mesh, frame);
    out.landmarks = estimated.landmarks;
    out.notes.push_back(estimate ? std::string(kEstimateNote) +
                                       " joint centres estimated from the mesh's shape (a skin, "
                                       "if any, is not used)"
                                 : "no --landmarks and no skin: joint centres estimated from "
                                   "the mesh's shape");
    for (const auto& n : estimated.notes) out.notes.push_back(n);
  } else {
    out.landmarks = ToScan(source, landmark_frame);
    ScaleLandmarks(scale, out.landmarks);
    out.landmarks_from_skin = request.landmarks.empty();
  }
  return out;
}

}  // namespace mannequin
