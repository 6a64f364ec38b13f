// DropDanglingPolygons: a fin on a side of a closed surface (the side then used three times,
// an open boundary chain through the fin) is removed; a closed surface is left alone.
#include "body/mesh_repair.h"

#include <gtest/gtest.h>

#include "body/edge_loops.h"

namespace mannequin {
namespace {

// A closed tetrahedron, outward.
Mesh Tetrahedron() {
  Mesh m;
  m.nodes = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.polygons = {Polygon::Triangle(0, 2, 1), Polygon::Triangle(0, 1, 3), Polygon::Triangle(1, 2, 3),
                Polygon::Triangle(0, 3, 2)};
  m.NumberNodesSequentially();
  return m;
}

TEST(DropDanglingPolygons, ClosedSurfaceIsUnchanged) {
  Mesh m = Tetrahedron();
  const DanglingRepair r = DropDanglingPolygons(m);
  EXPECT_EQ(r.dropped_polygons, 0);
  EXPECT_EQ(r.first_side_node_a, -1);
  EXPECT_EQ(m.polygons.size(), 4u);
}

TEST(DropDanglingPolygons, FinOfTwoTrianglesIsPeeledOffAndNoChainStaysOpen) {
  Mesh m = Tetrahedron();
  m.nodes.push_back({1, 1, -1});
  m.nodes.push_back({2, 1, -1});
  m.NumberNodesSequentially();
  m.polygons.push_back(Polygon::Triangle(0, 1, 4));  // on side 0-1, used three times
  m.polygons.push_back(Polygon::Triangle(1, 5, 4));  // the fin's second row
  ASSERT_FALSE(FindEdgeLoops(m).diagnostics.open_chains.empty());
  const DanglingRepair r = DropDanglingPolygons(m);
  EXPECT_EQ(r.first_side_node_a, 1);  // file numbers of side 0-1
  EXPECT_EQ(r.first_side_node_b, 2);
  EXPECT_EQ(r.remaining_non_manifold, 0);
  EXPECT_EQ(r.dropped_polygons, 1);  // the row on the side; the rest hangs by a node only
  const EdgeLoopResult loops = FindEdgeLoops(m);
  EXPECT_TRUE(loops.diagnostics.open_chains.empty());
  EXPECT_TRUE(loops.diagnostics.non_manifold_sides.empty());
}

}  // namespace
}  // namespace mannequin
