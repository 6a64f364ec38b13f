#include "io/axis_name.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

namespace mannequin {
namespace {

TEST(SignedAxis, ParsesEveryNameWithAndWithoutASign) {
  const char* names[] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    for (const std::string prefix : {"", "+", "-"}) {
      const auto axis = ParseSignedAxis(prefix + names[k]);
      ASSERT_TRUE(axis.has_value()) << prefix << names[k];
      EXPECT_EQ(axis->index, k);
      EXPECT_EQ(axis->sign, prefix == "-" ? -1 : 1);
      EXPECT_EQ(axis->Direction(), axis->sign * Eigen::Vector3d::Unit(k));
    }
  }
  EXPECT_EQ(ParseSignedAxis(" -Y ")->index, 1);  // case and white space are ignored
  EXPECT_EQ(ParseSignedAxis(" -Y ")->sign, -1);
}

TEST(SignedAxis, TakesTheNamesOfAnotherFrame) {
  constexpr std::array<std::string_view, 3> scan = {"frontal", "lateral", "vertical"};
  const auto axis = ParseSignedAxis("-lateral", scan);
  ASSERT_TRUE(axis.has_value());
  EXPECT_EQ(axis->index, 1);
  EXPECT_EQ(axis->sign, -1);
  EXPECT_FALSE(ParseSignedAxis("x", scan).has_value());
}

TEST(SignedAxis, RefusesWhatIsNoAxis) {
  for (const char* bad : {"", "+", "-", "w", "xy", "--x", "+-y", "x-", "1", "-", "z z"}) {
    EXPECT_FALSE(ParseSignedAxis(bad).has_value()) << "'" << bad << "'";
  }
}

TEST(ScanFromFrontUp, RowsAreFrontLeftUp) {
  // MakeHuman: y up, z front -> scan x = input z, scan y = input x (y x z), scan z = input y.
  const Eigen::Matrix3d m = ScanFromFrontUp(Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(m * Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX());
  EXPECT_EQ(m * Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY());
  EXPECT_EQ(m * Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ());
  EXPECT_DOUBLE_EQ(m.determinant(), 1.0);
  // The scan's own axes (front x, up z) give the identity.
  EXPECT_EQ(ScanFromFrontUp(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()),
            Eigen::Matrix3d::Identity());
}

}  // namespace
}  // namespace mannequin
