// Boundary edge loops of a polygon mesh and their centroids (SPEC 6.1).
//
// A side is an undirected node pair of a polygon; a side used by exactly one polygon lies on
// a boundary. Boundary sides are chained into loops in connectivity order. The loop centroid
// is the length-weighted mean of side midpoints, c = sum(L_i m_i) / sum(L_i), which for a
// segment edge approximates the joint centre. Cost is linear in the number of polygons.
#pragma once

#include <Eigen/Core>
#include <utility>
#include <vector>

#include "body/mesh.h"

namespace mannequin {

// Distances between opposite nodes of a loop (the node half the loop length further on).
struct LoopWidths {
  double min = 0.0;
  double mean = 0.0;
  double max = 0.0;
};

struct EdgeLoop {
  std::vector<int> nodes;  // node indices in connectivity order; the last connects to the first
  double length = 0.0;     // sum of side lengths
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  // Unit normal of the best-fit plane, oriented by the right-hand rule along `nodes`.
  Eigen::Vector3d plane_normal = Eigen::Vector3d::UnitZ();
  double planarity_rms = 0.0;  // RMS distance of the nodes to that plane
  LoopWidths widths;
};

// Problems found while resolving loops, by node index (Mesh::NumberOf gives file numbers).
struct MeshDiagnostics {
  std::vector<std::pair<int, int>> non_manifold_sides;  // sides used by more than two polygons
  std::vector<std::vector<int>> open_chains;            // boundary chains that do not close
  std::vector<int> pinch_nodes;                         // nodes on more than one loop pass
  std::vector<int> degenerate_polygons;                 // polygon indices with ~zero area
  std::vector<int> unreferenced_nodes;                  // nodes no polygon uses

  bool Clean() const {
    return non_manifold_sides.empty() && open_chains.empty() && pinch_nodes.empty() &&
           degenerate_polygons.empty() && unreferenced_nodes.empty();
  }
};

struct EdgeLoopResult {
  std::vector<EdgeLoop> loops;
  MeshDiagnostics diagnostics;
};

// Finds every boundary loop of `mesh`. Each loop starts along the winding of the lowest
// numbered polygon on it and follows that direction. Pinch nodes (where loops touch) are split
// deterministically: a pass through the node continues along the boundary side reached by
// walking around the node through the polygons of the incoming side's sector, and whenever a
// walk returns to a node already on it the closed part is cut off as its own loop, so every
// loop is simple (each node once).
EdgeLoopResult FindEdgeLoops(const Mesh& mesh);

// Fills length, centroid, plane and widths of a loop whose `nodes` are set.
void MeasureLoop(const Mesh& mesh, EdgeLoop& loop);

}  // namespace mannequin
