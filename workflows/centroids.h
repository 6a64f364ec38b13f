// `mannequin centroids FILE...`: the boundary loops of segment files or meshes and their
// centroids, lengths, planes and widths (SPEC 6.1), with the mesh diagnostics (SPEC 7).
#pragma once

#include <string>
#include <vector>

#include "body/edge_loops.h"
#include "body/mesh.h"
#include "workflows/workflow.h"

namespace mannequin {

struct CentroidsRequest {
  std::vector<std::string> files;  // segment files or meshes (.seg, .obj, .ply)
  std::string group;               // OBJ: only this g/o group ("" all)
};

struct CentroidsResult {
  std::vector<Mesh> meshes;           // one per file, in the request's order
  std::vector<EdgeLoopResult> loops;  // the edge loops of each mesh
};

// Reads every file before finding any loop, so that a bad file fails before any work; the
// readers' notes go to the log as each file is read.
CentroidsResult RunCentroids(const CentroidsRequest& request, const WorkflowLog& log = {});

}  // namespace mannequin
