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
// `tokens` as the x and z of one node each; `plus_node`: a last node whose y has a leading '+',
// which the one-pass read declines, so the whole file is read line by line instead.
std::string NumbersFile(const std::vector<std::string>& tokens, bool plus_node) {
  const std::size_t nodes = tokens.size() + (plus_node ? 1 : 0);
  std::string text = "NUMBERS\n" + std::to_string(nodes) + " 1 2 3\n";
  text += "1.0 0.0 0.0\n0.0 1.0 0.0\n0.0 0.0 1.0\n0.0 0.0 0.0\n";
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    text += std::to_string(i + 1) + "\t" + tokens[i] + "  0.5 " + tokens[i] + "\n";
  }
  if (plus_node) text += std::to_string(nodes) + " 0.0 +0.5 0.0\n";
  return text + "1 5 1 4 1\n1 1 1 2 3 3\n";
}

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
  // Without '+' tokens the file is read in one pass; with one, line by line: both as from_chars.
  std::vector<std::string> unsigned_tokens;
  for (const auto& t : tokens) {
    if (t.front() != '+') unsigned_tokens.push_back(t);
  }
  for (const bool plus_node : {false, true}) {
    const auto& read = plus_node ? tokens : unsigned_tokens;
    const BodySegment seg = ParseSegmentFile("numbers.seg", NumbersFile(read, plus_node));
    ASSERT_EQ(seg.mesh.nodes.size(), read.size() + (plus_node ? 1 : 0));
    for (std::size_t i = 0; i < read.size(); ++i) {
      std::string_view t = read[i];
      if (t.front() == '+') t.remove_prefix(1);
      double expected = 0.0;
      std::from_chars(t.data(), t.data() + t.size(), expected);
      for (const int c : {0, 2}) {
        const double got = seg.mesh.nodes[i][c];
        EXPECT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << read[i] << " read as " << got;
      }
    }
  }
}

// The appendix sphere laid out differently: CR LF line ends, blank and whitespace-only lines
// between records, tabs, no final newline. Every layout reads to the same segment.
TEST(SegmentFile, LayoutsReadAsThePlainFile) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kSphere);
  const std::string plain = ReadTextFile(kSphere);
  const BodySegment expected = ParseSegmentFile("plain", plain);
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string out;
    for (const char c : plain) out += c == from[0] ? to : std::string(1, c);
    return out;
  };
  const std::vector<std::string> layouts = {
      replaced("\n", "\r\n"), replaced("\n", "\n \t\n\r\n"), replaced(" ", "\t"),
      plain.substr(0, plain.find_last_not_of("\n") + 1), plain + "\n\n  \n"};
  for (std::size_t k = 0; k < layouts.size(); ++k) {
    const BodySegment seg = ParseSegmentFile("layout", layouts[k]);
    EXPECT_EQ(seg.mesh.nodes, expected.mesh.nodes) << "layout " << k;
    EXPECT_EQ(seg.mesh.node_numbers, expected.mesh.node_numbers) << "layout " << k;
    ASSERT_EQ(seg.mesh.polygons.size(), expected.mesh.polygons.size()) << "layout " << k;
    for (std::size_t e = 0; e < seg.mesh.polygons.size(); ++e) {
      const Polygon& a = seg.mesh.polygons[e];
      const Polygon& b = expected.mesh.polygons[e];
      EXPECT_TRUE(a.nodes == b.nodes && a.size == b.size && a.number == b.number &&
                  a.material == b.material)
          << "layout " << k << " element " << e;
    }
    EXPECT_EQ(seg.misc, expected.misc) << "layout " << k;
  }
}

// Malformed records found in the one pass are named as the line-by-line read names them: the
// lines counted across blank lines, the first problem in file order.
TEST(SegmentFile, MalformedRecordsNameTheirLines) {
  const std::string header = "T\n3 1 2 3\n1 0 0\n0 1 0\n0 0 1\n0 0 0\n";
  const std::string nodes = "1 0.0 0.0 0.0\n\n  \n2 1.0 0.0 0.0\n3 0.0 1.0 0.0\n";
  const auto message = [](const std::string& text) {
    try {
      ParseSegmentFile("m.seg", text);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(header + "1 0.0 0.0 0.0\n\n  \n1 1.0 0.0 0.0\n3 0.0 1.0 0.0\n"),
            "m.seg:10: node 1: duplicate node number (first defined on line 7)");
  EXPECT_EQ(message(header + nodes + "1 5 1 4 1\n\n1 1 1 2 3 2\n"),
            "m.seg:14: element 1: repeats node 2 (only n3 == n4 is allowed, marking a triangle)");
  EXPECT_EQ(message(header + nodes + "1 5 1 4 1\n1 1 1 2 4 4\n"),
            "m.seg:13: element 1 node 3: refers to node 4, which the file does not define");
  EXPECT_EQ(message(header + nodes + "1 5 1 4 1\n1 1 1 2 3 3\n\n7\n"),
            "m.seg:15: end of file: unexpected content after the 1 elements the misc line "
            "announced");
  EXPECT_EQ(message(header + nodes + "1 5 2 4 1\n1 1 1 2 3 3\n"),
            "m.seg:14: element line 2 of 2 (number material n1 n2 n3 n4): unexpected end of "
            "file, expected element line 2 of 2 (number material n1 n2 n3 n4)");
}

}  // namespace
}  // namespace mannequin
