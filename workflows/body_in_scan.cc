#include "workflows/body_in_scan.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "body/auto_landmarks.h"
#include "body/body_size.h"
#include "core/error.h"
#include "io/landmarks/landmarks_file.h"
#include "io/landmarks/rig_maps.h"
#include "io/mesh/body_mesh.h"

namespace mannequin {
namespace {

// Stature range of a standing body whose units are inferred in the common units (m, then cm,
// mm): wide enough for children and tall adults, narrow enough that two units never both fit
// (factor 10 apart).
constexpr double kInferredStatureMin = 0.5, kInferredStatureMax = 2.5;  // m

// The units that make the mesh's extent along `up` a standing body's stature, when nothing
// states them (no --units, landmarks file or format). First the one unit of m, cm, mm, dm and
// in that makes it an adult's stature (StatureRule's usual range, 1.2-2.3 m: no two of these
// units both fit, the closest pair, in and cm, being 2.54 apart), so that an adult modelled in
// inches (3ds Max's default) is not taken for a 0.7 m child in centimetres; else metres, cm
// or mm in [kInferredStatureMin, kInferredStatureMax] (a child, a statuette). Decimetres and
// inches only for an adult: a 5.1-unit game character is not a 0.51 m body in decimetres.
// Feet are never inferred (a 4-7-unit body is as likely in a game's own units). Unset when
// none fits (the size rule that follows says why).
std::optional<std::string> UnitsFromHeight(const Mesh& mesh, const std::string& up,
                                           const std::string& front, double* height_in_units,
                                           bool* adult) {
  const InputFrame axes = MakeInputFrame("m", up, front, ErrorLocation{"", 0, "--up/--front"});
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& p : mesh.nodes) {
    const double z = axes.ToScan(p).z();
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  const double height = hi - lo;
  *height_in_units = height;
  *adult = false;
  if (!(height > 0.0)) return std::nullopt;
  const StatureRule rule;
  for (const char* units : {"m", "cm", "mm", "dm", "in"}) {
    if (JudgeStature(height * MetresPerUnit(units), rule) == StatureVerdict::kUsual) {
      *adult = true;
      return units;
    }
  }
  *adult = false;
  for (const char* units : {"m", "cm", "mm"}) {
    const double metres = height * MetresPerUnit(units);
    if (metres >= kInferredStatureMin && metres <= kInferredStatureMax) return units;
  }
  return std::nullopt;
}

// Units nobody stated (an OBJ from many tools is in cm, mm or inches): from the body's height,
// a note says so. Units a format states (glTF's metres) that make the body no stature at all
// (a glb exported in centimetres stands 175 m tall) give way to the one unit that makes it an
// adult's, with a warning naming both. Units given by --units or a landmarks file stay.
void InferUnits(const BodyInScanRequest& request, const LoadedMesh& loaded, bool landmark_units,
                ChosenFrame& frame) {
  if (!request.frame.units.empty() || landmark_units) return;
  double height = 0.0;
  bool adult = false;
  const std::optional<std::string> units =
      UnitsFromHeight(loaded.mesh, frame.up, frame.front, &height, &adult);
  if (!units || *units == frame.units) return;
  char line[400];
  if (!loaded.frame.units) {
    std::snprintf(line, sizeof line,
                  "units: %s, from the mesh's height of %.4g units along %s (%s %.1f-%.1f m "
                  "tall; --units overrides)",
                  units->c_str(), height, frame.up.c_str(), adult ? "an adult is" : "a body is",
                  adult ? StatureRule{}.usual_min : kInferredStatureMin,
                  adult ? StatureRule{}.usual_max : kInferredStatureMax);
    frame.units = *units;
    frame.notes.push_back(line);
    return;
  }
  const double declared = height * MetresPerUnit(*loaded.frame.units);
  if (!adult || JudgeStature(declared) != StatureVerdict::kImplausible) return;
  std::snprintf(line, sizeof line,
                "%s states units %s, which make the body %.3g m tall; units %s instead, from its "
                "height of %.4g units along %s (an adult's stature; --units overrides)",
                loaded.frame.source.c_str(), loaded.frame.units->c_str(), declared, units->c_str(),
                height, frame.up.c_str());
  frame.units = *units;
  // The note that the format's units were taken no longer holds.
  std::erase_if(frame.notes, [](const std::string& n) { return n.starts_with("units: "); });
  frame.warnings.push_back(line);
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

// A body standing at an angle to the file's axes (a scan of someone turned to the scanner, the
// axes snapped to the nearest signed ones) is estimated turned about the vertical to face +x,
// as EstimateLandmarks reads left and right along y; the landmarks are turned back. Its
// left-right axis is the widest horizontal direction between the hips and the shoulders (0.55
// to 0.85 of the height: arms held out, shoulders (~0.4 m) wider than the chest is deep (~0.25
// m) even with the arms down), trusted when the spread along it is at least
// kMinHeadingSpreadRatio times the spread across it (standard deviations) and turned only when
// it lies more than kMinHeadingTurnDeg off y. Axes snapped to the nearest signed ones leave a
// turned body at most 45 deg off: further off, the front was read along the wrong axis (the
// defaults deciding), which the estimate then refuses.
constexpr double kMinHeadingSpreadRatio = 1.5, kMinHeadingTurnDeg = 2.0, kMaxHeadingTurnDeg = 45.0;

// Degrees about +z from y to the body's left-right axis, in (-90, 90]; unset when not clear.
std::optional<double> LateralAxisOffY(const Mesh& mesh) {
  const double height = HeightAlongZ(mesh);
  double lo = std::numeric_limits<double>::infinity();
  for (const auto& p : mesh.nodes) lo = std::min(lo, p.z());
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d second = Eigen::Matrix2d::Zero();
  int n = 0;
  for (const auto& p : mesh.nodes) {
    if (p.z() < lo + 0.55 * height || p.z() > lo + 0.85 * height) continue;
    const Eigen::Vector2d q = p.head<2>();
    mean += q;
    second += q * q.transpose();
    ++n;
  }
  if (n < 10) return std::nullopt;
  mean /= n;
  const Eigen::Matrix2d covariance = second / n - mean * mean.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(covariance);
  const Eigen::Vector2d spread = eigen.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  if (!(spread(1) >= kMinHeadingSpreadRatio * spread(0))) return std::nullopt;
  Eigen::Vector2d lateral = eigen.eigenvectors().col(1);
  if (lateral.y() < 0.0) lateral = -lateral;
  return std::atan2(-lateral.x(), lateral.y()) * 180.0 / std::numbers::pi;
}

// EstimateLandmarksSayingTheAxesWarnings on the body turned to face +x when it stands at an
// angle (a note says by how much), the landmarks turned back into the mesh's frame.
AutoLandmarks EstimateLandmarksFacingX(const Mesh& mesh, const ChosenFrame& frame) {
  const std::optional<double> off = LateralAxisOffY(mesh);
  if (!off || std::abs(*off) <= kMinHeadingTurnDeg || std::abs(*off) >= kMaxHeadingTurnDeg) {
    return EstimateLandmarksSayingTheAxesWarnings(mesh, frame);
  }
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo, y_lo = x_lo, y_hi = -x_lo;
  for (const auto& p : mesh.nodes) {
    x_lo = std::min(x_lo, p.x()), x_hi = std::max(x_hi, p.x());
    y_lo = std::min(y_lo, p.y()), y_hi = std::max(y_hi, p.y());
  }
  const Eigen::Vector3d centre(0.5 * (x_lo + x_hi), 0.5 * (y_lo + y_hi), 0.0);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(-*off * std::numbers::pi / 180.0, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  Mesh turned = mesh;
  for (auto& p : turned.nodes) p = centre + turn * (p - centre);
  AutoLandmarks estimated = EstimateLandmarksSayingTheAxesWarnings(turned, frame);
  const Eigen::Matrix3d back = turn.transpose();
  JointLandmarks& l = estimated.landmarks;
  for (auto& c : l.centres) {
    if (c) *c = centre + back * (*c - centre);
  }
  if (l.head_top) *l.head_top = centre + back * (*l.head_top - centre);
  for (auto* normals : {&l.normals, &l.back_normals}) {
    for (auto& v : *normals) {
      if (v) *v = back * *v;
    }
  }
  char note[200];
  std::snprintf(note, sizeof note,
                "heading: the body stands %.1f deg off the axes (its shoulders and arms span that "
                "way); its joints were estimated with it turned to face front",
                *off);
  estimated.notes.insert(estimated.notes.begin(), note);
  return estimated;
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
  InferUnits(request, loaded, found && source.units, out.frame);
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
    const AutoLandmarks estimated = EstimateLandmarksFacingX(out.mesh, frame);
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
