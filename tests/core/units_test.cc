#include "core/units.h"

#include <gtest/gtest.h>

#include <numbers>
#include <string>

namespace mannequin {
namespace {

TEST(Units, EveryLengthUnitInEveryCase) {
  for (const LengthUnit& u : kLengthUnits) {
    std::string upper(u.name);
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    std::string mixed(u.name);
    mixed[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(mixed[0])));
    for (const std::string& spelling : {std::string(u.name), upper, mixed, " " + upper + "\t"}) {
      ASSERT_TRUE(MetresPerLengthUnit(spelling).has_value()) << spelling;
      EXPECT_EQ(*MetresPerLengthUnit(spelling), u.metres) << spelling;
    }
    EXPECT_EQ(LengthUnitName(u.metres), u.name);
  }
}

TEST(Units, FactorsAreExact) {
  EXPECT_EQ(*MetresPerLengthUnit("m"), 1.0);
  EXPECT_EQ(*MetresPerLengthUnit("dm"), 0.1);
  EXPECT_EQ(*MetresPerLengthUnit("cm"), 0.01);
  EXPECT_EQ(*MetresPerLengthUnit("mm"), 0.001);
  EXPECT_EQ(*MetresPerLengthUnit("ft"), 0.3048);
}

TEST(Units, InIsTheInchInAnyCase) {
  for (const char* spelling : {"in", "IN", "In", "iN", " in "}) {
    ASSERT_TRUE(MetresPerLengthUnit(spelling).has_value()) << spelling;
    EXPECT_EQ(*MetresPerLengthUnit(spelling), 0.0254) << spelling;
  }
  EXPECT_DOUBLE_EQ(*MetresPerLengthUnit("ft"), 12.0 * *MetresPerLengthUnit("in"));
}

TEST(Units, UnknownNamesAreRefused) {
  for (const char* name : {"", " ", "yd", "inch", "metre", "m m", "km", "mmm", "deg"}) {
    EXPECT_FALSE(MetresPerLengthUnit(name).has_value()) << name;
  }
  for (const char* name : {"", "degree", "grad", "m"}) {
    EXPECT_FALSE(RadiansPerAngleUnit(name).has_value()) << name;
  }
}

TEST(Units, AngleUnitsWithDegrees) {
  EXPECT_EQ(*RadiansPerAngleUnit("rad"), 1.0);
  EXPECT_EQ(*RadiansPerAngleUnit("DEG"), kRadiansPerDegree);
  EXPECT_EQ(*RadiansPerAngleUnit(" Deg "), std::numbers::pi / 180.0);
  EXPECT_NEAR(90.0 * *RadiansPerAngleUnit("deg"), std::numbers::pi / 2, 1e-15);
  EXPECT_NEAR(kDegreesPerRadian * kRadiansPerDegree, 1.0, 1e-15);
}

TEST(Units, PrinterNamesOnlyTableUnits) {
  EXPECT_EQ(LengthUnitName(0.0254 * (1 + 1e-8)), "in");  // a float-stored factor
  EXPECT_EQ(LengthUnitName(0.05644), "");                // CMU units are not a table unit
  EXPECT_EQ(LengthUnitName(0.0), "");
  EXPECT_EQ(LengthUnitNames(), "m, dm, cm, mm, in, ft");
}

}  // namespace
}  // namespace mannequin
