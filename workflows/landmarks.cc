#include "workflows/landmarks.h"

#include "io/landmarks/landmarks_writer.h"
#include "io/render/mannequin_render.h"
#include "workflows/body_in_scan.h"
#include "workflows/mesh_input_fields.h"

namespace mannequin {
namespace {

// The landmarks in the mesh's own units: --height/--scale undone (segment applies them again).
JointLandmarks InMeshSize(const BodyInScan& body) {
  JointLandmarks in_mesh_size = body.landmarks;
  for (auto& c : in_mesh_size.centres) {
    if (c) *c /= body.scale;
  }
  if (in_mesh_size.head_top) *in_mesh_size.head_top /= body.scale;
  return in_mesh_size;
}

void WritePicture(const std::string& png, const std::string& mesh, const BodyInScan& body) {
  RenderScene scene;
  scene.parts.push_back({"body", &body.mesh, Rgb{0.78, 0.78, 0.78}});
  for (const auto& c : body.landmarks.centres) scene.targets.push_back(*c);
  scene.caption = "estimated landmarks: " + mesh;
  scene.targets_label = "landmark";
  scene.others_label = "body";
  WritePng(png, RenderScene8(scene, RenderOptions{}));
}

}  // namespace

const OptionRegistry<LandmarksRequest>& LandmarksOptionFields() {
  return MeshInputFields<LandmarksRequest>();
}

LandmarksResult RunLandmarks(const LandmarksRequest& request, const WorkflowLog&) {
  const BodyInScan body =
      LoadBodyInScan({request.mesh, request.group, request.frame, kEstimateLandmarks, "",
                      request.height, request.scale, request.part});
  LandmarksResult result;
  result.frame = body.frame;
  result.warnings = body.frame.warnings;
  std::vector<std::string> comments = {"estimated by `mannequin landmarks` from " + request.mesh +
                                       "; check and edit before use"};
  for (const auto& n : body.notes) {
    if (n.starts_with(kEstimateNote)) continue;  // what this command does anyway
    result.notes.push_back(n);
    comments.push_back(n);
  }
  WriteLandmarksYaml(request.out, InMeshSize(body), body.frame.units, body.frame.up,
                     body.frame.front, comments);
  for (const auto& n : body.notes) {
    if (n.starts_with("automatic landmarks")) result.estimate_notes.push_back(n);
  }
  if (!request.png.empty()) WritePicture(request.png, request.mesh, body);
  return result;
}

std::vector<WorkflowOutput> LandmarksOutputs(const LandmarksRequest& request) {
  return NonEmptyOutputs({{"landmarks", request.out}, {"picture", request.png}});
}

}  // namespace mannequin
