#include "io/mocap/trc_reader.h"

#include <gtest/gtest.h>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

std::string SmallTrc(const std::string& frames_value, const std::string& rows) {
  return "PathFileType\t4\t(X/Y/Z)\tsmall.trc\n"
         "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame\t"
         "OrigNumFrames\n"
         "60.00\t60.00\t" +
         frames_value +
         "\t2\tmm\t60.00\t1\t2\n"
         "Frame#\tTime\tA\t\t\tB\t\t\n"
         "\t\tX1\tY1\tZ1\tX2\tY2\tZ2\n"
         "\n" +
         rows;
}

TEST(TrcReader, ReadsHeaderLabelsAndBlankCellsAsMissing) {
  const MocapRecording rec =
      ParseTrc("small.trc", SmallTrc("2", "1\t0.0\t1\t2\t3\t4\t5\t6\n2\t0.0167\t7\t8\t9\t\t\t\n"));
  EXPECT_EQ(rec.format, "trc");
  EXPECT_EQ(rec.frame_count, 2);
  EXPECT_DOUBLE_EQ(rec.rate_hz, 60.0);
  EXPECT_EQ(rec.units, "mm");
  EXPECT_DOUBLE_EQ(rec.metres_per_unit, 0.001);
  EXPECT_EQ(rec.labels, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(rec.At(0, 1), Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(rec.At(1, 0), Eigen::Vector3d(7, 8, 9));
  EXPECT_FALSE(rec.IsMissing(1, 0));
  EXPECT_TRUE(rec.IsMissing(1, 1));
}

TEST(TrcReader, RejectsMalformedInputNamingTheLine) {
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      ParseTrc("bad.trc", text);
      ADD_FAILURE() << "no error, expected one mentioning '" << needle << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("bad.trc"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  const std::string row = "1\t0.0\t1\t2\t3\t4\t5\t6\n";
  expect_error("", "PathFileType");
  expect_error("garbage\n", "PathFileType");
  expect_error(SmallTrc("1", "1\t0.0\t1\t2\tinf\t4\t5\t6\n"), "A Z");  // non-finite
  expect_error(SmallTrc("1", "1\t0.0\t1\t2\tabc\t4\t5\t6\n"), "A Z");  // garbage
  expect_error(SmallTrc("1", "1\t0.0\t1\t2\t3\t4\t5\t6\t7\n"), "cells");
  expect_error(SmallTrc("x", row), "NumFrames");
  expect_error(SmallTrc("1", "1\t0.0\t1\t2\t3\t4\t5\t6\n") + "1\n", "Frame# and Time");
}

// OpenSim's own files separate the header values by two tabs and print counts as "100.0":
// read as OpenSim reads them (blanks and tabs collapse; an integral number is a count).
TEST(TrcReader, HeaderValuesAsOpenSimWritesThem) {
  const std::string row = "1\t0.0\t1\t2\t3\t4\t5\t6\n";
  std::string text = SmallTrc("1.0", row);
  const std::string values = "60.00\t60.00\t1.0\t2\tmm";
  text.replace(text.find(values), values.size(), "60.00\t\t60.00\t\t1.0\t\t2.0\t\tmm\t");
  const MocapRecording rec = ParseTrc("opensim.trc", text);
  EXPECT_EQ(rec.frame_count, 1);
  EXPECT_EQ(rec.units, "mm");
  EXPECT_EQ(rec.labels, (std::vector<std::string>{"A", "B"}));
  EXPECT_EQ(rec.At(0, 1), Eigen::Vector3d(4, 5, 6));
  // Malformed: a count that is not whole, or not a number, names the field.
  for (const char* bad : {"1.5", "1e400", "one"}) {
    try {
      ParseTrc("bad.trc", SmallTrc(bad, row));
      ADD_FAILURE() << bad;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("NumFrames"), std::string::npos) << e.what();
    }
  }
}

// Header counts that disagree with the rows are read as the rows say, with one warning each
// naming the header line; a huge NumFrames allocates nothing.
TEST(TrcReader, HeaderCountsThatDisagreeWarn) {
  const std::string row = "1\t0.0\t1\t2\t3\t4\t5\t6\n";
  struct Case {
    std::string text;
    int frames;
    std::string warning;
  };
  std::string markers = SmallTrc("1", row);
  markers.replace(markers.find("\t2\tmm"), 5, "\t3\tmm");
  for (const Case& c :
       {Case{SmallTrc("2", row), 1, "small.trc:3: NumFrames: NumFrames is 2 but the file holds 1"},
        Case{SmallTrc("1", row + row), 2, "NumFrames is 1 but the file holds 2 frame rows"},
        Case{SmallTrc("99999999999", row), 1, "NumFrames is 99999999999"},
        Case{markers, 1, "small.trc:3: NumMarkers: NumMarkers is 3 but the marker name row"}}) {
    std::vector<std::string> warnings;
    const MocapRecording rec = ParseTrc("small.trc", c.text, &warnings);
    EXPECT_EQ(rec.frame_count, c.frames);
    EXPECT_EQ(rec.LabelCount(), 2);
    ASSERT_EQ(warnings.size(), 1u) << c.warning;
    EXPECT_NE(warnings[0].find(c.warning), std::string::npos) << warnings[0];
  }
}

// Header field names in any case; rows that end before the last marker read it as missing.
TEST(TrcReader, UnitsInAnyCaseAndShortRows) {
  for (const char* name : {"UNITS", "units", "Units"}) {
    std::string text = SmallTrc("1", "1\t0.0\t1\t2\t3\n");
    text.replace(text.find("Units"), 5, name);
    std::vector<std::string> warnings;
    const MocapRecording rec = ParseTrc("case.trc", text, &warnings);
    EXPECT_EQ(rec.units, "mm") << name;
    EXPECT_DOUBLE_EQ(rec.metres_per_unit, 0.001);
    EXPECT_TRUE(warnings.empty());
    EXPECT_FALSE(rec.IsMissing(0, 0));
    EXPECT_TRUE(rec.IsMissing(0, 1));
  }
}

// Real data: OpenSim Gait2354 marker files (../shared/data/opensim, mm, +Y up). Values
// checked independently with a Python reader; lengths are anatomical and constant in a static
// trial.
TEST(TrcReader, OpenSimStaticTrial) {
  const std::string path = testing::SharedDataPath("opensim/subject01_static.trc");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  const MocapRecording rec = ReadTrcFile(path);
  EXPECT_EQ(rec.frame_count, 300);
  EXPECT_DOUBLE_EQ(rec.rate_hz, 60.0);
  EXPECT_EQ(rec.units, "mm");
  ASSERT_EQ(rec.LabelCount(), 49);
  EXPECT_EQ(rec.labels.front(), "R.ASIS");
  EXPECT_EQ(rec.labels.back(), "Top.Head");
  for (int l = 0; l < rec.LabelCount(); ++l) EXPECT_EQ(rec.MissingFrameCount(l), 0);
  auto at = [&](int f, const char* label) {
    const auto i = rec.LabelIndex(label);
    EXPECT_TRUE(i) << label;
    return i ? rec.At(f, *i) : Eigen::Vector3d::Zero();
  };
  EXPECT_EQ(at(0, "R.ASIS"), Eigen::Vector3d(608.66431, 1072.71313, 157.44215));
  EXPECT_EQ(at(299, "V.Sacral"), Eigen::Vector3d(404.8075, 1079.49463, 36.59144));
  // Subject 1803.4 mm tall: the top of the head stands 1.81 m up (+Y), facing +X (toes in front
  // of heels), right side +Z (R.ASIS at larger z than L.ASIS).
  EXPECT_NEAR(at(0, "Top.Head").y(), 1814.4, 0.1);
  EXPECT_GT(at(0, "R.Toe.Tip").x(), at(0, "R.Heel").x() + 200.0);
  EXPECT_GT(at(0, "R.ASIS").z(), at(0, "L.ASIS").z() + 200.0);
  // Shank (mid knee epicondyles to mid malleoli): right 442.7-443.5 mm, left 425.2-425.8 mm
  // over the 300 frames; constant within 1 mm (a static trial, skin markers).
  for (const auto& [knee_lat, knee_med, ankle_lat, ankle_med, expected] :
       {std::tuple{"R.Knee.Lat", "R.Knee.Med", "R.Ankle.Lat", "R.Ankle.Med", 443.1},
        std::tuple{"L.Knee.Lat", "L.Knee.Med", "L.Ankle.Lat", "L.Ankle.Med", 425.5}}) {
    for (int f = 0; f < rec.frame_count; ++f) {
      const Eigen::Vector3d knee = 0.5 * (at(f, knee_lat) + at(f, knee_med));
      const Eigen::Vector3d ankle = 0.5 * (at(f, ankle_lat) + at(f, ankle_med));
      ASSERT_NEAR((knee - ankle).norm(), expected, 0.5) << knee_lat << " frame " << f;
    }
  }
}

TEST(TrcReader, OpenSimWalkingTrial) {
  const std::string path = testing::SharedDataPath("opensim/subject01_walk1.trc");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  const MocapRecording rec = ReadTrcFile(path);
  EXPECT_EQ(rec.frame_count, 151);
  EXPECT_DOUBLE_EQ(rec.rate_hz, 60.0);
  EXPECT_EQ(rec.LabelCount(), 41);
  // The pelvis is rigid: the ASIS stay 259.8-263.5 mm apart (skin markers, 4 mm).
  const int r = *rec.LabelIndex("R.ASIS"), l = *rec.LabelIndex("L.ASIS");
  for (int f = 0; f < rec.frame_count; ++f) {
    const double d = (rec.At(f, r) - rec.At(f, l)).norm();
    ASSERT_GT(d, 259.5);
    ASSERT_LT(d, 264.0);
  }
}

}  // namespace
}  // namespace mannequin
