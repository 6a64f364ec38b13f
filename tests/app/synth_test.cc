// `mannequin synth` end to end: writes the fixture mannequin's files, equal to the committed ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "body/body_model.h"
#include "io/legacy/mannequin_directory.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::RunCli;

TEST(SynthCommand, WritesTheCommittedFixture) {
  const std::string out = testing::TempDir("cli_synth") + "/mannequin";
  const auto r = RunCli({"synth", "--out", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("15 segment files"), std::string::npos) << r.out;
  const std::string fixture = testing::FixturePath("mannequin");
  for (int s = 0; s < kSegmentCount; ++s) {
    EXPECT_EQ(ReadTextFile(MannequinSegmentPath(out, s)),
              ReadTextFile(MannequinSegmentPath(fixture, s)))
        << kSegmentNames[s];
  }
  for (const char* file : {"joints.yaml", "control_points.dat"}) {
    EXPECT_EQ(ReadTextFile(out + "/" + file), ReadTextFile(fixture + "/" + file)) << file;
  }
}

TEST(SynthCommand, LoopNodesChangesTheResolution) {
  const std::string out = testing::TempDir("cli_synth_coarse");
  const auto r = RunCli({"synth", "--out", out, "--loop-nodes", "8", "--ring-spacing", "0.1"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const MannequinSegments coarse = ReadMannequinDirectory(out);
  EXPECT_LT(
      coarse[*SegmentIndex("right_upper_arm")].mesh.nodes.size(),
      ReadMannequinDirectory(testing::FixturePath("mannequin"))[*SegmentIndex("right_upper_arm")]
          .mesh.nodes.size());
}

TEST(SynthCommand, BadOptionsExitTwo) {
  const std::string out = testing::TempDir("cli_synth_bad");
  auto r = RunCli({"synth", "--out", out, "--loop-nodes", "12"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("multiple of 8"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + "/torso.seg"));
  r = RunCli({"synth"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mannequin
