// Welding coincident nodes and splitting parts: a cube written as an exporter writes it (4
// nodes per face, 24 in all) becomes one closed 8-node surface; two cubes are two parts,
// the larger first; nodes farther apart than the tolerance stay apart.
#include "body/mesh_weld.h"

#include <gtest/gtest.h>

namespace mannequin {
namespace {

// A cube of side `a` at `origin`, each face with its own four nodes (a UV/normal seam on every
// edge), outward quads.
Mesh SeamedCube(double a, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero()) {
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  Mesh mesh;
  for (const auto& f : faces) {
    const int first = static_cast<int>(mesh.nodes.size());
    for (int c : f) {
      mesh.nodes.push_back(origin + a * Eigen::Vector3d(((c + 1) / 2) % 2, (c / 2) % 2, c / 4));
    }
    mesh.polygons.push_back(Polygon::Quad(first, first + 1, first + 2, first + 3));
  }
  mesh.NumberNodesSequentially();
  return mesh;
}

TEST(WeldCoincidentNodes, SeamedCubeBecomesOneClosedSurface) {
  const WeldResult r = WeldCoincidentNodes(SeamedCube(1.0), 1e-6);
  EXPECT_EQ(r.mesh.nodes.size(), 8u);
  EXPECT_EQ(r.merged_nodes, 16);
  EXPECT_EQ(r.mesh.polygons.size(), 6u);
  const std::vector<MeshPart> parts = SplitConnectedParts(r.mesh);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_TRUE(parts[0].Closed());
  EXPECT_NEAR(parts[0].area, 6.0, 1e-12);
}

TEST(WeldCoincidentNodes, NodesBeyondTheToleranceStayApart) {
  Mesh mesh = SeamedCube(1.0);
  mesh.nodes[4] += Eigen::Vector3d(1e-3, 0, 0);  // one corner of one face moved 1 mm
  const WeldResult r = WeldCoincidentNodes(mesh, 1e-6);
  EXPECT_EQ(r.mesh.nodes.size(), 9u);
  EXPECT_FALSE(SplitConnectedParts(r.mesh)[0].Closed());
  EXPECT_EQ(WeldCoincidentNodes(mesh, 2e-3).mesh.nodes.size(), 8u);
}

TEST(WeldCoincidentNodes, CollapsedAndRepeatedPolygonsAreDropped) {
  Mesh mesh = SeamedCube(1.0);
  mesh.polygons.push_back(mesh.polygons[0]);            // repeated
  mesh.polygons.push_back(Polygon::Triangle(0, 0, 1));  // collapsed
  const WeldResult r = WeldCoincidentNodes(mesh, 1e-6);
  EXPECT_EQ(r.dropped_polygons, 2);
  EXPECT_EQ(r.mesh.polygons.size(), 6u);
}

TEST(SplitConnectedParts, LargestAreaFirst) {
  Mesh two = SeamedCube(0.1, Eigen::Vector3d(5, 0, 0));
  two.Append(SeamedCube(1.0));
  const std::vector<MeshPart> parts = SplitConnectedParts(WeldCoincidentNodes(two, 1e-6).mesh);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_NEAR(parts[0].area, 6.0, 1e-12);
  EXPECT_NEAR(parts[1].area, 0.06, 1e-12);
  EXPECT_NEAR(parts[1].centre.x(), 5.05, 1e-12);
  EXPECT_TRUE(parts[1].Closed());
}

}  // namespace
}  // namespace mannequin
