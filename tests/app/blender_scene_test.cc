// scripts/blender/mannequin_scene.py in Debian's Blender (headless), when `blender` is on PATH:
// the fixture mannequin's DH walk (5 frames) as a .glb, imported at the motion's rate with its
// frame range and every part a collider, a generated tube baked around the torso into a PC2
// cache, the feet on Blender's ground; then `clearance --axes blender` reads that cache back.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "io/mesh/point_cache.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

std::string Shell(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer;
  for (std::size_t n; (n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0;)
    out.append(buffer.data(), n);
  pclose(pipe);
  return out;
}

TEST(BlenderScene, ImportsAtTheMotionsRateAndBakesAGarmentCache) {
  if (Shell("command -v blender").empty())
    GTEST_SKIP() << "blender not on PATH (Debian: apt-get install blender python3-numpy; "
                    "scripts/setup.sh installs it with MANNEQUIN_SETUP_BLENDER=1)";
  const std::string dir = testing::TempDir("blender_scene");
  const std::string model = testing::FixturePath("dh/full_body.yaml");
  const std::string mannequin = testing::FixturePath("mannequin");
  ASSERT_EQ(RunCli({"fk", "--model", model, "--angles", testing::FixturePath("dh/walking.angles"),
                    "--frames", "0:5", "--out", dir + "/walk.dat"})
                .exit_code,
            0);
  const auto animate = RunCli({"animate", "--mannequin", mannequin, "--data", dir + "/walk.dat",
                               "--out", dir + "/walk.glb"});
  ASSERT_EQ(animate.exit_code, 0) << animate.err;
  // The command animate prints is the one run here.
  const auto printed = RunCli({"animate", "--blender-script"});
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  const std::string script =
      std::string(MANNEQUIN_SOURCE_DIR) + "/scripts/blender/mannequin_scene.py";
  EXPECT_NE(printed.out.find(script), std::string::npos) << printed.out;
  const std::string out = Shell("timeout 300 blender -b --factory-startup --python " + script +
                                " -- " + dir + "/walk.glb --out " + dir + "/scene.blend" +
                                " --generate tube --quality 2 --lowest-sole 2>&1");
  const auto line = out.rfind("\n{\"glb\"");
  ASSERT_NE(line, std::string::npos) << out.substr(out.size() > 2000 ? out.size() - 2000 : 0);
  const auto json =
      nlohmann::json::parse(out.substr(line + 1, out.find('\n', line + 1) - line - 1));
  EXPECT_EQ(json["rate_hz"].get<double>(), 100.0);
  EXPECT_EQ(json["fps"].get<int>(), 100);
  EXPECT_EQ(json["frame_start"].get<int>(), 0);
  EXPECT_EQ(json["frames"].get<int>(), 5);  // the data's frames
  EXPECT_EQ(json["colliders"].get<int>(), 15);
  EXPECT_NEAR(json["lowest_sole_z"].get<double>(), 0.0, 0.005);  // the 5 mm
  ASSERT_TRUE(json["garment"].is_object());
  const std::string pc2 = json["garment"]["pc2"], mesh = json["garment"]["mesh"];
  const Pc2Cache cache = ReadPc2File(pc2);
  EXPECT_EQ(cache.header.samples, 5);
  EXPECT_EQ(cache.header.points, json["garment"]["vertices"].get<int>());
  EXPECT_TRUE(fs::exists(dir + "/scene.blend"));
  const auto clearance =
      RunCli({"clearance", "--mannequin", mannequin, "--data", dir + "/walk.dat", "--garment", pc2,
              "--garment-mesh", mesh, "--axes", "blender", "--out", dir + "/clearance.json"});
  ASSERT_EQ(clearance.exit_code, 0) << clearance.err;
  const auto c = nlohmann::json::parse(ReadTextFile(dir + "/clearance.json"));
  ASSERT_EQ(c["frames"].size(), 5u);
  EXPECT_EQ(c["garment_vertices"].get<int>(), cache.header.points);
}

}  // namespace
}  // namespace mannequin
