#include "io/legacy/control_file.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// The example of SPEC 4.2.
constexpr const char* kSpecExample =
    "   31   24   202   1\n"
    "   1.0  0.0  0.0\n"
    "   0.0  1.0  0.0\n"
    "   0.0  0.0  1.0\n"
    "   0.0  0.0  0.0\n";

TEST(ControlFile, ReadsTheSpecExample) {
  const AnimationControl c = ParseControlFile("spec.ctl", kSpecExample);
  EXPECT_EQ(c.segment_count, 31);
  EXPECT_EQ(c.control_point_count, 24);
  EXPECT_EQ(c.time_steps, 202);
  EXPECT_EQ(c.stride, 1);
  EXPECT_EQ(c.world_from_segment.linear, Eigen::Matrix3d::Identity());
  EXPECT_EQ(c.world_from_segment.translation, Eigen::Vector3d::Zero());
  EXPECT_TRUE(c.segment_files.empty());
  EXPECT_EQ(c.UsedSteps().size(), 202u);
}

TEST(ControlFile, FormatReproducesTheLegacyColumns) {
  const AnimationControl c = ParseControlFile("spec.ctl", kSpecExample);
  EXPECT_EQ(FormatControlFile(c),
            "   31   24   202   1\n"
            "   1.0   0.0   0.0\n"
            "   0.0   1.0   0.0\n"
            "   0.0   0.0   1.0\n"
            "   0.0   0.0   0.0\n");
}

TEST(ControlFile, StrideSelectsEveryKthStep) {
  AnimationControl c;
  c.time_steps = 10;
  c.stride = 3;
  EXPECT_EQ(c.UsedSteps(), (std::vector<int>{0, 3, 6, 9}));
}

TEST(ControlFile, RoundTripsWithASegmentListThroughAFile) {
  AnimationControl c;
  c.segment_count = 3;
  c.control_point_count = 24;
  c.time_steps = 5;
  c.stride = 2;
  c.world_from_segment.linear << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  c.world_from_segment.translation = {0.1 + 0.2, -1.5e-7, 1.2858};
  c.segment_files = {"torso.seg", "patches/right shoulder.seg", "/abs/head.seg"};
  const std::string dir = testing::TempDir("control_file");
  WriteControlFile(dir + "/anim.ctl", c);
  const AnimationControl back = ReadControlFile(dir + "/anim.ctl");
  EXPECT_EQ(back.segment_count, 3);
  EXPECT_EQ(back.stride, 2);
  EXPECT_EQ(back.world_from_segment.linear, c.world_from_segment.linear);
  EXPECT_EQ(back.world_from_segment.translation,
            c.world_from_segment.translation);  // exact: shortest round-trip decimals
  EXPECT_EQ(back.segment_files, c.segment_files);
  EXPECT_EQ(ResolveSegmentFiles(dir + "/anim.ctl", back),
            (std::vector<std::string>{dir + "/torso.seg", dir + "/patches/right shoulder.seg",
                                      "/abs/head.seg"}));
}

TEST(ControlFile, AcceptsAnyWhitespaceAndBlankLines) {
  const AnimationControl c = ParseControlFile(
      "ws.ctl", "\n2\t24 10 5\r\n1 0 0\n0 1 0\n0 0 1\n\n0 0 0.5\n\n a.seg \n\nb.seg\n");
  EXPECT_EQ(c.stride, 5);
  EXPECT_EQ(c.world_from_segment.translation.z(), 0.5);
  EXPECT_EQ(c.segment_files, (std::vector<std::string>{"a.seg", "b.seg"}));
}

// Each malformed case: the error names the file, the line and the field.
struct Malformed {
  const char* text;
  int line;
  const char* field;   // expected substring of the field
  const char* reason;  // expected substring of the message
};

TEST(ControlFile, RejectsMalformedInputNamingLineAndField) {
  const std::vector<Malformed> cases = {
      {"", 1, "segment-file count", "unexpected end of file"},
      {"2 24 10\n", 1, "segment-file count", "expected 4 values, got 3"},
      {"2 24 x 1\n", 1, "time steps", "expected an integer"},
      {"0 24 10 1\n", 1, "segment-file count", "positive integer"},
      {"2 24 10 -1\n", 1, "stride", "positive integer"},
      {"2 24 10 11\n", 1, "stride", "from 1 to the 10 time steps"},
      {"2 24 10 1\n1 0 0\n0 1 0\n", 4, "matrix row 3", "unexpected end of file"},
      {"2 24 10 1\n1 0 0\n0 nan 0\n0 0 1\n0 0 0\n", 3, "matrix row 2 column 2", "finite"},
      {"2 24 10 1\n1 0 0\n0 1 0\n0 0 1 0\n0 0 0\n", 4, "matrix row 3", "expected 3 values"},
      {"2 24 10 1\n1 0 0\n0 1 0\n0 0 1\n0 inf 0\n", 5, "translation y", "finite"},
      {"2 24 10 1\n1 0 0\n0 1 0\n0 0 1\n0 0 0\na.seg\n", 7, "segment file 2", "2 segment files"},
      {"2 24 10 1\n1 0 0\n0 1 0\n0 0 1\n0 0 0\na.seg\nb.seg\nc.seg\n", 8, "segment file 3",
       "more are listed"},
      {"2 24 10 1\n1 0 0\n0 1 0\n0 0 1\n0 0 0\na.seg\na.seg\n", 7, "segment file 2",
       "already listed on line 6"},
  };
  for (const Malformed& m : cases) {
    SCOPED_TRACE(m.text);
    try {
      ParseControlFile("bad.ctl", m.text);
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.where().file, "bad.ctl");
      EXPECT_EQ(e.where().line, m.line) << e.what();
      EXPECT_NE(e.where().field.find(m.field), std::string::npos) << e.what();
      EXPECT_NE(e.problem().find(m.reason), std::string::npos) << e.what();
    }
  }
}

TEST(ControlFile, MissingFileIsAnError) {
  EXPECT_THROW(ReadControlFile("/nonexistent/anim.ctl"), Error);
}

}  // namespace
}  // namespace mannequin
