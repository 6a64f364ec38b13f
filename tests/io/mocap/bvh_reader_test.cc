#include "io/mocap/bvh_reader.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// Two joints and an End Site; the child rotation channels are listed Z, X, Y.
constexpr const char* kSmallBvh = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT Knee
  {
    OFFSET 0 -2 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -3 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.02
1 2 3 0 0 0 0 0 0
0 0 0 90 0 0 0 90 0
)";

TEST(BvhReader, ComposesOffsetsAndRotationsInChannelOrder) {
  const MocapRecording rec = ParseBvh("small.bvh", kSmallBvh);
  EXPECT_EQ(rec.format, "bvh");
  EXPECT_EQ(rec.frame_count, 2);
  EXPECT_DOUBLE_EQ(rec.rate_hz, 50.0);
  EXPECT_EQ(rec.labels, (std::vector<std::string>{"Hips", "Knee", "Knee_end"}));
  ASSERT_TRUE(rec.HasOrientations());
  // Frame 0: translation only.
  EXPECT_TRUE(rec.At(0, 0).isApprox(Eigen::Vector3d(1, 2, 3)));
  EXPECT_TRUE(rec.At(0, 2).isApprox(Eigen::Vector3d(1, -3, 3)));
  // Frame 1: the root turns 90 deg about Z, so the knee offset (0,-2,0) points along +x; the
  // knee's own X rotation of 90 deg turns its child's (0,-3,0) to (0,0,-3) in the knee frame,
  // then Rz(90) keeps it at (0,0,-3): the end site lands at (2,0,-3).
  const double tolerance = 1e-12;  // exact trigonometry of 90 degrees, rounding only
  EXPECT_LT((rec.At(1, 1) - Eigen::Vector3d(2, 0, 0)).norm(), tolerance);
  EXPECT_LT((rec.At(1, 2) - Eigen::Vector3d(2, 0, -3)).norm(), tolerance);
  const Eigen::Matrix3d expected =
      (Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  EXPECT_LT((rec.orientations[rec.Index(1, 1)].toRotationMatrix() - expected).norm(), 1e-12);
}

TEST(BvhReader, RejectsMalformedInputNamingTheLine) {
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      ParseBvh("bad.bvh", text);
      ADD_FAILURE() << "no error, expected one mentioning '" << needle << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.bvh"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string good = kSmallBvh;
  expect_error("", "HIERARCHY");
  expect_error(good.substr(0, 60), "");
  expect_error(good.substr(0, good.size() - 4), "values");  // one value short
  std::string huge = good;
  huge.replace(huge.find("Frames: 2"), 9, "Frames: 99999999999");
  expect_error(huge, "frame count");
  std::string nan = good;
  nan.replace(nan.find("0 90 0\n"), 6, "0 nan 0");
  expect_error(nan, "channel");
  std::string bad_time = good;
  bad_time.replace(bad_time.find("0.02"), 4, "-1.0");
  expect_error(bad_time, "frame time");
  std::string bad_channel = good;
  bad_channel.replace(bad_channel.find("Xrotation Yrotation\n"), 9, "Wrotation");
  expect_error(bad_channel, "Wrotation");
  std::string seven = good;
  seven.replace(seven.find("CHANNELS 3"), 10, "CHANNELS 7");
  expect_error(seven, "0 to 6");
  expect_error("HIERARCHY\nROOT\n", "joint name");
}

// Frame counts that disagree with the frame lines: more lines read the declared count, fewer
// read those present; one warning each, with both numbers, at the Frames line.
TEST(BvhReader, FrameCountsThatDisagreeWarnWithBothNumbers) {
  std::string more = kSmallBvh;
  more += "0 0 0 0 0 0 0 0 0\n";
  std::vector<std::string> warnings;
  EXPECT_EQ(ParseBvh("more.bvh", more, {}, &warnings).frame_count, 2);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0],
            "more.bvh:17: frame count: declares Frames: 2 but holds 3 frame lines; read 2 frames");
  std::string fewer = kSmallBvh;
  fewer.replace(fewer.find("Frames: 2"), 9, "Frames: 7");
  warnings.clear();
  const MocapRecording rec = ParseBvh("fewer.bvh", fewer, {}, &warnings);
  EXPECT_EQ(rec.frame_count, 2);
  EXPECT_TRUE(rec.At(1, 2).allFinite());
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("Frames: 7 but holds 2"), std::string::npos) << warnings[0];
  EXPECT_EQ(ParseBvh("small.bvh", kSmallBvh, {}, &warnings).frame_count, 2);
  EXPECT_EQ(warnings.size(), 1u);  // a consistent file adds none
}

// A Frame Time of 0 or none leaves the rate unknown: an error naming --fps, unless the rate is
// given (which also overrides a valid Frame Time).
TEST(BvhReader, ZeroOrMissingFrameTimeNeedsTheRate) {
  std::string zero = kSmallBvh;
  zero.replace(zero.find("0.02"), 4, "0");
  std::string missing = kSmallBvh;
  missing.erase(missing.find("Frame Time: 0.02\n"), 17);
  for (const std::string& text : {zero, missing}) {
    try {
      ParseBvh("rate.bvh", text);
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("--fps"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("rate.bvh:"), std::string::npos) << e.what();
    }
    BvhReadOptions options;
    options.rate_hz = 30.0;
    const MocapRecording rec = ParseBvh("rate.bvh", text, options);
    EXPECT_DOUBLE_EQ(rec.rate_hz, 30.0);
    EXPECT_EQ(rec.frame_count, 2);
  }
  BvhReadOptions options;
  options.rate_hz = 25.0;
  EXPECT_DOUBLE_EQ(ParseBvh("small.bvh", kSmallBvh, options).rate_hz, 25.0);
}

// CRLF line ends, tabs, trailing blanks and joint names with spaces read as the plain file.
TEST(BvhReader, CrlfTabsAndSpacedNames) {
  std::string text;
  for (char c : std::string(kSmallBvh)) {
    if (c == '\n')
      text += " \t\r\n";
    else
      text += c;
  }
  text.replace(text.find("JOINT Knee"), 10, "JOINT\tLeft  Knee");
  const MocapRecording rec = ParseBvh("crlf.bvh", text);
  EXPECT_EQ(rec.labels, (std::vector<std::string>{"Hips", "Left Knee", "Left Knee_end"}));
  const MocapRecording plain = ParseBvh("small.bvh", kSmallBvh);
  ASSERT_EQ(rec.positions.size(), plain.positions.size());
  for (std::size_t i = 0; i < rec.positions.size(); ++i) {
    EXPECT_EQ(rec.positions[i], plain.positions[i]);
  }
}

// A brace mismatch is named at the opening of the block that lacks its '}', not where the
// hierarchy happens to end (MOTION, many lines later).
TEST(BvhReader, UnbalancedBraceNamesTheOpeningLine) {
  auto message = [](const std::string& text) -> std::string {
    try {
      ParseBvh("brace.bvh", text);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  // The Knee block (JOINT at line 6) loses its '}' (line 13): the file is indented, so the
  // '}' left at the Hips column shows which block lacks one.
  std::string no_close = kSmallBvh;
  no_close.erase(no_close.find("  }\n}\nMOTION"), 4);
  EXPECT_NE(
      message(no_close).find("brace.bvh:6: joint 'Knee': the block opened here is not closed"),
      std::string::npos)
      << message(no_close);
  // Unindented: the innermost block left open.
  std::string flat;
  bool line_start = true;
  for (char c : no_close) {
    if (c == ' ' && line_start) continue;
    flat += c;
    line_start = c == '\n';
  }
  EXPECT_NE(message(flat).find("brace.bvh:2: joint 'Hips'"), std::string::npos) << message(flat);
  // A missing '{' is named at its block's keyword.
  std::string no_open = kSmallBvh;
  no_open.erase(no_open.find("  {\n    OFFSET 0 -2 0"), 4);
  EXPECT_NE(message(no_open).find("brace.bvh:6: joint Knee: expected '{'"), std::string::npos)
      << message(no_open);
}

// Real file: Debian assimp-testmodels' Boxing_Toes declares 3069 frames and holds 3070; Assimp
// and Blender read the declared count, and so do we, with one warning giving both numbers.
TEST(BvhReader, BoxingToesReadsTheDeclaredFramesWithAWarning) {
  const std::string path = "/usr/share/assimp/models/BVH/Boxing_Toes.bvh";
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  std::vector<std::string> warnings;
  const MocapRecording rec = ReadBvhFile(path, {}, &warnings);
  EXPECT_EQ(rec.frame_count, 3069);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("Frames: 3069 but holds 3070"), std::string::npos) << warnings[0];
}

TEST(BvhReader, DeepNestingDoesNotOverflowTheStack) {
  std::string text = "HIERARCHY\nROOT J0\n{\nOFFSET 0 0 0\nCHANNELS 1 Xposition\n";
  const int depth = 20000;
  for (int i = 1; i < depth; ++i) {
    text += "JOINT J" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 0\n";
  }
  for (int i = 0; i < depth; ++i) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 0.1\n5\n";
  const MocapRecording rec = ParseBvh("deep.bvh", text);
  EXPECT_EQ(rec.LabelCount(), depth);
  EXPECT_DOUBLE_EQ(rec.At(0, depth - 1).y(), depth - 1.0);
}

// Position channels are the joint's translation from its parent in place of its OFFSET
// (Blender's and Assimp's reading): a file that repeats each OFFSET in its channels keeps its
// bone lengths, and a root OFFSET beside absolute positions does not lift the subject.
TEST(BvhReader, PositionChannelsReplaceTheOffset) {
  const std::string repeated = R"(HIERARCHY
ROOT Hips
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT Knee
  {
    OFFSET 0 -2 0
    CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 -3 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.02
0 10 0 0 0 0 0 -2 0 0 0 0
0 10 0 0 0 0 0 -2.5 0 0 0 0
)";
  const MocapRecording rec = ParseBvh("repeated.bvh", repeated);
  const double tolerance = 1e-12;
  EXPECT_LT((rec.At(0, 1) - Eigen::Vector3d(0, 8, 0)).norm(), tolerance);    // not 6
  EXPECT_LT((rec.At(1, 1) - Eigen::Vector3d(0, 7.5, 0)).norm(), tolerance);  // the channel's
  EXPECT_LT((rec.At(1, 2) - Eigen::Vector3d(0, 4.5, 0)).norm(), tolerance);
  EXPECT_EQ(rec.parents, (std::vector<int>{-1, 0, 1}));

  std::string root_offset = kSmallBvh;
  root_offset.replace(root_offset.find("OFFSET 0 0 0"), 12, "OFFSET 1 2 3");
  const MocapRecording plain = ParseBvh("small.bvh", kSmallBvh);
  const MocapRecording offset = ParseBvh("root_offset.bvh", root_offset);
  ASSERT_EQ(offset.positions.size(), plain.positions.size());
  for (std::size_t i = 0; i < plain.positions.size(); ++i) {
    EXPECT_LT((offset.positions[i] - plain.positions[i]).norm(), tolerance) << i;
  }
  // One position channel replaces that component only.
  std::string y_only = root_offset;
  y_only.replace(y_only.find("CHANNELS 6 Xposition Yposition Zposition"), 40,
                 "CHANNELS 4 Yposition");
  y_only.replace(y_only.find("1 2 3 0 0 0"), 11, "2 0 0 0");
  y_only.replace(y_only.find("0 0 0 90 0 0"), 12, "0 90 0 0");
  const MocapRecording partial = ParseBvh("y_only.bvh", y_only);
  EXPECT_LT((partial.At(0, 0) - Eigen::Vector3d(1, 2, 3)).norm(), tolerance);
  EXPECT_LT((partial.At(1, 0) - Eigen::Vector3d(1, 0, 3)).norm(), tolerance);
}

// Real data: CMU subject 131 trial 01 "start, walk, stop" (../shared/data/cmu, +Y up, CMU
// units of 0.05644 m). Frame-0 positions were computed independently (a Python forward
// kinematics of the same file); the plausibility checks hold for any correct reader.
TEST(BvhReader, CmuWalkingTrial) {
  const std::string path = testing::SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  const MocapRecording rec = ReadBvhFile(path);
  EXPECT_EQ(rec.frame_count, 994);
  EXPECT_NEAR(rec.rate_hz, 120.0, 0.01);  // Frame Time .0083333
  EXPECT_EQ(rec.LabelCount(), 38);        // 31 joints and 7 End Sites
  EXPECT_EQ(rec.labels.front(), "Hips");
  auto index = [&](const char* label) {
    const auto i = rec.LabelIndex(label);
    EXPECT_TRUE(i) << label;
    return i.value_or(0);
  };
  const double tolerance = 1e-3;  // the Python values are printed to 4 decimals
  EXPECT_LT((rec.At(0, index("Hips")) - Eigen::Vector3d(5.23, 16.9002, -33.8986)).norm(),
            tolerance);
  EXPECT_LT((rec.At(0, index("LeftKnee")) - Eigen::Vector3d(7.8879, 8.1963, -31.719)).norm(),
            tolerance);
  EXPECT_LT((rec.At(0, index("LeftWrist")) - Eigen::Vector3d(7.6289, 17.5547, -32.6551)).norm(),
            tolerance);
  EXPECT_LT((rec.At(0, index("Head")) - Eigen::Vector3d(5.3656, 24.0114, -32.9715)).norm(),
            tolerance);
  // Segment lengths (CMU units) stay constant over all frames; thigh 7.29 (0.41 m), shank 6.92
  // (0.39 m), upper arm 4.25 (0.24 m); the hips 2.431 apart (LHipJoint never rotates).
  const double units = 0.05644;
  struct Segment {
    const char* a;
    const char* b;
    double metres;
  };
  for (const Segment& s :
       {Segment{"LeftHip", "LeftKnee", 0.4115}, Segment{"LeftKnee", "LeftAnkle", 0.3907},
        Segment{"RightHip", "RightKnee", 0.4069}, Segment{"LeftShoulder", "LeftElbow", 0.2399},
        Segment{"LeftHip", "RightHip", 0.1372}}) {
    for (int f = 0; f < rec.frame_count; f += 7) {
      const double d = (rec.At(f, index(s.a)) - rec.At(f, index(s.b))).norm() * units;
      ASSERT_NEAR(d, s.metres, 5e-4) << s.a << "-" << s.b << " frame " << f;
    }
  }
  // A walk along +Z: the root moves 45.9 units (2.6 m) forward, and the
  // rotations are composed right if both feet come down to the same floor: the lowest toe
  // heights over the trial are within 2 cm of each other and of the floor (below 5 cm).
  const int hips = index("Hips");
  EXPECT_NEAR(rec.At(rec.frame_count - 1, hips).z() - rec.At(0, hips).z(), 45.86, 0.05);
  double left_toe = 1e9, right_toe = 1e9, low_hips = 1e9, high_hips = 0;
  for (int f = 0; f < rec.frame_count; ++f) {
    left_toe = std::min(left_toe, rec.At(f, index("LeftToe")).y() * units);
    right_toe = std::min(right_toe, rec.At(f, index("RightToe")).y() * units);
    low_hips = std::min(low_hips, rec.At(f, hips).y() * units);
    high_hips = std::max(high_hips, rec.At(f, hips).y() * units);
  }
  // The root starts at 0.95 m and dips to 0.50 m (the subject crouches during the trial).
  EXPECT_NEAR(rec.At(0, hips).y() * units, 0.954, 0.001);
  EXPECT_NEAR(low_hips, 0.496, 0.001);
  EXPECT_NEAR(high_hips, 0.965, 0.001);
  EXPECT_LT(left_toe, 0.05);
  EXPECT_LT(right_toe, 0.05);
  EXPECT_NEAR(left_toe, right_toe, 0.02);
}

}  // namespace
}  // namespace mannequin
