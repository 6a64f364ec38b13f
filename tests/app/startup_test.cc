// Every step of a batch starts the CLI anew, so what it loads at start is paid per step:
// OpenCV imgcodecs and videoio (GDAL, FFmpeg, GStreamer, ...) cost ~0.4 s of CPU per start
// (bench/README.md, "Batch"). PNGs go through zlib and video through a plugin instead; so does
// Assimp (FBX/Collada, ~8 ms of CPU per start when linked, io/mesh/assimp_plugin.h), and so
// does OpenCV's drawing (core + imgproc and the OpenGL/X11 they pull in, ~12 ms per start:
// io/render/draw_plugin.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/test_support.h"

namespace mannequin {
namespace {

std::string LinkedLibraries(const std::string& binary) {
  std::string out;
  FILE* pipe = popen(("ldd '" + binary + "' 2>&1").c_str(), "r");
  if (pipe == nullptr) return out;
  std::array<char, 4096> buffer;
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) out += buffer.data();
  pclose(pipe);
  return out;
}

TEST(CliStartup, DoesNotLinkImageCodecOrVideoLibraries) {
  const char* bin = std::getenv("MANNEQUIN_BIN");
  ASSERT_NE(bin, nullptr) << "MANNEQUIN_BIN not set";
  const std::string libraries = LinkedLibraries(bin);
  ASSERT_NE(libraries.find("libc.so"), std::string::npos) << libraries;  // ldd worked
  for (const char* heavy :
       {"libopencv", "libgdal", "libavcodec", "libgstreamer", "libassimp", "libX11", "libGLX"}) {
    EXPECT_EQ(libraries.find(heavy), std::string::npos) << heavy << " is linked:\n" << libraries;
  }
}

// Ceres's solver libraries are linked statically into the CLI where Debian ships their archives
// (cmake/StaticSolverLibraries.cmake): ~17 shared libraries fewer to map at every start.
TEST(CliStartup, LinksTheSolverLibrariesStatically) {
#if !MANNEQUIN_CLI_SOLVER_LIBRARIES_STATIC
  GTEST_SKIP() << "this build links the solver libraries shared (an archive was missing)";
#endif
  const char* bin = std::getenv("MANNEQUIN_BIN");
  ASSERT_NE(bin, nullptr) << "MANNEQUIN_BIN not set";
  const std::string libraries = LinkedLibraries(bin);
  ASSERT_NE(libraries.find("libc.so"), std::string::npos) << libraries;  // ldd worked
  for (const char* solver : {"libcholmod", "libcxsparse", "liblapack", "libblas", "libatlas",
                             "libgfortran", "libglog", "libgflags"}) {
    EXPECT_EQ(libraries.find(solver), std::string::npos) << solver << " is linked:\n" << libraries;
  }
}

// The drawing is in the render plugin: without it a render fails with one line naming where it
// looked and how to point at it, exit 2, and writes nothing.
TEST(CliStartup, RenderingWithoutTheRenderPluginIsOneLineAndExit2) {
  const std::string out = testing::TempDir("no_render_plugin") + "/rest.png";
  setenv("MANNEQUIN_RENDER_PLUGIN", "/nonexistent/libmannequin_render_plugin.so", 1);
  const testing::CliResult r =
      testing::RunCli({"render", "--mannequin", "fixtures/mannequin", "--out", out});
  unsetenv("MANNEQUIN_RENDER_PLUGIN");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find("render plugin"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/libmannequin_render_plugin.so (no such file)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("MANNEQUIN_RENDER_PLUGIN"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// main builds only the command argv[1] names (app/main.cc's table, the one list of names:
// each Add function registers its command under the name the table gives it): each command the
// root's help lists must be found alone, and a misspelt name still refused with the full list.
TEST(CliStartup, EachListedCommandRunsAloneAndAMisspeltOneIsRefused) {
  const testing::CliResult root = testing::RunCli({"--help"});
  ASSERT_EQ(root.exit_code, 0) << root.err;
  const std::size_t list = root.out.find("Subcommands:\n");
  ASSERT_NE(list, std::string::npos) << root.out;
  std::vector<std::string> names;
  for (std::size_t line = list + 13; line < root.out.size();) {
    const std::size_t end = std::min(root.out.find('\n', line), root.out.size());
    const std::size_t first = root.out.find_first_not_of(' ', line);
    if (first < end) names.push_back(root.out.substr(first, root.out.find(' ', first) - first));
    line = end + 1;
  }
  EXPECT_EQ(names.size(), 18u) << root.out;
  for (const std::string& name : names) {
    const testing::CliResult help = testing::RunCli({name, "--help"});
    EXPECT_EQ(help.exit_code, 0) << name << ": " << help.err;
    EXPECT_NE(help.out.find(" " + name + " [OPTIONS]"), std::string::npos) << help.out;
  }
  const testing::CliResult misspelt = testing::RunCli({"centroid"});
  EXPECT_EQ(misspelt.exit_code, 2);
  EXPECT_NE(misspelt.err.find("A subcommand is required"), std::string::npos) << misspelt.err;
}

}  // namespace
}  // namespace mannequin
