// PC2 point caches (io/mesh/point_cache.h): the byte layout Blender's Mesh Cache modifier reads,
// round trips, and writes that never leave a partial cache behind.
#include "io/mesh/point_cache.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

TEST(PointCache, LayoutIsPc2HeaderThenFrameMajorFloats) {
  const std::string path = (fs::path(testing::TempDir("pc2")) / "a.pc2").string();
  Pc2Header header;
  header.points = 2;
  header.samples = 3;
  header.start_frame = 5;
  header.sample_rate = 2;
  {
    Pc2Writer writer(path, header);
    for (int k = 0; k < 3; ++k) {
      Eigen::Matrix3Xd frame(3, 2);
      frame << k, 1, 2, 3, 4, 5;
      writer.AppendFrame(frame);
    }
    writer.Finish();
  }
  const std::string bytes = ReadTextFile(path);
  ASSERT_EQ(bytes.size(), 32u + 3 * 2 * 12);
  EXPECT_EQ(std::memcmp(bytes.data(), "POINTCACHE2\0", 12), 0);
  auto i32 = [&](int at) {
    std::int32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  auto f32 = [&](int at) {
    float v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  EXPECT_EQ(i32(12), 1);
  EXPECT_EQ(i32(16), 2);
  EXPECT_EQ(f32(20), 5.0f);
  EXPECT_EQ(f32(24), 2.0f);
  EXPECT_EQ(i32(28), 3);
  // Columns are points; `<<` fills rows, so at frame k point 0 is (k, 2, 4), point 1 (1, 3, 5).
  EXPECT_EQ(f32(32 + 2 * 24 + 0), 2.0f);   // x of point 0 at frame 2
  EXPECT_EQ(f32(32 + 2 * 24 + 8), 4.0f);   // z of point 0
  EXPECT_EQ(f32(32 + 2 * 24 + 12), 1.0f);  // x of point 1
  const Pc2Cache cache = ReadPc2File(path);
  ASSERT_EQ(cache.frames.size(), 3u);
  EXPECT_EQ(cache.frames[1](2, 1), 5.0f);
}

TEST(PointCache, UnfinishedCacheLeavesNoFileAndKeepsTheEarlierOne) {
  const std::string path = (fs::path(testing::TempDir("pc2_partial")) / "b.pc2").string();
  Pc2Header header;
  header.points = 1;
  header.samples = 1;
  {
    Pc2Writer writer(path, header);
    writer.AppendFrame(Eigen::Matrix3Xd::Zero(3, 1));
    writer.Finish();
  }
  const auto size = fs::file_size(path);
  header.samples = 2;
  {
    Pc2Writer writer(path, header);
    writer.AppendFrame(Eigen::Matrix3Xd::Zero(3, 1));
    EXPECT_THROW(writer.AppendFrame(Eigen::Matrix3Xd::Zero(3, 2)), Error);  // wrong size
    EXPECT_THROW(writer.Finish(), Error);                                   // one frame short
  }
  EXPECT_EQ(fs::file_size(path), size);
  EXPECT_FALSE(fs::exists(path + ".partial"));
}

TEST(PointCache, ReaderRejectsWhatIsNotAPointCache) {
  const std::string dir = testing::TempDir("pc2_bad");
  const std::string path = (fs::path(dir) / "c.pc2").string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  std::fputs("POINTCACHE3 and more bytes to fill a header....", f);
  std::fclose(f);
  EXPECT_THROW(ReadPc2File(path), Error);
}

}  // namespace
}  // namespace mannequin
