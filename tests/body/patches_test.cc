#include "body/patches.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cstdio>
#include <numbers>
#include <set>

#include "body/edge_loops.h"
#include "body/skin_surface.h"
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

// An open round tube of radius r along z between z0 and z1 (rings every 1 cm, n nodes each;
// node i of the ring at z sits at angle 2 pi i / n, so two tubes meeting at one z share it
// node for node).
Mesh RoundTube(double r, double z0, double z1, int n) {
  Mesh mesh;
  const int rings = static_cast<int>(std::lround((z1 - z0) / 0.01)) + 1;
  for (int k = 0; k < rings; ++k) {
    const double z = z0 + (z1 - z0) * k / (rings - 1);
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      mesh.nodes.push_back(Vector3d(r * std::cos(t), r * std::sin(t), z));
    }
  }
  for (int k = 0; k + 1 < rings; ++k) {
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      mesh.polygons.push_back(
          Polygon::Quad(k * n + i, k * n + j, (k + 1) * n + j, (k + 1) * n + i));
    }
  }
  for (std::size_t e = 0; e < mesh.polygons.size(); ++e)
    mesh.polygons[e].number = static_cast<int>(e) + 1;
  mesh.NumberNodesSequentially();
  return mesh;
}

// A knee made of two round tubes of radius 5 cm meeting at z = 0 (thigh above, shank below)
// whose shank bends up to 90 deg about the x axis through a centre 3 cm BELOW the edge, as a
// real knee turns about a point off its edge loop. Ground truth: the ball of radius 5 cm about
// that centre stays inside the two tubes in every frame (it turns onto itself and lies inside
// the thigh's and the shank's cylinder), so a patch placed there need not shrink; the edge
// centroid, where SPEC 6.6 puts the sphere, is 3 cm off it.
struct OffCentreKnee {
  static constexpr double kRadius = 0.05;
  const Vector3d centre = Vector3d(0, 0, -0.03);
  Mesh thigh = RoundTube(kRadius, 0.0, 0.25, 32), shank = RoundTube(kRadius, -0.25, 0.0, 32);
  ClosedSkin thigh_solid = CloseSkin(thigh), shank_solid = CloseSkin(shank);
  int thigh_group = GroupOfSegment("right_upper_leg"),
      shank_group = GroupOfSegment("right_lower_leg");
  GroupMotion motion;
  JointEdge edge;
  Vector3d thigh_out = -Vector3d::UnitZ();  // out of the thigh, towards the shank

  OffCentreKnee() {
    for (int k = 0; k <= 18; ++k) {
      std::array<RigidTransform<double>, kGroupCount> pose;
      const Eigen::Matrix3d r =
          Eigen::AngleAxisd(std::numbers::pi / 2.0 * k / 18, Vector3d::UnitX()).toRotationMatrix();
      pose[shank_group] = {r, centre - r * centre};  // about `centre`
      motion.world_from_rest.push_back(pose);
    }
    for (const EdgeLoop& loop : FindEdgeLoops(thigh).loops) {
      if (std::abs(loop.centroid.z()) > 1e-9) continue;
      edge.loop = loop;
      for (int v : loop.nodes) edge.points.push_back(thigh.nodes[v]);
    }
  }
  std::vector<PatchCarrier> Carriers() const {
    return {{&thigh_solid, &shank_solid, thigh_group, shank_group},
            {&shank_solid, &thigh_solid, shank_group, thigh_group}};
  }
  // Largest stand-out of the two copies (following thigh, shank) over the frames, posed.
  double WorstStandOut(const JointPatch& patch) const {
    double worst = 0.0;
    for (const auto& pose : motion.world_from_rest) {
      Mesh shank_posed = shank;
      for (Vector3d& p : shank_posed.nodes) p = pose[shank_group] * p;
      const ClosedSkin shank_now = CloseSkin(shank_posed);
      for (int group : {thigh_group, shank_group}) {
        std::vector<Vector3d> nodes = patch.segment.WorldMesh().nodes;
        for (Vector3d& p : nodes) p = pose[group] * p;
        worst = std::max(
            worst, MeasureStandOut(nodes, pose[group] * patch.centre, thigh_solid, shank_now).max);
      }
    }
    return worst;
  }
};

// Fitted about SPEC 6.6's centre the knee sphere must shrink and leaves the gap open; placed
// through the motion it moves to the true turning centre, keeps (nearly) its full size and
// fills more of the gap; both stay under the skin in every frame.
TEST(Patches, PlacedThroughAMotionMovesToTheTurningCentre) {
  const OffCentreKnee knee;
  constexpr double kTolerance = 0.005;    // m, PatchOptions::skin_tolerance
  constexpr double kPolygonSlack = 5e-4;  // m, the 32-gon tubes lie inside the true cylinders
  JointPatch shrunk = SpherePatch(knee.edge, 16);
  shrunk.joint = kRightKneeJoint;
  ASSERT_NEAR(shrunk.axes.x(), 2 * OffCentreKnee::kRadius, 1e-9);
  JointPatch placed = shrunk;
  FitUnderSkinThroughMotion(shrunk, knee.Carriers(), knee.motion, kTolerance, 16);
  PlaceThroughMotion(placed, knee.Carriers(), knee.edge, knee.thigh_out, knee.motion, kTolerance,
                     16);
  std::vector<JointPatch> copies = {shrunk, shrunk};
  copies[0].group = knee.thigh_group;
  copies[1].group = knee.shank_group;
  const GapFill shrunk_fill =
      MeasureGapFill(kRightKneeJoint, knee.edge, knee.thigh_out, copies, knee.motion);
  std::printf(
      "off-centre knee: shrunk to %.1f%% fills %.1f%%; placed %.1f mm off the edge, %.1f%% "
      "of its size, fills %.1f%%\n",
      100.0 * shrunk.axes.x() / shrunk.sized_axes.x(), 100.0 * shrunk_fill.Fraction(),
      1000.0 * (placed.centre - placed.rule_centre).norm(),
      100.0 * placed.axes.x() / placed.sized_axes.x(), 100.0 * placed.gap_fill);
  // Moved at least half-way to the turning centre (the candidates are a few on the way there,
  // each also moved along the edge's normal; the best filling one need not be the centre).
  EXPECT_LT((placed.centre - knee.centre).norm(), 0.5 * (placed.rule_centre - knee.centre).norm());
  EXPECT_GT(placed.axes.x(), 0.95 * 2 * OffCentreKnee::kRadius);
  EXPECT_LT(shrunk.axes.x(), 0.9 * 2 * OffCentreKnee::kRadius);
  EXPECT_GT(placed.gap_fill, shrunk_fill.Fraction());
  EXPECT_LE(knee.WorstStandOut(placed), kTolerance + kPolygonSlack);
  EXPECT_LE(knee.WorstStandOut(shrunk), kTolerance + kPolygonSlack);
}

// The candidate search gives up on a sphere once the limits its fit has found show it cannot
// beat a candidate scored before it: the patch chosen and fitted is the same, bit for bit, as
// when every candidate is fitted whole.
TEST(Patches, GivingUpLosingCandidatesKeepsTheChoice) {
  const OffCentreKnee knee;
  constexpr double kTolerance = 0.005;  // m, PatchOptions::skin_tolerance
  JointPatch whole = SpherePatch(knee.edge, 16);
  whole.joint = kRightKneeJoint;
  JointPatch given_up = whole;
  PlaceThroughMotion(whole, knee.Carriers(), knee.edge, knee.thigh_out, knee.motion, kTolerance, 16,
                     false);
  PlaceThroughMotion(given_up, knee.Carriers(), knee.edge, knee.thigh_out, knee.motion, kTolerance,
                     16, true);
  EXPECT_EQ(given_up.centre, whole.centre);
  EXPECT_EQ(given_up.axes, whole.axes);
  EXPECT_EQ(given_up.gap_fill, whole.gap_fill);
  EXPECT_EQ(given_up.segment.mesh.nodes, whole.segment.mesh.nodes);
}

// An ellipsoid fitted through the frames that bind its first directions (later rounds walk
// those frames alone, the settled ellipsoid is checked along its nodes through every frame)
// stays under the skin in every frame and comes out as the whole walk's fit here.
TEST(Patches, EllipsoidFittedThroughItsBindingFramesStaysUnderTheSkin) {
  const OffCentreKnee knee;
  constexpr double kTolerance = 0.005;    // m, PatchOptions::skin_tolerance
  constexpr double kPolygonSlack = 5e-4;  // m, the 32-gon tubes lie inside the true cylinders
  // Wider than the tubes across the hinge axis, so that the bent frames bind it.
  JointPatch whole;
  whole.shape = PatchShape::kEllipsoid;
  whole.joint = kRightKneeJoint;
  whole.centre = whole.rule_centre = Vector3d(0, 0, -0.01);
  whole.axes = whole.sized_axes = Vector3d(0.14, 0.12, 0.10);
  whole.segment.world_from_file.translation = whole.centre;
  JointPatch kept = whole;
  FitUnderSkinThroughMotion(whole, knee.Carriers(), knee.motion, kTolerance, 16, false);
  FitUnderSkinThroughMotion(kept, knee.Carriers(), knee.motion, kTolerance, 16, true);
  const double stand_out = knee.WorstStandOut(kept);
  std::printf(
      "knee ellipsoid: whole walk %.1f x %.1f x %.1f mm, binding frames %.1f x %.1f x "
      "%.1f mm, stand-out %.2f mm\n",
      1e3 * whole.axes.x(), 1e3 * whole.axes.y(), 1e3 * whole.axes.z(), 1e3 * kept.axes.x(),
      1e3 * kept.axes.y(), 1e3 * kept.axes.z(), 1e3 * stand_out);
  EXPECT_LT(whole.axes.z(), 0.10);  // it had to shrink
  EXPECT_LE(stand_out, kTolerance + kPolygonSlack);
  EXPECT_EQ(kept.axes, whole.axes);
}

// The gap-fill measure on a hinge opened by a known angle: a ball of the edge's radius about
// the hinge's centre (the edge centroid) covers every gap point, half that radius only the
// samples near the centre.
TEST(Patches, GapFillCountsTheOpenGapBetweenTheCaps) {
  PosedRim a, b;
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.5, Vector3d::UnitX()).toRotationMatrix();
  for (int i = 0; i < 32; ++i) {
    const double t = 2.0 * std::numbers::pi * i / 32;
    a.nodes.push_back(Vector3d(0.05 * std::cos(t), 0.05 * std::sin(t), 0));
    b.nodes.push_back(r * a.nodes.back());
  }
  a.out = -Vector3d::UnitZ();
  b.out = r * Vector3d::UnitZ();
  const GapFill none = CountGapFill(a, b, {}, kOpenGap);
  EXPECT_GT(none.gap_points, 0);
  EXPECT_EQ(none.covered, 0);
  const GapFill full = CountGapFill(
      a, b, {{Vector3d::Zero(), Eigen::Matrix3d::Identity(), Vector3d::Constant(0.0501)}},
      kOpenGap);
  EXPECT_EQ(full.covered, full.gap_points);
  EXPECT_EQ(full.gap_points, none.gap_points);
  const GapFill half = CountGapFill(
      a, b, {{Vector3d::Zero(), Eigen::Matrix3d::Identity(), Vector3d::Constant(0.025)}}, kOpenGap);
  EXPECT_GT(half.covered, 0);
  EXPECT_LT(half.covered, half.gap_points / 2);
  // Closed (b on a): no gap.
  EXPECT_EQ(CountGapFill(a, a, {}, kOpenGap).gap_points, 0);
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
