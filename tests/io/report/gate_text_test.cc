// The gate outcome (core/quality_gate.h) as calibrate and ik print it: the texts their reports'
// gate.failed and their messages have always had.
#include <gtest/gtest.h>

#include "io/report/calibrate_report.h"
#include "io/report/ik_report.h"

namespace mannequin {
namespace {

TEST(GateText, CalibrateNamesTheFrameOnlyWhenGiven) {
  EXPECT_EQ(CalibrateGateFailureText({"right_wrist", 0.031, std::nullopt}),
            "right_wrist 0.031000 m");
  EXPECT_EQ(CalibrateGateFailureText({"right_wrist", 0.031, 3}), "frame 3 right_wrist 0.031000 m");
}

TEST(GateText, IkNamesTheWorstFrame) {
  EXPECT_EQ(IkGateFailureText({"left_knee", 0.031, 12}), "left_knee 0.0310 m at frame 12");
}

}  // namespace
}  // namespace mannequin
