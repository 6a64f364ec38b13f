#include "body/patches.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <numbers>
#include <set>

#include "body/edge_loops.h"
#include "body/synth_mannequin.h"
#include "core/error.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;
// An open elliptic tube along z: `n` nodes per ring at angles 2 pi i / n, half-axes a (x) and
// b (y), rings at z = 0 and z = 0.1. Its bottom edge is an ellipse of known axes.
JointEdge BottomEdgeOfEllipticTube(double a, double b, int n, const Vector3d& centre) {
  Mesh mesh;
  for (double z : {0.0, 0.1}) {
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      mesh.nodes.push_back(centre + Vector3d(a * std::cos(t), b * std::sin(t), z));
    }
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.polygons.push_back(Polygon::Quad(i, j, n + j, n + i));
  }
  const EdgeLoopResult loops = FindEdgeLoops(mesh);
  EXPECT_EQ(loops.loops.size(), 2u);
  for (const EdgeLoop& loop : loops.loops) {
    if (std::abs(loop.centroid.z() - centre.z()) < 1e-12) {
      JointEdge edge{loop, {}};
      for (int v : loop.nodes) edge.points.push_back(mesh.nodes[v]);
      return edge;
    }
  }
  ADD_FAILURE() << "no bottom loop";
  return {};
}

// Opposite nodes of a regular polygon with an even node count lie exactly one diameter apart;
// the only error is floating-point rounding of cos/sin and the norm.
constexpr double kRounding = 1e-12;

int LoopCount(const Mesh& mesh) { return static_cast<int>(FindEdgeLoops(mesh).loops.size()); }

TEST(Patches, SphereFromACircularEdgeHasItsDiameter) {
  const double r = 0.062;
  const JointEdge edge = BottomEdgeOfEllipticTube(r, r, 24, Vector3d(0.1, -0.2, 1.3));
  const JointPatch patch = SpherePatch(edge, 16);
  EXPECT_EQ(patch.shape, PatchShape::kSphere);
  EXPECT_NEAR(patch.axes.x(), 2 * r, kRounding);
  EXPECT_NEAR(patch.axes.y(), 2 * r, kRounding);
  EXPECT_NEAR(patch.axes.z(), 2 * r, kRounding);
  EXPECT_LT((patch.centre - Vector3d(0.1, -0.2, 1.3)).norm(), kRounding);
  // Placed by R and t: the file holds the sphere about the origin, t = centre.
  EXPECT_EQ(patch.segment.world_from_file.translation, patch.centre);
  const Mesh world = patch.segment.WorldMesh();
  for (const Vector3d& p : world.nodes) EXPECT_NEAR((p - patch.centre).norm(), r, kRounding);
  EXPECT_EQ(LoopCount(patch.segment.mesh), 0);
  EXPECT_GT(CappedSignedVolume(patch.segment.mesh), 0.0);  // outward winding
}

TEST(Patches, EllipsoidAxesFromAnEllipticEdge) {
  const double a = 0.10, b = 0.145;  // frontal, lateral half-axes
  const JointEdge edge = BottomEdgeOfEllipticTube(a, b, 32, Vector3d(0.03, 0, 1.045));
  const JointPatch patch = EllipticEdgePatch(edge, Vector3d::UnitZ(), Vector3d::UnitY(), 0.75, 20);
  EXPECT_EQ(patch.shape, PatchShape::kEllipsoid);
  // Frame (across, widest, normal) = (x, y, z) for a laterally wide transverse edge.
  EXPECT_LT((patch.segment.world_from_file.linear - Eigen::Matrix3d::Identity()).norm(), 1e-9);
  EXPECT_NEAR(patch.axes.x(), 2 * a, kRounding);         // minimum width
  EXPECT_NEAR(patch.axes.y(), 2 * b, kRounding);         // maximum width, lateral
  EXPECT_NEAR(patch.axes.z(), 0.75 * 2 * a, kRounding);  // vertical = ratio * minor
  // World extent along each axis is the axis length.
  const Mesh world = patch.segment.WorldMesh();
  Vector3d lo = Vector3d::Constant(1e9), hi = -lo;
  for (const Vector3d& p : world.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_NEAR(hi.y() - lo.y(), 2 * b, 1e-9);    // nodes at phi = 90 deg exist (20 per ring)
  EXPECT_NEAR(hi.z() - lo.z(), 1.5 * a, 1e-9);  // poles
  EXPECT_EQ(LoopCount(patch.segment.mesh), 0);
}

TEST(Patches, EllipsoidTurnsWithAnEdgeWideAlongAnotherDirection) {
  // Same ellipse with its long axis along x: the widest direction becomes the patch's y.
  const JointEdge edge = BottomEdgeOfEllipticTube(0.145, 0.10, 32, Vector3d::Zero());
  const JointPatch patch = EllipticEdgePatch(edge, Vector3d::UnitZ(), Vector3d::UnitX(), 1.0, 8);
  const Eigen::Matrix3d& r = patch.segment.world_from_file.linear;
  EXPECT_LT((r.col(1) - Vector3d::UnitX()).norm(), 1e-9);
  EXPECT_LT((r.col(2) - Vector3d::UnitZ()).norm(), 1e-9);
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
  EXPECT_NEAR(patch.axes.y(), 0.29, kRounding);
}

TEST(Patches, EllipsoidMeshIsClosedAtEveryResolution) {
  for (int resolution : {4, 6, 16, 64}) {
    const Mesh mesh = EllipsoidMesh(Vector3d(0.1, 0.2, 0.3), resolution);
    const EdgeLoopResult loops = FindEdgeLoops(mesh);
    EXPECT_TRUE(loops.loops.empty()) << resolution;
    EXPECT_TRUE(loops.diagnostics.Clean()) << resolution;
    EXPECT_EQ(static_cast<int>(mesh.nodes.size()), 2 + (resolution / 2 - 1) * resolution);
    // Volume of the polyhedron approaches 4/3 pi abc from below.
    const double v = CappedSignedVolume(mesh),
                 exact = 4.0 / 3.0 * std::numbers::pi * 0.1 * 0.2 * 0.3;
    EXPECT_GT(v, 0.0);
    EXPECT_LT(v, exact);
    if (resolution == 64) {
      EXPECT_GT(v, 0.99 * exact);
    }
  }
}

TEST(Patches, FixtureMannequinGetsTheMethodsSixteenPatches) {
  const SyntheticMannequin m = GenerateSyntheticMannequin();
  PatchOptions spec_sizes;  // SPEC 6.6's sizes, before fitting them under the skin
  spec_sizes.keep_under_skin = false;
  const std::vector<JointPatch> patches = GeneratePatches(m.segments, spec_sizes);
  // Fitted under the skin, the same patches at most as large, centres and frames kept.
  const std::vector<JointPatch> fitted = GeneratePatches(m.segments);
  ASSERT_EQ(fitted.size(), patches.size());
  for (std::size_t i = 0; i < fitted.size(); ++i) {
    EXPECT_EQ(fitted[i].sized_axes, patches[i].axes) << fitted[i].name;
    EXPECT_TRUE((fitted[i].axes.array() <= patches[i].axes.array() + 1e-15).all())
        << fitted[i].name;
    EXPECT_EQ(fitted[i].centre, patches[i].centre) << fitted[i].name;
  }
  int spheres = 0, ellipsoids = 0;
  std::set<std::string> names;
  for (const JointPatch& p : patches) {
    (p.shape == PatchShape::kSphere ? spheres : ellipsoids)++;
    EXPECT_TRUE(names.insert(p.name).second) << p.name;
    EXPECT_EQ(LoopCount(p.segment.mesh), 0) << p.name;
    EXPECT_EQ(p.segment.control_points, kGroups[p.group].control_points) << p.name;
  }
  // 12 spheres (pairs at shoulders, elbows, knees) and 4 ellipsoids (a pelvis_torso pair and
  // one per hip): with the 15 segments, the method's 31 files.
  EXPECT_EQ(spheres, 12);
  EXPECT_EQ(ellipsoids, 4);
  auto find = [&](const std::string& name) -> const JointPatch& {
    for (const JointPatch& p : patches) {
      if (p.name == name) return p;
    }
    ADD_FAILURE() << "no patch " << name;
    return patches.front();
  };
  // The fixture's shoulder edge is a 24-gon of radius 0.050 around the shoulder centre (nodes
  // on the 1e-8 grid, hence the tolerance).
  const JointPatch& torso_side = find("patch_right_shoulder_torso");
  const JointPatch& arm_side = find("patch_right_shoulder_right_upper_arm");
  EXPECT_NEAR(torso_side.axes.x(), 0.100, 1e-7);
  EXPECT_EQ(torso_side.axes, arm_side.axes);
  EXPECT_EQ(torso_side.centre, arm_side.centre);
  EXPECT_LT((torso_side.centre - Vector3d(0, -0.174903, 1.43)).norm(), 1e-8);
  EXPECT_EQ(arm_side.segment.control_points, (std::array<int, 3>{3, 5, 17}));
  EXPECT_NEAR(find("patch_left_knee_left_lower_leg").axes.x(), 0.110, 1e-7);
  // pelvis_torso: superelliptic waist of half-axes 0.100 (frontal) x 0.145 (lateral); its
  // unevenly spaced rim nodes pair up by half the loop length, so the largest opposite-node
  // distance runs slightly off the lateral axis (0.2903 m, within 1 mm of 0.290).
  const JointPatch& waist = find("patch_pelvis_torso_pelvis");
  EXPECT_NEAR(waist.axes.x(), 0.200, 1e-7);
  EXPECT_NEAR(waist.axes.y(), 0.290, 1e-3);
  EXPECT_NEAR(waist.axes.z(), 0.150, 1e-7);
  EXPECT_EQ(waist.axes, find("patch_pelvis_torso_torso").axes);
  // Hips: circular transverse section = the thigh's lateral span (radius 0.075), vertical =
  // 1.5 * pelvis span (1.045 - 0.81), centre medial of the true hip centre, frontal 0.
  const JointPatch& hip = find("patch_right_hip");
  EXPECT_NEAR(hip.axes.x(), 0.150, 1e-7);
  EXPECT_NEAR(hip.axes.y(), 0.150, 1e-7);
  EXPECT_NEAR(hip.axes.z(), 1.5 * (1.045 - 0.81), 1e-7);
  EXPECT_GT(hip.centre.y(), -0.09);
  EXPECT_LT(hip.centre.y(), 0.0);
  EXPECT_NEAR(hip.centre.x(), 0.0, 1e-9);
  EXPECT_EQ(hip.group, GroupOfSegment("pelvis"));
  EXPECT_NEAR(find("patch_left_hip").centre.y(), -hip.centre.y(), 1e-9);
}

TEST(Patches, OptionsAreChecked) {
  PatchOptions options;
  EXPECT_NO_THROW(options.Check());
  options.resolution = 7;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.hip_vertical_ratio = 1.0;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.pelvis_torso_vertical_ratio = 1.2;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.wrists_and_ankles = true;
  const SyntheticMannequin m = GenerateSyntheticMannequin();
  // Wrist and ankle: one sphere each, since hand and foot ride with their groups.
  EXPECT_EQ(GeneratePatches(m.segments, options).size(), 20u);
}

}  // namespace
}  // namespace mannequin
