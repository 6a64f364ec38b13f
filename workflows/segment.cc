#include "workflows/segment.h"

#include "body/segment_option_fields.h"
#include "calib/scan_joints.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "io/mesh/segment_colours.h"
#include "io/render/mannequin_render.h"
#include "workflows/body_in_scan.h"
#include "workflows/mesh_input_fields.h"

namespace mannequin {
namespace {

// The segments as align and calibrate will read them (each formatted as its file and parsed
// back) through the one check they run on a mannequin directory (FindScanJoints): what it
// refuses is not written.
void CheckAsTheNextCommandWill(const std::string& out, const MannequinSegments& segments) {
  MannequinSegments written;
  for (int s = 0; s < kSegmentCount; ++s) {
    written[s] = ParseSegmentFile(MannequinSegmentPath(out, s), FormatSegmentFile(segments[s]));
  }
  try {
    FindScanJoints(written);
  } catch (const Error& e) {
    throw Error(
        e.where(),
        "the cut is no mannequin align and calibrate accept (nothing written): " + e.problem());
  }
}

// Front and side, a colour per segment, edge centroids as dots, landmarks as crosses.
void WritePicture(const std::string& png, const std::string& mesh, const Segmentation& cut) {
  std::vector<Mesh> meshes;
  meshes.reserve(kSegmentCount);
  RenderScene scene;
  for (int s = 0; s < kSegmentCount; ++s) meshes.push_back(cut.segments[s].WorldMesh());
  for (int s = 0; s < kSegmentCount; ++s) {
    scene.parts.push_back({std::string(kSegmentNames[s]), &meshes[s],
                           SegmentColour(kSegmentNames[s], cut.segments[s].control_points)});
  }
  for (const JointCut& j : cut.joints) {
    scene.joint_centres.push_back(j.centroid);
    scene.targets.push_back(j.landmark);
  }
  scene.caption = "segmented: " + mesh;
  scene.joint_centres_label = "edge centroid";
  scene.targets_label = "landmark";
  WritePng(png, RenderScene8(scene, RenderOptions{}));
}

}  // namespace

const OptionRegistry<SegmentRequest>& SegmentOptionFields() {
  static const OptionRegistry<SegmentRequest> fields = [] {
    OptionRegistry<SegmentRequest> r;
    RegisterMeshInputFields(r);
    r.Include(SegmentCutOptionFields(),
              [](SegmentRequest& q) -> SegmentOptions& { return q.segmentation; });
    return r;
  }();
  return fields;
}

SegmentResult RunSegment(const SegmentRequest& request, const WorkflowLog& log) {
  const BodyInScan body =
      LoadBodyInScan({request.mesh, request.group, request.frame, request.landmarks,
                      request.joint_map, request.height, request.scale, request.part});
  SegmentResult result;
  result.inputs = SegmentInputs{request.mesh,        request.group,       body.frame.units,
                                body.frame.up,       body.frame.front,    body.input_nodes,
                                body.input_polygons, body.landmarks_path, body.notes};
  log.Warnings(body.frame.warnings);
  for (const auto& n : result.inputs.notes) log.Note(n);

  result.cut = SegmentBody(body.mesh, body.landmarks, request.segmentation);
  CheckAsTheNextCommandWill(request.out, result.cut.segments);
  WriteMannequinDirectory(request.out, result.cut.segments);
  if (!request.report.empty()) {
    WriteStringAtomically(request.report, SegmentReportJson(result.inputs, result.cut));
  }
  if (!request.png.empty()) WritePicture(request.png, request.mesh, result.cut);
  result.open_edges = OpenJointEdges(result.cut);
  return result;
}

std::vector<WorkflowOutput> SegmentOutputs(const SegmentRequest& request) {
  return NonEmptyOutputs(
      {{"mannequin", request.out}, {"report", request.report}, {"picture", request.png}});
}

}  // namespace mannequin
