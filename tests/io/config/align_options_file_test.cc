#include "io/config/align_options_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "calib/option_fields.h"
#include "core/error.h"

namespace mannequin {
namespace {

using ::testing::HasSubstr;

TEST(AlignOptionsFile, EmptyFileKeepsDefaults) {
  const AlignOptions o = ParseAlignOptionsFile("align.yaml", "");
  EXPECT_EQ(o.target_sigma, AlignOptions{}.target_sigma);
  EXPECT_EQ(o.loss.kind, RobustLoss::kNone);
}

TEST(AlignOptionsFile, EveryKeyIsRead) {
  const AlignOptions o = ParseAlignOptionsFile("align.yaml", R"(
target_sigma: 0.004
weights: {right_wrist: 0.5, left_ankle: 0}
offset_priors:
  neck: {mean: [-0.025, 0, 0.001], sigma: [0.02, 0.003, 0.01]}
  left_hip: {sigma: [0.004, 0.01, 0.01]}
twist_weight: 0.1
torso_twist_weight: 0.0
scale_segments: true
scale_sigma: 0.1
loss: cauchy
loss_scale: 0.01
max_iterations: 50
axes: {front: -y, up: z}
)");
  EXPECT_EQ(o.target_sigma, 0.004);
  EXPECT_EQ(o.joint_weight[6], 0.5);
  EXPECT_EQ(o.joint_weight[13], 0.0);
  EXPECT_EQ(o.joint_weight[0], 1.0);
  EXPECT_EQ(o.offset_prior_in_body[0].mean, Eigen::Vector3d(-0.025, 0, 0.001));
  EXPECT_EQ(o.offset_prior_in_body[0].sigma, Eigen::Vector3d(0.02, 0.003, 0.01));
  EXPECT_EQ(o.offset_prior_in_body[3].mean, AlignOptions{}.offset_prior_in_body[3].mean);
  EXPECT_EQ(o.offset_prior_in_body[3].sigma, Eigen::Vector3d(0.004, 0.01, 0.01));
  EXPECT_EQ(o.twist_weight, 0.1);
  EXPECT_EQ(o.torso_twist_weight, 0.0);
  EXPECT_TRUE(o.scale_segments);
  EXPECT_EQ(o.scale_sigma, 0.1);
  EXPECT_EQ(o.loss.kind, RobustLoss::kCauchy);
  EXPECT_EQ(o.loss.scale, 0.01);
  EXPECT_EQ(o.solver.max_iterations, 50);
  // front -y, up z: lateral (towards the left) = up x front = +x.
  EXPECT_EQ(o.body_from_mannequin.row(0), Eigen::RowVector3d(0, -1, 0));
  EXPECT_EQ(o.body_from_mannequin.row(1), Eigen::RowVector3d(1, 0, 0));
  EXPECT_EQ(o.body_from_mannequin.row(2), Eigen::RowVector3d(0, 0, 1));
}

// The align options' `axes:` is read by the one axes parser (io/yaml/axes_block.h): the
// front/up spelling, SPEC 5's file axis -> scan axis and the older scan axis -> file axis give
// the same body_from_mannequin, read in that parser's direction (no transpose at the call).
TEST(AlignOptionsFile, AxesInEverySpellingOfTheSharedParser) {
  const Eigen::Matrix3d front_up =
      ParseAlignOptionsFile("align.yaml", "axes: {front: -y, up: z}\n").body_from_mannequin;
  EXPECT_EQ(front_up,
            ParseAlignOptionsFile("align.yaml", "axes: {x: lateral, y: -frontal, z: vertical}\n")
                .body_from_mannequin);
  EXPECT_EQ(front_up,
            ParseAlignOptionsFile("align.yaml", "axes: {frontal: -y, lateral: x, up: z}\n")
                .body_from_mannequin);
  // The scan's frontal direction (-y) is body_from_mannequin's first row.
  EXPECT_EQ(front_up.row(0), Eigen::RowVector3d(0, -1, 0));
}

// Each malformed input fails with the file, its line and the key.
struct Malformed {
  const char* text;
  const char* expect;  // part of the message
};

class AlignOptionsFileMalformed : public ::testing::TestWithParam<Malformed> {};

TEST_P(AlignOptionsFileMalformed, IsAnErrorNamingTheProblem) {
  try {
    ParseAlignOptionsFile("align.yaml", GetParam().text);
    FAIL() << "expected an error for: " << GetParam().text;
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("align.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find(GetParam().expect), std::string::npos) << what;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, AlignOptionsFileMalformed,
    ::testing::Values(
        Malformed{"target_sigma: 0.003\nfoo: 1\n", "unknown key 'foo'"},
        Malformed{"loss: l1\n", "expected none, huber or cauchy"},
        Malformed{"weights: {right_thumb: 1}\n", "unknown joint 'right_thumb'"},
        Malformed{"weights: {neck: -1}\n", ">= 0"},
        Malformed{"weights: {neck: .nan}\n", "weights.neck"},
        Malformed{"offset_priors: {right_knee: {mean: [0, 0, 0]}}\n", "unknown offset joint"},
        Malformed{"offset_priors: {neck: {mean: [0, 0]}}\n", "expected [x, y, z]"},
        Malformed{"offset_priors: {neck: {sigma: [0, 1, 1]}}\n", "sigmas > 0"},
        Malformed{"offset_priors: {neck: {median: [0, 0, 0]}}\n", "unknown key 'median'"},
        Malformed{"axes: {front: x, up: x}\n", "different axes"},
        Malformed{"axes: {front: q, up: z}\n", "expected x, y, z"},
        Malformed{"axes: {front: x}\n", "expected front and up"},
        Malformed{"axes: {x: frontal, y: frontal, z: vertical}\n", "used twice"},
        Malformed{"axes: {x: lateral, y: frontal, z: vertical}\n", "left-handed"},
        Malformed{"axes: [x, z]\n", "axes"}, Malformed{"max_iterations: 2.5\n", "integer"},
        Malformed{"scale_segments: maybe\n", "true or false"},
        Malformed{"loss_scale: 0\n", "loss_scale"}, Malformed{"[1, 2]\n", "expected a map"},
        Malformed{"a: [\n", "YAML syntax error"}));

TEST(AlignOptionsFile, ErrorNamesTheLine) {
  try {
    ParseAlignOptionsFile("align.yaml", "target_sigma: 0.003\n\nloss: l1\n");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.where().field, "loss");
  }
}

// Every registered key round-trips: a value other than the default, written as YAML, read
// back into the struct, reads out as written (the registration and the YAML cannot drift
// apart: a field registered but not read, or read into another member).
TEST(AlignOptionsFile, EveryRegisteredFieldIsReadFromItsKey) {
  const AlignOptions defaults;
  for (const auto& field : AlignOptionFields().fields()) {
    if (!field.InFile() || field.kind == OptionKind::kStructured) continue;
    std::string value;
    switch (field.kind) {
      case OptionKind::kNumber:
      case OptionKind::kLength:
        value = OptionNumberText(std::stod(field.ValueText(defaults)) * 1.5);
        break;
      case OptionKind::kInteger:
        value = std::to_string(std::stoi(field.ValueText(defaults)) + 7);
        break;
      case OptionKind::kBool:
        value = field.ValueText(defaults) == "true" ? "false" : "true";
        break;
      case OptionKind::kChoice:
        value = field.choices.back();
        break;
      case OptionKind::kText:
        value = "other";
        break;
      case OptionKind::kStructured:
        break;
    }
    ASSERT_NE(value, field.ValueText(defaults)) << field.name;
    const AlignOptions read = ParseAlignOptionsFile("align.yaml", field.name + ": " + value + "\n");
    EXPECT_EQ(field.ValueText(read), value) << field.name;
    // Every other field keeps its default.
    for (const auto& other : AlignOptionFields().fields()) {
      if (&other != &field && other.kind != OptionKind::kStructured) {
        EXPECT_EQ(other.ValueText(read), other.ValueText(defaults))
            << field.name << " " << other.name;
      }
    }
  }
}

// The file's keys are the registry's, in the order SPEC's example and the messages list them;
// the flag-only floor is no key.
TEST(AlignOptionFields, KeysAreTheRegisteredNames) {
  EXPECT_EQ(AlignOptionFields().Names(),
            (std::vector<std::string>{"target_sigma", "weights", "offset_priors", "twist_weight",
                                      "torso_twist_weight", "scale_segments", "scale_sigma",
                                      "across_scale_sigma", "floor_weight", "foot_height_sigma",
                                      "loss", "loss_scale", "max_iterations", "axes"}));
  try {
    ParseAlignOptionsFile("align.yaml", "loss: huber\nfloor_height: 0.1\n");
    FAIL() << "floor_height is a flag only";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_EQ(e.where().field, "align options.floor_height");
    EXPECT_THAT(e.problem(), HasSubstr("unknown key 'floor_height'"));
  }
}

// The struct's Check() runs after the keys are set: a value every key accepts alone but the
// struct refuses is an error naming the file.
TEST(AlignOptionsFile, ChecksTheStructAfterTheKeys) {
  try {
    ParseAlignOptionsFile("align.yaml", "loss_scale: -0.5\n");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "align.yaml");
    EXPECT_THAT(e.problem(), HasSubstr("loss_scale must be > 0"));
  }
  try {
    ParseAlignOptionsFile("align.yaml", "max_iterations: 0\n");  // the field's own check
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().field, "max_iterations");
    EXPECT_EQ(e.problem(), "expected an integer >= 1");
  }
}

TEST(AlignOptionFields, FlagsAndHelpComeFromTheRegistration) {
  const auto* loss_scale = AlignOptionFields().Find("loss_scale");
  ASSERT_NE(loss_scale, nullptr);
  EXPECT_EQ(loss_scale->Flag(), "--loss-scale");
  EXPECT_EQ(loss_scale->HelpText(), "Scale of the robust loss (m)");
  const auto* loss = AlignOptionFields().Find("loss");
  ASSERT_NE(loss, nullptr);
  EXPECT_EQ(loss->HelpText(), "Robust loss: none, huber or cauchy");
  const auto& floor = AlignOptionFields().Get("floor_height");
  EXPECT_EQ(floor.Flag(), "--floor");
  EXPECT_TRUE(floor.OnCli());
  EXPECT_FALSE(floor.InFile());
  const auto* weights = AlignOptionFields().Find("weights");  // structured: its own reader
  ASSERT_NE(weights, nullptr);
  EXPECT_FALSE(weights->OnCli());
}

}  // namespace
}  // namespace mannequin
