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

}  // namespace
}  // namespace mannequin
