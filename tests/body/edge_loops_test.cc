#include "body/edge_loops.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <random>
#include <set>

#include "io/legacy/segment_file.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// Centroids and lengths below are sums of a handful of exact terms: 1e-12 covers rounding.
constexpr double kExact = 1e-12;

Mesh MakeMesh(std::vector<Eigen::Vector3d> nodes, std::vector<Polygon> polygons) {
  Mesh mesh;
  mesh.nodes = std::move(nodes);
  mesh.NumberNodesSequentially();
  mesh.polygons = std::move(polygons);
  return mesh;
}

// Every consecutive pair of a loop (and last -> first) must be a side of exactly one polygon.
void ExpectLoopFollowsBoundary(const Mesh& mesh, const EdgeLoop& loop) {
  std::map<std::pair<int, int>, int> uses;
  for (const Polygon& p : mesh.polygons) {
    for (int k = 0; k < p.size; ++k) {
      const int a = p.nodes[k], b = p.nodes[(k + 1) % p.size];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  const int n = static_cast<int>(loop.nodes.size());
  for (int i = 0; i < n; ++i) {
    const int a = loop.nodes[i], b = loop.nodes[(i + 1) % n];
    EXPECT_EQ((uses[{std::min(a, b), std::max(a, b)}]), 1) << "side " << a << "-" << b;
  }
}

const std::string kSphere =
    std::string(MANNEQUIN_SOURCE_DIR) + "/../shared/reference/appendix_b_sphere.seg";

TEST(EdgeLoops, AppendixSphereIsClosed) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kSphere);
  const BodySegment seg = ReadSegmentFile(kSphere);
  const EdgeLoopResult result = FindEdgeLoops(seg.WorldMesh());
  EXPECT_TRUE(result.loops.empty());
  EXPECT_TRUE(result.diagnostics.Clean());
}

// A prism tube whose cross-section is the pentagon (0,0) (2,0) (4,0) (4,3) (0,3), bottom at
// z = 0 and top at z = 1. By hand: sides 2, 2, 3, 4, 3 (length 14) with midpoints (1,0)
// (3,0) (4,1.5) (2,3) (0,1.5); sum L*m = (28, 21), centroid (2, 1.5). The node mean would
// be (2, 1.2), so this checks the length weighting.
Mesh PentagonTube() {
  const double xy[5][2] = {{0, 0}, {2, 0}, {4, 0}, {4, 3}, {0, 3}};
  std::vector<Eigen::Vector3d> nodes;
  for (int ring = 0; ring < 2; ++ring) {
    for (const auto& p : xy) nodes.emplace_back(p[0], p[1], ring);
  }
  std::vector<Polygon> quads;
  for (int k = 0; k < 5; ++k)
    quads.push_back(Polygon::Quad(k, (k + 1) % 5, 5 + (k + 1) % 5, 5 + k));
  return MakeMesh(nodes, quads);
}

TEST(EdgeLoops, OpenTubeHasTwoLoopsWithHandComputedCentroids) {
  const Mesh tube = PentagonTube();
  const EdgeLoopResult result = FindEdgeLoops(tube);
  EXPECT_TRUE(result.diagnostics.Clean());
  ASSERT_EQ(result.loops.size(), 2u);
  std::vector<EdgeLoop> loops = result.loops;
  std::sort(loops.begin(), loops.end(),
            [](const EdgeLoop& a, const EdgeLoop& b) { return a.centroid.z() < b.centroid.z(); });
  for (int ring = 0; ring < 2; ++ring) {
    const EdgeLoop& loop = loops[ring];
    EXPECT_EQ(loop.nodes.size(), 5u);
    ExpectLoopFollowsBoundary(tube, loop);
    EXPECT_NEAR(loop.length, 14.0, kExact);
    EXPECT_LT((loop.centroid - Eigen::Vector3d(2, 1.5, ring)).norm(), kExact);
    EXPECT_NEAR(std::abs(loop.plane_normal.z()), 1.0, kExact);
    EXPECT_NEAR(loop.planarity_rms, 0.0, kExact);
  }
  // The loops run along their polygons' winding. The quads' normals point out of the tube, so
  // they run along the bottom ring counter-clockwise seen from +z (right-hand normal +z) and
  // along the top ring clockwise (normal -z).
  EXPECT_GT(loops[0].plane_normal.z(), 0.0);
  EXPECT_LT(loops[1].plane_normal.z(), 0.0);
}

TEST(EdgeLoops, RegularOctagonWidthsAreTheDiameter) {
  // An octagonal tube of radius 0.05: every opposite-node distance is 0.1, length 16 r sin(pi/8).
  const double r = 0.05;
  std::vector<Eigen::Vector3d> nodes;
  for (int ring = 0; ring < 2; ++ring) {
    for (int k = 0; k < 8; ++k) {
      nodes.emplace_back(r * std::cos(k * std::numbers::pi / 4),
                         r * std::sin(k * std::numbers::pi / 4), 0.3 * ring);
    }
  }
  std::vector<Polygon> quads;
  for (int k = 0; k < 8; ++k)
    quads.push_back(Polygon::Quad(k, (k + 1) % 8, 8 + (k + 1) % 8, 8 + k));
  const EdgeLoopResult result = FindEdgeLoops(MakeMesh(nodes, quads));
  ASSERT_EQ(result.loops.size(), 2u);
  for (const EdgeLoop& loop : result.loops) {
    EXPECT_NEAR(loop.length, 16 * r * std::sin(std::numbers::pi / 8), kExact);
    EXPECT_NEAR(loop.widths.min, 2 * r, kExact);
    EXPECT_NEAR(loop.widths.mean, 2 * r, kExact);
    EXPECT_NEAR(loop.widths.max, 2 * r, kExact);
    EXPECT_NEAR(loop.centroid.head<2>().norm(), 0.0, kExact);
  }
}

TEST(EdgeLoops, TriangleStripIsOneRectangularLoop) {
  // m = 6 unit columns of two triangles each: the loop is the 6 x 1 rectangle, 2 (m + 1) nodes,
  // length 2m + 2 = 14, centroid (m / 2, 1 / 2).
  const int m = 6;
  std::vector<Eigen::Vector3d> nodes;
  for (int i = 0; i <= m; ++i) nodes.emplace_back(i, 0, 0);
  for (int i = 0; i <= m; ++i) nodes.emplace_back(i, 1, 0);
  std::vector<Polygon> tris;
  for (int i = 0; i < m; ++i) {
    tris.push_back(Polygon::Triangle(i, i + 1, m + 1 + i));
    tris.push_back(Polygon::Triangle(i + 1, m + 2 + i, m + 1 + i));
  }
  const Mesh strip = MakeMesh(nodes, tris);
  const EdgeLoopResult result = FindEdgeLoops(strip);
  EXPECT_TRUE(result.diagnostics.Clean());
  ASSERT_EQ(result.loops.size(), 1u);
  EXPECT_EQ(result.loops[0].nodes.size(), 14u);
  ExpectLoopFollowsBoundary(strip, result.loops[0]);
  EXPECT_NEAR(result.loops[0].length, 14.0, kExact);
  EXPECT_LT((result.loops[0].centroid - Eigen::Vector3d(3, 0.5, 0)).norm(), kExact);
  EXPECT_NEAR(result.loops[0].widths.min, 1.0, kExact);  // top node above each bottom node
}

// Nodes without a polygon (a reader's faces all dropped): no loop, and no pointer arithmetic
// on the empty side table (found by fuzz_ply under UBSan).
TEST(EdgeLoops, NodesWithoutPolygonsHaveNoLoops) {
  const Mesh mesh = MakeMesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {});
  EXPECT_TRUE(FindEdgeLoops(mesh).loops.empty());
}

TEST(EdgeLoops, QuadWithOneTriangle) {
  // Unit square plus the triangle (1,0) (2,0.5) (1,1). With s = sqrt(1.25) the loop has sides
  // 1, s, s, 1, 1: length 3 + 2s; sum L*m = (0.5 + 1.5s + 1.5s + 0.5, 0.25s + 0.75s + 1 + 0.5).
  const Mesh mesh = MakeMesh({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0.5, 0}},
                             {Polygon::Quad(0, 1, 2, 3), Polygon::Triangle(1, 4, 2)});
  const double s = std::sqrt(1.25);
  const EdgeLoopResult result = FindEdgeLoops(mesh);
  EXPECT_TRUE(result.diagnostics.Clean());
  ASSERT_EQ(result.loops.size(), 1u);
  const EdgeLoop& loop = result.loops[0];
  EXPECT_EQ(loop.nodes.size(), 5u);
  ExpectLoopFollowsBoundary(mesh, loop);
  EXPECT_NEAR(loop.length, 3 + 2 * s, kExact);
  const Eigen::Vector3d expected((1 + 3 * s) / (3 + 2 * s), (1.5 + s) / (3 + 2 * s), 0);
  EXPECT_LT((loop.centroid - expected).norm(), kExact);
  EXPECT_GT(loop.plane_normal.z(), 0.0);  // both polygons wind counter-clockwise seen from +z
}

// A w x h grid of unit quads in the plane z = 0 with some cells left out.
Mesh Grid(int w, int h, const std::set<std::pair<int, int>>& holes) {
  std::vector<Eigen::Vector3d> nodes;
  for (int j = 0; j <= h; ++j) {
    for (int i = 0; i <= w; ++i) nodes.emplace_back(i, j, 0);
  }
  const auto id = [&](int i, int j) { return j * (w + 1) + i; };
  std::vector<Polygon> quads;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (holes.count({i, j})) continue;
      quads.push_back(Polygon::Quad(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)));
    }
  }
  return MakeMesh(nodes, quads);
}

TEST(EdgeLoops, MeshWithTwoHoles) {
  // 5 x 3 grid without cells (1,1) and (3,1): the outer rectangle (length 16, centroid
  // (2.5, 1.5)) and two unit squares (length 4, centroids (1.5, 1.5) and (3.5, 1.5)).
  const Mesh mesh = Grid(5, 3, {{1, 1}, {3, 1}});
  const EdgeLoopResult result = FindEdgeLoops(mesh);
  EXPECT_TRUE(result.diagnostics.Clean());
  ASSERT_EQ(result.loops.size(), 3u);
  std::vector<EdgeLoop> loops = result.loops;
  std::sort(loops.begin(), loops.end(), [](const EdgeLoop& a, const EdgeLoop& b) {
    return std::make_pair(-a.length, a.centroid.x()) < std::make_pair(-b.length, b.centroid.x());
  });
  EXPECT_NEAR(loops[0].length, 16.0, kExact);
  EXPECT_LT((loops[0].centroid - Eigen::Vector3d(2.5, 1.5, 0)).norm(), kExact);
  EXPECT_EQ(loops[0].nodes.size(), 16u);
  EXPECT_NEAR(loops[1].length, 4.0, kExact);
  EXPECT_LT((loops[1].centroid - Eigen::Vector3d(1.5, 1.5, 0)).norm(), kExact);
  EXPECT_NEAR(loops[2].length, 4.0, kExact);
  EXPECT_LT((loops[2].centroid - Eigen::Vector3d(3.5, 1.5, 0)).norm(), kExact);
  for (const EdgeLoop& loop : loops) ExpectLoopFollowsBoundary(mesh, loop);
  // The holes run against the outer loop (the surface's winding): opposite normals.
  EXPECT_GT(loops[0].plane_normal.z(), 0.0);
  EXPECT_LT(loops[1].plane_normal.z(), 0.0);
  EXPECT_LT(loops[2].plane_normal.z(), 0.0);
}

// ---- diagnostics ----

TEST(EdgeLoopDiagnostics, NonManifoldSideAndTheOpenChainItLeaves) {
  // Three triangles share the side 0-1 (a fin).
  const Mesh mesh = MakeMesh(
      {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -1, 0}, {0.5, 0, 1}},
      {Polygon::Triangle(0, 1, 2), Polygon::Triangle(1, 0, 3), Polygon::Triangle(0, 1, 4)});
  const EdgeLoopResult result = FindEdgeLoops(mesh);
  const MeshDiagnostics& d = result.diagnostics;
  EXPECT_EQ(d.non_manifold_sides, (std::vector<std::pair<int, int>>{{0, 1}}));
  // The six boundary sides make one closed loop and one chain from 0 to 1 that cannot close.
  ASSERT_EQ(d.open_chains.size(), 1u);
  ASSERT_EQ(d.open_chains[0].size(), 3u);
  std::vector<int> ends{d.open_chains[0].front(), d.open_chains[0].back()};
  std::sort(ends.begin(), ends.end());
  EXPECT_EQ(ends, (std::vector<int>{0, 1}));
  EXPECT_EQ(result.loops.size(), 1u);
  EXPECT_FALSE(d.Clean());
}

TEST(EdgeLoopDiagnostics, PinchBetweenTwoHolesIsSplitBySector) {
  // 4 x 4 grid without cells (1,1) and (2,2): the holes touch at node (2,2) = index 12.
  // Splitting by sector gives two unit-square loops, not one figure-eight of 8 sides.
  const Mesh mesh = Grid(4, 4, {{1, 1}, {2, 2}});
  const EdgeLoopResult result = FindEdgeLoops(mesh);
  EXPECT_EQ(result.diagnostics.pinch_nodes, (std::vector<int>{12}));
  ASSERT_EQ(result.loops.size(), 3u);
  int squares = 0;
  for (const EdgeLoop& loop : result.loops) {
    ExpectLoopFollowsBoundary(mesh, loop);
    if (loop.nodes.size() != 4) continue;
    ++squares;
    EXPECT_NEAR(loop.length, 4.0, kExact);
    EXPECT_NE(std::find(loop.nodes.begin(), loop.nodes.end(), 12), loop.nodes.end());
  }
  EXPECT_EQ(squares, 2);
  // Deterministic: the same input gives the same loops in the same order.
  const EdgeLoopResult again = FindEdgeLoops(mesh);
  ASSERT_EQ(again.loops.size(), result.loops.size());
  for (std::size_t i = 0; i < again.loops.size(); ++i) {
    EXPECT_EQ(again.loops[i].nodes, result.loops[i].nodes);
  }
}

TEST(EdgeLoopDiagnostics, BowTieTrianglesGiveTwoLoops) {
  const Mesh mesh = MakeMesh({{0, 0, 0}, {1, 0.5, 0}, {1, -0.5, 0}, {-1, -0.5, 0}, {-1, 0.5, 0}},
                             {Polygon::Triangle(0, 2, 1), Polygon::Triangle(0, 4, 3)});
  const EdgeLoopResult result = FindEdgeLoops(mesh);
  EXPECT_EQ(result.diagnostics.pinch_nodes, (std::vector<int>{0}));
  ASSERT_EQ(result.loops.size(), 2u);
  for (const EdgeLoop& loop : result.loops) EXPECT_EQ(loop.nodes.size(), 3u);
}

TEST(EdgeLoopDiagnostics, DegeneratePolygonsAndUnreferencedNodes) {
  // Polygon 1 is a triangle on a line, polygon 2 a quad with all four nodes on the x axis;
  // node 6 is used by nobody.
  const Mesh folded =
      MakeMesh({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0}, {3, 0, 0}, {5, 5, 5}},
               {Polygon::Quad(0, 1, 4, 3), Polygon::Triangle(0, 1, 2), Polygon::Quad(1, 2, 5, 0)});
  const EdgeLoopResult result = FindEdgeLoops(folded);
  EXPECT_EQ(result.diagnostics.degenerate_polygons, (std::vector<int>{1, 2}));
  EXPECT_EQ(result.diagnostics.unreferenced_nodes, (std::vector<int>{6}));
}

TEST(EdgeLoopDiagnostics, EmptyMeshHasNoLoops) {
  const EdgeLoopResult result = FindEdgeLoops(Mesh{});
  EXPECT_TRUE(result.loops.empty());
  EXPECT_TRUE(result.diagnostics.Clean());
}

// ---- synthetic: random closed meshes with random holes, against brute force ----

// A torus of m x n quads (radii R, r), node positions jittered so no two sides are equal.
Mesh Torus(int m, int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  std::vector<Eigen::Vector3d> nodes;
  const double R = 1.0, r = 0.3;
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      const double u = 2 * std::numbers::pi * i / m, v = 2 * std::numbers::pi * j / n;
      nodes.emplace_back((R + r * std::cos(v)) * std::cos(u) + jitter(rng),
                         (R + r * std::cos(v)) * std::sin(u) + jitter(rng),
                         r * std::sin(v) + jitter(rng));
    }
  }
  std::vector<Polygon> quads;
  const auto id = [&](int i, int j) { return ((i + m) % m) * n + (j + n) % n; };
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) {
      quads.push_back(Polygon::Quad(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)));
    }
  }
  return MakeMesh(nodes, quads);
}

// An icosahedron subdivided `levels` times and projected on the unit sphere (all triangles).
Mesh IcoSphere(int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Eigen::Vector3d> nodes = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                                        {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                                        {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> tris = {
      {0, 11, 5},  {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},   {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> middle;
    const auto mid = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      nodes.push_back(0.5 * (nodes[a] + nodes[b]));
      return middle[key] = static_cast<int>(nodes.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : tris) {
      const int ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      next.push_back({f[0], ab, ca});
      next.push_back({f[1], bc, ab});
      next.push_back({f[2], ca, bc});
      next.push_back({ab, bc, ca});
    }
    tris = std::move(next);
  }
  for (auto& p : nodes) p.normalize();
  std::vector<Polygon> polygons;
  for (const auto& f : tris) polygons.push_back(Polygon::Triangle(f[0], f[1], f[2]));
  return MakeMesh(nodes, polygons);
}

// Removes random polygons such that no two removed polygons share a node (so the holes
// never touch and each removed polygon leaves exactly one loop of its own nodes).
Mesh PunchHoles(const Mesh& closed, int holes, std::mt19937& rng) {
  std::vector<int> order(closed.polygons.size());
  std::iota(order.begin(), order.end(), 0);
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<char> touched(closed.nodes.size(), 0), removed(closed.polygons.size(), 0);
  int made = 0;
  for (int pi : order) {
    if (made == holes) break;
    const Polygon& p = closed.polygons[pi];
    bool free = true;
    for (int k = 0; k < p.size; ++k) free = free && !touched[p.nodes[k]];
    if (!free) continue;
    for (int k = 0; k < p.size; ++k) touched[p.nodes[k]] = 1;
    removed[pi] = 1;
    ++made;
  }
  Mesh open = closed;
  open.polygons.clear();
  for (std::size_t pi = 0; pi < closed.polygons.size(); ++pi) {
    if (!removed[pi]) open.polygons.push_back(closed.polygons[pi]);
  }
  return open;
}

// Brute force, independent of FindEdgeLoops: count every side in a std::map, keep the sides
// used once, group them into connected components with union-find, and sum L * m per
// component. Returns component node set -> (length, centroid).
std::map<std::set<int>, std::pair<double, Eigen::Vector3d>> BruteForceLoops(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> uses;
  for (const Polygon& p : mesh.polygons) {
    for (int k = 0; k < p.size; ++k) {
      const int a = p.nodes[k], b = p.nodes[(k + 1) % p.size];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::vector<int> parent(mesh.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto find = [&](int v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  std::vector<std::pair<int, int>> boundary;
  for (const auto& [side, count] : uses) {
    if (count != 1) continue;
    boundary.push_back(side);
    parent[find(side.first)] = find(side.second);
  }
  std::map<int, std::set<int>> nodes_of;
  std::map<int, std::pair<double, Eigen::Vector3d>> sums;
  for (const auto& [a, b] : boundary) {
    const int root = find(a);
    nodes_of[root].insert({a, b});
    const double l = (mesh.nodes[b] - mesh.nodes[a]).norm();
    auto& [length, weighted] = sums.try_emplace(root, 0.0, Eigen::Vector3d::Zero()).first->second;
    length += l;
    weighted += l * 0.5 * (mesh.nodes[a] + mesh.nodes[b]);
  }
  std::map<std::set<int>, std::pair<double, Eigen::Vector3d>> out;
  for (const auto& [root, sum] : sums) {
    out[nodes_of[root]] = {sum.first, sum.second / sum.first};
  }
  return out;
}

void ExpectMatchesBruteForce(const Mesh& mesh, std::size_t expected_loops) {
  const EdgeLoopResult result = FindEdgeLoops(mesh);
  // (Cutting out a block leaves its inner nodes unreferenced; nothing else may be reported.)
  EXPECT_TRUE(result.diagnostics.non_manifold_sides.empty());
  EXPECT_TRUE(result.diagnostics.open_chains.empty());
  EXPECT_TRUE(result.diagnostics.pinch_nodes.empty());
  EXPECT_TRUE(result.diagnostics.degenerate_polygons.empty());
  const auto expected = BruteForceLoops(mesh);
  ASSERT_EQ(expected.size(), expected_loops);
  ASSERT_EQ(result.loops.size(), expected_loops);
  for (const EdgeLoop& loop : result.loops) {
    const std::set<int> key(loop.nodes.begin(), loop.nodes.end());
    ASSERT_EQ(key.size(), loop.nodes.size()) << "a node repeats in a loop";
    const auto it = expected.find(key);
    ASSERT_NE(it, expected.end()) << "loop not found by brute force";
    // Same sums in a different order: a few ulps of the unit-size coordinates.
    EXPECT_NEAR(loop.length, it->second.first, 1e-12);
    EXPECT_LT((loop.centroid - it->second.second).norm(), 1e-12);
    ExpectLoopFollowsBoundary(mesh, loop);
  }
}

TEST(EdgeLoopsSynthetic, TorusWithRandomHolesMatchesBruteForce) {
  std::mt19937 rng(20261214);
  for (int trial = 0; trial < 20; ++trial) {
    const Mesh closed = Torus(24 + trial, 12 + trial % 5, rng);
    EXPECT_TRUE(FindEdgeLoops(closed).loops.empty());
    const int holes = 1 + trial % 9;
    ExpectMatchesBruteForce(PunchHoles(closed, holes, rng), holes);
  }
}

TEST(EdgeLoopsSynthetic, IcoSphereWithRandomHolesMatchesBruteForce) {
  std::mt19937 rng(7);
  const Mesh closed = IcoSphere(3);  // 1280 triangles
  const EdgeLoopResult whole = FindEdgeLoops(closed);
  EXPECT_TRUE(whole.loops.empty());
  EXPECT_TRUE(whole.diagnostics.Clean());
  for (int trial = 0; trial < 20; ++trial) {
    const int holes = 1 + 3 * trial;
    ExpectMatchesBruteForce(PunchHoles(closed, holes, rng), holes);
  }
}

TEST(EdgeLoopsSynthetic, MergedHolesMatchBruteForce) {
  // Rectangular blocks cut out of a torus, separated so they never touch: loops of 2 (w + h)
  // nodes each, still against brute force.
  std::mt19937 rng(99);
  for (int trial = 0; trial < 10; ++trial) {
    const int m = 40, n = 20;
    const Mesh closed = Torus(m, n, rng);
    std::set<int> cut;
    int blocks = 0;
    std::vector<char> near(closed.nodes.size(), 0);
    std::uniform_int_distribution<int> pick_i(0, m - 1), pick_j(0, n - 1), size(1, 4);
    for (int attempt = 0; attempt < 50 && blocks < 4; ++attempt) {
      const int i0 = pick_i(rng), j0 = pick_j(rng), w = size(rng), h = size(rng);
      std::vector<int> cells;
      bool free = true;
      for (int di = 0; di < w && free; ++di) {
        for (int dj = 0; dj < h && free; ++dj) {
          const int cell = ((i0 + di) % m) * n + (j0 + dj) % n;
          const Polygon& p = closed.polygons[cell];
          for (int k = 0; k < 4; ++k) free = free && !near[p.nodes[k]];
          cells.push_back(cell);
        }
      }
      if (!free) continue;
      // Mark the block's nodes and a one-cell margin so the next block cannot touch it.
      for (int di = -1; di <= w; ++di) {
        for (int dj = -1; dj <= h; ++dj) {
          const int cell = ((i0 + di + m) % m) * n + (j0 + dj + n) % n;
          for (int k = 0; k < 4; ++k) near[closed.polygons[cell].nodes[k]] = 1;
        }
      }
      cut.insert(cells.begin(), cells.end());
      ++blocks;
    }
    Mesh open = closed;
    open.polygons.clear();
    for (int pi = 0; pi < static_cast<int>(closed.polygons.size()); ++pi) {
      if (!cut.count(pi)) open.polygons.push_back(closed.polygons[pi]);
    }
    ExpectMatchesBruteForce(open, blocks);
  }
}

}  // namespace
}  // namespace mannequin
