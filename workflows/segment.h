// `mannequin segment`: a whole-body mesh cut into the 15 segment files (SPEC 6.7, 7), posed to
// neutral first. The body is read as workflows/body_in_scan.h reads it (units inferred from
// the stature, axes from the skeleton or the body's shape, landmarks from a file, the mesh's
// skin or its shape); the cut is checked as align and calibrate will read it before anything
// is written; a picture and the JSON report on request.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "body/segmentation.h"
#include "core/option_registry.h"
#include "io/report/segment_report.h"
#include "workflows/input_frame_choice.h"
#include "workflows/workflow.h"

namespace mannequin {

struct SegmentRequest {
  std::string mesh;       // body mesh (io/mesh/load_mesh.h kBodyMeshExtensions)
  std::string group;      // OBJ: only this g/o group ("" all)
  std::string part;       // glTF, FBX, Collada: only the mesh nodes of this name ("" all)
  FrameFlags frame;       // --units/--up/--front, empty when not given
  std::string landmarks;  // landmarks file, "" (the skin, else the shape), kEstimateLandmarks
  std::string joint_map;  // canonical joint -> skeleton joint names ("" the default)
  std::optional<double> height;  // the body's stature (m) to scale the mesh to
  std::optional<double> scale;   // factor on the coordinates after the units
  SegmentOptions segmentation;   // --cap-holes, --keep-posture
  std::string out;               // folder for the 15 <segment>.seg files
  std::string report;            // report JSON ("" none)
  std::string png;               // picture of the segmented mannequin ("" none)
};

struct SegmentResult {
  SegmentInputs inputs;  // what was read, as the report's header says it
  Segmentation cut;
  // The quality gate (exit 1): the joints whose edge is not one closed loop, kJoints order.
  std::vector<std::string> open_edges;
};

// Reads the body, cuts it, checks and writes the outputs. The frame's warnings and the
// reading's notes go to `log` before the cut (a refusal of the cut still follows them); the
// cut's own warnings are `cut.warnings`. Throws Error (exit 2) on bad input or a cut align
// and calibrate would refuse (nothing written).
// segment's options registered once (the mesh input fields landmarks shares,
// workflows/mesh_input_fields.h, and the cut's cap_holes, keep_posture:
// body/segment_option_fields.h): bound to its flags by app/segment.cc.
const OptionRegistry<SegmentRequest>& SegmentOptionFields();

SegmentResult RunSegment(const SegmentRequest& request, const WorkflowLog& log = {});

std::vector<WorkflowOutput> SegmentOutputs(const SegmentRequest& request);

}  // namespace mannequin
