// Automatic landmarks (body/auto_landmarks.h) on the synthetic fixture mannequin (a T-pose body
// with known joint centres) and on shapes that are no body.
#include "body/auto_landmarks.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "body/patches.h"
#include "body/synth_mannequin.h"
#include "core/error.h"

namespace mannequin {
namespace {

TEST(AutoLandmarks, SyntheticTPoseMannequinIsFoundSymmetricallyAndSegments) {
  const Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  const AutoLandmarks found = EstimateLandmarks(body);
  EXPECT_EQ(found.posture, "T-pose");
  for (int j = 2; j < kJointCount; j += 2) {
    // Left and right by the same code on a mirror-symmetric mesh: mirrored results.
    Eigen::Vector3d right = *found.landmarks.centres[j], left = *found.landmarks.centres[j + 1];
    left.y() = -left.y();
    EXPECT_LE((right - left).norm(), 1e-6) << kJoints[j].name;
  }
  // The estimate is good enough to segment the body into 15 segments with closed edges.
  const Segmentation result = SegmentBody(body, found.landmarks);
  for (const JointCut& cut : result.joints) {
    EXPECT_TRUE(cut.closed) << cut.name;
    EXPECT_LE(cut.length, 0.5 * found.stature * 2.0) << cut.name;
  }
}

TEST(AutoLandmarks, ShapesThatAreNoBodyAreRefused) {
  // A person-sized ellipsoid: no legs.
  const Mesh blob = EllipsoidMesh(Eigen::Vector3d(0.2, 0.3, 0.9), 32);
  EXPECT_THROW(EstimateLandmarks(blob), Error);
  // A tiny one (millimetres read as metres the other way round): implausible height.
  const Mesh tiny = EllipsoidMesh(Eigen::Vector3d(0.01, 0.01, 0.02), 32);
  try {
    EstimateLandmarks(tiny);
    FAIL() << "a 4 cm mesh was taken for a body";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("tall"), std::string::npos) << e.what();
  }
  AutoLandmarkOptions bad;
  bad.step_fraction = 0.5;
  EXPECT_THROW(bad.Check(), Error);
}

// The welded synthetic body without the polygons whose nodes all satisfy `drop`.
template <typename Drop>
Mesh SyntheticWithout(Drop drop) {
  const Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  Mesh out = body;
  out.polygons.clear();
  for (const Polygon& p : body.polygons) {
    bool dropped = true;
    for (int k = 0; k < p.size; ++k) dropped = dropped && drop(body.nodes[p.nodes[k]]);
    if (!dropped) out.polygons.push_back(p);
  }
  return out;
}

TEST(AutoLandmarks, OpenShellIsRefusedNamingItsHoleButOpenSolesAreNot) {
  // The top of the head open (a 56 cm hole, over 0.1 of the stature): an open shell.
  const Mesh open = SyntheticWithout([](const Eigen::Vector3d& p) { return p.z() > 1.62; });
  try {
    EstimateLandmarks(open);
    FAIL() << "an open shell was taken for a body";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("open shell: a hole 56.5 cm around"), std::string::npos)
        << e.what();
  }
  // The soles open (below 5 % of the stature): estimated as the closed body is.
  const Mesh soles = SyntheticWithout([](const Eigen::Vector3d& p) { return p.z() < 0.005; });
  const AutoLandmarks closed =
      EstimateLandmarks(WeldSegments(GenerateSyntheticMannequin().segments));
  const AutoLandmarks found = EstimateLandmarks(soles);
  constexpr double kSameEstimate = 1e-3;  // m
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LE((*found.landmarks.centres[j] - *closed.landmarks.centres[j]).norm(), kSameEstimate)
        << kJoints[j].name;
  }
}

}  // namespace
}  // namespace mannequin
