// The one quality gate (core/quality_gate.h): its comparisons, its outcome and its registered
// fields' checks.
#include "core/quality_gate.h"

#include <gtest/gtest.h>

namespace mannequin {
namespace {

TEST(QualityGate, UnsetLimitsNeverFail) {
  const QualityGate gate;
  EXPECT_FALSE(gate.RmsFails(1e9));
  EXPECT_FALSE(gate.ErrorFails(1e9));
}

TEST(QualityGate, FailsOnlyAboveTheLimit) {
  const QualityGate gate{0.01, 0.02};
  EXPECT_FALSE(gate.RmsFails(0.01));  // at the limit: passes
  EXPECT_TRUE(gate.RmsFails(0.0101));
  EXPECT_FALSE(gate.ErrorFails(0.02));
  EXPECT_TRUE(gate.ErrorFails(0.0201));
}

TEST(QualityGate, ResultPassesOnlyWithNothingFailed) {
  QualityGateResult result;
  result.Decide();
  EXPECT_TRUE(result.passed);
  result.failed.push_back({"right_wrist", 0.03, 12});
  result.Decide();
  EXPECT_FALSE(result.passed);
  result.failed.clear();
  result.rms_failed = true;
  result.Decide();
  EXPECT_FALSE(result.passed);
}

TEST(QualityGate, FieldsAreLengthsAboveZeroRefusingBareMillimetres) {
  const auto& fields = QualityGateFields();
  for (const char* name : {"max_rms", "max_error"}) {
    const auto& field = fields.Get(name);
    EXPECT_EQ(field.kind, OptionKind::kLength) << name;
    QualityGate gate;
    EXPECT_FALSE(field.SetNumber(gate, 0.01).has_value());
    EXPECT_EQ(field.ValueText(gate), "0.01");
    EXPECT_TRUE(field.SetNumber(gate, 0.0).has_value());
    EXPECT_TRUE(field.SetNumber(gate, -0.001).has_value());
    EXPECT_EQ(field.ValueText(gate), "0.01");  // a refused value leaves the field as it was
    ASSERT_TRUE(field.check_bare) << name;
    EXPECT_FALSE(field.check_bare("0.5", 0.5).has_value());
    const auto why = field.check_bare("10", 10.0);
    ASSERT_TRUE(why.has_value());
    EXPECT_NE(why->find("write 10mm"), std::string::npos) << *why;
  }
  EXPECT_EQ(fields.Names(), (std::vector<std::string>{"max_rms", "max_error"}));
}

}  // namespace
}  // namespace mannequin
