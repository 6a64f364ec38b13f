#include "workflows/input_frame_choice.h"

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "body/body_shape_axes.h"
#include "core/angle_units.h"

namespace mannequin {
namespace {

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

std::optional<ShapeAxes> AxesFromShape(const Mesh& mesh, std::string* why) {
  const std::optional<BodyShapeAxes> body = AxesFromBodyShape(mesh, why);
  if (!body) return std::nullopt;
  ShapeAxes axes;
  axes.up = NearestAxis(body->up, &axes.up_off_degrees);
  if (body->front) axes.front = NearestAxis(*body->front, &axes.front_off_degrees, axes.up);
  double off = 0.0;
  if (body->feet_front) axes.feet_front = NearestAxis(*body->feet_front, &off, axes.up);
  if (body->face_front) axes.face_front = NearestAxis(*body->face_front, &off, axes.up);
  return axes;
}

std::string ShapeAxes::FrontCue() const {
  if (!feet_front.empty() && !face_front.empty()) return "the feet and the face point that way";
  return face_front.empty() ? "the feet point that way" : "the face looks that way";
}

namespace {

// What an axis was taken from, for the notes.
struct AxisPick {
  std::string axis, from;
};

bool Parallel(const std::string& a, const std::string& b) { return a.back() == b.back(); }

constexpr const char* kShapeUpFrom = "the body's shape (two legs at the bottom, a head at the top)";
std::string ShapeFrontFrom(const ShapeAxes& shape) {
  return "the body's shape (" + shape.FrontCue() + ")";
}

std::string SkeletonFrom(const SkeletonAxes& skeleton) {
  char off[96];
  std::snprintf(off, sizeof(off), " (skeleton %.0f and %.0f degrees from these axes)",
                skeleton.up_off_degrees, skeleton.front_off_degrees);
  return "the skeleton: neck above pelvis above ankles, left shoulder on the left" +
         std::string(off);
}

AxisPick PickUp(const FrameFlags& flags, const DeclaredFrame& declared,
                const LandmarkSource* landmarks, const std::optional<SkeletonAxes>& skeleton,
                const ShapeAxes* shape) {
  if (!flags.up.empty()) return {flags.up, "--up"};
  if (skeleton) return {skeleton->up, SkeletonFrom(*skeleton)};
  if (landmarks && landmarks->up && landmarks->front) return {*landmarks->up, "the landmarks file"};
  if (shape) return {shape->up, kShapeUpFrom};
  if (declared.up && declared.front) return {*declared.up, declared.source};
  return {"z", "the defaults"};
}

// The front, never parallel to `up` (a source whose front is parallel to it is passed over).
AxisPick PickFront(const FrameFlags& flags, const DeclaredFrame& declared,
                   const LandmarkSource* landmarks, const std::optional<SkeletonAxes>& skeleton,
                   const ShapeAxes* shape, const std::string& up) {
  if (!flags.front.empty()) return {flags.front, "--front"};
  if (skeleton && !Parallel(skeleton->front, up)) return {skeleton->front, SkeletonFrom(*skeleton)};
  if (landmarks && landmarks->up && landmarks->front && !Parallel(*landmarks->front, up)) {
    return {*landmarks->front, "the landmarks file"};
  }
  if (shape && !shape->front.empty() && !Parallel(shape->front, up)) {
    return {shape->front, ShapeFrontFrom(*shape)};
  }
  if (declared.up && declared.front && !Parallel(*declared.front, up)) {
    return {*declared.front, declared.source};
  }
  return {Parallel("x", up) ? "y" : "x", "the defaults"};
}

std::string AxesNote(const AxisPick& up, const AxisPick& front) {
  if (up.from == front.from) return "axes: " + Axes(up.axis, front.axis) + " from " + up.from;
  return "axes: up " + up.axis + " from " + up.from + "; front " + front.axis + " from " +
         front.from;
}

// Warnings where the body's shape disagrees with the flags or the format that decided.
void CheckAgainstShape(const ShapeAxes& shape, const AxisPick& up, const AxisPick& front,
                       std::vector<std::string>& warnings) {
  const bool up_differs = up.from != kShapeUpFrom && up.axis != shape.up;
  const bool front_differs = !shape.front.empty() && Parallel(shape.up, up.axis) &&
                             front.from != ShapeFrontFrom(shape) && front.axis != shape.front;
  if (!up_differs && !front_differs) return;
  const std::string from = up_differs ? up.from : front.from;
  warnings.push_back(Axes(up.axis, front.axis) + " (from " + from +
                     ") contradict the body's shape, " + "which has up " + shape.up +
                     (shape.front.empty() ? std::string() : ", front " + shape.front) +
                     " (two legs at the bottom, a head at the top, " + shape.FrontCue() +
                     "); using " + from);
}

// A warning where the format's axes differ from those the body's shape decided.
void CheckFormatAgainstShape(const DeclaredFrame& declared, const ShapeAxes& shape,
                             const AxisPick& up, const AxisPick& front,
                             std::vector<std::string>& warnings) {
  if (!declared.up || !declared.front) return;
  const bool shape_up = up.from == kShapeUpFrom;
  const bool shape_front = !shape.front.empty() && front.from == ShapeFrontFrom(shape);
  if ((shape_up && *declared.up != up.axis) || (shape_front && *declared.front != front.axis)) {
    warnings.push_back(declared.source + " says " + Axes(*declared.up, *declared.front) +
                       ", but the body's shape has " + Axes(up.axis, front.axis) +
                       " (two legs at the bottom, a head at the top, " + shape.FrontCue() +
                       "); using the body's shape (--up/--front override)");
  }
}

// A warning where the feet and the face disagree (a mirrored foot, a head turned back): the
// front then came from what else there was, the format's default at most a tie-break.
void CheckShapeCues(const ShapeAxes& shape, const AxisPick& front,
                    std::vector<std::string>& warnings) {
  if (shape.feet_front.empty() || shape.face_front.empty() || !shape.front.empty()) return;
  if (front.from == "--front") return;
  warnings.push_back("the body's feet point " + shape.feet_front + " but its face looks " +
                     shape.face_front + "; front " + front.axis + " from " + front.from +
                     " (--front decides)");
}

}  // namespace

ChosenFrame ChooseMeshFrame(const FrameFlags& flags, const DeclaredFrame& declared,
                            const LandmarkSource* landmarks, const ShapeAxes* shape) {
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
  const AxisPick up = PickUp(flags, declared, landmarks, skeleton, shape);
  const AxisPick front = PickFront(flags, declared, landmarks, skeleton, shape, up.axis);
  out.up = up.axis;
  out.front = front.axis;
  if (flags.up.empty() || flags.front.empty()) {
    out.notes.push_back(AxesNote(up, front));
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
  } else if (!skeleton && shape) {
    CheckAgainstShape(*shape, up, front, out.warnings);
    CheckFormatAgainstShape(declared, *shape, up, front, out.warnings);
    CheckShapeCues(*shape, front, out.warnings);
  }
  if (landmarks && !landmarks->up && !skeleton && !why.empty()) {
    out.notes.push_back("axes: the landmarks do not tell the axes (" + why + ")");
  }
  return out;
}

}  // namespace mannequin
