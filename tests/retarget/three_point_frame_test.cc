#include "retarget/three_point_frame.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/error.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

// Hand-computed values are exact decimals or simple surds; 1e-12 allows only rounding.
constexpr double kExact = 1e-12;

TEST(ThreePointFrame, GoldenSpec62) {
  // P1 = 0, P2 = (3, 4, 0): |P2-P1| = 5, e1 = (0.6, 0.8, 0).
  // P3 = (0, 5, 2): lambda = (P3-P1).(P2-P1) / 25 = 20 / 25 = 0.8, O = (2.4, 3.2, 0).
  // P3 - O = (-2.4, 1.8, 2), |P3 - O| = sqrt(13); e3 = e1 x e2 = (1.6, -1.2, 3) / sqrt(13).
  const ThreePointFrame frame =
      MakeThreePointFrame(Vector3d(0, 0, 0), Vector3d(3, 4, 0), Vector3d(0, 5, 2));
  const double s = std::sqrt(13.0);
  EXPECT_NEAR((frame.origin - Vector3d(2.4, 3.2, 0)).norm(), 0, kExact);
  Eigen::Matrix3d expected;
  expected << 0.6, 0.8, 0, -2.4 / s, 1.8 / s, 2 / s, 1.6 / s, -1.2 / s, 3 / s;
  EXPECT_NEAR((frame.frame_from_world - expected).norm(), 0, kExact) << frame.frame_from_world;
}

TEST(ThreePointFrame, AxisAlignedGolden) {
  // P1 = (1,1,1), P2 = (1,1,3): e1 = z; P3 = (1.5,1,2): lambda = 0.5, O = (1,1,2), e2 = x,
  // e3 = z x x = y.
  const ThreePointFrame frame =
      MakeThreePointFrame(Vector3d(1, 1, 1), Vector3d(1, 1, 3), Vector3d(1.5, 1, 2));
  EXPECT_NEAR((frame.origin - Vector3d(1, 1, 2)).norm(), 0, kExact);
  Eigen::Matrix3d expected;
  expected << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  EXPECT_NEAR((frame.frame_from_world - expected).norm(), 0, kExact);
  // A node at (2, 1, 2) is 0.5 along e2 from O.
  EXPECT_NEAR((frame.ToFrame(Vector3d(2, 1, 2)) - Vector3d(0, 1, 0)).norm(), 0, kExact);
}

TEST(ThreePointFrame, IsOrthonormalAndRightHanded) {
  const ThreePointFrame frame = MakeThreePointFrame(
      Vector3d(0.1, -0.3, 1.2), Vector3d(0.15, -0.28, 0.9), Vector3d(0.2, -0.25, 1.05));
  const Eigen::Matrix3d& e = frame.frame_from_world;
  EXPECT_NEAR((e * e.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, kExact);
  EXPECT_NEAR(e.determinant(), 1.0, kExact);
  const Vector3d p(0.4, 0.5, -0.6);
  EXPECT_NEAR((frame.ToWorld(frame.ToFrame(p)) - p).norm(), 0, kExact);
}

void ExpectDefect(const Vector3d& p1, const Vector3d& p2, const Vector3d& p3, FrameDefect defect) {
  EXPECT_EQ(CheckThreePointFrame(p1, p2, p3), defect);
}

TEST(ThreePointFrame, DetectsCoincidentEnds) {
  ExpectDefect(Vector3d(1, 2, 3), Vector3d(1, 2, 3), Vector3d(0, 0, 0),
               FrameDefect::kCoincidentEnds);
  ExpectDefect(Vector3d(1, 2, 3), Vector3d(1, 2, 3 + 1e-12), Vector3d(0, 0, 0),
               FrameDefect::kCoincidentEnds);
  ExpectDefect(Vector3d::Zero(), Vector3d::Zero(), Vector3d::Zero(), FrameDefect::kCoincidentEnds);
}

TEST(ThreePointFrame, DetectsCollinearOffset) {
  ExpectDefect(Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(0, 0, 0.5),
               FrameDefect::kCollinearOffset);
  ExpectDefect(Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(0, 0, 7),
               FrameDefect::kCollinearOffset);  // beyond the ends still collinear
  ExpectDefect(Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(1e-12, 0, 0.5),
               FrameDefect::kCollinearOffset);
  ExpectDefect(Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(0, 0, 0),
               FrameDefect::kCollinearOffset);  // offset on P1
  ExpectDefect(Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(0, 0, 1),
               FrameDefect::kCollinearOffset);  // offset on P2
}

TEST(ThreePointFrame, ToleranceIsRelativeToTheFrameSize) {
  // A 1 mm frame is fine; so is one 100 m from the origin.
  ExpectDefect(Vector3d(0, 0, 0), Vector3d(0, 0, 1e-3), Vector3d(1e-3, 0, 0), FrameDefect::kNone);
  ExpectDefect(Vector3d(100, 0, 0), Vector3d(100, 0, 0.3), Vector3d(100.1, 0, 0.1),
               FrameDefect::kNone);
}

TEST(ThreePointFrame, NonFinitePointsAreDegenerate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ExpectDefect(Vector3d(nan, 0, 0), Vector3d(0, 0, 1), Vector3d(1, 0, 0),
               FrameDefect::kCoincidentEnds);
  ExpectDefect(Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(INFINITY, 0, 0),
               FrameDefect::kCoincidentEnds);
}

TEST(ThreePointFrame, ErrorNamesGroupAndStep) {
  try {
    MakeThreePointFrame(Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(0, 0, 2),
                        FrameContext{"right_lower_arm", 12});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("right_lower_arm"), std::string::npos) << what;
    EXPECT_NE(what.find("time step 12"), std::string::npos) << what;
    EXPECT_NE(what.find("data line 13"), std::string::npos) << what;
    EXPECT_NE(what.find("line through the two end points"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace mannequin
