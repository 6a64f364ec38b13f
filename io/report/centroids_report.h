// Output of `mannequin centroids`: JSON per SPEC 7 and a readable table.
#pragma once

#include <string>
#include <vector>

#include "body/edge_loops.h"
#include "body/mesh.h"

namespace mannequin {

struct CentroidsEntry {
  std::string path;
  const Mesh* mesh = nullptr;
  EdgeLoopResult loops;
};

// {"files": [{"path", "nodes", "polygons", "loops": [{"nodes", "length", "centroid", ...}],
//   "diagnostics": {...}}], "units": "m"}
std::string CentroidsJson(const std::vector<CentroidsEntry>& entries);
std::string CentroidsTable(const std::vector<CentroidsEntry>& entries);

}  // namespace mannequin
