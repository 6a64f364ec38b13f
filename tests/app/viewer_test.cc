// The animated .glb as a web viewer shows it: three.js (Debian libjs-three) in headless
// Chromium loads the CMU walk aligned to the fixture mannequin and reports the figure's
// extent along Y (its height: it stands upright), its lowest point (on the
// ground, y = 0, by default) and the clip's duration (994 frames at 120 Hz). A screenshot is
// written beside the test's outputs for a human to look at.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <regex>

#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::FixturePath;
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

std::string Chromium(const std::string& flags, const std::string& url) {
  return "timeout 120 chromium --headless=new --no-sandbox --disable-gpu --use-gl=swiftshader "
         "--enable-unsafe-swiftshader --allow-file-access-from-files --virtual-time-budget=8000 " +
         flags + " '" + url + "' 2>/dev/null";
}

TEST(WebViewer, CmuWalkStandsUprightOnTheGroundForItsCaptureDuration) {
  if (!fs::exists("/usr/bin/chromium") ||
      !fs::exists("/usr/share/javascript/three/examples/js/loaders/GLTFLoader.js"))
    GTEST_SKIP() << "chromium or libjs-three not installed (scripts/setup.sh installs them)";
  const std::string bvh = testing::SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string dir = testing::TempDir("viewer");
  auto r = RunCli({"control-points", "--from", "mocap", "--mocap", bvh, "--map", "cmu", "--out",
                   dir + "/cmu.dat"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"align", "--mannequin", FixturePath("mannequin"), "--targets", dir + "/cmu.dat",
              "--scale-segments", "--out", dir + "/aligned", "--report", dir + "/align.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string page = std::string(MANNEQUIN_SOURCE_DIR) + "/tests/support/view_glb.html";
  for (const char* layout : {"parts", "skinned"}) {
    const std::string glb = dir + "/cmu_" + layout + ".glb";
    r = RunCli({"animate", "--mannequin", dir + "/aligned", "--data", dir + "/cmu.dat", "--out",
                glb, "--layout", layout});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string url = "file://" + page + "?glb=" + glb + "&t=0";
    const std::string dom = Shell(Chromium("--dump-dom", url));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(dom, m, std::regex(R"(<title>ready (\S+) (\S+) (\S+)</title>)")))
        << layout << ": " << dom.substr(0, 400);
    const double height = std::stod(m[1]), lowest = std::stod(m[2]), duration = std::stod(m[3]);
    // Upright: the fixture's 1.78 m scaled to CMU subject 131 spans 1.4-1.7 m along Y (lying
    // on its back it would span ~0.3 m).
    EXPECT_GT(height, 1.3) << layout;
    EXPECT_LT(height, 1.9) << layout;
    // animate stands the motion on the capture's floor (y = 0) by default; the standing first
    // frame is that low within a few centimetres (a bounding box of the parts' boxes is a
    // little looser; tests/app/floor_test.cc checks the soles within 5 mm).
    EXPECT_NEAR(lowest, 0.0, 0.05) << layout;
    EXPECT_NEAR(duration, 993 / 120.0, 0.01) << layout;
    Shell(Chromium("--window-size=640,720 --screenshot=" + dir + "/cmu_" + layout + ".png", url));
    EXPECT_TRUE(fs::exists(dir + "/cmu_" + layout + ".png"));
    std::printf("screenshot: %s/cmu_%s.png\n", dir.c_str(), layout);
  }
}

}  // namespace
}  // namespace mannequin
