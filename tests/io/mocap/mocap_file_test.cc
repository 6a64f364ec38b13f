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

// Every file of the inconsistent corpus (fixtures/inconsistent/{bvh,trc}: counts that disagree
// with the rows, CRLF and tabs, joint names with spaces) loads, as the reference tools load
// such files, and tells each inconsistency once, naming the file.
TEST(MocapFile, LoadsTheInconsistentCorpusWithWarnings) {
  int files = 0;
  for (const char* format : {"bvh", "trc"}) {
    const std::string folder = testing::FixturePath(std::string("inconsistent/") + format);
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
      const std::string path = entry.path().string();
      ++files;
      std::vector<std::string> warnings;
      const MocapRecording rec = ReadMocapFile(path, {}, &warnings);
      EXPECT_GE(rec.frame_count, 1) << path;
      ASSERT_EQ(warnings.size(), 1u) << path;
      EXPECT_NE(warnings[0].find(entry.path().filename().string()), std::string::npos)
          << warnings[0];
    }
  }
  EXPECT_GE(files, 6);
}

// A directory where a file is expected is "is a directory" (it read as an empty BVH).
TEST(MocapFile, DirectoryIsNamedAsSuch) {
  const std::string folder = testing::TempDir("mocap_directory") + "/walk.bvh";
  std::filesystem::create_directories(folder);
  try {
    ReadMocapFile(folder);
    ADD_FAILURE() << "a directory was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

// Every BVH of Debian's assimp-testmodels loads; Boxing_Toes declares 3069 frames and holds
// 3070, so the declared count is read with one warning giving both numbers.
TEST(MocapFile, LoadsEveryAssimpTestModel) {
  const std::string folder = "/usr/share/assimp/models/BVH";
  MANNEQUIN_REQUIRE_SHARED_DATA(folder + "/Boxing_Toes.bvh");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    if (entry.path().extension() != ".bvh") continue;
    ++files;
    std::vector<std::string> warnings;
    const MocapRecording rec = ReadMocapFile(entry.path().string(), {}, &warnings);
    EXPECT_GT(rec.frame_count, 100) << entry.path();
    if (entry.path().filename() == "Boxing_Toes.bvh") {
      EXPECT_EQ(rec.frame_count, 3069);
      ASSERT_EQ(warnings.size(), 1u);
      EXPECT_NE(warnings[0].find("3069"), std::string::npos) << warnings[0];
      EXPECT_NE(warnings[0].find("3070"), std::string::npos) << warnings[0];
    } else {
      EXPECT_TRUE(warnings.empty()) << entry.path() << ": " << warnings.front();
    }
  }
  EXPECT_EQ(files, 3);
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
    std::vector<std::string> warnings;
    const MocapRecording rec = ReadMocapFile(path, {}, &warnings);
    EXPECT_TRUE(warnings.empty()) << c.path;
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
