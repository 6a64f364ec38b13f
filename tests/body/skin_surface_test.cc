#include "body/skin_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>

#include "body/patches.h"
#include "body/synth_mannequin.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;
// An open cylinder of radius r along z from 0 to h, `n` nodes per ring, `rings` rings.
Mesh OpenCylinder(double r, double h, int n, int rings, bool reversed) {
  Mesh mesh;
  for (int k = 0; k < rings; ++k) {
    for (int i = 0; i < n; ++i) {
      const double t = 2.0 * std::numbers::pi * i / n;
      mesh.nodes.push_back(Vector3d(r * std::cos(t), r * std::sin(t), h * k / (rings - 1)));
    }
  }
  for (int k = 0; k + 1 < rings; ++k) {
    for (int i = 0; i < n; ++i) {
      const int a = k * n + i, b = k * n + (i + 1) % n;
      mesh.polygons.push_back(reversed ? Polygon::Quad(a, a + n, b + n, b)
                                       : Polygon::Quad(a, b, b + n, a + n));
    }
  }
  mesh.NumberNodesSequentially();
  return mesh;
}

TEST(SkinSurface, WindingNumberOfAClosedEllipsoid) {
  const ClosedSkin solid = CloseSkin(EllipsoidMesh(Vector3d(0.1, 0.2, 0.3), 32));
  EXPECT_TRUE(solid.caps.empty());
  EXPECT_NEAR(WindingNumber(solid, Vector3d::Zero()), 1.0, 1e-9);
  EXPECT_NEAR(WindingNumber(solid, Vector3d(0.05, 0.1, 0.1)), 1.0, 1e-9);
  EXPECT_NEAR(WindingNumber(solid, Vector3d(0.2, 0, 0)), 0.0, 1e-9);
  EXPECT_NEAR(WindingNumber(solid, Vector3d(0, 0, 0.5)), 0.0, 1e-9);
}

// The caps close an open tube whichever way its skin is wound; distances are to the nearest
// triangle, caps included or not.
TEST(SkinSurface, CapsCloseAnOpenTubeEitherWinding) {
  for (bool reversed : {false, true}) {
    const ClosedSkin solid = CloseSkin(OpenCylinder(0.05, 0.3, 24, 4, reversed));
    EXPECT_EQ(solid.loops.size(), 2u);
    EXPECT_EQ(solid.caps.size(), 48u);
    EXPECT_TRUE(IsInside(solid, Vector3d(0, 0, 0.15))) << reversed;
    EXPECT_TRUE(IsInside(solid, Vector3d(0.04, 0, 0.01))) << reversed;
    EXPECT_FALSE(IsInside(solid, Vector3d(0, 0, -0.01))) << reversed;
    EXPECT_FALSE(IsInside(solid, Vector3d(0, 0, 0.31))) << reversed;
    EXPECT_FALSE(IsInside(solid, Vector3d(0.06, 0, 0.15))) << reversed;
    EXPECT_NEAR(DistanceToSurface(solid, Vector3d(0, 0, -0.02)), 0.02, 1e-12);
    // Without caps the nearest skin of the axis point is the ring (chord error of a 24-gon).
    EXPECT_NEAR(DistanceToSurface(solid, Vector3d(0, 0, 0.15), false), 0.05, 0.05 * 0.01);
    EXPECT_NEAR(DistanceToSurface(solid, Vector3d(0.08, 0, 0.15)), 0.03, 0.05 * 0.01);
  }
}

// A patch sticking out of a straight tube shrinks until its nodes are within the tolerance.
TEST(SkinSurface, FitUnderSkinShrinksASphereToTheTube) {
  const ClosedSkin upper = CloseSkin(OpenCylinder(0.05, 0.3, 48, 8, false));
  Mesh lower_mesh = OpenCylinder(0.05, 0.3, 48, 8, false);
  for (Vector3d& p : lower_mesh.nodes) p.z() -= 0.3;
  const ClosedSkin lower = CloseSkin(lower_mesh);
  JointPatch patch;
  patch.shape = PatchShape::kSphere;
  patch.axes = patch.sized_axes = Vector3d::Constant(0.14);  // 2 cm out of the skin
  patch.segment.mesh = EllipsoidMesh(0.5 * patch.axes, 16);
  FitUnderSkin(patch, upper, lower, Vector3d::Zero(), 0.002, 16);
  EXPECT_LT(patch.axes.x(), 0.1 + 2 * 0.002);
  EXPECT_GT(patch.axes.x(), 0.09);
  EXPECT_EQ(patch.axes.x(), patch.axes.z());
  std::vector<Vector3d> nodes = patch.segment.mesh.nodes;
  EXPECT_LE(MeasureStandOut(nodes, Vector3d::Zero(), upper, lower).max, 0.002 + 1e-9);
}

// A ray along the tube's axis from inside leaves through the far cap; one across it enters
// and leaves the skin; the directions say in or out whichever way the skin is wound.
TEST(SkinSurface, RayCrossingsSayInAndOut) {
  for (bool reversed : {false, true}) {
    const ClosedSkin solid = CloseSkin(OpenCylinder(0.05, 0.3, 24, 4, reversed));
    std::vector<SurfaceCrossing> x =
        RayCrossings(solid, Vector3d(0, 0, 0.1), Vector3d(0, 0, 1), 1.0);
    ASSERT_EQ(x.size(), 1u) << reversed;
    EXPECT_NEAR(x[0].t, 0.2, 1e-12);
    EXPECT_FALSE(x[0].entering);
    x = RayCrossings(solid, Vector3d(-0.1, 0.001, 0.15), Vector3d(0.2, 0, 0), 1.0);
    ASSERT_EQ(x.size(), 2u) << reversed;
    EXPECT_TRUE(x[0].entering);
    EXPECT_FALSE(x[1].entering);
    EXPECT_NEAR(x[0].t, 0.25, 0.01);
    EXPECT_TRUE(RayCrossings(solid, Vector3d(-0.1, 0, 0.15), Vector3d(0.02, 0, 0), 1.0).empty());
    // The part near a point keeps the faces a ball about it can reach.
    const ClosedSkin near = NearPart(solid, Vector3d(0, 0, 0.3), 0.06);
    EXPECT_EQ(near.caps.size(), 24u);
    EXPECT_LT(near.skin.size(), solid.skin.size());
  }
}

// The index answers exactly as the brute-force queries do, on the fixture's torso (a real
// segment with open loops and caps): the same distance and the same crossings, in order,
// for points and rays inside, outside and through the solid, rays along axes included.
TEST(SkinSurface, IndexAnswersAsTheBruteForceQueries) {
  const SyntheticMannequin body = GenerateSyntheticMannequin();
  const ClosedSkin solid = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
  ASSERT_FALSE(solid.caps.empty());
  const SurfaceIndex index(solid);
  Eigen::AlignedBox3d box;
  for (const auto& t : solid.skin) {
    for (const Vector3d& p : t) box.extend(p);
  }
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto point = [&] {
    const Vector3d u(unit(random), unit(random), unit(random));
    return Vector3d(box.center() + 0.75 * u.cwiseProduct(box.sizes()));
  };
  int crossings = 0;
  constexpr int kQueries = 2000;
  for (int q = 0; q < kQueries; ++q) {
    const Vector3d p = point();
    ASSERT_EQ(index.Distance(p), DistanceToSurface(solid, p)) << q;
    Vector3d d = point() - p;
    if (q % 10 == 0) d = Vector3d::Unit(q % 3) * d.norm();  // along an axis: zero components
    const double t_max = q % 2 == 0 ? 1.0 : 0.5;
    const std::vector<SurfaceCrossing> a = index.Crossings(p, d, t_max);
    const std::vector<SurfaceCrossing> b = RayCrossings(solid, p, d, t_max);
    ASSERT_EQ(a.size(), b.size()) << q;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].t, b[k].t) << q;
      EXPECT_EQ(a[k].entering, b[k].entering) << q;
    }
    crossings += static_cast<int>(a.size());
  }
  EXPECT_GT(crossings, kQueries / 2);  // the rays do cross the surface
  EXPECT_EQ(SurfaceIndex(ClosedSkin{}).Distance(Vector3d::Zero()),
            std::numeric_limits<double>::infinity());
  EXPECT_TRUE(
      SurfaceIndex(ClosedSkin{}).Crossings(Vector3d::Zero(), Vector3d::UnitX(), 1.0).empty());
}

// The index's shortcuts (the slab test without branches, the faces' planes) keep the brute
// force's crossings on the hardest rays: segments from one skin corner to another (through
// corners and along shared edges), short ones near the skin (a patch walk's cast), and
// directions with a component of zero or so small that its inverse is infinite.
TEST(SkinSurface, IndexCrossesAsTheBruteForceThroughCornersAndEdges) {
  const SyntheticMannequin body = GenerateSyntheticMannequin();
  const ClosedSkin solid = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
  const SurfaceIndex index(solid, false);
  std::mt19937 random(29);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto corner = [&] { return solid.skin[random() % solid.skin.size()][random() % 3]; };
  std::vector<SurfaceCrossing> a;
  int crossings = 0;
  for (int q = 0; q < 1500; ++q) {
    Vector3d p = corner(), d = corner() - p;
    if (q % 3 == 1) d = 0.074 * Vector3d(unit(random), unit(random), unit(random)).normalized();
    if (q % 3 == 2) p += 0.004 * Vector3d(unit(random), unit(random), unit(random));
    if (q % 5 == 0) d[q % 3] = 0.0;
    if (q % 7 == 0) d[(q + 1) % 3] = 1e-310;  // denormal: 1 / d is infinite
    const double t_max = q % 2 == 0 ? 1.0 : 0.7;
    index.Crossings(p, d, t_max, a);
    const std::vector<SurfaceCrossing> b = RayCrossings(solid, p, d, t_max);
    ASSERT_EQ(a.size(), b.size()) << q;
    for (std::size_t k = 0; k < a.size(); ++k) {
      EXPECT_EQ(a[k].t, b[k].t) << q;
      EXPECT_EQ(a[k].entering, b[k].entering) << q;
    }
    crossings += static_cast<int>(a.size());
  }
  EXPECT_GT(crossings, 500);
}

// The faces near a box (FacesNear) answer every distance within reach from that box as the
// whole index does, bit for bit: boxes of 16 mm (a distance grid's block) all over the fixture's
// torso, 20 points in each, searched within 7.5 mm (the patch walks' grid reach).
TEST(SkinSurface, FacesNearABoxAnswerItsDistancesAsTheWholeIndex) {
  const SyntheticMannequin body = GenerateSyntheticMannequin();
  const ClosedSkin solid = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
  const SurfaceIndex index(solid);
  constexpr double kSide = 0.016, kWithin = 0.0075;  // m
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<int> faces;
  int found = 0, beyond = 0;
  for (int b = 0; b < 200; ++b) {
    // A box about a random skin corner, so that most hold the surface or lie near it.
    const Vector3d corner = solid.skin[random() % solid.skin.size()][0] +
                            Vector3d(unit(random), unit(random), unit(random)) * 0.03 -
                            Vector3d::Constant(0.015 + 0.5 * kSide);
    const Eigen::AlignedBox3d box(corner, corner + Vector3d::Constant(kSide));
    index.FacesNear(box, kWithin, faces);
    for (int q = 0; q < 20; ++q) {
      const Vector3d p = corner + kSide * Vector3d(unit(random), unit(random), unit(random));
      const double whole = index.DistanceWithin(p, kWithin);
      ASSERT_EQ(index.DistanceWithinFaces(p, kWithin, faces), whole) << b << " " << q;
      ++(whole <= kWithin ? found : beyond);
    }
  }
  EXPECT_GT(found, 1000);  // most points are within reach, some are not
  EXPECT_GT(beyond, 100);
}

// The part near a point found through the index is the brute-force NearPart: the same faces in
// the same order, for balls all over the fixture's torso, from a few faces to most of it.
TEST(SkinSurface, IndexedNearPartIsTheBruteForceOne) {
  const SyntheticMannequin body = GenerateSyntheticMannequin();
  const ClosedSkin solid = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
  const SurfaceIndex index(solid);
  std::mt19937 random(17);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), radius(0.005, 0.2);
  for (int q = 0; q < 50; ++q) {
    const Vector3d centre =
        solid.box.center() +
        0.6 * solid.box.sizes().cwiseProduct(Vector3d(unit(random), unit(random), unit(random)));
    const double r = radius(random);
    const ClosedSkin a = NearPart(solid, centre, r), b = NearPart(solid, index, centre, r);
    ASSERT_EQ(a.skin.size(), b.skin.size()) << q;
    ASSERT_EQ(a.caps.size(), b.caps.size()) << q;
    for (std::size_t k = 0; k < a.skin.size(); ++k) EXPECT_EQ(a.skin[k], b.skin[k]);
    for (std::size_t k = 0; k < a.caps.size(); ++k) EXPECT_EQ(a.caps[k], b.caps[k]);
    EXPECT_TRUE(a.box.isApprox(b.box) || (a.box.isEmpty() && b.box.isEmpty()));
  }
}

// The faces near a segment (FacesNearSegment) give every segment that stays within the radius of
// it the crossings the whole index gives, bit for bit (CrossingsOfFaces): rays through the
// fixture's torso, each moved and turned by up to a centimetre as a ray is from frame to frame
// of a motion.
TEST(SkinSurface, FacesNearASegmentGiveTheCrossingsOfSegmentsNearIt) {
  const SyntheticMannequin body = GenerateSyntheticMannequin();
  const ClosedSkin solid = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
  const SurfaceIndex index(solid);
  std::mt19937 random(13);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto jitter = [&](double size) {
    return Vector3d(Vector3d(unit(random), unit(random), unit(random)).normalized() * size);
  };
  std::vector<int> faces;
  std::vector<SurfaceCrossing> near, whole;
  int crossings = 0;
  for (int r = 0; r < 300; ++r) {
    const Vector3d origin = solid.box.center() + 0.4 * solid.box.sizes().cwiseProduct(jitter(1.0));
    const Vector3d direction = jitter(0.2);
    const double radius = 0.01 * std::abs(unit(random));  // m
    index.FacesNearSegment(origin, direction, 1.0, radius, faces);
    for (int q = 0; q < 10; ++q) {
      // Both ends within the radius of this segment's: every point of it is.
      const Vector3d start = origin + jitter(radius * std::abs(unit(random)));
      const Vector3d end = origin + direction + jitter(radius * std::abs(unit(random)));
      index.CrossingsOfFaces(start, end - start, 1.0, faces, near);
      index.Crossings(start, end - start, 1.0, whole);
      ASSERT_EQ(near.size(), whole.size()) << r << " " << q;
      for (std::size_t k = 0; k < near.size(); ++k) {
        EXPECT_EQ(near[k].t, whole[k].t);
        EXPECT_EQ(near[k].entering, whole[k].entering);
      }
      crossings += static_cast<int>(whole.size());
    }
  }
  EXPECT_GT(crossings, 1000);  // the segments do cross the surface
}

// The hierarchical winding number (SurfaceIndex::WindingNumber) against the exact sum over
// every face, on a closed ellipsoid and on the fixture's torso (open loops closed by caps), at
// random points near the surface (a corner moved up to 5 mm along a random direction) and far
// from it (anywhere in twice the box): within kWindingError everywhere, and the same inside
// answer as IsInside wherever the exact number is not within that of 1/2.
TEST(SkinSurface, FastWindingNumberAgreesWithTheExactSum) {
  const SyntheticMannequin body = GenerateSyntheticMannequin();
  const ClosedSkin capped = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
  ASSERT_FALSE(capped.caps.empty());
  const ClosedSkin closed = CloseSkin(EllipsoidMesh(Vector3d(0.1, 0.15, 0.3), 64));
  ASSERT_TRUE(closed.caps.empty());
  std::mt19937 random(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  constexpr double kNear = 0.005;  // m
  constexpr int kPoints = 400;     // of each kind per solid
  for (const ClosedSkin* solid : {&closed, &capped}) {
    const SurfaceIndex index(*solid);
    std::vector<Vector3d> points;
    for (int i = 0; i < kPoints; ++i) {
      const auto& face = solid->skin[random() % solid->skin.size()];
      const Vector3d u(unit(random), unit(random), unit(random));
      points.push_back(face[random() % 3] + kNear * unit(random) * u.normalized());
      const Vector3d v(unit(random), unit(random), unit(random));
      points.push_back(Vector3d(solid->box.center() + v.cwiseProduct(solid->box.sizes())));
    }
    double worst = 0.0;
    int inside = 0;
    for (const Vector3d& p : points) {
      const double exact = WindingNumber(*solid, p);
      const double fast = index.WindingNumber(p);
      worst = std::max(worst, std::abs(fast - exact));
      if (std::abs(exact - 0.5) > SurfaceIndex::kWindingError) {
        EXPECT_EQ(index.Inside(p), IsInside(*solid, p)) << p.transpose();
      }
      inside += IsInside(*solid, p);
    }
    std::printf("%s: %zu faces, worst |fast - exact| winding number %.2e, %d of %zu inside\n",
                solid == &closed ? "closed ellipsoid" : "capped torso",
                solid->skin.size() + solid->caps.size(), worst, inside, points.size());
    EXPECT_LE(worst, SurfaceIndex::kWindingError);
    EXPECT_GT(inside, kPoints / 4);  // near points fall on both sides
  }
  EXPECT_EQ(SurfaceIndex(ClosedSkin{}).WindingNumber(Vector3d::Zero()), 0.0);
  EXPECT_FALSE(SurfaceIndex(ClosedSkin{}).Inside(Vector3d::Zero()));
}

// A knee bending 60 degrees about a centre 1 cm off its edge centroid, the lower tube sliding
// 3 mm away along its axis on the way: the sphere pair fitted against that motion stands out
// by no more than the tolerance in any frame, and is still more than half the tube's width.
TEST(SkinSurface, FitUnderSkinThroughMotionHoldsInEveryFrame) {
  const ClosedSkin upper = CloseSkin(OpenCylinder(0.05, 0.3, 48, 8, false));
  Mesh lower_mesh = OpenCylinder(0.05, 0.3, 48, 8, false);
  for (Vector3d& p : lower_mesh.nodes) p.z() -= 0.3;
  const ClosedSkin lower = CloseSkin(lower_mesh);
  const Vector3d turn_centre(0.0, 0.0, 0.01);
  GroupMotion motion;
  constexpr int kFrames = 13;
  std::vector<RigidTransform<double>> lower_poses;
  for (int k = 0; k < kFrames; ++k) {
    const double angle = std::numbers::pi / 3.0 * k / (kFrames - 1);
    RigidTransform<double> pose;
    pose.rotation = Eigen::AngleAxisd(angle, Vector3d::UnitY()).toRotationMatrix();
    pose.translation = turn_centre - pose.rotation * turn_centre;
    pose.translation += pose.rotation * Vector3d(0, 0, -0.003 * k / (kFrames - 1));
    std::array<RigidTransform<double>, kGroupCount> groups{};
    groups[1] = pose;  // group 1 carries the lower tube, group 0 the upper one
    motion.world_from_rest.push_back(groups);
    lower_poses.push_back(pose);
  }
  constexpr double kTolerance = 0.002;
  JointPatch patch;
  patch.shape = PatchShape::kSphere;
  patch.axes = patch.sized_axes = Vector3d::Constant(0.1);
  patch.segment.mesh = EllipsoidMesh(0.5 * patch.axes, 16);
  FitUnderSkinThroughMotion(patch, {{&upper, &lower, 0, 1}, {&lower, &upper, 1, 0}}, motion,
                            kTolerance, 16);
  EXPECT_GT(patch.axes.x(), 0.05);
  EXPECT_LT(patch.axes.x(), 0.1);
  EXPECT_EQ(patch.axes.x(), patch.axes.z());
  for (int k = 0; k < kFrames; ++k) {
    Mesh posed_lower = lower_mesh;
    for (Vector3d& p : posed_lower.nodes) p = lower_poses[k] * p;
    const ClosedSkin lower_k = CloseSkin(posed_lower);
    // The copy following the upper tube, then the one following the lower tube.
    std::vector<Vector3d> nodes = patch.segment.mesh.nodes;
    EXPECT_LE(MeasureStandOut(nodes, Vector3d::Zero(), upper, lower_k).max, kTolerance + 1e-9)
        << "frame " << k;
    for (Vector3d& p : nodes) p = lower_poses[k] * p;
    EXPECT_LE(MeasureStandOut(nodes, lower_poses[k] * Vector3d::Zero(), upper, lower_k).max,
              kTolerance + 1e-9)
        << "frame " << k;
  }
}

TEST(SkinSurface, FixturePatchesStayUnderTheSkin) {
  const SyntheticMannequin m = GenerateSyntheticMannequin();
  PatchOptions options;
  std::array<ClosedSkin, kSegmentCount> solids;
  for (int s = 0; s < kSegmentCount; ++s) solids[s] = CloseSkin(m.segments[s].WorldMesh());
  for (const JointPatch& p : GeneratePatches(m.segments, options)) {
    const StandOut out = MeasureStandOut(p.segment.WorldMesh().nodes, p.centre,
                                         solids[*SegmentIndex(kJoints[p.joint].proximal_segment)],
                                         solids[*SegmentIndex(kJoints[p.joint].distal_segment)]);
    EXPECT_LE(out.max, options.skin_tolerance) << p.name;
  }
}

}  // namespace
}  // namespace mannequin
