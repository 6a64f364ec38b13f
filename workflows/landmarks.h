// `mannequin landmarks`: the 14 joint centres of a standing T- or A-pose body mesh estimated
// from its shape (body/auto_landmarks.h), written as a landmarks YAML in the mesh's own units
// and axes for a person to check (and for `segment --landmarks`), with a picture on request.
// The body is read as segment reads it (workflows/body_in_scan.h: welded, separate parts
// set aside, units and axes chosen the same way), so the landmarks written are the estimate
// segment makes by itself.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/option_registry.h"
#include "workflows/input_frame_choice.h"
#include "workflows/workflow.h"

namespace mannequin {

struct LandmarksRequest {
  std::string mesh;              // body mesh (io/mesh/load_mesh.h kBodyMeshExtensions)
  std::string group;             // OBJ: only this g/o group ("" all)
  std::string part;              // glTF: only the mesh nodes of this name ("" all)
  FrameFlags frame;              // --units/--up/--front, empty when not given
  std::optional<double> height;  // the body's stature (m), as segment --height
  std::optional<double> scale;   // factor after the units, as segment --scale
  std::string out;               // landmarks YAML to write
  std::string png;               // picture of the mesh with the landmarks ("" none)
};

struct LandmarksResult {
  ChosenFrame frame;                        // the units and axes the file is in
  std::vector<std::string> warnings;        // about the frame chosen
  std::vector<std::string> notes;           // the reader's and the frame choice's
  std::vector<std::string> estimate_notes;  // how the landmarks were estimated
};

// The request's mesh input fields (workflows/mesh_input_fields.h): group, part, units, up,
// front, height, scale.
const OptionRegistry<LandmarksRequest>& LandmarksOptionFields();

LandmarksResult RunLandmarks(const LandmarksRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> LandmarksOutputs(const LandmarksRequest& request);

}  // namespace mannequin
