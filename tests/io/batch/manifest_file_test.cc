#include "io/batch/manifest_file.h"

#include <gtest/gtest.h>

#include <cctype>
#include <string>

#include "core/error.h"
#include "io/mesh/animation_export_fields.h"
#include "retarget/option_fields.h"

namespace mannequin {
namespace {

// animate's keys as the CLI's registrations give them (workflows/batch_steps.h binds every
// step; this floor's tests read animate's alone).
const BatchStepKeys& AnimateKeys() {
  static const BatchStepKeys keys = [] {
    BatchStepKeys k;
    k["animate"].Add(AnimationExportOptionFields()).Add(AnimationOptionFields());
    return k;
  }();
  return keys;
}

const char* kGood = R"(output: out
steps: [animate, align, control-points]
gates: {max_rms: 0.01, max_error: 0.02}
animate: {format: obj, stride: 2}
align: {args: [--loss, huber]}
subjects:
  - {name: fixture, mannequin: fixtures/mannequin, model: dh/full_body.yaml, stature: 1.75}
motions:
  - {name: walk, angles: dh/walking.angles}
  - {name: cmu, mocap: /abs/131_01.bvh, map: maps/cmu.yaml, args: [--gaps, "fill:5"]}
)";

TEST(ManifestFile, ParsesEveryFieldAndResolvesRelativePaths) {
  const BatchManifest m = ParseManifest("m.yaml", kGood, "/base", AnimateKeys());
  EXPECT_EQ(m.output, "/base/out");
  EXPECT_EQ(m.steps,
            (std::vector<std::string>{"control-points", "align", "animate"}));  // fixed order
  ASSERT_TRUE(m.gates.max_rms.has_value());
  EXPECT_DOUBLE_EQ(*m.gates.max_rms, 0.01);
  EXPECT_DOUBLE_EQ(*m.gates.max_error, 0.02);
  EXPECT_EQ(m.animate_format, "obj");
  EXPECT_EQ(m.animate_stride, 2);
  EXPECT_EQ(m.FlagsOf("align"), (std::vector<std::string>{"--loss", "huber"}));
  ASSERT_EQ(m.subjects.size(), 1u);
  EXPECT_EQ(m.subjects[0].mannequin, "/base/fixtures/mannequin");
  EXPECT_EQ(m.subjects[0].model, "/base/dh/full_body.yaml");
  EXPECT_DOUBLE_EQ(*m.subjects[0].stature, 1.75);
  ASSERT_EQ(m.motions.size(), 2u);
  EXPECT_EQ(m.motions[0].kind, MotionKind::kAngles);
  EXPECT_EQ(m.motions[1].kind, MotionKind::kMocap);
  EXPECT_EQ(m.motions[1].path, "/abs/131_01.bvh");
  EXPECT_EQ(m.motions[1].control_point_args, (std::vector<std::string>{"--gaps", "fill:5"}));
}

// One motion retargeted to every subject: the retarget step and its extra flags.
TEST(ManifestFile, ParsesTheRetargetStepAndItsArgs) {
  const BatchManifest m = ParseManifest("m.yaml", R"(steps: [render, retarget, segment]
retarget: {args: [--feet, free]}
subjects:
  - {name: mh, mesh: base.obj, landmarks: default.mhskel}
  - {name: fixture, mannequin: fixtures/mannequin}
motions:
  - {name: cmu, mocap: /abs/131_01.bvh, map: cmu}
)",
                                        "/base");
  EXPECT_EQ(m.steps, (std::vector<std::string>{"segment", "retarget", "render"}));
  EXPECT_EQ(m.FlagsOf("retarget"), (std::vector<std::string>{"--feet", "free"}));
}

// Each malformed manifest must fail with the file name, the 1-based line of the culprit and
// the field in the message.
struct MalformedCase {
  const char* what;
  const char* text;
  const char* expected;  // part of the message
};

class ManifestMalformed : public ::testing::TestWithParam<MalformedCase> {};

TEST_P(ManifestMalformed, IsRejectedWithLineAndField) {
  const MalformedCase& c = GetParam();
  try {
    ParseManifest("bad.yaml", c.text, "/base", AnimateKeys());
    FAIL() << c.what << ": expected Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(c.expected), std::string::npos)
        << c.what << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ManifestMalformed,
    ::testing::Values(
        MalformedCase{"unknown top key", "steps: [align]\nsubject: []\n",
                      "bad.yaml:2: manifest.subject"},
        MalformedCase{"unknown step", "steps: [align, dance]\n", "unknown step 'dance'"},
        MalformedCase{"unknown retarget key", "steps: [retarget]\nretarget: {feet: free}\n",
                      "bad.yaml:2: retarget.feet"},
        MalformedCase{"repeated key", "steps: [align]\nsteps: [fk]\n",
                      "bad.yaml:2: manifest: duplicate key 'steps'"},
        MalformedCase{"no steps", "subjects: []\n", "bad.yaml:1: steps"},
        MalformedCase{"no subjects", "steps: [align]\nmotions: [{name: a, data: x.dat}]\n",
                      "subjects"},
        MalformedCase{
            "subject both kinds",
            "steps: [align]\nsubjects:\n  - {name: s, mannequin: m, mesh: b.obj, landmarks: l}\n"
            "motions: [{name: a, data: x.dat}]\n",
            "bad.yaml:3: subjects.s"},
        MalformedCase{"unknown subject key",
                      "steps: [align]\nsubjects:\n  - {name: s, mannequin: m, height: 2}\n"
                      "motions: [{name: a, data: x.dat}]\n",
                      "subjects[].height"},
        MalformedCase{
            "duplicate subject",
            "steps: [align]\nsubjects:\n  - {name: s, mannequin: m}\n  - {name: s, mannequin: n}\n"
            "motions: [{name: a, data: x.dat}]\n",
            "bad.yaml:4: subjects.s: duplicate"},
        MalformedCase{"name with slash",
                      "steps: [align]\nsubjects:\n  - {name: a/b, mannequin: m}\nmotions: [{name: "
                      "a, data: x}]\n",
                      "subjects[].name"},
        MalformedCase{"mocap without map",
                      "steps: [align]\nsubjects: [{name: s, mannequin: m}]\nmotions:\n  - {name: "
                      "a, mocap: x.c3d}\n",
                      "motions.a.map"},
        MalformedCase{"non-finite gate", "steps: [align]\ngates: {max_rms: .nan}\n",
                      "gates.max_rms"},
        MalformedCase{"negative gate", "steps: [align]\ngates: {max_error: -0.01}\n",
                      "bad.yaml:2: gates.max_error: a residual gate must be > 0"},
        MalformedCase{"gate in millimetres", "steps: [align]\ngates: {max_rms: 10}\n",
                      "probably meant in millimetres"},
        MalformedCase{"bad stride", "steps: [align]\nanimate: {stride: 0}\n", "animate.stride"},
        MalformedCase{"bad format", "steps: [align]\nanimate: {format: fbx}\n", "animate.format"},
        MalformedCase{"not yaml", "steps: [align\n", "bad.yaml:"},
        MalformedCase{"not a map", "- a\n- b\n", "bad.yaml:1: manifest"}),
    [](const ::testing::TestParamInfo<MalformedCase>& info) {
      std::string name = info.param.what;
      for (char& ch : name) {
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      }
      return name;
    });

// Without a step's registrations its block takes `args` alone.
TEST(ManifestFile, BlocksWithoutRegistrationsTakeArgsAlone) {
  const char* text = R"(steps: [align]
gates: {max_rms: 0.01, max_error: 0.02}
align: {args: [--loss, huber]}
subjects: [{name: s, mannequin: m}]
motions: [{name: a, data: x.dat}]
)";
  const BatchManifest m = ParseManifest("m.yaml", text, "/base");
  EXPECT_DOUBLE_EQ(*m.gates.max_rms, 0.01);
  EXPECT_EQ(m.FlagsOf("align"), (std::vector<std::string>{"--loss", "huber"}));
  EXPECT_THROW(ParseManifest("m.yaml", "steps: [align]\nalign: {loss: huber}\n", "/base"), Error);
}

TEST(ManifestFile, MissingFileNamesThePath) {
  try {
    ReadManifestFile("/nonexistent/manifest.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/manifest.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace mannequin
