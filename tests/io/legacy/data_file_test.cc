// Animation data files (SPEC 4.3) and the rate sidecar beside them (docs/animation_data.md):
// the rate survives a write and a read, the legacy file itself is unchanged by it, a stale or
// malformed sidecar is an error naming it.
#include "io/legacy/data_file.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

ControlPointSeries TwoSteps() {
  ControlPointSeries series;
  series.point_count = 2;
  series.AppendStep({{0, 0, 1}, {0.1, 0, 1}});
  series.AppendStep({{0, 0, 1.1}, {0.1, 0, 1.1}});
  return series;
}

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

TEST(DataFileSidecar, RateSurvivesAWriteAndARead) {
  const std::string dir = testing::TempDir("data_sidecar");
  ControlPointSeries series = TwoSteps();
  series.rate_hz = 120;
  WriteDataFile(dir + "/walk.dat", series);
  ASSERT_TRUE(fs::exists(dir + "/walk.dat.meta"));
  // The legacy file is exactly what it was without a rate: numbers only.
  EXPECT_EQ(ReadTextFile(dir + "/walk.dat"), FormatDataFile(TwoSteps()));
  const ControlPointSeries back = ReadDataFile(dir + "/walk.dat");
  EXPECT_EQ(back.rate_hz, 120);
  EXPECT_EQ(back.StepCount(), 2);
}

TEST(DataFileSidecar, ARatelessSeriesRemovesAStaleSidecar) {
  const std::string dir = testing::TempDir("data_sidecar_none");
  ControlPointSeries series = TwoSteps();
  series.rate_hz = 60;
  WriteDataFile(dir + "/walk.dat", series);
  WriteDataFile(dir + "/walk.dat", TwoSteps());
  EXPECT_FALSE(fs::exists(dir + "/walk.dat.meta"));
  EXPECT_EQ(ReadDataFile(dir + "/walk.dat").rate_hz, 0);
}

TEST(DataFileSidecar, SourceAndFloorSurviveAWriteAndARead) {
  const std::string dir = testing::TempDir("data_sidecar_source");
  ControlPointSeries series = TwoSteps();
  series.source = MotionSource::kMocap;
  series.floor_z = -0.0233;
  WriteDataFile(dir + "/walk.dat", series);  // no rate: the sidecar still carries the source
  ASSERT_TRUE(fs::exists(dir + "/walk.dat.meta"));
  ControlPointSeries back = ReadDataFile(dir + "/walk.dat");
  EXPECT_EQ(back.rate_hz, 0);
  EXPECT_EQ(back.source, MotionSource::kMocap);
  ASSERT_TRUE(back.floor_z.has_value());
  EXPECT_DOUBLE_EQ(*back.floor_z, -0.0233);
  series = TwoSteps();
  series.source = MotionSource::kDh;
  series.rate_hz = 100;
  WriteDataFile(dir + "/walk.dat", series);
  back = ReadDataFile(dir + "/walk.dat");
  EXPECT_EQ(back.source, MotionSource::kDh);
  EXPECT_FALSE(back.floor_z.has_value());
  EXPECT_EQ(back.rate_hz, 100);
  // A legacy file (no sidecar) states no source.
  WriteDataFile(dir + "/walk.dat", TwoSteps());
  EXPECT_EQ(ReadDataFile(dir + "/walk.dat").source, MotionSource::kUnknown);
}

TEST(DataFileSidecar, StaleOrMalformedSidecarsAreErrors) {
  const std::string dir = testing::TempDir("data_sidecar_bad");
  WriteDataFile(dir + "/walk.dat", TwoSteps());
  struct Case {
    std::string text;
    std::string message;
  };
  for (const Case& c :
       {Case{"rate_hz: 100\nsteps: 3\n", "says 3 time steps"}, Case{"rate_hz: 0\n", "above 0"},
        Case{"rate_hz: fast\n", "rate_hz"}, Case{"rate: 100\n", "unknown key"},
        Case{"rate_hz 100\n", "key: value"}, Case{"source: vicon\n", "expected dh or mocap"},
        Case{"floor_z: low\n", "floor_z"}}) {
    Write(dir + "/walk.dat.meta", c.text);
    try {
      ReadDataFile(dir + "/walk.dat");
      ADD_FAILURE() << "no error for " << c.text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("walk.dat.meta"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
  Write(dir + "/walk.dat.meta", "# comment\nrate_hz: 59.94\nsteps: 2\n");
  EXPECT_DOUBLE_EQ(ReadDataFile(dir + "/walk.dat").rate_hz, 59.94);
}

}  // namespace
}  // namespace mannequin
