// CLI tests of `mannequin centroids`: SPEC 7 JSON keys, and exit 2 with one `file:line` line for
// every file of the malformed mesh corpus (fixtures/malformed/{seg,obj,ply}).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

const std::string kSphere =
    std::string(MANNEQUIN_SOURCE_DIR) + "/../shared/reference/appendix_b_sphere.seg";

// A square tube 0.2 x 0.2 wide from z = 1 to z = 1.3, in the legacy segment format, whose
// file transform moves it by t = (0.5, 0, 0): loop centroids (0.5, 0, 1) and (0.5, 0, 1.3),
// each of length 0.8.
std::string WriteTube(const std::string& dir) {
  const std::string path = dir + "/tube.seg";
  std::ofstream out(path);
  out << "TUBE\n8 1 2 5\n1.0 0.0 0.0\n0.0 1.0 0.0\n0.0 0.0 1.0\n0.5 0.0 0.0\n";
  const double xy[4][2] = {{-0.1, -0.1}, {0.1, -0.1}, {0.1, 0.1}, {-0.1, 0.1}};
  for (int ring = 0; ring < 2; ++ring) {
    for (int k = 0; k < 4; ++k) {
      out << 4 * ring + k + 1 << " " << xy[k][0] << " " << xy[k][1] << " " << 1.0 + 0.3 * ring
          << "\n";
    }
  }
  out << "1 5 4 4 1\n";
  for (int k = 0; k < 4; ++k) {
    out << k + 1 << " 1 " << k + 1 << " " << (k + 1) % 4 + 1 << " " << (k + 1) % 4 + 5 << " "
        << k + 5 << "\n";
  }
  return path;
}

void ExpectSpecKeys(const nlohmann::json& file) {
  for (const char* key : {"path", "nodes", "polygons", "loops"}) {
    EXPECT_TRUE(file.contains(key)) << key;
  }
  for (const auto& loop : file["loops"]) {
    for (const char* key : {"nodes", "length", "centroid"}) EXPECT_TRUE(loop.contains(key)) << key;
    EXPECT_EQ(loop["centroid"].size(), 3u);
  }
}

TEST(CentroidsCli, JsonForTheAppendixSphereAndATube) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kSphere);
  const std::string tube = WriteTube(testing::TempDir("centroids_cli"));
  const auto r = testing::RunCli({"centroids", kSphere, tube, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["files"].size(), 2u);
  for (const auto& file : j["files"]) ExpectSpecKeys(file);

  const auto& sphere = j["files"][0];
  EXPECT_EQ(sphere["path"], kSphere);
  EXPECT_EQ(sphere["nodes"], 42);
  EXPECT_EQ(sphere["polygons"], 40);
  EXPECT_TRUE(sphere["loops"].empty());

  const auto& t = j["files"][1];
  EXPECT_EQ(t["nodes"], 8);
  EXPECT_EQ(t["polygons"], 4);
  ASSERT_EQ(t["loops"].size(), 2u);
  std::vector<double> heights;
  for (const auto& loop : t["loops"]) {
    // Printed with full precision; 1e-12 covers the decimal node coordinates.
    EXPECT_NEAR(loop["length"].get<double>(), 0.8, 1e-12);
    EXPECT_NEAR(loop["centroid"][0].get<double>(), 0.5, 1e-12);
    EXPECT_NEAR(loop["centroid"][1].get<double>(), 0.0, 1e-12);
    heights.push_back(loop["centroid"][2].get<double>());
    EXPECT_EQ(loop["nodes"].size(), 4u);
  }
  std::sort(heights.begin(), heights.end());
  EXPECT_NEAR(heights[0], 1.0, 1e-12);
  EXPECT_NEAR(heights[1], 1.3, 1e-12);
}

TEST(CentroidsCli, TableListsLoops) {
  const std::string tube = WriteTube(testing::TempDir("centroids_table"));
  const auto r = testing::RunCli({"centroids", tube});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("8 nodes, 4 polygons, 2 loops"), std::string::npos) << r.out;
}

TEST(CentroidsCli, MalformedCorpusExitsTwoWithFileAndLine) {
  int files = 0;
  for (const char* format : {"seg", "obj", "ply"}) {
    const fs::path dir = testing::FixturePath(std::string("malformed/") + format);
    ASSERT_TRUE(fs::is_directory(dir)) << dir;
    std::vector<fs::path> paths;
    for (const auto& entry : fs::directory_iterator(dir)) paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end());
    for (const fs::path& path : paths) {
      SCOPED_TRACE(path.string());
      ++files;
      const auto r = testing::RunCli({"centroids", path.string()});
      EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
      EXPECT_TRUE(r.out.empty()) << r.out;
      // One line: "mannequin: FILE:LINE: field: what was expected" (binary PLY: byte offset).
      ASSERT_FALSE(r.err.empty());
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      const std::string prefix = "mannequin: " + path.string();
      ASSERT_EQ(r.err.rfind(prefix, 0), 0u) << r.err;
      const std::string rest = r.err.substr(prefix.size());
      const bool binary = path.filename().string().rfind("binary_", 0) == 0;
      if (binary) {
        EXPECT_TRUE(std::regex_search(rest, std::regex(R"(^: .*\(byte [0-9]+\): .+)"))) << r.err;
      } else {
        EXPECT_TRUE(std::regex_search(rest, std::regex(R"(^:[1-9][0-9]*: .+)"))) << r.err;
      }
    }
  }
  EXPECT_GE(files, 50);
}

// A tube large enough (2.7 MB) for the command's heap reserve and the parser's in-place scan:
// a regular 200-gon of radius 0.1 swept from z = 0 to z = 1 in 120 rings of quads. Each end loop
// has its centroid on the axis and the 200-gon's perimeter as its length.
TEST(CentroidsCli, LargeTubeThroughTheHeapReserve) {
  constexpr int kAround = 200, kRings = 120;
  constexpr double kRadius = 0.1;
  const std::string path = testing::TempDir("centroids_large") + "/tube.seg";
  {
    std::ofstream out(path);
    out << "LARGE TUBE\n" << kAround * (kRings + 1) << " 1 2 3\n";
    out << "1.0 0.0 0.0\n0.0 1.0 0.0\n0.0 0.0 1.0\n0.0 0.0 0.0\n";
    char line[128];
    for (int j = 0; j <= kRings; ++j) {
      for (int i = 0; i < kAround; ++i) {
        const double a = 2 * M_PI * i / kAround;
        std::snprintf(line, sizeof line, "%d%16.8f%16.8f%16.8f\n", j * kAround + i + 1,
                      kRadius * std::cos(a), kRadius * std::sin(a),
                      static_cast<double>(j) / kRings);
        out << line;
      }
    }
    out << "1 5 " << kAround * kRings << " 4 1\n";
    const auto id = [&](int i, int j) { return j * kAround + i % kAround + 1; };
    for (int j = 0; j < kRings; ++j) {
      for (int i = 0; i < kAround; ++i) {
        std::snprintf(line, sizeof line, "%d%10d%10d%10d%10d%10d\n", j * kAround + i + 1, 1,
                      id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
        out << line;
      }
    }
  }
  ASSERT_GT(fs::file_size(path), 2u << 20);
  const auto r = testing::RunCli({"centroids", path, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& file = j["files"][0];
  EXPECT_EQ(file["nodes"], kAround * (kRings + 1));
  EXPECT_EQ(file["polygons"], kAround * kRings);
  ASSERT_EQ(file["loops"].size(), 2u);
  // The file's 8 decimals put each node within 5e-9 of the circle.
  constexpr double kTolerance = 1e-8;
  const double perimeter = 2 * kAround * kRadius * std::sin(M_PI / kAround);
  std::vector<double> heights;
  for (const auto& loop : file["loops"]) {
    EXPECT_EQ(loop["nodes"].size(), static_cast<std::size_t>(kAround));
    EXPECT_NEAR(loop["length"].get<double>(), perimeter, kAround * kTolerance);
    EXPECT_NEAR(loop["centroid"][0].get<double>(), 0.0, kTolerance);
    EXPECT_NEAR(loop["centroid"][1].get<double>(), 0.0, kTolerance);
    heights.push_back(loop["centroid"][2].get<double>());
  }
  std::sort(heights.begin(), heights.end());
  EXPECT_NEAR(heights[0], 0.0, kTolerance);
  EXPECT_NEAR(heights[1], 1.0, kTolerance);
}

}  // namespace
}  // namespace mannequin
