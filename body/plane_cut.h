// Cutting a polygon mesh by a plane, or by a surface made of two planes (the hip edge: an
// inclined plane medially, a transverse plane laterally, meeting in a crease).
//
// Polygons that cross the surface are split with new nodes exactly on the surface. A new node
// is computed once per crossed side and shared by the polygons on both sides, so the cut is
// watertight; nodes within a tiny tolerance of the surface are moved onto it and used as
// cut nodes instead of creating slivers. A quad may become two quads, a triangle and a
// pentagon (triangulated), and so on; every piece keeps its polygon's orientation.
//
// Cutting is two-step so that a caller can cut only part of the intersection: AnalyseCut
// finds the connected pieces of the intersection (cross-sections: one loop per arm, leg,
// finger the surface meets) without changing the mesh; ApplyCut splits the polygons of the
// chosen cross-sections. Both are linear in the number of polygons of the piece cut.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "body/mesh.h"

namespace mannequin {

// An oriented plane: value(p) = normal . (p - point), positive on the side `normal` points to.
struct Plane {
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit length

  double SignedDistance(const Eigen::Vector3d& p) const { return normal.dot(p - point); }
};

// The surface that separates two segments; its positive side is the distal segment. Either
// one plane (`front`), or two planes whose half-spaces intersect: the distal side is where
// both signed distances are positive, Value(p) = min(front(p), back(p)). That surface is
// continuous (a crease along the line where the planes meet), so a cut by it is one loop per
// cross-section with every node exactly on one of the two planes. The hip edge is such a
// surface (SPEC 3): the inclined plane on the medial side, the transverse plane on the lateral
// side, meeting at the hip centre.
struct CutSurface {
  Plane front;
  bool piecewise = false;
  Plane back;  // the second plane (piecewise only)

  static CutSurface FromPlane(const Plane& plane);
  static CutSurface FromTwoPlanes(const Plane& front, const Plane& back);
  // The plane that applies at p (the one with the smaller signed distance).
  const Plane& ActivePlane(const Eigen::Vector3d& p) const;
  // Signed distance to the active plane; > 0 on the distal side.
  double Value(const Eigen::Vector3d& p) const { return ActivePlane(p).SignedDistance(p); }
  // The point on segment a -> b where the side changes; a and b must be on opposite sides.
  // The point lies exactly (up to rounding) on one of the planes; the result does not depend
  // on the order of a and b.
  Eigen::Vector3d Crossing(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
};

struct PlaneCutOptions {
  double snap_tolerance = 1e-9;  // nodes closer than this (mesh units) are moved onto the surface

  void Check() const;  // throws mannequin::Error
};

// One connected piece of the intersection of the surface with the mesh, e.g. one loop.
struct CutCrossSection {
  std::vector<std::pair<int, int>> sides;              // loop sides as pairs of cut-point ids
  double length = 0.0;                                 // sum of side lengths
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // length-weighted side midpoints
  int point_count = 0;                                 // cut points in this cross-section
};

// What AnalyseCut found; feed it to ApplyCut. Valid until the mesh is changed otherwise.
struct CutAnalysis {
  // A point on the surface: an existing node (node >= 0) or a crossed side (a, b).
  struct CutPoint {
    int node = -1;
    int a = -1, b = -1;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
  };
  // A piece of a split polygon: its corners as (node index) or (-1 - cut point id).
  struct Piece {
    std::vector<int> corners;
    int8_t side = 0;  // +1 distal, -1 proximal
  };
  struct SplitPolygon {
    int polygon = -1;           // index into mesh.polygons
    std::vector<Piece> pieces;  // replaces the polygon
    int section = -1;           // cross-section the polygon's cut belongs to
  };

  std::vector<CutPoint> points;
  std::vector<int> point_section;  // per point: index into sections
  std::vector<CutCrossSection> sections;
  std::vector<SplitPolygon> split;  // polygons with nodes on both sides
  std::vector<int8_t> node_side;    // per mesh node: +1, -1, 0 (on the surface), 2 (not in piece)
  int snapped_nodes = 0;            // nodes moved onto the surface
  CutSurface surface;               // the surface analysed
};

// Finds the cross-sections of `surface` with the polygons `piece` (indices into
// mesh.polygons). Nodes within the snap tolerance are moved onto the surface (the only change
// to `mesh`).
CutAnalysis AnalyseCut(Mesh& mesh, const std::vector<int>& piece, const CutSurface& surface,
                       const PlaneCutOptions& options = {});

struct AppliedCut {
  std::vector<int> removed_polygons;  // split polygons (indices into mesh.polygons, now stale)
  std::vector<int> added_polygons;    // their pieces, appended to mesh.polygons
  std::vector<int8_t> added_sides;    // side of each added polygon
  int added_nodes = 0;                // new nodes appended to mesh.nodes
  std::vector<std::pair<int, int>> loop_sides;  // node pairs of the cut loops, the new edge
};

// Splits the polygons whose cut belongs to one of `sections` (indices into
// analysis.sections). New nodes are appended to mesh.nodes (numbered after the largest node
// number), pieces to mesh.polygons; the split polygons stay in place and must be dropped by
// the caller (see removed_polygons). Pentagons are triangulated.
AppliedCut ApplyCut(Mesh& mesh, const CutAnalysis& analysis, const std::vector<int>& sections);

// Side of a polygon that does not cross: +1 if any node is distal, -1 if any is proximal.
// A polygon lying in the surface (every node on it, e.g. the flat top of a torso at the neck
// plane) goes with the body it closes: proximal when its normal points along the surface
// normal (it is the proximal part's distal face), distal otherwise. This needs consistently
// outward-oriented polygons, as segment meshes are.
int PolygonSide(const CutAnalysis& analysis, const Mesh& mesh, const Polygon& polygon);

// Convenience: cuts every crossing polygon of the whole mesh. Returns the cut mesh (split
// polygons replaced by their pieces, others kept in order) and the side of each polygon.
struct MeshCut {
  Mesh mesh;
  std::vector<int8_t> polygon_sides;
  std::vector<std::pair<int, int>> loop_sides;
  int new_nodes = 0;
  int sections = 0;
};
MeshCut CutMesh(const Mesh& mesh, const CutSurface& surface, const PlaneCutOptions& options = {});

}  // namespace mannequin
