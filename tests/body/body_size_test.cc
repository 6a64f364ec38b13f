// The one stature rule: usual, unusual (a warning) and implausible (refused) statures.
#include "body/body_size.h"

#include <gtest/gtest.h>

#include <limits>

#include "core/error.h"

namespace mannequin {
namespace {

TEST(StatureRule, UsualUnusualAndImplausible) {
  EXPECT_EQ(JudgeStature(1.75), StatureVerdict::kUsual);
  EXPECT_EQ(JudgeStature(1.0), StatureVerdict::kUnusual);
  EXPECT_EQ(JudgeStature(2.5), StatureVerdict::kUnusual);
  EXPECT_EQ(JudgeStature(0.29), StatureVerdict::kImplausible);  // SMPL read with z up
  EXPECT_EQ(JudgeStature(5.1), StatureVerdict::kImplausible);
  EXPECT_EQ(JudgeStature(std::numeric_limits<double>::quiet_NaN()), StatureVerdict::kImplausible);
  StatureRule bad;
  bad.usual_min = 3.0;
  EXPECT_THROW(JudgeStature(1.75, bad), Error);
}

TEST(StatureRule, HeightAlongZ) {
  Mesh m;
  m.nodes = {{0, 0, -1.0}, {5, 5, 0.8}};
  EXPECT_DOUBLE_EQ(HeightAlongZ(m), 1.8);
  EXPECT_EQ(HeightAlongZ(Mesh{}), 0.0);
}

}  // namespace
}  // namespace mannequin
