#include "io/cli_values.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "core/frame_range.h"

namespace mannequin {
namespace {

TEST(FrameRange, ParsesBothSidesAndOpenEnds) {
  const FrameRange r = ParseFrameRange("2:5");
  EXPECT_EQ(r.begin, 2);
  EXPECT_EQ(r.end, 5);
  EXPECT_EQ(r.Resolve(10).begin, 2);
  EXPECT_EQ(r.Resolve(10).count(), 3);
  EXPECT_EQ(ParseFrameRange("2:").Resolve(10).end, 10);
  EXPECT_EQ(ParseFrameRange(":4").Resolve(10).begin, 0);
  EXPECT_TRUE(ParseFrameRange(":").IsAll());
  EXPECT_EQ(ParseSingleFrame("7").Resolve(10).begin, 7);
  EXPECT_EQ(ParseSingleFrame("7").Resolve(10).count(), 1);
}

TEST(FrameRange, RefusesWhatIsNoRange) {
  EXPECT_THROW(ParseFrameRange("5"), Error);  // a single frame is --frame K
  EXPECT_THROW(ParseFrameRange("5:5"), Error);
  EXPECT_THROW(ParseFrameRange("5:2"), Error);
  EXPECT_THROW(ParseFrameRange("-1:2"), Error);
  EXPECT_THROW(ParseFrameRange("a:2"), Error);
  EXPECT_THROW(ParseSingleFrame("-3"), Error);
  EXPECT_THROW(ParseFrameRange("8:").Resolve(8), Error);
  EXPECT_THROW(ParseFrameRange(":9").Resolve(8), Error);
  EXPECT_THROW(ParseSingleFrame("8").Resolve(8, "--frame"), Error);
}

TEST(FrameRange, MessagesNameTheFlag) {
  try {
    ParseSingleFrame("12").Resolve(10, "--frame");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--frame"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("10 frames"), std::string::npos) << e.what();
  }
}

TEST(Length, AcceptsUnitSuffixes) {
  EXPECT_DOUBLE_EQ(ParseLength("0.01", "--x"), 0.01);
  EXPECT_DOUBLE_EQ(ParseLength("10mm", "--x"), 0.01);
  EXPECT_DOUBLE_EQ(ParseLength("1cm", "--x"), 0.01);
  EXPECT_DOUBLE_EQ(ParseLength("0.01m", "--x"), 0.01);
  EXPECT_DOUBLE_EQ(ParseLength("1.5 dm", "--x"), 0.15);
  EXPECT_DOUBLE_EQ(ParseLength("70in", "--x"), 70 * 0.0254);  // core/units.h
  EXPECT_DOUBLE_EQ(ParseLength("6 ft", "--x"), 6 * 0.3048);
  EXPECT_THROW(ParseLength("mm", "--x"), Error);
  EXPECT_THROW(ParseLength("MM", "--x"), Error);
  EXPECT_THROW(ParseLength("10 furlongs", "--x"), Error);
  EXPECT_THROW(ParseLength("nan", "--x"), Error);
}

// Suffixes in any case, as the one table reads names (core/units.h).
TEST(Length, SuffixesInAnyCase) {
  EXPECT_DOUBLE_EQ(ParseLength("10MM", "--x"), 0.01);
  EXPECT_DOUBLE_EQ(ParseLength("1Cm", "--x"), 0.01);
  EXPECT_DOUBLE_EQ(ParseLength("2 M", "--x"), 2.0);
  EXPECT_DOUBLE_EQ(ParseLength("70IN", "--x"), 70 * 0.0254);
  EXPECT_DOUBLE_EQ(ParseLength("1E-2m", "--x"), 0.01);
}

// A length as typed says whether it had a unit: a gate refuses a bare 10 (core/quality_gate.h).
TEST(Length, TypedLengthSaysWhetherAUnitWasWritten) {
  const TypedLength bare = ParseTypedLength(" 10 ", "--max-rms");
  EXPECT_DOUBLE_EQ(bare.metres, 10.0);
  EXPECT_FALSE(bare.has_unit);
  EXPECT_EQ(bare.text, "10");
  const TypedLength suffixed = ParseTypedLength("10mm", "--max-rms");
  EXPECT_DOUBLE_EQ(suffixed.metres, 0.01);
  EXPECT_TRUE(suffixed.has_unit);
  EXPECT_THROW(ParseTypedLength("mm", "--max-rms"), Error);
  EXPECT_THROW(ParseTypedLength("ten", "--max-rms"), Error);
}

TEST(Shard, IsIOfNWithIBelowN) {
  const Shard shard = ParseShard("2/4");
  EXPECT_EQ(shard.index, 2);
  EXPECT_EQ(shard.count, 4);
  EXPECT_EQ(ParseShard("0/1").count, 1);
  for (const char* bad : {"4/4", "-1/4", "1/0", "2", "a/b", "1/", "/3", ""}) {
    EXPECT_THROW(ParseShard(bad), Error) << bad;
  }
  try {
    ParseShard("5/2");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("0 <= I < N"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mannequin
