#include "io/mocap/mocap_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// Every file of the malformed corpus (fixtures/malformed/{bvh,trc,c3d}) is rejected
// with an Error that names the file, never a crash or a recording.
TEST(MocapFile, RejectsEveryFileOfTheMalformedCorpus) {
  int files = 0;
  for (const char* format : {"bvh", "trc", "c3d"}) {
    const std::string folder = testing::FixturePath(std::string("malformed/") + format);
    ASSERT_TRUE(std::filesystem::is_directory(folder)) << folder;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      const std::string path = entry.path().string();
      ++files;
      try {
        const MocapRecording rec = ReadMocapFile(path);
        ADD_FAILURE() << path << " was accepted: " << rec.frame_count << " frames";
      } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(entry.path().filename().string()), std::string::npos)
            << e.what();
      }
    }
  }
  EXPECT_GE(files, 20);
}

// Every real file in ../shared/data loads through the one entry point.
TEST(MocapFile, LoadsEveryRealFile) {
  struct Case {
    const char* path;
    const char* format;
    int frames;
  };
  for (const Case& c :
       {Case{"cmu/131_01.bvh", "bvh", 994}, Case{"btk/PiG_Calibration-FlatFoot-One.c3d", "c3d", 1},
        Case{"btk/PiG_Motion-FlatFoot-Full.c3d", "c3d", 315},
        Case{"opensim/subject01_static.trc", "trc", 300},
        Case{"opensim/subject01_walk1.trc", "trc", 151}}) {
    const std::string path = testing::SharedDataPath(c.path);
    MANNEQUIN_REQUIRE_SHARED_DATA(path);
    const MocapRecording rec = ReadMocapFile(path);
    EXPECT_EQ(rec.format, c.format) << c.path;
    EXPECT_EQ(rec.frame_count, c.frames) << c.path;
  }
}

TEST(MocapFile, UnitsOptionAppliesToBvhOnlyAndIsChecked) {
  EXPECT_THROW(MocapReadOptions{"furlong"}.Check(), Error);
  const std::string path = testing::FixturePath("malformed/bvh/garbage.bvh");
  EXPECT_THROW(ReadMocapFile(path, MocapReadOptions{"cm"}), Error);
}

}  // namespace
}  // namespace mannequin
