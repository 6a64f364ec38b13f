#include "io/landmarks/body_in_scan.h"

#include <optional>

#include "body/auto_landmarks.h"
#include "core/error.h"
#include "io/landmarks/landmarks_file.h"
#include "io/landmarks/rig_maps.h"
#include "io/mesh/body_mesh.h"

namespace mannequin {

BodyInScan LoadBodyInScan(const BodyInScanRequest& request) {
  const std::optional<JointNameMap> map =
      request.joint_map.empty() ? std::nullopt : std::optional(ReadJointNameMap(request.joint_map));
  LoadedMesh loaded = LoadBodyMesh(request.mesh, BodyMeshOptions{request.group});
  // Landmarks: the file given, else the mesh's own skin, else (below) the mesh's shape.
  const bool estimate = request.landmarks == kEstimateLandmarks;
  const std::optional<LandmarkSource> found =
      estimate ? std::nullopt : LandmarksForMesh(request.landmarks, request.mesh, loaded, map);
  const LandmarkSource source = found.value_or(LandmarkSource{});
  BodyInScan out;
  out.frame = ChooseMeshFrame(request.frame, loaded.frame, found ? &source : nullptr);
  const ChosenFrame& frame = out.frame;
  const InputFrame mesh_frame =
      MakeInputFrame(frame.units, frame.up, frame.front, ErrorLocation{"", 0, "--up/--front"});
  // Landmarks: in the frame their file declares, else in the mesh's.
  const InputFrame landmark_frame = MakeInputFrame(
      source.units.value_or(frame.units), source.up.value_or(frame.up),
      source.front.value_or(frame.front),
      ErrorLocation{request.landmarks.empty() || estimate ? request.mesh : request.landmarks, 0,
                    "landmarks"});

  out.input_nodes = static_cast<int>(loaded.mesh.nodes.size());
  out.input_polygons = static_cast<int>(loaded.mesh.polygons.size());
  for (const auto& n : loaded.notes) out.notes.push_back(n);
  for (const auto& n : source.notes) out.notes.push_back(n);
  for (const auto& n : frame.notes) out.notes.push_back(n);
  for (const auto& w : frame.warnings) out.notes.push_back("warning: " + w);
  for (auto& p : loaded.mesh.nodes) p = mesh_frame.ToScan(p);
  out.mesh = std::move(loaded.mesh);
  if (!found) {
    const AutoLandmarks estimated = EstimateLandmarks(out.mesh);
    out.landmarks = estimated.landmarks;
    out.notes.push_back(estimate ? "--landmarks auto: joint centres estimated from the mesh's "
                                   "shape (a skin, if any, is not used)"
                                 : "no --landmarks and no skin: joint centres estimated from "
                                   "the mesh's shape");
    for (const auto& n : estimated.notes) out.notes.push_back(n);
  } else {
    out.landmarks = ToScan(source, landmark_frame);
  }
  return out;
}

}  // namespace mannequin
