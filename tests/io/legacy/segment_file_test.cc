#include "io/legacy/segment_file.h"

#include <gtest/gtest.h>

#include "body/edge_loops.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

const std::string kSphere =
    std::string(MANNEQUIN_SOURCE_DIR) + "/../shared/reference/appendix_b_sphere.seg";

TEST(SegmentFile, ReadsAppendixSphere) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kSphere);
  const BodySegment seg = ReadSegmentFile(kSphere);
  EXPECT_EQ(seg.title, "SPHERICAL MESH");
  EXPECT_EQ(seg.mesh.nodes.size(), 42u);
  EXPECT_EQ(seg.mesh.polygons.size(), 40u);
  EXPECT_EQ(seg.control_points, (std::array<int, 3>{7, 23, 9}));
  EXPECT_DOUBLE_EQ(seg.world_from_file.translation.y(), 0.1585);
  EXPECT_DOUBLE_EQ(seg.world_from_file.translation.z(), 1.2858);
  // Every node lies on the sphere of radius 0.062 around the file origin.
  for (const auto& p : seg.mesh.nodes) EXPECT_NEAR(p.norm(), 0.062, 1e-7);
}

TEST(SegmentFile, AppendixSphereRoundTripsToIdenticalNumbers) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kSphere);
  const std::string original = ReadTextFile(kSphere);
  const BodySegment seg = ParseSegmentFile("sphere", original);
  const std::string written = FormatSegmentFile(seg);
  // Token by token, every number reads back to the same value.
  const auto a = SplitWhitespace(original);
  const auto b = SplitWhitespace(written);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 2; i < a.size(); ++i) {  // after the two title words
    EXPECT_EQ(std::stod(std::string(a[i])), std::stod(std::string(b[i]))) << "token " << i;
  }
  // Node lines keep the legacy layout exactly.
  EXPECT_NE(written.find("1      0.03100000      0.00000000      0.05369358\n"), std::string::npos);
  EXPECT_NE(written.find("1         1         1         2         5         4\n"),
            std::string::npos);
}

TEST(SegmentFile, AppendixSphereIsClosed) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kSphere);
  const BodySegment seg = ReadSegmentFile(kSphere);
  const EdgeLoopResult loops = FindEdgeLoops(seg.mesh);
  EXPECT_TRUE(loops.loops.empty());
  EXPECT_TRUE(loops.diagnostics.Clean());
}

}  // namespace
}  // namespace mannequin
