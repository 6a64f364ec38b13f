// Preparing a body mesh as files deliver it: coincident nodes (UV and normal seams, where an
// exporter duplicates a vertex per face corner) welded, and the mesh split into its connected
// parts so that eyes, teeth or hair cards can be set aside from the body surface.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "body/mesh.h"

namespace mannequin {

struct WeldResult {
  Mesh mesh;                 // used nodes in file order, keeping their file numbers
  int merged_nodes = 0;      // nodes that were folded into another within the tolerance
  int dropped_polygons = 0;  // polygons that collapsed (two corners merged) or repeated one
};

// Nodes closer than `tolerance` (same units as the mesh) become one, the first in file order
// standing for the rest; nodes no polygon uses are dropped. Grid hashing: O(n).
WeldResult WeldCoincidentNodes(const Mesh& mesh, double tolerance);

// Diagonal of the mesh's bounding box (0 for an empty mesh).
double BoundingBoxDiagonal(const Mesh& mesh);

struct MeshPart {
  Mesh mesh;                     // the part alone (nodes in file order, file numbers kept)
  int boundary_edges = 0;        // edges used by one polygon only (0: a closed surface)
  double boundary_length = 0.0;  // their total length, mesh units
  double area = 0.0;             // surface area, mesh units squared
  Eigen::Vector3d centre{};      // mean of its nodes
  double size = 0.0;             // bounding-box diagonal
  bool Closed() const { return boundary_edges == 0; }
};

// The edge-connected parts, largest area first.
std::vector<MeshPart> SplitConnectedParts(const Mesh& mesh);

}  // namespace mannequin
