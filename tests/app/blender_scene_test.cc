// scripts/blender/mannequin_scene.py in Debian's Blender (headless), when `blender` is on PATH:
// the fixture mannequin's DH walk (5 frames) as a .glb, imported at the motion's rate with its
// frame range and every part a collider, a generated tube baked around the torso into a PC2
// cache, the feet on Blender's ground; then `clearance --axes blender` reads that cache back and
// finds it outside the body. A small sheet falls at real gravity at the motion's rate. The
// issue's full sheet and tube measurements are scripts/blender/cloth_bar.sh (minutes, by hand).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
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

bool BlenderMissing() { return Shell("command -v blender").empty(); }
constexpr const char* kNoBlender =
    "blender not on PATH (Debian: apt-get install blender python3-numpy; scripts/setup.sh "
    "installs it with MANNEQUIN_SETUP_BLENDER=1)";

std::string SceneScript() {
  // A path, not std::string(...) + "...": GCC 12's false -Warray-bounds on the inlined append.
  return (std::filesystem::path(MANNEQUIN_SOURCE_DIR) / "scripts/blender/mannequin_scene.py")
      .string();
}

// The fixture mannequin's DH walk, frames 0..4 (100 Hz), as dir/walk.dat and dir/walk.glb.
void AnimateFixtureWalk(const std::string& dir) {
  const std::string model = testing::FixturePath("dh/full_body.yaml");
  ASSERT_EQ(RunCli({"fk", "--model", model, "--angles", testing::FixturePath("dh/walking.angles"),
                    "--frames", "0:5", "--out", dir + "/walk.dat"})
                .exit_code,
            0);
  const auto animate = RunCli({"animate", "--mannequin", testing::FixturePath("mannequin"),
                               "--data", dir + "/walk.dat", "--out", dir + "/walk.glb"});
  ASSERT_EQ(animate.exit_code, 0) << animate.err;
}

// Runs the scene script on dir/walk.glb with `options`; its JSON line.
nlohmann::json RunScene(const std::string& dir, const std::string& options) {
  const std::string out = Shell("timeout 300 blender -b --factory-startup --python " +
                                SceneScript() + " -- " + dir + "/walk.glb " + options + " 2>&1");
  const auto line = out.rfind("\n{\"glb\"");
  if (line == std::string::npos) {
    ADD_FAILURE() << out.substr(out.size() > 2000 ? out.size() - 2000 : 0);
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(out.substr(line + 1, out.find('\n', line + 1) - line - 1));
}

TEST(BlenderScene, ImportsAtTheMotionsRateAndBakesAGarmentCache) {
  if (BlenderMissing()) GTEST_SKIP() << kNoBlender;
  const std::string dir = testing::TempDir("blender_scene");
  const std::string mannequin = testing::FixturePath("mannequin");
  ASSERT_NO_FATAL_FAILURE(AnimateFixtureWalk(dir));
  // The command animate prints is the one run here.
  const auto printed = RunCli({"animate", "--blender-script"});
  ASSERT_EQ(printed.exit_code, 0) << printed.err;
  EXPECT_NE(printed.out.find(SceneScript()), std::string::npos) << printed.out;
  const auto json =
      RunScene(dir, "--out " + dir + "/scene.blend --generate tube --quality 2 --lowest-sole");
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
  // The generated tube follows the torso's cross-section clear of the arms (it once started
  // inside both upper arms) and the cloth holds it outside the body.
  for (const auto& frame : c["frames"]) EXPECT_EQ(frame["inside"].get<int>(), 0) << frame["frame"];
}

// Blender's cloth counts time in frames (gravity scaled for 31.6 frames a second): at the
// motion's 100 Hz the script's speed multiplier sqrt(1000) / 100 makes a sheet that touches
// nothing fall 0.5 g t^2, where Blender's 1.0 would drop it ten times as far (through the head
// of the MakeHuman sheet test, docs/cloth.md).
TEST(BlenderScene, ClothFallsAtRealGravityAtTheMotionsRate) {
  if (BlenderMissing()) GTEST_SKIP() << kNoBlender;
  const std::string dir = testing::TempDir("blender_scene_fall");
  ASSERT_NO_FATAL_FAILURE(AnimateFixtureWalk(dir));
  const auto json =
      RunScene(dir, "--out " + dir + "/scene.blend --generate sheet --sheet-vertices 5");
  ASSERT_TRUE(json["garment"].is_object());
  EXPECT_NEAR(json["cloth_time_scale"].get<double>(), std::sqrt(1000.0) / 100.0, 1e-9);
  const Pc2Cache cache = ReadPc2File(json["garment"]["pc2"]);
  ASSERT_EQ(cache.header.samples, 5);
  const int last = cache.header.samples - 1;
  const double t = last / 100.0;
  constexpr double kGravity = 9.81;
  constexpr double kFallTolerance = 0.2;  // of the fall: the solver's substeps, air damping
  const double expected = 0.5 * kGravity * t * t;  // 7.8 mm, the sheet starts 30 mm up
  for (int i = 0; i < cache.header.points; ++i) {
    const double fall = cache.frames[0](2, i) - cache.frames[last](2, i);
    EXPECT_NEAR(fall, expected, kFallTolerance * expected) << "vertex " << i;
  }
}

}  // namespace
}  // namespace mannequin
