// The mesh axes a skeleton tells, in any of the 24 axis-aligned frames, and which of the flags,
// the skeleton, the format and the defaults decides the frame a body mesh is read in.
#include "workflows/input_frame_choice.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <map>
#include <string>

#include "tests/support/standing_joints.h"

namespace mannequin {
namespace {

using ::mannequin::testing::StandingJoints;

// Landmarks in an input frame given by (up, front) axis names.
JointLandmarks InFrame(const std::string& up, const std::string& front) {
  const InputFrame frame = MakeInputFrame("m", up, front);
  JointLandmarks l;
  const auto standing = StandingJoints();
  for (int j = 0; j < kJointCount; ++j) {
    // p_in_scan = scan_from_input * p_in_input: invert with the transpose (a rotation).
    l.centres[j] = frame.scan_from_input.transpose() * standing.at(std::string(kJoints[j].name));
  }
  return l;
}

TEST(SkeletonAxes, RecoverAllTwentyFourFrames) {
  const char* axes[] = {"x", "y", "z", "-x", "-y", "-z"};
  int frames = 0;
  for (const char* up : axes) {
    for (const char* front : axes) {
      if (up[std::string(up).size() - 1] == front[std::string(front).size() - 1]) continue;
      std::string why;
      const auto found = AxesFromSkeleton(InFrame(up, front), &why);
      ASSERT_TRUE(found) << why;
      EXPECT_EQ(found->up, up);
      EXPECT_EQ(found->front, front) << "up " << up;
      EXPECT_NEAR(found->up_off_degrees, 0.0, 1e-9);
      ++frames;
    }
  }
  EXPECT_EQ(frames, 24);
}

TEST(SkeletonAxes, UpsideDownOrDegenerateSkeletonsTellNothing) {
  JointLandmarks l = InFrame("z", "x");
  std::swap(l.centres[0], l.centres[1]);  // pelvis above the neck
  std::string why;
  EXPECT_FALSE(AxesFromSkeleton(l, &why));
  EXPECT_NE(why.find("pelvis"), std::string::npos);
}

TEST(ChooseMeshFrame, SkeletonDecidesOverTheFormatAndFlagsWinWithAWarning) {
  LandmarkSource source;
  source.landmarks = InFrame("y", "x");  // like male_base_mesh.glb: +Y up, faces +X
  const DeclaredFrame gltf{"m", "y", "z", "glTF 2.0"};
  const ChosenFrame free = ChooseMeshFrame({}, gltf, &source);
  EXPECT_EQ(free.up, "y");
  EXPECT_EQ(free.front, "x");
  EXPECT_TRUE(free.warnings.empty());
  const ChosenFrame flagged = ChooseMeshFrame({"", "y", "z"}, gltf, &source);
  EXPECT_EQ(flagged.front, "z");
  ASSERT_EQ(flagged.warnings.size(), 1u);
  EXPECT_NE(flagged.warnings[0].find("--up y --front z"), std::string::npos);
  EXPECT_NE(flagged.warnings[0].find("up y, front x"), std::string::npos);
  // No skeleton: the format's axes; nothing at all: z up, x front, metres.
  const ChosenFrame bare = ChooseMeshFrame({}, gltf, nullptr);
  EXPECT_EQ(bare.front, "z");
  const ChosenFrame none = ChooseMeshFrame({}, DeclaredFrame{}, nullptr);
  EXPECT_EQ(none.up, "z");
  EXPECT_EQ(none.front, "x");
  EXPECT_EQ(none.units, "m");
}

}  // namespace
}  // namespace mannequin
