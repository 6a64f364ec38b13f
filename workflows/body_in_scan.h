// What `segment` cuts (SPEC 6.7): a body mesh in scan axes and metres with its joint
// landmarks, from what the user gave. Landmarks: the landmarks file, else the mesh's own skin,
// else estimated from the mesh's shape (body/auto_landmarks.h). Units and axes: the flags, the
// skeleton, the landmarks file, the mesh format, then the defaults (input_frame_choice.h); units
// nobody states are the ones that make the body's height a stature (a note says so); up and
// front nobody states are read from the body's shape (two legs at the bottom, the feet pointing
// forward) before the format's convention. Every route ends in one size rule (body/body_size.h):
// a warning outside the usual statures, an Error outside the plausible ones unless the request
// says what the body is (height or scale).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/mesh.h"
#include "workflows/input_frame_choice.h"

namespace mannequin {

// `--landmarks auto`: estimate the joint centres from the mesh's shape even when it has a skin
// (a rig no built-in map fits, or a skeleton placed badly).
inline constexpr const char* kEstimateLandmarks = "auto";
// How BodyInScan::notes begins the note that says so.
inline constexpr const char* kEstimateNote = "--landmarks auto:";

struct BodyInScanRequest {
  std::string mesh;       // body mesh path
  std::string group;      // OBJ: only this g/o group ("" all)
  FrameFlags frame;       // --units/--up/--front, empty when not given
  std::string landmarks;  // landmarks file ("" none; kEstimateLandmarks: from the shape)
  std::string joint_map;  // canonical joint -> skeleton joint names ("" the default)
  // What the body is, when its size is not a stature in the units used (a statuette, a
  // giant, a file in odd units): the stature to scale it to (m), or a factor on top of the
  // units. At most one; either lets a body outside the plausible range through.
  std::optional<double> height, scale;
  std::string part;  // glTF: only the nodes of this name (the skin among clothes and props)
};

struct BodyInScan {
  Mesh mesh;                   // scan axes, metres
  JointLandmarks landmarks;    // scan axes, metres
  std::string landmarks_path;  // where they came from: the file given, else the mesh (skin, shape)
  bool landmarks_from_skin = false;         // the mesh's own skin gave them (no landmarks file)
  ChosenFrame frame;                        // the mesh's units and axes as used, and why
  int input_nodes = 0, input_polygons = 0;  // as read, before anything is changed
  double scale = 1.0;  // factor applied after the units (--height/--scale), 1 without them
  // Reader, landmark-source and frame notes, then each frame warning as "warning: ...", then
  // how the landmarks were estimated when they were.
  std::vector<std::string> notes;
};

// Throws Error naming the file and field of anything that cannot be read or used.
BodyInScan LoadBodyInScan(const BodyInScanRequest& request);

}  // namespace mannequin
