// AxesFromBodyShape on the synthetic fixture mannequin turned into other axes (its legs, head
// and feet known): up is the end with two legs at the bottom, front where the feet point and
// the face looks; a shape with no legs tells nothing.
#include "body/body_shape_axes.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <numbers>

#include "body/segmentation.h"
#include "body/synth_mannequin.h"

namespace mannequin {
namespace {

// The welded synthetic body (scan axes: x front, y left, z up), its nodes mapped by
// `input_from_scan`.
Mesh SyntheticBodyIn(const Eigen::Matrix3d& input_from_scan) {
  Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  for (auto& p : body.nodes) p = input_from_scan * p;
  return body;
}

// Snapped directions agree to rounding: the fixture's axes are exact.
constexpr double kAxisTolerance = 1e-9;

TEST(BodyShapeAxes, ScanAxesGiveUpZAndFrontX) {
  std::string why;
  const auto axes = AxesFromBodyShape(SyntheticBodyIn(Eigen::Matrix3d::Identity()), &why);
  ASSERT_TRUE(axes) << why;
  EXPECT_LE((axes->up - Eigen::Vector3d::UnitZ()).norm(), kAxisTolerance);
  ASSERT_TRUE(axes->front);
  EXPECT_GT(axes->front->x(), 0.95);      // the feet's centre ahead of the shins, straight ahead
  EXPECT_NEAR(axes->height, 1.75, 0.01);  // the proportions sheet's stature
}

TEST(BodyShapeAxes, YUpFacingMinusZLikeAGltfTurnedAround) {
  // input x = scan y (left), input y = scan z (up), input z = -scan x (front is -z).
  Eigen::Matrix3d input_from_scan;
  input_from_scan << 0, 1, 0, 0, 0, 1, -1, 0, 0;
  const auto axes = AxesFromBodyShape(SyntheticBodyIn(input_from_scan));
  ASSERT_TRUE(axes);
  EXPECT_LE((axes->up - Eigen::Vector3d::UnitY()).norm(), kAxisTolerance);
  ASSERT_TRUE(axes->front);
  EXPECT_LT(axes->front->z(), -0.95);
}

TEST(BodyShapeAxes, UpsideDownBodyHasUpAlongMinusZ) {
  const Eigen::Matrix3d flipped = Eigen::Vector3d(1, -1, -1).asDiagonal();  // a half turn about x
  const auto axes = AxesFromBodyShape(SyntheticBodyIn(flipped));
  ASSERT_TRUE(axes);
  EXPECT_LE((axes->up + Eigen::Vector3d::UnitZ()).norm(), kAxisTolerance);
}

// The fixture's head moved forward over its neck (nodes above 88 % of the height, by 3 % of it):
// a face looking +x. With its feet turned back (nodes below 5 %, mirrored about x = 0 where the
// shins stand) the feet point -x: the cues disagree and the front is left to the caller.
TEST(BodyShapeAxes, FaceAndFeetCombineAndLeaveTheFrontUnsetWhenTheyDisagree) {
  Mesh body = SyntheticBodyIn(Eigen::Matrix3d::Identity());
  double lo = body.nodes[0].z(), hi = lo;
  for (const auto& p : body.nodes) {
    lo = std::min(lo, p.z());
    hi = std::max(hi, p.z());
  }
  const double h = hi - lo;
  for (auto& p : body.nodes) {
    if (p.z() > lo + 0.88 * h) p.x() += 0.03 * h;
  }
  auto axes = AxesFromBodyShape(body);
  ASSERT_TRUE(axes && axes->front && axes->feet_front && axes->face_front);
  EXPECT_GT(axes->face_front->x(), 0.95);
  EXPECT_GT(axes->front->x(), 0.95);  // both cues: their mean direction
  double shin_x = 0.0;
  int shin_nodes = 0;
  for (const auto& p : body.nodes) {
    if (p.z() > lo + 0.08 * h && p.z() < lo + 0.14 * h) {
      shin_x += p.x();
      ++shin_nodes;
    }
  }
  shin_x /= shin_nodes;
  for (auto& p : body.nodes) {
    if (p.z() < lo + 0.05 * h) p.x() = 2.0 * shin_x - p.x();
  }
  axes = AxesFromBodyShape(body);
  ASSERT_TRUE(axes && axes->feet_front && axes->face_front);
  EXPECT_LT(axes->feet_front->x(), -0.95);
  EXPECT_GT(axes->face_front->x(), 0.95);
  EXPECT_FALSE(axes->front);
}

TEST(BodyShapeAxes, ABoxTellsNothing) {
  Mesh box;
  for (int i = 0; i < 8; ++i)
    box.nodes.emplace_back(i & 1 ? 0.3 : 0.0, i & 2 ? 0.5 : 0.0, i & 4 ? 1.8 : 0.0);
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) box.polygons.push_back(Polygon::Quad(q[0], q[1], q[2], q[3]));
  std::string why;
  EXPECT_FALSE(AxesFromBodyShape(box, &why));
  EXPECT_NE(why.find("two legs"), std::string::npos) << why;
}

}  // namespace
}  // namespace mannequin
