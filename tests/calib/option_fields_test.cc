#include "calib/option_fields.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "core/option_registry.h"
#include "kinematics/calibration_settings_fields.h"

namespace mannequin {
namespace {

// The registries read the struct's own defaults through their accessors: nothing to drift.
// Pinned here so that a default changed in the struct is a change a reviewer sees.
TEST(OptionFields, DefaultsAreTheStructs) {
  const AlignOptions align;
  EXPECT_EQ(AlignOptionFields().Get("target_sigma").ValueText(align), "0.003");
  EXPECT_EQ(AlignOptionFields().Get("scale_segments").ValueText(align), "false");
  EXPECT_EQ(AlignOptionFields().Get("loss").ValueText(align), "none");
  EXPECT_EQ(AlignOptionFields().Get("loss_scale").ValueText(align), "0.02");
  EXPECT_EQ(AlignOptionFields().Get("max_iterations").ValueText(align),
            std::to_string(align.solver.max_iterations));
  EXPECT_EQ(AlignOptionFields().Get("floor_height").ValueText(align), "");  // unset
  const IkOptions ik;
  EXPECT_EQ(IkOptionFields().Get("max_iterations").ValueText(ik),
            std::to_string(ik.solver.max_iterations));  // IkOptions' own 20, not Solver's 100
  EXPECT_EQ(IkOptionFields().Get("use_limits").ValueText(ik), "true");
}

// An included registry (LossOptions) reads and writes the member it is reached through.
TEST(OptionFields, IncludedFieldsReachTheMember) {
  IkOptions ik;
  const auto& loss = IkOptionFields().Get("loss");
  ASSERT_TRUE(loss.choose(ik, "cauchy"));
  EXPECT_EQ(ik.loss.kind, RobustLoss::kCauchy);
  EXPECT_FALSE(loss.choose(ik, "l1"));
  EXPECT_EQ(ik.loss.kind, RobustLoss::kCauchy);
  IkOptionFields().Get("loss_scale").number(ik) = 0.05;
  EXPECT_EQ(ik.loss.scale, 0.05);
  AlignOptions align;
  AlignOptionFields().Get("max_iterations").integer(align) = 7;
  EXPECT_EQ(align.solver.max_iterations, 7);
}

TEST(OptionFields, ChecksRefuseWithAReason) {
  const auto& iterations = SolverOptionFields().Get("max_iterations");
  EXPECT_FALSE(iterations.check(5).has_value());
  EXPECT_EQ(iterations.check(0).value_or(""), "expected an integer >= 1");
  EXPECT_TRUE(iterations.check(2.5).has_value());
  EXPECT_TRUE(SolverOptionFields().Get("function_tolerance").check(0.0).has_value());
}

// Only the given fields of an override replace the options' values.
TEST(OptionOverrides, ApplyOnlyWhatWasGiven) {
  OptionOverrides<AlignOptions> given;
  given.values.target_sigma = 1.0;  // set but not given: no effect
  given.Give("loss_scale").loss.scale = 0.07;
  given.Give("floor_height").floor_height = 0.25;
  given.Give("loss_scale");  // once
  EXPECT_EQ(given.given.size(), 2u);
  AlignOptions options;
  options.target_sigma = 0.004;
  given.ApplyTo(AlignOptionFields(), options);
  EXPECT_EQ(options.target_sigma, 0.004);
  EXPECT_EQ(options.loss.scale, 0.07);
  ASSERT_TRUE(options.floor_height.has_value());
  EXPECT_EQ(*options.floor_height, 0.25);
  EXPECT_TRUE(given.IsGiven("floor_height"));
  EXPECT_FALSE(given.IsGiven("loss"));
}

TEST(OptionRegistry, RefusesProgrammingErrors) {
  struct Toy {
    double a = 1.0;
  };
  OptionRegistry<Toy> r;
  r.Number("a", "m", "A", [](Toy& t) -> double& { return t.a; });
  EXPECT_THROW(r.Number("a", "m", "again", [](Toy& t) -> double& { return t.a; }),
               std::logic_error);
  EXPECT_THROW(r.Get("b"), std::logic_error);
  r.Structured("s", "A map");
  OptionOverrides<Toy> given;
  given.Give("s");
  Toy toy;
  EXPECT_THROW(given.ApplyTo(r, toy), std::logic_error);  // a structured key has no flag
  EXPECT_EQ(r.Get("a").Flag(), "--a");
  EXPECT_EQ(r.Get("a").HelpText(), "A (m)");
}

// fixed_origin and neutral are the negations of fit_translation and fit_posture: the option
// reads "false" by default and setting it clears the member.
TEST(OptionFields, NegatedBoolsClearTheirMember) {
  LinkLengthOptions solve;
  const auto& fixed = LinkLengthOptionFields().Get("fixed_origin");
  EXPECT_EQ(fixed.ValueText(solve), "false");
  fixed.SetYes(solve, true);
  EXPECT_FALSE(solve.fit_translation);
  EXPECT_TRUE(solve.fit_posture);
  OptionOverrides<LinkLengthOptions> given;
  LinkLengthOptionFields().Get("neutral").SetYes(given.Give("neutral"), true);
  given.ApplyTo(LinkLengthOptionFields(), solve);
  EXPECT_FALSE(solve.fit_posture);
}

TEST(OptionFields, CalibrationSettingsOverTheModelFile) {
  DhCalibrationSettings settings;
  settings.stature = 1.6;  // the model file's
  OptionOverrides<DhCalibrationSettings> given;
  given.Give("symmetry_weight").symmetry_weight = 0.5;
  given.ApplyTo(CalibrationSettingFields(), settings);
  EXPECT_EQ(settings.symmetry_weight, 0.5);
  ASSERT_TRUE(settings.stature.has_value());
  EXPECT_EQ(*settings.stature, 1.6);  // not given: the file's stays
  EXPECT_EQ(CalibrationSettingFields().Get("stature").Flag(), "--stature");
  EXPECT_EQ(CalibrationSettingFields().Get("stature").ValueText(DhCalibrationSettings{}), "");
}

}  // namespace
}  // namespace mannequin
