// The nodal forces file (io/contact/nodal_forces_file.h): what it accepts, and every
// malformed file of fixtures/malformed/forces rejected with file, line and field.
#include "io/contact/nodal_forces_file.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>

#include "body/body_model.h"
#include "core/error.h"
#include "io/legacy/mannequin_directory.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

std::vector<BodySegment> Segments() {
  const MannequinSegments segments = ReadMannequinDirectory(testing::FixturePath("mannequin"));
  return {segments.begin(), segments.end()};
}

TEST(NodalForcesFile, ReadsFramesSegmentsNodeNumbersAndForces) {
  const auto segments = Segments();
  const auto forces = ParseNodalForces(
      "f.forces", "# comment\n\n0 right_hand 1 0 0 -10\n   2 torso 5 0.5 -0.25 1e-3 \n", segments,
      3);
  ASSERT_EQ(forces.size(), 2u);
  EXPECT_EQ(forces[0].frame, 0);
  EXPECT_EQ(forces[0].segment, *SegmentIndex("right_hand"));
  EXPECT_EQ(forces[0].node, segments[forces[0].segment].mesh.nodes.size() > 0 ? 0 : -1);
  EXPECT_EQ(forces[0].force, Eigen::Vector3d(0, 0, -10));
  EXPECT_EQ(forces[1].frame, 2);
  EXPECT_EQ(forces[1].segment, *SegmentIndex("torso"));
  EXPECT_EQ(segments[forces[1].segment].mesh.NumberOf(forces[1].node), 5);
  EXPECT_EQ(forces[1].force, Eigen::Vector3d(0.5, -0.25, 1e-3));
}

TEST(NodalForcesFile, RoundTripsThroughItsText) {
  const auto segments = Segments();
  const std::vector<NodalForce> forces = {{1, 3, 7, Eigen::Vector3d(0.1, -2.5, 1e-7)},
                                          {0, 14, 0, Eigen::Vector3d(3, 0, -0.3)}};
  const auto back = ParseNodalForces("f", FormatNodalForces(forces, segments), segments, 2);
  ASSERT_EQ(back.size(), forces.size());
  for (std::size_t i = 0; i < forces.size(); ++i) {
    EXPECT_EQ(back[i].frame, forces[i].frame);
    EXPECT_EQ(back[i].segment, forces[i].segment);
    EXPECT_EQ(back[i].node, forces[i].node);
    EXPECT_EQ(back[i].force, forces[i].force);  // shortest round-trip digits
  }
}

TEST(NodalForcesFile, EmptyFileCarriesNoForces) {
  EXPECT_TRUE(ParseNodalForces("f", "# nothing\n", Segments(), 1).empty());
}

TEST(NodalForcesFile, MalformedCorpusIsRejectedWithFileLineAndField) {
  const auto segments = Segments();
  const fs::path dir = testing::FixturePath("malformed/forces");
  std::vector<fs::path> paths;
  for (const auto& entry : fs::directory_iterator(dir)) paths.push_back(entry.path());
  std::sort(paths.begin(), paths.end());
  EXPECT_GE(paths.size(), 10u);
  for (const fs::path& path : paths) {
    SCOPED_TRACE(path.string());
    try {
      ReadNodalForcesFile(path.string(), segments, 3);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, path.string());
      EXPECT_GT(e.where().line, 0) << e.what();
      EXPECT_FALSE(e.where().field.empty()) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

TEST(NodalForcesFile, ErrorsNameTheLineAndWhatWasExpected) {
  const auto segments = Segments();
  auto message = [&](const std::string& text) {
    try {
      ParseNodalForces("f.forces", text, segments, 3);
    } catch (const Error& e) {
      return std::to_string(e.where().line) + " " + e.where().field + ": " + e.what();
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("0 right_hand 1 0 0 0\n0 nose 1 0 0 0\n").find("2 segment"), std::string::npos);
  EXPECT_NE(message("3 right_hand 1 0 0 0\n").find("frames 0..2"), std::string::npos);
  EXPECT_NE(message("0 right_hand 1 0 0 0\n0 right_hand 1 1 1 1\n").find("already on line 1"),
            std::string::npos);
  EXPECT_NE(message("0 right_hand 1 nan 0 0\n").find("1 fx"), std::string::npos);
}

// The binary form (docs/contact.md 3.1): float64 round-trips exactly, float32 to its rounding,
// and ReadNodalForcesFile tells it from text by its magic.
TEST(NodalForcesBinary, RoundTripsInBothScalarSizesAndIsReadByTheFileReader) {
  const auto segments = Segments();
  const std::vector<NodalForce> forces = {{0, 14, 0, Eigen::Vector3d(3, 0, -0.3)},
                                          {1, 3, 7, Eigen::Vector3d(0.1, -2.5, 1e-7)},
                                          {1, 0, 2, Eigen::Vector3d(-1, 2, 4)}};
  for (int scalar : {4, 8}) {
    SCOPED_TRACE(scalar);
    const std::string bytes = FormatNodalForcesBinary(forces, segments, scalar);
    EXPECT_EQ(bytes.size(), 40u + forces.size() * (8 + 3 * scalar));
    const std::string path = testing::TempDir("forces_binary") + "/f.forces";
    std::ofstream(path, std::ios::binary) << bytes;
    const auto back = ReadNodalForcesFile(path, segments, 2);
    ASSERT_EQ(back.size(), forces.size());
    for (std::size_t i = 0; i < forces.size(); ++i) {
      EXPECT_EQ(back[i].frame, forces[i].frame);
      EXPECT_EQ(back[i].segment, forces[i].segment);
      EXPECT_EQ(back[i].node, forces[i].node);
      if (scalar == 8)
        EXPECT_EQ(back[i].force, forces[i].force);
      else
        EXPECT_EQ(back[i].force, forces[i].force.cast<float>().cast<double>());
    }
  }
}

TEST(NodalForcesBinary, MalformedInputIsRejectedNamingTheField) {
  const auto segments = Segments();
  const std::vector<NodalForce> forces = {{0, 1, 0, Eigen::Vector3d(1, 2, 3)},
                                          {2, 1, 0, Eigen::Vector3d(1, 2, 3)}};
  const std::string good = FormatNodalForcesBinary(forces, segments, 8);
  ASSERT_EQ(ParseNodalForcesBinary("f", good, segments, 3).size(), 2u);
  auto field = [&](std::string bytes, int frames = 3) {
    try {
      ParseNodalForcesBinary("f", bytes, segments, frames);
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, "f");
      return e.where().field;
    }
    return std::string("accepted");
  };
  auto with = [&](std::size_t at, const void* value, std::size_t size) {
    std::string bytes = good;
    bytes.replace(at, size, static_cast<const char*>(value), size);
    return bytes;
  };
  const std::uint32_t zero = 0, one = 1, two = 2, three = 3, seven = 7, huge = 1u << 30;
  const double nan = std::nan("");
  EXPECT_EQ(field(good.substr(0, 39)), "header");
  EXPECT_EQ(field("mannequin-forcex" + good.substr(16)), "header");
  EXPECT_EQ(field(with(16, &two, 4)), "version");
  EXPECT_EQ(field(with(20, &seven, 4)), "scalar");
  EXPECT_EQ(field(with(24, "kN", 2)), "units");
  EXPECT_EQ(field(good.substr(0, good.size() - 1)), "count");
  EXPECT_EQ(field(good + std::string(32, '\0')), "count");
  EXPECT_EQ(field(good, 2), "record 1 frame");                 // frame 2 outside frames 0..1
  EXPECT_EQ(field(with(40, &three, 4)), "record 0 frame");     // outside 0..2
  EXPECT_EQ(field(with(40 + 32, &zero, 4)), "record 1 node");  // the same node twice at frame 0
  EXPECT_EQ(field(with(40 + 32, &one, 4)), "accepted");        // frames 0, 1
  EXPECT_EQ(field(with(40, &three, 4), 4), "record 1 frame");  // 3 then 2: going back
  EXPECT_EQ(field(with(44, &huge, 4)), "record 0 node");
  EXPECT_EQ(field(with(48, &nan, 8)), "record 0 fx");
}

}  // namespace
}  // namespace mannequin
