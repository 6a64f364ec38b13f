#include "io/legacy/segment_file.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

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

// The node lines are scanned in place with a fast path for plain decimals; every value must be
// the one std::from_chars gives for the same token, bit for bit, including the cases at the
// fast path's limits (15 digits, 22 decimals, signed zeros) and the ones it hands on (16+
// digits, exponents, a leading '+', numbers without a digit on one side of the point).
TEST(SegmentFile, NodeCoordinatesReadAsFromChars) {
  std::vector<std::string> tokens = {"0.0",
                                     "-0.0",
                                     "-0.00000000",
                                     "1.5",
                                     "0.11182696",
                                     "123456789012.345",
                                     "1234567890.12345",
                                     "12345678901.2345678",
                                     "0.0000000000000000000001",
                                     "0.00000000000000000000001",
                                     "1e-3",
                                     "-2.5E2",
                                     "+0.5",
                                     "7",
                                     "-7",
                                     "0.1000000000000000055511151231257827",
                                     "9007199254740993.0",
                                     "00012.50"};
  std::mt19937 rng(27);
  for (int i = 0; i < 2000; ++i) {
    const int decimals = static_cast<int>(rng() % 17);
    char buffer[64];
    const double v = std::uniform_real_distribution<double>(-5000.0, 5000.0)(rng) /
                     std::pow(10.0, static_cast<double>(rng() % 8));
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
    tokens.push_back(buffer);
  }
  std::string text = "NUMBERS\n" + std::to_string(tokens.size()) + " 1 2 3\n";
  text += "1.0 0.0 0.0\n0.0 1.0 0.0\n0.0 0.0 1.0\n0.0 0.0 0.0\n";
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    text += std::to_string(i + 1) + "\t" + tokens[i] + "  0.5 " + tokens[i] + "\n";
  }
  text += "1 5 1 4 1\n1 1 1 2 3 3\n";
  const BodySegment seg = ParseSegmentFile("numbers.seg", text);
  ASSERT_EQ(seg.mesh.nodes.size(), tokens.size());
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    std::string_view t = tokens[i];
    if (t.front() == '+') t.remove_prefix(1);
    double expected = 0.0;
    std::from_chars(t.data(), t.data() + t.size(), expected);
    for (const int c : {0, 2}) {
      const double got = seg.mesh.nodes[i][c];
      EXPECT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << tokens[i] << " read as " << got;
    }
  }
}

}  // namespace
}  // namespace mannequin
