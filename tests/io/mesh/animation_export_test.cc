// The seg, OBJ and PLY sequences of `mannequin animate`, read back with the project's readers.
#include "io/mesh/animation_export.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "io/legacy/segment_file.h"
#include "io/mesh/animation_export_fields.h"
#include "io/mesh/obj.h"
#include "io/mesh/ply.h"
#include "tests/io/mesh/animated_fixture.h"
#include "tests/io/mesh/sliding_triangle.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;
using testing::MakeAnimated;
using testing::SlidingTriangle;
using testing::SlidingTrianglePart;

// Segment files print %16.8f: half a unit of the 8th decimal, plus rounding.
constexpr double kSegTolerance = 1e-8;
// The OBJ sequence prints 6 decimals (micrometres).
constexpr double kObjTolerance = 1e-6;

TEST(AnimationExport, FrameNamesAreTheFramesOwnIndexPaddedToFourDigits) {
  EXPECT_EQ(AnimationFrameName(7, 49), "frame_0007");
  EXPECT_EQ(AnimationFrameName(12, 19999), "frame_00012");
}

// The format names are the registration's, spelled once (animate --format, a manifest's
// animate.format): each chooses its format and is printed back; glb is read as gltf.
TEST(AnimationExport, FormatNamesAreTheRegisteredChoices) {
  const auto& field = AnimationExportOptionFields().Get("format");
  EXPECT_EQ(field.choices, (std::vector<std::string>{"seg", "obj", "ply", "gltf"}));
  AnimationExportOptions options;
  for (const std::string& name : field.choices) {
    ASSERT_TRUE(field.choose(options, name)) << name;
    EXPECT_EQ(AnimationFormatName(options.format), name);
  }
  ASSERT_TRUE(field.choose(options, "glb"));
  EXPECT_EQ(options.format, AnimationFormat::kGltf);
  EXPECT_FALSE(field.choose(options, "fbx"));
  EXPECT_EQ(options.format, AnimationFormat::kGltf);
}

TEST(AnimationExport, SegmentFolderPerStepHoldsThePosedNodes) {
  const auto a = MakeAnimated(4);
  const std::string dir = testing::TempDir("anim_seg");
  AnimationExportOptions options;
  options.format = AnimationFormat::kSeg;
  const AnimationExportSummary summary =
      WriteAnimation(dir, AnimatorFrames(*a->animator), a->parts, options);
  EXPECT_EQ(summary.steps, 4);
  EXPECT_EQ(summary.files.size(), 4u * kSegmentCount);
  EXPECT_GT(summary.bytes, 0u);
  Eigen::Matrix3Xd expected;
  for (int k = 0; k < 4; ++k) {
    a->animator->Pose(k, expected);
    for (int p = 0; p < a->animator->PartCount(); ++p) {
      const std::string path =
          dir + "/" + AnimationFrameName(k, 3) + "/" + a->animator->PartName(p) + ".seg";
      const BodySegment segment = ReadSegmentFile(path);
      EXPECT_EQ(segment.control_points, a->parts[p].control_points);
      EXPECT_EQ(segment.mesh.polygons.size(), a->parts[p].mesh.polygons.size());
      EXPECT_TRUE(segment.world_from_file.linear.isIdentity());
      ASSERT_EQ(segment.mesh.nodes.size(), a->parts[p].mesh.nodes.size());
      for (std::size_t i = 0; i < segment.mesh.nodes.size(); ++i) {
        EXPECT_NEAR(
            (segment.mesh.nodes[i] - expected.col(a->animator->PartNodeBegin(p) + i)).norm(), 0,
            kSegTolerance);
      }
    }
  }
}

TEST(AnimationExport, ObjSequenceHasOneObjectPerPart) {
  const auto a = MakeAnimated(3);
  const std::string dir = testing::TempDir("anim_obj");
  AnimationExportOptions options;
  options.format = AnimationFormat::kObj;
  const AnimationExportSummary summary =
      WriteAnimation(dir, AnimatorFrames(*a->animator), a->parts, options);
  ASSERT_EQ(summary.files.size(), 3u);
  Eigen::Matrix3Xd expected;
  a->animator->Pose(2, expected);
  const std::string path = dir + "/frame_0002.obj";
  EXPECT_EQ(ListObjGroups(path).size(), static_cast<std::size_t>(kSegmentCount));
  const int p = *SegmentIndex("right_lower_arm");
  const Mesh mesh = ReadObjFile(path, "right_lower_arm");
  ASSERT_EQ(mesh.nodes.size(), a->parts[p].mesh.nodes.size());
  EXPECT_EQ(mesh.polygons.size(), a->parts[p].mesh.polygons.size());
  double worst = 0;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i)
    worst =
        std::max(worst, (mesh.nodes[i] - expected.col(a->animator->PartNodeBegin(p) + i)).norm());
  EXPECT_LT(worst, kObjTolerance);
}

TEST(AnimationExport, PlySequenceIsTheMergedPoseExactly) {
  const auto a = MakeAnimated(3);
  const std::string dir = testing::TempDir("anim_ply");
  AnimationExportOptions options;
  options.format = AnimationFormat::kPly;
  WriteAnimation(dir, AnimatorFrames(*a->animator), a->parts, options);
  Eigen::Matrix3Xd expected;
  a->animator->Pose(1, expected);
  const Mesh mesh = ReadPlyFile(dir + "/frame_0001.ply");
  ASSERT_EQ(static_cast<int>(mesh.nodes.size()), a->animator->NodeCount());
  for (int i = 0; i < a->animator->NodeCount(); ++i)
    ASSERT_EQ(mesh.nodes[i], Vector3d(expected.col(i))) << i;  // binary doubles: exact
}

TEST(AnimationExport, PartCountMismatchIsAnError) {
  const auto a = MakeAnimated(2);
  std::vector<BodySegment> fewer(a->parts.begin(), a->parts.end() - 1);
  EXPECT_THROW(WriteAnimation(testing::TempDir("anim_bad"), AnimatorFrames(*a->animator), fewer),
               Error);
  AnimationExportOptions options;
  options.rate_hz = -1;
  EXPECT_THROW(
      WriteAnimation(testing::TempDir("anim_bad"), AnimatorFrames(*a->animator), a->parts, options),
      Error);
}

TEST(AnimationExport, WritesAnyFrameSourcePosingEachStepOnceAsItIsWritten) {
  SlidingTriangle frames;
  const BodySegment part = SlidingTrianglePart();
  const std::string dir = testing::TempDir("anim_source");
  AnimationExportOptions options;
  options.format = AnimationFormat::kObj;
  const AnimationExportSummary summary = WriteAnimation(dir, frames, {part}, options);
  EXPECT_EQ(frames.poses, 3);  // one pose per step: nothing held beyond the step written
  ASSERT_EQ(summary.files.size(), 3u);
  EXPECT_EQ(summary.files[2], dir + "/frame_0014.obj");  // the data frame's own index
  const Mesh last = ReadObjFile(summary.files[2], "torso");
  ASSERT_EQ(last.nodes.size(), 3u);
  EXPECT_NEAR((last.nodes[1] - Vector3d(3, 0, 0)).norm(), 0, kObjTolerance);
}

}  // namespace
}  // namespace mannequin
