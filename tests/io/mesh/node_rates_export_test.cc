// The node velocity writer on a frame source that is no animator: the point caches (header
// from the steps' data frames, one sample per step) and the text sidecars beside an OBJ
// sequence, each step's pose and velocities asked for once, as the step is written.
#include "io/mesh/node_rates_export.h"

#include <gtest/gtest.h>

#include <string>

#include "io/mesh/point_cache.h"
#include "io/text_reader.h"
#include "tests/io/mesh/sliding_triangle.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::ConstantVelocity;
using testing::SlidingTriangle;
using testing::SlidingTrianglePart;

// PC2 stores floats.
constexpr double kPc2Tolerance = 1e-6;

TEST(NodeRatesExport, WritesCachesAndSidecarsOfAnyFrameSourceStepByStep) {
  const SlidingTriangle frames;
  const ConstantVelocity rates(0.5);
  const std::string dir = testing::TempDir("node_rates_source");
  NodeRatesExportOptions options;
  options.format = AnimationFormat::kObj;
  options.show_progress = false;
  const AnimationExportSummary summary =
      WriteNodeRates(dir, frames, rates, {SlidingTrianglePart()}, options);
  EXPECT_EQ(frames.poses, 3);
  EXPECT_EQ(rates.steps, 3);
  ASSERT_EQ(summary.files.size(), 5u);  // 3 sidecars, positions.pc2, velocities.pc2
  EXPECT_EQ(summary.files[0], dir + "/frame_0010.vel");

  const Pc2Cache velocities = ReadPc2File(dir + "/velocities.pc2");
  EXPECT_EQ(velocities.header.points, 3);
  EXPECT_EQ(velocities.header.samples, 3);
  EXPECT_EQ(velocities.header.start_frame, 10.0f);
  EXPECT_EQ(velocities.header.sample_rate, 2.0f);  // every other data frame
  EXPECT_NEAR(velocities.frames.at(2)(0, 1), 0.5, kPc2Tolerance);
  const Pc2Cache positions = ReadPc2File(dir + "/positions.pc2");
  EXPECT_NEAR(positions.frames.at(2)(0, 1), 3.0, kPc2Tolerance);  // 1 + 2 steps of 1 m

  const std::string sidecar = ReadTextFile(dir + "/frame_0014.vel");
  EXPECT_NE(sidecar.find("data time step 14"), std::string::npos) << sidecar;
  EXPECT_NE(sidecar.find("\ntorso 2 0.500000 0.000000 0.000000\n"), std::string::npos) << sidecar;
}

}  // namespace
}  // namespace mannequin
