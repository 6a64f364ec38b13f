#include "workflows/segment.h"

#include <cstdio>
#include <optional>

#include "body/auto_landmarks.h"
#include "body/mesh_repair.h"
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

// What a refusal of the cut says itself when the surface has sides used by more than two
// polygons (the reader's note, dropped with a refusal: app/file_options.h): their count and
// the first; "" on a manifold surface.
std::string NonManifoldCause(const Mesh& mesh) {
  Mesh copy = mesh;
  const DanglingRepair sides = DropDanglingPolygons(copy);
  if (sides.remaining_non_manifold == 0) return "";
  return "; the mesh has " + std::to_string(sides.remaining_non_manifold) +
         " sides used by more than two polygons (first at nodes " +
         std::to_string(sides.first_side_node_a) + "-" + std::to_string(sides.first_side_node_b) +
         "; a non-manifold surface, e.g. pinched by vertex-clustering decimation), and a cut "
         "through one leaves an open edge";
}

// The cut of `body` at its landmarks. A skin's joint that the cut finds off its limb's axis
// (LandmarkOffLimbAxis: a Rigify upper_arm.head under the top of the shoulder) is no place the
// body bends, and the edge cut around the limb lies where the loop could close instead (6 cm
// out along the glb's upper arm): such joints are taken from the body's shape (EstimateLandmarks,
// as --landmarks auto) and the body cut again, a warning naming each. A landmarks file is the
// user's word and is kept; so are the skin's joints when the shape gives none (the estimate
// refuses the body, or its cut is worse): the first cut's warnings then say what is off.
Segmentation CutAtWhereTheBodyBends(const BodyInScan& body, const SegmentOptions& options) {
  Segmentation cut = SegmentBody(body.mesh, body.landmarks, options);
  if (!body.landmarks_from_skin) return cut;
  std::vector<int> off;
  for (int j = 0; j < kJointCount; ++j) {
    if (LandmarkOffLimbAxis(j, cut.joints[j])) off.push_back(j);
  }
  if (off.empty()) return cut;
  AutoLandmarks estimate;
  try {
    estimate = EstimateLandmarks(body.mesh);
  } catch (const Error&) {
    return cut;
  }
  JointLandmarks landmarks = body.landmarks;
  std::vector<std::string> said;
  for (int j : off) {
    landmarks.centres[j] = estimate.landmarks.centres[j];
    char line[300];
    std::snprintf(line, sizeof line,
                  "%s: the skin's joint lies %.1f cm under the skin, off the limb's axis (%.1f cm "
                  "from the edge centroid); cut at the centre estimated from the body's shape "
                  "instead (a --landmarks file cuts where it says)",
                  cut.joints[j].name.c_str(), 100.0 * cut.joints[j].landmark_depth,
                  100.0 * cut.joints[j].distance);
    said.emplace_back(line);
  }
  // The second cut is kept only when it is no worse: it cuts, closes as many edges, and the
  // estimate's centres lie on their limbs' axes.
  std::optional<Segmentation> again;
  try {
    again = SegmentBody(body.mesh, landmarks, options);
  } catch (const Error&) {
    return cut;
  }
  if (OpenJointEdges(*again).size() > OpenJointEdges(cut).size()) return cut;
  for (int j : off) {
    if (LandmarkOffLimbAxis(j, again->joints[j])) return cut;
  }
  again->warnings.insert(again->warnings.begin(), said.begin(), said.end());
  return *again;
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

  result.cut = CutAtWhereTheBodyBends(body, request.segmentation);
  try {
    CheckAsTheNextCommandWill(request.out, result.cut.segments);
  } catch (const Error& e) {
    const std::string cause = NonManifoldCause(body.mesh);
    if (cause.empty()) throw;
    throw Error(e.where(), e.problem() + cause);
  }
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
