// GarmentClearance on the synthetic mannequin whose right forearm is an exact cylinder
// (radius 4 cm, open at the elbow and wrist): a sleeve 1 cm outside it and one 1 cm inside it,
// in the rest pose and with the whole body turned and moved, give the known distances
// (the limb is a 64-gon: its flats lie R (1 - cos(pi / 64)) = 0.05 mm inside the circle).
#include "retarget/garment_clearance.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "body/body_model.h"
#include "body/synth_mannequin.h"
#include "core/error.h"

namespace mannequin {
namespace {

constexpr double kRadius = 0.04;
constexpr int kAround = 64;
constexpr double kDistanceTolerance = 1e-3;  // the bar

// A cylinder of kAround x rings nodes between a and b, outward quads, open ends.
Mesh Cylinder(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double radius, int rings,
              double from = 0.0, double to = 1.0) {
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d u = axis.unitOrthogonal(), v = axis.cross(u);
  Mesh mesh;
  for (int r = 0; r < rings; ++r) {
    const Eigen::Vector3d c = a + (from + (to - from) * r / (rings - 1)) * (b - a);
    for (int i = 0; i < kAround; ++i) {
      const double t = 2 * M_PI * i / kAround;
      mesh.nodes.push_back(c + radius * (std::cos(t) * u + std::sin(t) * v));
    }
  }
  for (int r = 0; r + 1 < rings; ++r)
    for (int i = 0; i < kAround; ++i) {
      const int j = (i + 1) % kAround;
      Polygon quad;
      quad.size = 4;
      quad.nodes = {r * kAround + i, r * kAround + j, (r + 1) * kAround + j, (r + 1) * kAround + i};
      mesh.polygons.push_back(quad);
    }
  OrientOutward(mesh);
  return mesh;
}

struct Limb {
  std::vector<BodySegment> parts;
  ControlPointSeries data;
  Eigen::Vector3d elbow, wrist;
  RigidTransform<double> moved;  // world_from_rest of frame 1 (every group alike)
};

Limb MakeLimb() {
  Limb limb;
  const SyntheticMannequin m = GenerateSyntheticMannequin();
  const int forearm = *SegmentIndex("right_lower_arm");
  limb.elbow = m.joints.neutral_control_points[5 - 1];  // right elbow centre (SPEC 3 point 5)
  limb.wrist = m.joints.neutral_control_points[7 - 1];  // right wrist centre (point 7)
  for (int s = 0; s < kSegmentCount; ++s) {
    BodySegment segment = m.segments[s];
    if (s == forearm) segment.mesh = Cylinder(limb.elbow, limb.wrist, kRadius, 12);
    limb.parts.push_back(segment);
  }
  limb.moved.rotation = Eigen::AngleAxisd(0.5, Eigen::Vector3d(0.2, 0.3, 1).normalized()).matrix();
  limb.moved.translation = Eigen::Vector3d(0.3, -0.2, 0.1);
  limb.data.point_count = kControlPointCount;
  std::vector<Eigen::Vector3d> step(m.joints.neutral_control_points.begin(),
                                    m.joints.neutral_control_points.end());
  limb.data.AppendStep(step);
  for (Eigen::Vector3d& p : step) p = limb.moved * p;
  limb.data.AppendStep(step);
  return limb;
}

Eigen::Matrix3Xd Columns(const std::vector<Eigen::Vector3d>& points,
                         const RigidTransform<double>& t) {
  Eigen::Matrix3Xd out(3, points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out.col(i) = t * points[i];
  return out;
}

std::vector<AnimatedPart> Animated(const Limb& limb,
                                   std::vector<std::vector<Eigen::Vector3d>>& nodes) {
  std::vector<AnimatedPart> parts;
  nodes.clear();
  for (const BodySegment& s : limb.parts) nodes.push_back(s.mesh.nodes);
  for (int s = 0; s < kSegmentCount; ++s)
    parts.push_back({std::string(kSegmentNames[s]), limb.parts[s].control_points, nodes[s]});
  return parts;
}

TEST(GarmentClearance, SleevesAtKnownDistancesFromACylinderLimb) {
  const Limb limb = MakeLimb();
  std::vector<std::vector<Eigen::Vector3d>> nodes;
  const RigidAnimator animator(Animated(limb, nodes), limb.data, {});
  ClearanceOptions options;
  options.contact_distance = 0.015;
  const GarmentClearance clearance(animator, limb.parts, options);
  const int forearm = *SegmentIndex("right_lower_arm");
  for (const double offset : {0.01, -0.01}) {
    // The middle half of the forearm, so the elbow and wrist caps are farther than the skin.
    const Mesh sleeve = Cylinder(limb.elbow, limb.wrist, kRadius + offset, 8, 0.25, 0.75);
    for (int k = 0; k < 2; ++k) {
      SCOPED_TRACE("offset " + std::to_string(offset) + " frame " + std::to_string(k));
      const FrameClearance frame = clearance.Measure(
          k, Columns(sleeve.nodes, k == 0 ? RigidTransform<double>{} : limb.moved));
      const SegmentClearance& c = frame.segments[forearm];
      EXPECT_EQ(c.vertices, static_cast<int>(sleeve.nodes.size()));
      ASSERT_TRUE(c.min && c.mean);
      EXPECT_NEAR(*c.min, offset, kDistanceTolerance);
      EXPECT_NEAR(*c.mean, offset, kDistanceTolerance);
      EXPECT_EQ(c.inside, offset < 0 ? c.vertices : 0);
      EXPECT_NEAR(c.deepest, offset < 0 ? -offset : 0.0, kDistanceTolerance);
      EXPECT_EQ(frame.inside, c.inside);
      // Within 15 mm of a sleeve 10 mm away: the forearm's rings under the sleeve (6 of 12).
      EXPECT_NEAR(c.contact, 0.5, 0.1);
      EXPECT_EQ(frame.segments[*SegmentIndex("head")].vertices, 0);
    }
  }
}

// Penalty forces: each vertex within the contact distance pushes its nearest node inward,
// f = -k (d - distance) n: a uniform sleeve 1 cm out with d = 15 mm gives 5 mm x k per vertex
// radially, whose sum nearly cancels around the limb.
TEST(GarmentClearance, PenaltyForcesPushTheSkinInwardByKTimesPenetration) {
  const Limb limb = MakeLimb();
  std::vector<std::vector<Eigen::Vector3d>> nodes;
  const RigidAnimator animator(Animated(limb, nodes), limb.data, {});
  ClearanceOptions options;
  options.contact_distance = 0.015;
  options.stiffness = 200.0;
  options.forces = true;
  const GarmentClearance clearance(animator, limb.parts, options);
  const Mesh sleeve = Cylinder(limb.elbow, limb.wrist, kRadius + 0.01, 8, 0.25, 0.75);
  const FrameClearance frame = clearance.Measure(1, Columns(sleeve.nodes, limb.moved));
  ASSERT_FALSE(frame.forces.empty());
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double magnitude = 0.0;
  const Eigen::Vector3d axis = limb.moved.rotation * (limb.wrist - limb.elbow).normalized();
  for (const NodalForce& f : frame.forces) {
    EXPECT_EQ(f.frame, 1);
    EXPECT_EQ(f.segment, *SegmentIndex("right_lower_arm"));
    total += f.force;
    magnitude += f.force.norm();
    // Radial and inward: along the node's position off the axis, pointing at it.
    const Eigen::Vector3d node = limb.moved * limb.parts[f.segment].mesh.nodes[f.node];
    const Eigen::Vector3d off = node - limb.moved * limb.elbow;
    const Eigen::Vector3d radial = (off - off.dot(axis) * axis).normalized();
    EXPECT_LT(f.force.normalized().dot(radial), -0.99);
  }
  EXPECT_NEAR(magnitude, sleeve.nodes.size() * 200.0 * 0.005, 0.05 * magnitude);
  EXPECT_LT(total.norm(), 0.02 * magnitude);
}

TEST(GarmentClearance, BadOptionsAreErrors) {
  ClearanceOptions options;
  options.contact_distance = -1;
  EXPECT_THROW(options.Check(), Error);
  options.contact_distance = 0.01;
  options.stiffness = std::nan("");
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace mannequin
