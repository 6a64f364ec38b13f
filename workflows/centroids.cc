#include "workflows/centroids.h"

#include "io/mesh/load_mesh.h"

namespace mannequin {

CentroidsResult RunCentroids(const CentroidsRequest& request, const WorkflowLog& log) {
  CentroidsResult result;
  result.meshes.reserve(request.files.size());
  for (const auto& path : request.files) {
    LoadedMesh loaded = LoadMeshFileWithNotes(path, MeshLoadOptions{request.group, ""});
    for (const auto& note : loaded.notes) log.Note(note);
    result.meshes.push_back(std::move(loaded.mesh));
  }
  result.loops.reserve(result.meshes.size());
  for (const Mesh& mesh : result.meshes) result.loops.push_back(FindEdgeLoops(mesh));
  return result;
}

}  // namespace mannequin
