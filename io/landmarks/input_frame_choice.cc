#include "io/landmarks/input_frame_choice.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace mannequin {
namespace {

constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

Eigen::Vector3d Centre(const JointLandmarks& l, std::string_view joint) {
  for (int j = 0; j < kJointCount; ++j) {
    if (kJoints[j].name == joint) return *l.centres[j];
  }
  return Eigen::Vector3d::Zero();
}

// The signed axis nearest `v` among those not parallel to `exclude` (when given).
std::string NearestAxis(const Eigen::Vector3d& v, double* off_degrees,
                        const std::string& exclude = "") {
  static const char* names[] = {"x", "y", "z"};
  std::string best;
  double best_cos = -2.0;
  for (int a = 0; a < 3; ++a) {
    if (!exclude.empty() && exclude.back() == names[a][0]) continue;
    for (double sign : {1.0, -1.0}) {
      const double c = sign * v[a] / v.norm();
      if (c > best_cos) {
        best_cos = c;
        best = std::string(sign < 0 ? "-" : "") + names[a];
      }
    }
  }
  *off_degrees = std::acos(std::min(1.0, std::max(-1.0, best_cos))) * kDegreesPerRadian;
  return best;
}

std::string Axes(const std::string& up, const std::string& front) {
  return "up " + up + ", front " + front;
}

}  // namespace

std::optional<SkeletonAxes> AxesFromSkeleton(const JointLandmarks& landmarks, std::string* why) {
  for (const auto& c : landmarks.centres) {
    if (!c) {
      if (why) *why = "not every joint is known";
      return std::nullopt;
    }
  }
  const Eigen::Vector3d neck = Centre(landmarks, "neck");
  const Eigen::Vector3d pelvis = Centre(landmarks, "pelvis_torso");
  const Eigen::Vector3d ankles =
      0.5 * (Centre(landmarks, "left_ankle") + Centre(landmarks, "right_ankle"));
  const Eigen::Vector3d up = neck - ankles;
  if (!(up.norm() > 0.0) || (neck - pelvis).dot(up) <= 0.0 || (pelvis - ankles).dot(up) <= 0.0) {
    if (why) *why = "the pelvis does not lie between the ankles and the neck";
    return std::nullopt;
  }
  const Eigen::Vector3d u = up.normalized();
  Eigen::Vector3d left = Centre(landmarks, "left_shoulder") - Centre(landmarks, "right_shoulder") +
                         Centre(landmarks, "left_hip") - Centre(landmarks, "right_hip");
  left -= left.dot(u) * u;
  if (!(left.norm() > 1e-3 * up.norm())) {
    if (why) *why = "left and right joints coincide";
    return std::nullopt;
  }
  SkeletonAxes axes;
  axes.up = NearestAxis(u, &axes.up_off_degrees);
  axes.front = NearestAxis(left.normalized().cross(u), &axes.front_off_degrees, axes.up);
  return axes;
}

ChosenFrame ChooseMeshFrame(const FrameFlags& flags, const DeclaredFrame& declared,
                            const LandmarkSource* landmarks) {
  ChosenFrame out;
  // Units: flag, landmarks file, format, metres.
  if (!flags.units.empty()) {
    out.units = flags.units;
  } else if (landmarks && landmarks->units) {
    out.units = *landmarks->units;
  } else if (declared.units) {
    out.units = *declared.units;
    out.notes.push_back("units: " + out.units + " (" + declared.source + ")");
  } else {
    out.units = "m";
  }
  // The skeleton tells the mesh's axes only when its coordinates are in the mesh's frame.
  std::optional<SkeletonAxes> skeleton;
  std::string why;
  if (landmarks && !landmarks->up) skeleton = AxesFromSkeleton(landmarks->landmarks, &why);
  std::string up, front, from;
  if (skeleton) {
    up = skeleton->up;
    front = skeleton->front;
    char off[96];
    std::snprintf(off, sizeof(off), " (skeleton %.0f and %.0f degrees from these axes)",
                  skeleton->up_off_degrees, skeleton->front_off_degrees);
    from = "the skeleton: neck above pelvis above ankles, left shoulder on the left" +
           std::string(off);
  } else if (landmarks && landmarks->up && landmarks->front) {
    up = *landmarks->up;
    front = *landmarks->front;
    from = "the landmarks file";
  } else if (declared.up && declared.front) {
    up = *declared.up;
    front = *declared.front;
    from = declared.source;
  } else {
    up = "z";
    front = "x";
    from = "the defaults";
  }
  out.up = flags.up.empty() ? up : flags.up;
  out.front = flags.front.empty() ? front : flags.front;
  if (flags.up.empty() || flags.front.empty()) {
    out.notes.push_back("axes: " + Axes(out.up, out.front) + " from " + from);
    if (skeleton && declared.up && declared.front &&
        (*declared.up != skeleton->up || *declared.front != skeleton->front)) {
      out.notes.push_back("axes: " + declared.source + " says " +
                          Axes(*declared.up, *declared.front) + "; the skeleton decides");
    }
  }
  if (skeleton && (out.up != skeleton->up || out.front != skeleton->front)) {
    out.warnings.push_back("--up " + out.up + " --front " + out.front +
                           " contradict the skeleton, which has " +
                           Axes(skeleton->up, skeleton->front) +
                           " (neck above pelvis above ankles, left shoulder on the left); using "
                           "the flags");
  }
  if (landmarks && !landmarks->up && !skeleton && !why.empty()) {
    out.notes.push_back("axes: the landmarks do not tell the axes (" + why + ")");
  }
  return out;
}

}  // namespace mannequin
