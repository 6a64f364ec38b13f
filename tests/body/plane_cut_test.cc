// Plane cuts of analytic closed meshes (capsule, torus segment) by known planes: synthetic
// ground truth. Every polygon of these meshes is planar (surface-of-revolution quads are
// isosceles trapezoids, caps are fans of triangles), so splitting along a line preserves
// area exactly up to rounding.
#include "body/plane_cut.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <set>

#include "body/edge_loops.h"
#include "core/error.h"

namespace mannequin {
namespace {

// New nodes are computed as a + t (b - a) with t from the plane equation: exact up to a few
// ulps of coordinates of order 1, far below 1e-12.
constexpr double kOnPlaneTolerance = 1e-12;
// Areas are sums of O(1000) triangle areas of order 1e-3; rounding stays near 1e-14 relative.
constexpr double kAreaTolerance = 1e-9;

// A closed surface of revolution about z from a profile (rho, z), first and last rho = 0
// (poles), `around` nodes per ring. Quads between rings, triangle fans at the poles, outward.
Mesh SurfaceOfRevolution(const std::vector<std::pair<double, double>>& profile, int around) {
  Mesh mesh;
  const int rings = static_cast<int>(profile.size()) - 2;
  mesh.nodes.emplace_back(0.0, 0.0, profile.front().second);
  for (int i = 1; i <= rings; ++i) {
    for (int j = 0; j < around; ++j) {
      const double phi = 2.0 * std::numbers::pi * j / around;
      mesh.nodes.emplace_back(profile[i].first * std::cos(phi), profile[i].first * std::sin(phi),
                              profile[i].second);
    }
  }
  const int top = static_cast<int>(mesh.nodes.size());
  mesh.nodes.emplace_back(0.0, 0.0, profile.back().second);
  auto node = [&](int ring, int j) { return 1 + (ring - 1) * around + (j % around); };
  for (int j = 0; j < around; ++j)
    mesh.polygons.push_back(Polygon::Triangle(0, node(1, j + 1), node(1, j)));
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < around; ++j) {
      mesh.polygons.push_back(
          Polygon::Quad(node(i, j), node(i, j + 1), node(i + 1, j + 1), node(i + 1, j)));
    }
  }
  for (int j = 0; j < around; ++j) {
    mesh.polygons.push_back(Polygon::Triangle(node(rings, j), node(rings, j + 1), top));
  }
  mesh.NumberNodesSequentially();
  return mesh;
}

// Capsule of radius r, cylinder from z = -h to h, hemispheres of `cap_rings` rings.
Mesh Capsule(double r, double h, int around, int cap_rings, int cylinder_rings) {
  std::vector<std::pair<double, double>> profile;
  profile.emplace_back(0.0, -h - r);
  for (int i = 1; i <= cap_rings; ++i) {
    const double a = -std::numbers::pi / 2 + (std::numbers::pi / 2) * i / cap_rings;
    profile.emplace_back(r * std::cos(a), -h + r * std::sin(a));
  }
  for (int i = 1; i < cylinder_rings; ++i)
    profile.emplace_back(r, -h + 2.0 * h * i / cylinder_rings);
  for (int i = 0; i < cap_rings; ++i) {
    const double a = (std::numbers::pi / 2) * i / cap_rings;
    profile.emplace_back(r * std::cos(a), h + r * std::sin(a));
  }
  profile.emplace_back(0.0, h + r);
  return SurfaceOfRevolution(profile, around);
}

// The part of a torus (axis z, radii R and r) with u in [u0, u1], closed by triangle fans at
// both ends.
Mesh TorusSegment(double big_r, double r, double u0, double u1, int along, int around) {
  Mesh mesh;
  for (int i = 0; i <= along; ++i) {
    const double u = u0 + (u1 - u0) * i / along;
    for (int j = 0; j < around; ++j) {
      const double v = 2.0 * std::numbers::pi * j / around;
      const double rho = big_r + r * std::cos(v);
      mesh.nodes.emplace_back(rho * std::cos(u), rho * std::sin(u), r * std::sin(v));
    }
  }
  auto node = [&](int i, int j) { return i * around + (j % around); };
  for (int i = 0; i < along; ++i) {
    for (int j = 0; j < around; ++j) {
      mesh.polygons.push_back(
          Polygon::Quad(node(i, j), node(i, j + 1), node(i + 1, j + 1), node(i + 1, j)));
    }
  }
  for (int end = 0; end < 2; ++end) {
    const double u = end == 0 ? u0 : u1;
    const int centre = static_cast<int>(mesh.nodes.size());
    mesh.nodes.emplace_back(big_r * std::cos(u), big_r * std::sin(u), 0.0);
    const int i = end == 0 ? 0 : along;
    for (int j = 0; j < around; ++j) {
      mesh.polygons.push_back(end == 0 ? Polygon::Triangle(node(i, j + 1), node(i, j), centre)
                                       : Polygon::Triangle(node(i, j), node(i, j + 1), centre));
    }
  }
  mesh.NumberNodesSequentially();
  return mesh;
}

double PolygonArea(const Mesh& mesh, const Polygon& p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& o = mesh.nodes[p.nodes[0]];
  for (int k = 1; k + 1 < p.size; ++k) {
    sum += (mesh.nodes[p.nodes[k]] - o).cross(mesh.nodes[p.nodes[k + 1]] - o);
  }
  return 0.5 * sum.norm();
}

double Area(const Mesh& mesh, const std::vector<int>& polygons) {
  double a = 0.0;
  for (int i : polygons) a += PolygonArea(mesh, mesh.polygons[i]);
  return a;
}

std::vector<int> All(const Mesh& mesh) {
  std::vector<int> all(mesh.polygons.size());
  std::iota(all.begin(), all.end(), 0);
  return all;
}

using Side = std::pair<int, int>;
Side Sorted(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// Sides used once by `polygons`: the boundary of that part of the mesh.
std::set<Side> BoundarySides(const Mesh& mesh, const std::vector<int>& polygons) {
  std::map<Side, int> uses;
  for (int i : polygons) {
    const Polygon& p = mesh.polygons[i];
    for (int k = 0; k < p.size; ++k) ++uses[Sorted(p.nodes[k], p.nodes[(k + 1) % p.size])];
  }
  std::set<Side> out;
  for (const auto& [side, n] : uses) {
    if (n == 1) out.insert(side);
  }
  return out;
}

// Every side of the whole mesh used exactly twice (closed and manifold).
bool Watertight(const Mesh& mesh) {
  std::map<Side, int> uses;
  for (const Polygon& p : mesh.polygons) {
    for (int k = 0; k < p.size; ++k) ++uses[Sorted(p.nodes[k], p.nodes[(k + 1) % p.size])];
  }
  for (const auto& [side, n] : uses) {
    if (n != 2) return false;
  }
  return true;
}

// The checks every cut of a closed mesh must pass.
struct CutCheck {
  double max_new_node_distance = 0.0;
  double area_before = 0.0, area_distal = 0.0, area_proximal = 0.0;
  std::set<Side> distal_boundary, proximal_boundary, loop;
};

CutCheck Check(const Mesh& original, const MeshCut& cut, const CutSurface& surface) {
  CutCheck c;
  for (std::size_t i = original.nodes.size(); i < cut.mesh.nodes.size(); ++i) {
    c.max_new_node_distance =
        std::max(c.max_new_node_distance, std::abs(surface.Value(cut.mesh.nodes[i])));
  }
  c.area_before = Area(original, All(original));
  std::vector<int> distal, proximal;
  for (std::size_t i = 0; i < cut.mesh.polygons.size(); ++i) {
    (cut.polygon_sides[i] > 0 ? distal : proximal).push_back(static_cast<int>(i));
  }
  c.area_distal = Area(cut.mesh, distal);
  c.area_proximal = Area(cut.mesh, proximal);
  c.distal_boundary = BoundarySides(cut.mesh, distal);
  c.proximal_boundary = BoundarySides(cut.mesh, proximal);
  for (const auto& [a, b] : cut.loop_sides) c.loop.insert(Sorted(a, b));
  return c;
}

void ExpectCleanCut(const Mesh& original, const MeshCut& cut, const CutSurface& surface) {
  const CutCheck c = Check(original, cut, surface);
  EXPECT_GT(cut.new_nodes, 0);
  EXPECT_LE(c.max_new_node_distance, kOnPlaneTolerance);
  EXPECT_NEAR(c.area_distal + c.area_proximal, c.area_before, kAreaTolerance * c.area_before);
  EXPECT_GT(c.area_distal, 0.0);
  EXPECT_GT(c.area_proximal, 0.0);
  EXPECT_FALSE(c.loop.empty());
  EXPECT_EQ(c.distal_boundary, c.loop);
  EXPECT_EQ(c.proximal_boundary, c.loop);
  EXPECT_TRUE(Watertight(cut.mesh));
  EXPECT_EQ(cut.polygon_sides.size(), cut.mesh.polygons.size());
}

// Every original polygon is either kept (same nodes) or replaced by pieces covering its area:
// none lost, none duplicated. Pieces are found as the added polygons; their total area must
// equal the removed polygons' total area.
void ExpectNoPolygonLostOrDuplicated(const Mesh& original, const MeshCut& cut) {
  std::multiset<std::vector<int>> before, after;
  auto key = [](const Polygon& p) {
    return std::vector<int>(p.nodes.begin(), p.nodes.begin() + p.size);
  };
  for (const Polygon& p : original.polygons) before.insert(key(p));
  for (const Polygon& p : cut.mesh.polygons) after.insert(key(p));
  double removed_area = 0.0;
  int removed = 0;
  for (const Polygon& p : original.polygons) {
    const auto n = after.count(key(p));
    EXPECT_LE(n, 1u) << "duplicated polygon";
    if (n == 0) {
      removed_area += PolygonArea(original, p);
      ++removed;
    }
  }
  double added_area = 0.0;
  int added = 0;
  for (const Polygon& p : cut.mesh.polygons) {
    if (before.count(key(p)) == 0) {
      added_area += PolygonArea(cut.mesh, p);
      ++added;
    }
  }
  EXPECT_GT(removed, 0);
  EXPECT_GE(added, 2 * removed);
  EXPECT_EQ(static_cast<int>(cut.mesh.polygons.size()),
            static_cast<int>(original.polygons.size()) - removed + added);
  EXPECT_NEAR(added_area, removed_area, kAreaTolerance * removed_area);
}

TEST(PlaneCut, CapsuleTransversePlaneGivesOneSharedLoop) {
  const Mesh capsule = Capsule(0.05, 0.10, 24, 6, 7);
  const CutSurface surface = CutSurface::FromPlane(Plane{{0, 0, 0.0123}, {0, 0, 1}});
  const MeshCut cut = CutMesh(capsule, surface);
  EXPECT_EQ(cut.sections, 1);
  EXPECT_EQ(cut.new_nodes, 24);  // one per vertical side of the ring crossed
  ExpectCleanCut(capsule, cut, surface);
  ExpectNoPolygonLostOrDuplicated(capsule, cut);
  // The loop is a regular 24-gon of radius 0.05 in the plane z = 0.0123.
  Mesh loop_mesh = cut.mesh;
  std::vector<int> distal;
  for (std::size_t i = 0; i < cut.mesh.polygons.size(); ++i) {
    if (cut.polygon_sides[i] > 0) distal.push_back(static_cast<int>(i));
  }
  std::vector<Polygon> kept;
  for (int i : distal) kept.push_back(cut.mesh.polygons[i]);
  loop_mesh.polygons = kept;
  const EdgeLoopResult loops = FindEdgeLoops(loop_mesh);
  ASSERT_EQ(loops.loops.size(), 1u);
  EXPECT_NEAR(loops.loops[0].centroid.z(), 0.0123, 1e-12);
  EXPECT_NEAR(loops.loops[0].centroid.head<2>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(loops.loops[0].length, 24 * 2 * 0.05 * std::sin(std::numbers::pi / 24), 1e-12);
}

TEST(PlaneCut, CapsuleObliquePlaneThroughCylinderAndCap) {
  const Mesh capsule = Capsule(0.05, 0.10, 32, 8, 9);
  const Eigen::Vector3d normal = Eigen::Vector3d(0.3, -0.5, 1.0).normalized();
  const CutSurface surface = CutSurface::FromPlane(Plane{{0.01, 0.02, 0.11}, normal});
  const MeshCut cut = CutMesh(capsule, surface);
  EXPECT_EQ(cut.sections, 1);
  ExpectCleanCut(capsule, cut, surface);
  ExpectNoPolygonLostOrDuplicated(capsule, cut);
}

TEST(PlaneCut, PlaneThroughExistingRingSnapsAndAddsNoNodes) {
  const Mesh capsule = Capsule(0.05, 0.10, 16, 4, 4);
  // The cylinder rings sit at z = -0.1 + 0.05 i; z = 0 is ring 2 of the cylinder, and a plane
  // 1e-10 above it is within the snap tolerance.
  const CutSurface surface = CutSurface::FromPlane(Plane{{0, 0, 1e-10}, {0, 0, 1}});
  const MeshCut cut = CutMesh(capsule, surface);
  EXPECT_EQ(cut.sections, 1);
  EXPECT_EQ(cut.new_nodes, 0);
  const CutCheck c = Check(capsule, cut, surface);
  EXPECT_EQ(c.loop.size(), 16u);
  EXPECT_EQ(c.distal_boundary, c.loop);
  EXPECT_EQ(c.proximal_boundary, c.loop);
  EXPECT_NEAR(c.area_distal + c.area_proximal, c.area_before, kAreaTolerance * c.area_before);
  EXPECT_EQ(cut.mesh.polygons.size(), capsule.polygons.size());
}

TEST(PlaneCut, TorusSegmentPlaneMeetsTwoTubesAndCutsBoth) {
  // 270 degrees of torus; the plane x = 0.2 crosses the tube twice (near u = +-80 degrees).
  const Mesh torus =
      TorusSegment(1.0, 0.25, -0.75 * std::numbers::pi, 0.75 * std::numbers::pi, 60, 20);
  const CutSurface surface = CutSurface::FromPlane(Plane{{0.2, 0, 0}, {1, 0, 0}});
  const MeshCut cut = CutMesh(torus, surface);
  EXPECT_EQ(cut.sections, 2);
  ExpectCleanCut(torus, cut, surface);
  ExpectNoPolygonLostOrDuplicated(torus, cut);
}

TEST(PlaneCut, ApplyingOneOfTwoCrossSectionsLeavesTheOtherTubeWhole) {
  const Mesh original =
      TorusSegment(1.0, 0.25, -0.75 * std::numbers::pi, 0.75 * std::numbers::pi, 60, 20);
  Mesh mesh = original;
  const CutSurface surface = CutSurface::FromPlane(Plane{{0.2, 0, 0}, {1, 0, 0}});
  const CutAnalysis analysis = AnalyseCut(mesh, All(mesh), surface);
  ASSERT_EQ(analysis.sections.size(), 2u);
  // The cross-section at y > 0.
  const int upper = analysis.sections[0].centroid.y() > 0.0 ? 0 : 1;
  EXPECT_NEAR(analysis.sections[upper].centroid.x(), 0.2, 1e-12);
  const AppliedCut applied = ApplyCut(mesh, analysis, {upper});
  EXPECT_GT(applied.added_nodes, 0);
  for (int r : applied.removed_polygons) {
    // Only polygons of the upper tube are split.
    for (int k = 0; k < 4; ++k) EXPECT_GT(original.nodes[original.polygons[r].nodes[k]].y(), 0.0);
  }
  for (std::size_t i = original.nodes.size(); i < mesh.nodes.size(); ++i) {
    EXPECT_LE(std::abs(surface.Value(mesh.nodes[i])), kOnPlaneTolerance);
    EXPECT_GT(mesh.nodes[i].y(), 0.0);
  }
  std::set<Side> loop;
  for (const auto& [a, b] : applied.loop_sides) loop.insert(Sorted(a, b));
  EXPECT_EQ(loop.size(), analysis.sections[upper].sides.size());
}

TEST(PlaneCut, HipSurfaceOfTwoPlanesIsOneContinuousLoop) {
  // A vertical tube (capsule) cut like a right hip: inclined plane with normal (0, -1, -1)
  // medially, transverse plane laterally, both through the centre.
  const Mesh tube = Capsule(0.08, 0.3, 40, 6, 20);
  const Eigen::Vector3d centre(0.0, 0.0, 0.05);
  const Plane inclined{centre, Eigen::Vector3d(0, -1, -1).normalized()};
  const Plane transverse{centre, {0, 0, -1}};
  const CutSurface surface = CutSurface::FromTwoPlanes(inclined, transverse);
  const MeshCut cut = CutMesh(tube, surface);
  EXPECT_EQ(cut.sections, 1);
  ExpectCleanCut(tube, cut, surface);
  ExpectNoPolygonLostOrDuplicated(tube, cut);
  // Each new node lies on one of the two planes, on the side where that plane applies.
  int on_inclined = 0, on_transverse = 0;
  for (std::size_t i = tube.nodes.size(); i < cut.mesh.nodes.size(); ++i) {
    const Eigen::Vector3d& p = cut.mesh.nodes[i];
    if (std::abs(inclined.SignedDistance(p)) <= kOnPlaneTolerance) {
      ++on_inclined;
      EXPECT_GE(p.y(), -kOnPlaneTolerance);  // medial half
    } else {
      EXPECT_LE(std::abs(transverse.SignedDistance(p)), kOnPlaneTolerance);
      EXPECT_LE(p.y(), kOnPlaneTolerance);
      ++on_transverse;
    }
  }
  EXPECT_GT(on_inclined, 0);
  EXPECT_GT(on_transverse, 0);
  // Crossing does not depend on the order of its end points (shared nodes are bit-identical).
  const Eigen::Vector3d a(0.0, 0.05, 0.2), b(0.0, 0.05, -0.2);
  EXPECT_EQ(surface.Crossing(a, b), surface.Crossing(b, a));
}

TEST(PlaneCut, PlaneMissingTheMeshFindsNoCrossSection) {
  const Mesh capsule = Capsule(0.05, 0.10, 16, 4, 4);
  const MeshCut cut = CutMesh(capsule, CutSurface::FromPlane(Plane{{0, 0, 1.0}, {0, 0, 1}}));
  EXPECT_EQ(cut.sections, 0);
  EXPECT_EQ(cut.new_nodes, 0);
  EXPECT_EQ(cut.mesh.polygons.size(), capsule.polygons.size());
  for (int8_t s : cut.polygon_sides) EXPECT_EQ(s, -1);
}

TEST(PlaneCut, OptionsRejectNegativeTolerance) {
  PlaneCutOptions options;
  options.snap_tolerance = -1.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace mannequin
