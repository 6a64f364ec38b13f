// Which units and axes a body mesh is in (SPEC 7.1 --units/--up/--front), from what is known:
// the command-line flags, the skeleton (neck above pelvis above ankles, left shoulder on the
// left), the landmarks file, the body's own shape (two legs at the bottom, a head on top, the
// feet pointing forward) and what the mesh format declares (glTF: +Y up, +Z front; Collada: its
// up axis; FBX: its axis settings). Flags win; a skeleton or a body shape that disagrees with
// what decided is a warning naming both. Without flags the skeleton decides, then the landmarks
// file, then the body's shape, then the format (a tie-break), then the defaults (m, z up, x
// front). Each note says where each axis came from.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/mesh.h"
#include "io/landmarks/landmarks_file.h"
#include "io/mesh/skinned_mesh.h"

namespace mannequin {

// Up and front of a standing subject's landmarks, each snapped to the nearest signed axis of
// the input (x, y, z, -x, -y, -z), with how far (degrees) the skeleton is from that axis.
struct SkeletonAxes {
  std::string up, front;
  double up_off_degrees = 0.0, front_off_degrees = 0.0;
};

// Up: from the ankles' midpoint to the neck, when the pelvis lies between them along it.
// Left: left minus right shoulder plus left minus right hip, made perpendicular to up.
// Front = left x up (scan axes: x front, y left, z up). Unset (with `why`) when the
// landmarks do not look like a standing skeleton.
std::optional<SkeletonAxes> AxesFromSkeleton(const JointLandmarks& landmarks,
                                             std::string* why = nullptr);

// Up and front read from the mesh's own shape (body/body_shape_axes.h: two legs at the bottom,
// a head at the top, the feet pointing forward and the face looking forward), snapped to signed
// axes of the mesh.
struct ShapeAxes {
  std::string up;
  std::string front;  // empty when neither feet nor face tell it, or when they disagree
  std::string feet_front, face_front;  // what each cue says; empty when it does not tell
  double up_off_degrees = 0.0, front_off_degrees = 0.0;

  // What told the front, for the notes: "the feet point that way", "the face looks that way"
  // or "the feet and the face point that way".
  std::string FrontCue() const;
};

// Unset (with `why`) when the mesh does not look like a standing body.
std::optional<ShapeAxes> AxesFromShape(const Mesh& mesh, std::string* why = nullptr);

struct FrameFlags {
  std::string units, up, front;  // empty when not given
};

struct ChosenFrame {
  std::string units, up, front;
  std::vector<std::string> notes;     // where each came from
  std::vector<std::string> warnings;  // flags contradicting the skeleton
};

// `landmarks`: the source as read; its own frame fields say whether its coordinates are in
// the mesh's frame (none declared: the skeleton can tell the mesh's axes). `shape`: the axes
// the mesh's shape tells, if any. Each of up and front: the flag, else the skeleton, else the
// landmarks file, else the body's shape, else the format, else z up and x front; the body's
// shape contradicting the flags or format that decided is a warning naming both.
ChosenFrame ChooseMeshFrame(const FrameFlags& flags, const DeclaredFrame& declared,
                            const LandmarkSource* landmarks, const ShapeAxes* shape = nullptr);

}  // namespace mannequin
