#include "body/synth_mannequin.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "body/body_model.h"
#include "body/edge_loops.h"
#include "core/error.h"

namespace mannequin {
namespace {

// Round edges are regular polygons (or symmetric superellipses) around the joint centre with
// coordinates on the 1e-8 grid, mirror nodes exact mirrors: the centroid sum cancels to the
// rounding of a few dozen additions of ~1 m values.
constexpr double kExactTolerance = 1e-12;

const SyntheticMannequin& Fixture() {
  static const SyntheticMannequin mannequin = GenerateSyntheticMannequin();
  return mannequin;
}

const BodySegment& Segment(const SyntheticMannequin& m, std::string_view name) {
  return m.segments[*SegmentIndex(name)];
}

// The loop of `mesh` whose node positions match `expected` as a set, or nullptr.
const EdgeLoop* MatchingLoop(const Mesh& mesh, const EdgeLoopResult& loops,
                             const std::vector<Eigen::Vector3d>& expected) {
  for (const EdgeLoop& loop : loops.loops) {
    if (loop.nodes.size() != expected.size()) continue;
    std::set<std::array<double, 3>> a, b;
    for (int v : loop.nodes) a.insert({mesh.nodes[v].x(), mesh.nodes[v].y(), mesh.nodes[v].z()});
    for (const auto& p : expected) b.insert({p.x(), p.y(), p.z()});
    if (a == b) return &loop;
  }
  return nullptr;
}

TEST(SynthMannequin, EachSegmentsBoundaryLoopsAreExactlyItsJointEdges) {
  const SyntheticMannequin& m = Fixture();
  for (int s = 0; s < kSegmentCount; ++s) {
    const std::string_view name = kSegmentNames[s];
    const Mesh& mesh = m.segments[s].mesh;
    const EdgeLoopResult loops = FindEdgeLoops(mesh);
    EXPECT_TRUE(loops.diagnostics.Clean()) << name;
    int expected = 0;
    for (int j = 0; j < kJointCount; ++j) {
      if (kJoints[j].proximal_segment != name && kJoints[j].distal_segment != name) continue;
      ++expected;
      EXPECT_NE(MatchingLoop(mesh, loops, m.edge_loops[j]), nullptr)
          << name << " lacks edge " << kJoints[j].name;
    }
    EXPECT_EQ(static_cast<int>(loops.loops.size()), expected) << name;
  }
}

TEST(SynthMannequin, NeighboursShareIdenticalEdgeNodes) {
  const SyntheticMannequin& m = Fixture();
  for (int j = 0; j < kJointCount; ++j) {
    const Mesh& a = Segment(m, kJoints[j].proximal_segment).mesh;
    const Mesh& b = Segment(m, kJoints[j].distal_segment).mesh;
    // Keep the results alive: MatchingLoop returns a pointer into them.
    const EdgeLoopResult loops_a = FindEdgeLoops(a);
    const EdgeLoopResult loops_b = FindEdgeLoops(b);
    const EdgeLoop* la = MatchingLoop(a, loops_a, m.edge_loops[j]);
    const EdgeLoop* lb = MatchingLoop(b, loops_b, m.edge_loops[j]);
    ASSERT_NE(la, nullptr) << kJoints[j].name;
    ASSERT_NE(lb, nullptr) << kJoints[j].name;
    // Same positions bit for bit (the set comparison in MatchingLoop is exact).
    EXPECT_EQ(la->nodes.size(), lb->nodes.size());
  }
}

TEST(SynthMannequin, EdgesLieInTheirSpecPlanes) {
  const SyntheticMannequin& m = Fixture();
  const auto centres = SyntheticJointCentres();
  for (int j = 0; j < kJointCount; ++j) {
    const auto& loop = m.edge_loops[j];
    const Eigen::Vector3d& c = centres[j];
    for (const auto& p : loop) {
      switch (kJoints[j].plane) {
        case EdgePlane::kSagittal:
          EXPECT_EQ(p.y(), c.y()) << kJoints[j].name;
          break;
        case EdgePlane::kTransverse:
          EXPECT_EQ(p.z(), c.z()) << kJoints[j].name;
          break;
        case EdgePlane::kHip: {
          // Either on the tilted front plane through the hip centre (normal (0, -+1, -1)) or
          // on the transverse plane of the back part, z = hip height.
          const double side = c.y() < 0 ? -1.0 : 1.0;
          const double tilted = Eigen::Vector3d(0, side, -1).dot(p - c);
          EXPECT_TRUE(std::abs(tilted) < 1e-12 || p.z() == c.z()) << kJoints[j].name;
          break;
        }
      }
    }
  }
}

TEST(SynthMannequin, HipEdgeHasBothPartsAndMirrors) {
  const SyntheticMannequin& m = Fixture();
  for (const char* name : {"right_hip", "left_hip"}) {
    const int j = *ControlPointNumber(name) - 1;
    int tilted_only = 0, transverse_only = 0;
    const Eigen::Vector3d c = SyntheticJointCentres()[j];
    const double side = c.y() < 0 ? -1.0 : 1.0;
    for (const auto& p : m.edge_loops[j]) {
      const bool on_tilted = std::abs(Eigen::Vector3d(0, side, -1).dot(p - c)) < 1e-12;
      const bool on_transverse = p.z() == c.z();
      tilted_only += on_tilted && !on_transverse;
      transverse_only += on_transverse && !on_tilted;
    }
    EXPECT_GT(tilted_only, 2) << name;
    EXPECT_GT(transverse_only, 2) << name;
  }
  const auto& r = m.edge_loops[*ControlPointNumber("right_hip") - 1];
  const auto& l = m.edge_loops[*ControlPointNumber("left_hip") - 1];
  std::set<std::array<double, 3>> mirrored, left;
  for (const auto& p : r) mirrored.insert({p.x(), -p.y(), p.z()});
  for (const auto& p : l) left.insert({p.x(), p.y(), p.z()});
  EXPECT_EQ(mirrored, left);
}

TEST(SynthMannequin, EdgeCentroidsEqualTheRecordedOnes) {
  const SyntheticMannequin& m = Fixture();
  const auto centres = SyntheticJointCentres();
  for (int j = 0; j < kJointCount; ++j) {
    const Mesh& mesh = Segment(m, kJoints[j].proximal_segment).mesh;
    const EdgeLoopResult loops = FindEdgeLoops(mesh);
    const EdgeLoop* loop = MatchingLoop(mesh, loops, m.edge_loops[j]);
    ASSERT_NE(loop, nullptr);
    const std::string_view name = kJoints[j].name;
    EXPECT_LT((loop->centroid - m.joints.edge_centroids[j]).norm(), kExactTolerance) << name;
    EXPECT_LT(loop->planarity_rms, name.ends_with("hip") ? 1.0 : 1e-12) << name;
    if (name == "neck" || name == "pelvis_torso") {
      EXPECT_LT((loop->centroid - (centres[j] + Eigen::Vector3d(0.030, 0, 0))).norm(),
                kExactTolerance)
          << name;
    } else if (name.ends_with("hip")) {
      // Nearer the median plane than the true centre, frontal exact by symmetry, a little
      // below it (the medial half dips towards the crotch).
      EXPECT_LT(std::abs(loop->centroid.y()), std::abs(centres[j].y()));
      EXPECT_NEAR(loop->centroid.x(), 0.0, kExactTolerance);
      EXPECT_LT(loop->centroid.z(), centres[j].z());
      EXPECT_GT(loop->centroid.z(), centres[j].z() - 0.05);
    } else {
      EXPECT_LT((loop->centroid - centres[j]).norm(), kExactTolerance) << name;
    }
  }
}

TEST(SynthMannequin, ClosedOutwardAndPlausible) {
  const SyntheticMannequin& m = Fixture();
  double volume = 0.0;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  int polygons = 0;
  for (int s = 0; s < kSegmentCount; ++s) {
    const Mesh& mesh = m.segments[s].mesh;
    const double v = CappedSignedVolume(mesh);
    EXPECT_GT(v, 0.0) << kSegmentNames[s];
    volume += v;
    polygons += static_cast<int>(mesh.polygons.size());
    for (const auto& p : mesh.nodes) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    EXPECT_EQ(m.segments[s].control_points,
              kGroups[GroupOfSegment(kSegmentNames[s])].control_points);
  }
  // The caps of shared loops cancel, so the sum is the union's enclosed volume: a slim
  // adult of 1.75 m has ~0.06-0.08 m^3.
  EXPECT_GT(volume, 0.04);
  EXPECT_LT(volume, 0.10);
  EXPECT_NEAR(lo.z(), 0.0, 1e-9);   // soles
  EXPECT_NEAR(hi.z(), 1.75, 1e-9);  // crown
  EXPECT_GT(hi.x(), 0.15);          // toes forward
  EXPECT_LT(lo.x(), -0.05);         // heels, back
  EXPECT_GT(polygons, 1000);
  EXPECT_LT(polygons, 10000);
}

TEST(SynthMannequin, ResolutionIsConfigurable) {
  SynthOptions options;
  options.loop_nodes = 16;
  const SyntheticMannequin coarse = GenerateSyntheticMannequin(options);
  for (int j = 0; j < kJointCount; ++j) {
    if (kJoints[j].name != "pelvis_torso") {
      EXPECT_EQ(coarse.edge_loops[j].size(), 16u);
    }
  }
  const Mesh& arm = Segment(coarse, "right_upper_arm").mesh;
  EXPECT_EQ(FindEdgeLoops(arm).loops.size(), 2u);
  options.loop_nodes = 12;
  EXPECT_THROW(options.Check(), Error);
  options.loop_nodes = 24;
  options.ring_spacing = 0.0;
  EXPECT_THROW(options.Check(), Error);
}

TEST(SynthMannequin, NeutralControlPointsFollowTheOffsetRule) {
  const SyntheticMannequin& m = Fixture();
  const auto& cp = m.joints.neutral_control_points;
  for (int j = 0; j < kJointCount; ++j) EXPECT_EQ(cp[j], m.joints.joint_centres[j]);
  // Pelvis offset point: between the hips, 0.1 m frontal.
  EXPECT_LT((cp[15] - Eigen::Vector3d(0.1, 0, 0.89)).norm(), 1e-15);
  // Right upper arm: between shoulder and elbow, 0.1 m frontal.
  EXPECT_LT((cp[16] - Eigen::Vector3d(0.1, -(0.174903 + 0.461847) / 2, 1.43)).norm(), 1e-15);
}

}  // namespace
}  // namespace mannequin
