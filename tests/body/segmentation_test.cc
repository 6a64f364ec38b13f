// Segmentation of a whole-body mesh (SPEC 6.7) on the synthetic fixture mannequin: its 15
// segments welded into one closed mesh and cut again with the true joint centres as
// landmarks (synthetic ground truth), plus malformed inputs.
#include "body/segmentation.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <set>

#include "body/body_model.h"
#include "body/edge_loops.h"
#include "body/synth_mannequin.h"
#include "core/error.h"

namespace mannequin {
namespace {

// The fixture's edges are cut again by the same planes through the same points; the only
// differences are the snap tolerance (1e-9 m) and rounding, so 1 mm (the brief's bar) is loose.
constexpr double kCentroidTolerance = 1e-3;

JointLandmarks TrueLandmarks() {
  JointLandmarks l;
  const auto centres = SyntheticJointCentres();
  for (int j = 0; j < kJointCount; ++j) l.centres[j] = centres[j];
  return l;
}

bool Closed(const Mesh& mesh) {
  const EdgeLoopResult r = FindEdgeLoops(mesh);
  return r.loops.empty() && r.diagnostics.Clean();
}

class SegmentationOfFixture : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    synth_ = new SyntheticMannequin(GenerateSyntheticMannequin());
    body_ = new Mesh(WeldSegments(synth_->segments));
  }
  static void TearDownTestSuite() {
    delete synth_;
    delete body_;
  }
  static SyntheticMannequin* synth_;
  static Mesh* body_;
};
SyntheticMannequin* SegmentationOfFixture::synth_ = nullptr;
Mesh* SegmentationOfFixture::body_ = nullptr;

TEST_F(SegmentationOfFixture, WeldedBodyIsClosed) { EXPECT_TRUE(Closed(*body_)); }

TEST_F(SegmentationOfFixture, ReproducesTheFourteenEdgeCentroids) {
  const Segmentation result = SegmentBody(*body_, TrueLandmarks());
  for (const auto& w : result.warnings) ADD_FAILURE() << "warning: " << w;
  for (int j = 0; j < kJointCount; ++j) {
    const JointCut& cut = result.joints[j];
    EXPECT_EQ(cut.name, kJoints[j].name);
    EXPECT_TRUE(cut.closed) << cut.name;
    EXPECT_TRUE(cut.enclosed) << cut.name;
    EXPECT_LE((cut.centroid - synth_->joints.edge_centroids[j]).norm(), kCentroidTolerance)
        << cut.name << " centroid " << cut.centroid.transpose() << " expected "
        << synth_->joints.edge_centroids[j].transpose();
    EXPECT_LE(cut.max_plane_distance, 1e-9) << cut.name;
  }
  EXPECT_EQ(result.arm_rotation_rad[0], 0.0);
  EXPECT_EQ(result.arm_rotation_rad[1], 0.0);
}

TEST_F(SegmentationOfFixture, EachJointEdgeIsOneLoopSharedByItsTwoSegments) {
  const Segmentation result = SegmentBody(*body_, TrueLandmarks());
  std::size_t polygons = 0;
  for (int s = 0; s < kSegmentCount; ++s) {
    polygons += result.segments[s].mesh.polygons.size();
    EXPECT_FALSE(result.segments[s].mesh.polygons.empty()) << kSegmentNames[s];
    EXPECT_EQ(result.segments[s].mesh.polygons.size(), synth_->segments[s].mesh.polygons.size())
        << kSegmentNames[s];
  }
  EXPECT_EQ(polygons, body_->polygons.size());
  for (int j = 0; j < kJointCount; ++j) {
    const JointSpec& spec = kJoints[j];
    std::array<std::set<std::array<double, 3>>, 2> loop_nodes;
    int side = 0;
    for (std::string_view name : {spec.proximal_segment, spec.distal_segment}) {
      const Mesh& mesh = result.segments[*SegmentIndex(name)].mesh;
      const EdgeLoopResult loops = FindEdgeLoops(mesh);
      EXPECT_TRUE(loops.diagnostics.Clean()) << name;
      int matches = 0;
      for (const EdgeLoop& loop : loops.loops) {
        if ((loop.centroid - result.joints[j].centroid).norm() > 1e-9) continue;
        ++matches;
        for (int v : loop.nodes)
          loop_nodes[side].insert({mesh.nodes[v].x(), mesh.nodes[v].y(), mesh.nodes[v].z()});
      }
      EXPECT_EQ(matches, 1) << spec.name << " on " << name;
      ++side;
    }
    EXPECT_EQ(loop_nodes[0], loop_nodes[1]) << spec.name;
    EXPECT_EQ(static_cast<int>(loop_nodes[0].size()), result.joints[j].loop_nodes) << spec.name;
  }
  // Segment loops: torso 4 (neck, pelvis_torso, shoulders), pelvis 3, hands 1, ...
  EXPECT_EQ(FindEdgeLoops(result.segments[*SegmentIndex("torso")].mesh).loops.size(), 4u);
  EXPECT_EQ(FindEdgeLoops(result.segments[*SegmentIndex("pelvis")].mesh).loops.size(), 3u);
  EXPECT_EQ(FindEdgeLoops(result.segments[*SegmentIndex("right_hand")].mesh).loops.size(), 1u);
}

TEST_F(SegmentationOfFixture, ArmsInAnAPoseAreBroughtBackToHorizontal) {
  // Rotate everything lateral of each shoulder plane 40 degrees down about the shoulder
  // centre (coronal plane): the arms of an A-pose, torso connectivity unchanged.
  Mesh apose = *body_;
  const auto centres = SyntheticJointCentres();
  const double angle = 40.0 * std::numbers::pi / 180.0;
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d s = centres[JointIndex(side == 0 ? "right_shoulder" : "left_shoulder")];
    const double sign = side == 0 ? -1.0 : 1.0;
    // Right arm (-y) goes down by a rotation of +angle about +x, the left by -angle.
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(side == 0 ? angle : -angle, Eigen::Vector3d::UnitX()).matrix();
    for (auto& p : apose.nodes) {
      if (sign * (p.y() - s.y()) >= -1e-12) p = s + r * (p - s);
    }
  }
  JointLandmarks landmarks = TrueLandmarks();
  for (int side = 0; side < 2; ++side) {
    const std::string prefix = side == 0 ? "right_" : "left_";
    const Eigen::Vector3d s = centres[JointIndex(prefix + "shoulder")];
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(side == 0 ? angle : -angle, Eigen::Vector3d::UnitX()).matrix();
    for (const char* j : {"elbow", "wrist"}) {
      const int i = JointIndex(prefix + j);
      landmarks.centres[i] = s + r * (centres[i] - s);
    }
  }
  const Segmentation result = SegmentBody(apose, landmarks);
  EXPECT_NEAR(result.arm_rotation_rad[0], -angle, 1e-9);
  EXPECT_NEAR(result.arm_rotation_rad[1], angle, 1e-9);
  // The blend deforms the shoulder (its loop is only partly rotated back); elbows and wrists
  // lie where the weight is 1 and come back exactly.
  for (const char* name : {"right_shoulder", "left_shoulder"}) {
    const int j = JointIndex(name);
    EXPECT_TRUE(result.joints[j].closed) << name;
    EXPECT_LE((result.joints[j].centroid - synth_->joints.edge_centroids[j]).norm(), 0.03) << name;
  }
  for (const char* name : {"right_elbow", "left_elbow", "right_wrist", "left_wrist"}) {
    const int j = JointIndex(name);
    EXPECT_TRUE(result.joints[j].closed) << name;
    EXPECT_LE((result.joints[j].centroid - synth_->joints.edge_centroids[j]).norm(),
              kCentroidTolerance)
        << name << " " << result.joints[j].centroid.transpose();
  }
  // The arm is rigid: the hand comes back to where the fixture's hand is.
  const Mesh& hand = result.segments[*SegmentIndex("right_hand")].mesh;
  const Mesh& expected = synth_->segments[*SegmentIndex("right_hand")].mesh;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  for (const auto& p : hand.nodes) a += p / hand.nodes.size();
  for (const auto& p : expected.nodes) b += p / expected.nodes.size();
  EXPECT_LE((a - b).norm(), 1e-6);
}

// A steep A-pose (arms 56 degrees below horizontal, shoulder -> wrist 34 degrees from straight
// down): seen from the shoulder centre the inner upper arm lies only 15-25 degrees from
// straight down, beside the torso. Posing by position along the limb turns the whole upper arm
// back rigidly: every upper-arm node more than kBlendReach from the shoulder centre comes back
// onto the fixture's upper arm.
TEST_F(SegmentationOfFixture, SteepAPoseUpperArmsComeBackRigidlyFromTheArmpitOut) {
  Mesh apose = *body_;
  const auto centres = SyntheticJointCentres();
  const double angle = 56.0 * std::numbers::pi / 180.0;
  JointLandmarks landmarks = TrueLandmarks();
  for (int side = 0; side < 2; ++side) {
    const std::string prefix = side == 0 ? "right_" : "left_";
    const Eigen::Vector3d s = centres[JointIndex(prefix + "shoulder")];
    const double sign = side == 0 ? -1.0 : 1.0;
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(side == 0 ? angle : -angle, Eigen::Vector3d::UnitX()).matrix();
    for (auto& p : apose.nodes) {
      if (sign * (p.y() - s.y()) >= -1e-12) p = s + r * (p - s);
    }
    for (const char* j : {"elbow", "wrist"}) {
      const int i = JointIndex(prefix + j);
      landmarks.centres[i] = s + r * (centres[i] - s);
    }
  }
  const Segmentation result = SegmentBody(apose, landmarks);
  EXPECT_NEAR(result.arm_rotation_rad[0], -angle, 1e-9);
  EXPECT_NEAR(result.arm_rotation_rad[1], angle, 1e-9);
  // The blend reaches one arm radius along the bone past the shoulder centre, and the
  // upper arm's radius (5 cm at the shoulder) across it: 2.5 radii.
  constexpr double kBlendReach = 0.125;  // m
  constexpr double kRigid = 1e-9;        // m: rotated down and back, rounding only
  for (const char* name : {"right_upper_arm", "left_upper_arm"}) {
    const Mesh& posed = result.segments[*SegmentIndex(name)].mesh;
    const Mesh& expected = synth_->segments[*SegmentIndex(name)].mesh;
    const Eigen::Vector3d s =
        centres[JointIndex(name[0] == 'r' ? "right_shoulder" : "left_shoulder")];
    int checked = 0;
    for (const auto& p : posed.nodes) {
      if ((p - s).norm() <= kBlendReach) continue;
      double nearest = std::numeric_limits<double>::infinity();
      for (const auto& q : expected.nodes) nearest = std::min(nearest, (p - q).norm());
      EXPECT_LE(nearest, kRigid) << name << " node " << p.transpose();
      ++checked;
    }
    EXPECT_GT(checked, 100) << name;
  }
}

TEST_F(SegmentationOfFixture, MissingLandmarkIsAnErrorNamingTheJoint) {
  JointLandmarks landmarks = TrueLandmarks();
  landmarks.centres[kLeftKneeJoint].reset();
  try {
    SegmentBody(*body_, landmarks);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("left_knee"), std::string::npos) << e.what();
  }
}

TEST_F(SegmentationOfFixture, PlaneMissingTheMeshIsAnErrorNamingTheJoint) {
  JointLandmarks landmarks = TrueLandmarks();
  landmarks.centres[kNeckJoint] = Eigen::Vector3d(0.0, 0.0, 2.5);
  try {
    SegmentBody(*body_, landmarks);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("neck"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not meet the mesh"), std::string::npos);
  }
}

TEST_F(SegmentationOfFixture, HoleAwayFromTheCutsIsReportedAndCanBeCapped) {
  // Remove one polygon of the head's top: an open mesh with one hole.
  Mesh open = *body_;
  int top = -1;
  double best = -1.0;
  for (std::size_t i = 0; i < open.polygons.size(); ++i) {
    const double z = open.nodes[open.polygons[i].nodes[0]].z();
    if (z > best) {
      best = z;
      top = static_cast<int>(i);
    }
  }
  open.polygons.erase(open.polygons.begin() + top);
  const Segmentation result = SegmentBody(open, TrueLandmarks());
  ASSERT_EQ(result.holes.size(), 1u);
  EXPECT_EQ(result.holes[0].segment, "head");
  EXPECT_FALSE(result.holes[0].capped);
  SegmentOptions options;
  options.cap_holes = true;
  const Segmentation capped = SegmentBody(open, TrueLandmarks(), options);
  ASSERT_EQ(capped.holes.size(), 1u);
  EXPECT_TRUE(capped.holes[0].capped);
  EXPECT_EQ(FindEdgeLoops(capped.segments[*SegmentIndex("head")].mesh).loops.size(), 1u);
}

TEST_F(SegmentationOfFixture, HoleAcrossACutPlaneIsAWarningOrAnErrorNeverACrash) {
  // Remove polygons the left knee plane crosses: its loop then runs into the hole.
  Mesh open = *body_;
  const double knee_z = SyntheticJointCentres()[kLeftKneeJoint].z();
  std::vector<Polygon> kept;
  bool removed = false;
  for (const Polygon& p : open.polygons) {
    // A polygon just above the knee loop, touching it: the hole opens onto the loop.
    bool above = false, on = false, left = true;
    for (int k = 0; k < p.size; ++k) {
      above |= open.nodes[p.nodes[k]].z() > knee_z + 1e-6;
      on |= std::abs(open.nodes[p.nodes[k]].z() - knee_z) < 1e-9;
      left &= open.nodes[p.nodes[k]].y() > 0.09;
    }
    if (!removed && above && on && left) {
      removed = true;
      continue;
    }
    kept.push_back(p);
  }
  ASSERT_TRUE(removed);
  open.polygons = kept;
  try {
    const Segmentation result = SegmentBody(open, TrueLandmarks());
    EXPECT_FALSE(result.warnings.empty());
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("left_knee"), std::string::npos) << e.what();
  }
}

TEST_F(SegmentationOfFixture, NonManifoldSideIsReported) {
  Mesh fin = *body_;
  // A triangle hanging off a side of the head: that side is used three times.
  const Polygon& p = fin.polygons.back();
  const int extra = static_cast<int>(fin.nodes.size());
  fin.nodes.push_back(fin.nodes[p.nodes[0]] + Eigen::Vector3d(0.0, 0.0, 0.001));
  fin.node_numbers.push_back(extra + 1);
  fin.polygons.push_back(Polygon::Triangle(p.nodes[0], p.nodes[1], extra));
  try {
    const Segmentation result = SegmentBody(fin, TrueLandmarks());
    bool reported = false;
    for (const auto& w : result.warnings) reported |= w.find("non-manifold") != std::string::npos;
    EXPECT_TRUE(reported);
  } catch (const Error& e) {
    SUCCEED() << e.what();
  }
}

TEST_F(SegmentationOfFixture, SpreadLegsAreBroughtBackToVertical) {
  // Rotate everything below each hip centre and lateral of the median plane 8 degrees
  // outwards about the hip (coronal plane): the legs of a spread stance, connectivity kept.
  Mesh spread = *body_;
  const auto centres = SyntheticJointCentres();
  const double angle = 8.0 * std::numbers::pi / 180.0;
  JointLandmarks landmarks = TrueLandmarks();
  for (int side = 0; side < 2; ++side) {
    const std::string prefix = side == 0 ? "right_" : "left_";
    const Eigen::Vector3d h = centres[JointIndex(prefix + "hip")];
    const double sign = side == 0 ? -1.0 : 1.0;
    // Outwards: the right leg's foot to -y is a rotation of -angle about +x, the left +angle.
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(side == 0 ? -angle : angle, Eigen::Vector3d::UnitX()).matrix();
    for (auto& p : spread.nodes) {
      if (sign * p.y() > 0.0 && p.z() < h.z()) p = h + r * (p - h);
    }
    for (const char* j : {"knee", "ankle"}) {
      const int i = JointIndex(prefix + j);
      landmarks.centres[i] = h + r * (centres[i] - h);
    }
  }
  const Segmentation result = SegmentBody(spread, landmarks);
  EXPECT_NEAR(result.leg_rotation_rad[0], angle, 1e-9);
  EXPECT_NEAR(result.leg_rotation_rad[1], -angle, 1e-9);
  // Knees and ankles lie where the weight is 1 (the leg moves rigidly) and come back; 5 mm
  // allows for the blended inner thigh near the knee loop.
  for (const char* name : {"right_knee", "left_knee", "right_ankle", "left_ankle"}) {
    const int j = JointIndex(name);
    EXPECT_TRUE(result.joints[j].closed) << name;
    EXPECT_LE((result.joints[j].centroid - synth_->joints.edge_centroids[j]).norm(), 0.005)
        << name << " " << result.joints[j].centroid.transpose();
  }
}

TEST_F(SegmentationOfFixture, ImplausibleShoulderLoopIsRetriedAndMirrored) {
  // Both shoulder landmarks 12 cm towards the median plane, inside the torso: the sagittal
  // plane there would cut through the chest. The loop must be refused, the cut retried, and
  // whatever is written must be plausible and mirrored left to right.
  JointLandmarks landmarks = TrueLandmarks();
  for (const char* name : {"right_shoulder", "left_shoulder"}) {
    Eigen::Vector3d& p = *landmarks.centres[JointIndex(name)];
    p.y() -= (p.y() > 0 ? 1.0 : -1.0) * 0.12;
  }
  double low = 1e9, high = -1e9;
  for (const auto& p : body_->nodes) {
    low = std::min(low, p.z());
    high = std::max(high, p.z());
  }
  try {
    const Segmentation result = SegmentBody(*body_, landmarks);
    const JointCut& right = result.joints[kRightShoulderJoint];
    const JointCut& left = result.joints[kLeftShoulderJoint];
    for (const JointCut* cut : {&right, &left}) {
      EXPECT_LE(cut->length, kMaxLoopLengthPerStature[JointIndex(cut->name)] * (high - low));
      EXPECT_TRUE(cut->closed);
    }
    EXPECT_NEAR(right.length, left.length, 1e-6);
    EXPECT_NEAR(right.centroid.y(), -left.centroid.y(), 1e-6);
    EXPECT_EQ(right.attempt, left.attempt);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no plausible cut"), std::string::npos) << e.what();
  }
}

TEST(Segmentation, EmptyMeshAndBadOptionsAreErrors) {
  EXPECT_THROW(SegmentBody(Mesh{}, TrueLandmarks()), Error);
  SegmentOptions options;
  options.snap_tolerance = -1.0;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace mannequin
