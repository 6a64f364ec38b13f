// Every step of a batch starts the CLI anew, so what it loads at start is paid per step:
// OpenCV imgcodecs and videoio (GDAL, FFmpeg, GStreamer, ...) cost ~0.4 s of CPU per start
// (bench/README.md, "Batch"). PNGs go through zlib and video through a plugin instead; so does
// Assimp (FBX/Collada, ~8 ms of CPU per start when linked, io/mesh/assimp_plugin.h).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <string>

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
  for (const char* heavy : {"libopencv_imgcodecs", "libopencv_videoio", "libgdal", "libavcodec",
                            "libgstreamer", "libassimp"}) {
    EXPECT_EQ(libraries.find(heavy), std::string::npos) << heavy << " is linked:\n" << libraries;
  }
}

}  // namespace
}  // namespace mannequin
