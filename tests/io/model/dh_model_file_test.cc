// DH model files (SPEC 5): validation with file:line, and the writer's round trip.
#include "io/model/dh_model_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "kinematics/calibration_settings_fields.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::testing::HasSubstr;

constexpr const char* kMinimal = R"(name: tiny
dofs:
  - {name: base_tz, type: prismatic, d: 0.5, a: 0, alpha: 1.5, theta: 0}
  - {name: hip, type: revolute, d: 0, a: 0.4, alpha: 0, theta: 0.1}
control_points:
  right_hip: {dof: hip, offset: [0, 0, 0]}
)";

// Parses `text` expecting an Error; returns it.
Error ParseError(const std::string& text) {
  try {
    ParseDhModel("m.yaml", text);
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected an Error for:\n" << text;
  return Error("no error");
}

void ExpectSameModel(const DhModel& a, const DhModel& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.convention, b.convention);
  EXPECT_EQ(a.scan_from_model, b.scan_from_model);
  ASSERT_EQ(a.DofCount(), b.DofCount());
  for (int i = 0; i < a.DofCount(); ++i) {
    const DhDof& x = a.dofs[i];
    const DhDof& y = b.dofs[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent) << x.name;
    EXPECT_EQ(x.type, y.type) << x.name;
    // Bit-exact: the writer prints shortest round-trip representations.
    EXPECT_EQ(x.d, y.d) << x.name;
    EXPECT_EQ(x.a, y.a) << x.name;
    EXPECT_EQ(x.alpha, y.alpha) << x.name;
    EXPECT_EQ(x.theta, y.theta) << x.name;
    ASSERT_EQ(x.limits.has_value(), y.limits.has_value()) << x.name;
    if (x.limits) {
      EXPECT_EQ(x.limits->lower, y.limits->lower);
      EXPECT_EQ(x.limits->upper, y.limits->upper);
    }
  }
  ASSERT_EQ(a.control_points.size(), b.control_points.size());
  for (std::size_t i = 0; i < a.control_points.size(); ++i) {
    EXPECT_EQ(a.control_points[i].name, b.control_points[i].name);
    EXPECT_EQ(a.control_points[i].dof, b.control_points[i].dof);
    EXPECT_EQ(a.control_points[i].offset_in_dof, b.control_points[i].offset_in_dof);
  }
  ASSERT_EQ(a.calibration.has_value(), b.calibration.has_value());
  if (a.calibration) {
    const auto& c = *a.calibration;
    const auto& d = *b.calibration;
    EXPECT_EQ(c.free, d.free);
    ASSERT_EQ(c.ratio_priors.size(), d.ratio_priors.size());
    for (std::size_t i = 0; i < c.ratio_priors.size(); ++i) {
      EXPECT_EQ(c.ratio_priors[i].lengths, d.ratio_priors[i].lengths);
      EXPECT_EQ(c.ratio_priors[i].ratios, d.ratio_priors[i].ratios);
      EXPECT_EQ(c.ratio_priors[i].weight, d.ratio_priors[i].weight);
    }
    ASSERT_EQ(c.symmetry.size(), d.symmetry.size());
    for (std::size_t i = 0; i < c.symmetry.size(); ++i) {
      EXPECT_EQ(c.symmetry[i].right_dof, d.symmetry[i].right_dof);
      EXPECT_EQ(c.symmetry[i].left_dof, d.symmetry[i].left_dof);
    }
    EXPECT_EQ(c.symmetry_weight, d.symmetry_weight);
    EXPECT_EQ(c.stature, d.stature);
    EXPECT_EQ(c.stature_weight, d.stature_weight);
  }
  EXPECT_EQ(a.evaluation_order, b.evaluation_order);
}

TEST(DhModelFile, ReadsMinimalModelWithDefaults) {
  const DhModel m = ParseDhModel("m.yaml", kMinimal);
  EXPECT_EQ(m.name, "tiny");
  EXPECT_EQ(m.convention, DhConvention::kStandard);  // omitted = standard (SPEC 5)
  EXPECT_EQ(m.scan_from_model, DhModel::DefaultScanFromModel());
  ASSERT_EQ(m.DofCount(), 2);
  EXPECT_EQ(m.dofs[0].parent, -1);
  EXPECT_EQ(m.dofs[1].parent, 0);  // parent omitted = previous DOF
  EXPECT_EQ(m.dofs[0].type, DofType::kPrismatic);
  EXPECT_DOUBLE_EQ(m.dofs[1].theta, 0.1);
  ASSERT_EQ(m.control_points.size(), 1u);
  EXPECT_EQ(m.control_points[0].dof, 1);
  EXPECT_TRUE(m.finalized());
}

TEST(DhModelFile, ModifiedConventionMustBeDeclaredAndSpelledExactly) {
  std::string text = kMinimal;
  text.insert(text.find("dofs:"), "convention: modified\n");
  EXPECT_EQ(ParseDhModel("m.yaml", text).convention, DhConvention::kModified);
  for (const char* wrong : {"craig", "Modified", "dh", "\"\""}) {
    std::string bad = kMinimal;
    bad.insert(bad.find("dofs:"), std::string("convention: ") + wrong + "\n");
    const Error e = ParseError(bad);
    EXPECT_EQ(e.where().line, 2) << wrong;
    EXPECT_THAT(e.problem(), HasSubstr("'standard' or 'modified'")) << wrong;
  }
  // Conventions are never mixed: there is no per-DOF convention.
  std::string mixed = kMinimal;
  mixed.replace(mixed.find("theta: 0.1}"), 11, "theta: 0.1, convention: modified}");
  const Error e = ParseError(mixed);
  EXPECT_EQ(e.where().line, 4);
  EXPECT_THAT(e.problem(), HasSubstr("unknown key 'convention'"));
}

TEST(DhModelFile, UnknownKeysAreErrorsWithTheirLine) {
  std::string top = kMinimal;
  top.insert(top.find("dofs:"), "units: m\n");
  Error e = ParseError(top);
  EXPECT_EQ(e.where().line, 2);
  EXPECT_THAT(e.problem(), HasSubstr("unknown key 'units'"));

  std::string in_dof = kMinimal;
  in_dof.replace(in_dof.find("a: 0.4"), 6, "length: 0.4");
  e = ParseError(in_dof);
  EXPECT_EQ(e.where().line, 4);
  EXPECT_THAT(e.problem(), HasSubstr("unknown key 'length'"));

  std::string in_point = kMinimal;
  in_point.replace(in_point.find("offset:"), 7, "ofset:");
  e = ParseError(in_point);
  EXPECT_EQ(e.where().line, 6);
  EXPECT_THAT(e.problem(), HasSubstr("unknown key 'ofset'"));

  std::string in_calibration = std::string(kMinimal) + "calibration:\n  fre: [hip.a]\n";
  e = ParseError(in_calibration);
  EXPECT_EQ(e.where().line, 8);
  EXPECT_THAT(e.problem(), HasSubstr("unknown key 'fre'"));
}

TEST(DhModelFile, DuplicateDofNamesNameBothLines) {
  std::string text = kMinimal;
  text.replace(text.find("name: hip"), 9, "name: base_tz");
  const Error e = ParseError(text);
  EXPECT_EQ(e.where().file, "m.yaml");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_THAT(e.problem(), HasSubstr("duplicate DOF name"));
  EXPECT_THAT(e.problem(), HasSubstr("line 3"));
}

TEST(DhModelFile, UnknownParentIsAnError) {
  std::string text = kMinimal;
  text.replace(text.find("name: hip,"), 10, "name: hip, parent: pelvis,");
  const Error e = ParseError(text);
  EXPECT_EQ(e.where().line, 4);
  EXPECT_THAT(e.problem(), HasSubstr("unknown parent DOF 'pelvis'"));
}

TEST(DhModelFile, ParentCyclesAreErrors) {
  const Error self = ParseError(R"(dofs:
  - {name: a1, type: revolute, d: 0, a: 0, alpha: 0, theta: 0}
  - {name: a2, parent: a2, type: revolute, d: 0, a: 0, alpha: 0, theta: 0}
)");
  EXPECT_EQ(self.where().line, 3);
  EXPECT_THAT(self.problem(), HasSubstr("own parent"));

  const Error loop = ParseError(R"(dofs:
  - {name: a1, type: revolute, d: 0, a: 0, alpha: 0, theta: 0}
  - {name: b1, parent: b3, type: revolute, d: 0, a: 0, alpha: 0, theta: 0}
  - {name: b2, type: revolute, d: 0, a: 0, alpha: 0, theta: 0}
  - {name: b3, type: revolute, d: 0, a: 0, alpha: 0, theta: 0}
)");
  EXPECT_GE(loop.where().line, 3);
  EXPECT_THAT(loop.problem(), HasSubstr("cycle"));
}

TEST(DhModelFile, ParentMayComeLaterInTheFile) {
  const DhModel m = ParseDhModel("m.yaml", R"(dofs:
  - {name: child, parent: root, type: revolute, d: 0, a: 1, alpha: 0, theta: 0}
  - {name: root, parent: base, type: prismatic, d: 0, a: 0, alpha: 0, theta: 0}
)");
  EXPECT_EQ(m.dofs[0].parent, 1);
  EXPECT_EQ(m.evaluation_order, (std::vector<int>{1, 0}));
}

TEST(DhModelFile, MissingFieldsAreErrors) {
  for (const char* key :
       {"name: hip, ", "type: revolute, ", "d: 0, ", "a: 0.4, ", "alpha: 0, ", "theta: 0.1"}) {
    std::string text = kMinimal;
    const std::string k = key;
    const auto at = text.find(k, text.find("name: hip"));
    ASSERT_NE(at, std::string::npos) << key;
    text.erase(at, k.size());
    const Error e = ParseError(text);
    EXPECT_EQ(e.where().line, 4) << key;
    EXPECT_THAT(e.problem(), HasSubstr("missing")) << key;
  }
  const Error no_dofs = ParseError("name: x\n");
  EXPECT_THAT(no_dofs.problem(), HasSubstr("dofs"));
  const Error empty_dofs = ParseError("dofs: []\n");
  EXPECT_THAT(empty_dofs.problem(), HasSubstr("non-empty"));
  std::string no_dof = kMinimal;
  no_dof.replace(no_dof.find("{dof: hip, "), 11, "{");
  EXPECT_THAT(ParseError(no_dof).problem(), HasSubstr("missing 'dof'"));
}

TEST(DhModelFile, NonFiniteAndMalformedNumbersAreErrors) {
  for (const char* bad : {".nan", "nan", "inf", "-.inf", "1e400", "0.4m", "[1]", "''"}) {
    std::string text = kMinimal;
    text.replace(text.find("a: 0.4"), 6, std::string("a: ") + bad);
    const Error e = ParseError(text);
    EXPECT_EQ(e.where().line, 4) << bad;
    EXPECT_THAT(e.where().field, HasSubstr("'hip' a")) << bad;
  }
  std::string offset = kMinimal;
  offset.replace(offset.find("[0, 0, 0]"), 9, "[0, nan, 0]");
  const Error e = ParseError(offset);
  EXPECT_EQ(e.where().line, 6);
  EXPECT_THAT(e.where().field, HasSubstr("offset y"));
  std::string short_offset = kMinimal;
  short_offset.replace(short_offset.find("[0, 0, 0]"), 9, "[0, 0]");
  EXPECT_THAT(ParseError(short_offset).problem(), HasSubstr("[x, y, z]"));
}

TEST(DhModelFile, ControlPointsOnUnknownDofsOrWithUnknownNamesAreErrors) {
  std::string text = kMinimal;
  text.replace(text.find("{dof: hip"), 9, "{dof: knee");
  Error e = ParseError(text);
  EXPECT_EQ(e.where().line, 6);
  EXPECT_THAT(e.problem(), HasSubstr("unknown DOF 'knee'"));

  std::string name = kMinimal;
  name.replace(name.find("right_hip:"), 10, "right_toe:");
  e = ParseError(name);
  EXPECT_EQ(e.where().line, 6);
  EXPECT_THAT(e.problem(), HasSubstr("SPEC 3"));

  const Error duplicate = ParseError(std::string(kMinimal) + "  right_hip: {dof: hip}\n");
  EXPECT_EQ(duplicate.where().line, 7);
  EXPECT_THAT(duplicate.problem(), HasSubstr("duplicate"));
}

TEST(DhModelFile, BadTypesAxesAndLimitsAreErrors) {
  std::string type = kMinimal;
  type.replace(type.find("type: revolute"), 14, "type: hinge");
  EXPECT_THAT(ParseError(type).problem(), HasSubstr("'revolute' or 'prismatic'"));

  std::string axes = kMinimal;
  axes.insert(axes.find("dofs:"), "axes: {x: lateral, y: lateral, z: frontal}\n");
  EXPECT_THAT(ParseError(axes).problem(), HasSubstr("used twice"));
  std::string left = kMinimal;
  left.insert(left.find("dofs:"), "axes: {x: lateral, y: vertical, z: -frontal}\n");
  EXPECT_THAT(ParseError(left).problem(), HasSubstr("left-handed"));
  std::string unknown_axis = kMinimal;
  unknown_axis.insert(unknown_axis.find("dofs:"), "axes: {x: sideways, y: vertical, z: frontal}\n");
  EXPECT_THAT(ParseError(unknown_axis).problem(), HasSubstr("frontal, lateral or vertical"));

  std::string limits = kMinimal;
  limits.replace(limits.find("theta: 0.1}"), 11, "theta: 0.1, limits: [1, -1]}");
  EXPECT_THAT(ParseError(limits).problem(), HasSubstr("lower limit is above"));

  EXPECT_THAT(
      ParseError("dofs: [{name: base, type: revolute, d: 0, a: 0, alpha: 0, theta: 0}]").problem(),
      HasSubstr("reserved"));
  EXPECT_EQ(ParseError("dofs: [\n").where().file, "m.yaml");  // YAML syntax error
  EXPECT_THAT(ParseError("- 1\n- 2\n").problem(), HasSubstr("YAML map"));
}

TEST(DhModelFile, BadCalibrationSettingsAreErrors) {
  const std::string base = kMinimal;
  EXPECT_THAT(ParseError(base + "calibration: {free: [knee.d]}\n").problem(),
              HasSubstr("unknown DOF 'knee'"));
  EXPECT_THAT(ParseError(base + "calibration: {free: [hip.alpha]}\n").problem(),
              HasSubstr("'<dof>.d' or '<dof>.a'"));
  EXPECT_THAT(ParseError(base + "calibration: {free: [hip.a, hip.a]}\n").problem(),
              HasSubstr("listed twice"));
  EXPECT_THAT(ParseError(base + "calibration: {ratio_priors: [{lengths: [hip.a, base_tz.d], "
                                "ratios: [1]}]}\n")
                  .problem(),
              HasSubstr("same size"));
  EXPECT_THAT(ParseError(base + "calibration: {stature: -1}\n").problem(), HasSubstr("positive"));
  EXPECT_THAT(ParseError(base + "calibration: {symmetry: [[hip]]}\n").problem(),
              HasSubstr("[right, left]"));
}

// The calibration: section's keys are the registration's (CalibrationSettingFields): the
// numbers are checked by it and named "calibration <key>" as before, the lists by io/model.
TEST(DhModelFile, MalformedCalibrationNumbersNameTheirKeyAndLine) {
  const std::string base = std::string(kMinimal) + "calibration:\n  free: [hip.a]\n";
  for (const char* key : {"symmetry_weight", "stature", "stature_weight"}) {
    for (const char* value : {"0", "-1", "abc", "[1, 2]", ".nan"}) {
      const Error e = ParseError(base + "  " + key + ": " + value + "\n");
      EXPECT_EQ(e.where().field, std::string("calibration ") + key) << key << " " << value;
      EXPECT_EQ(e.where().line, 9) << key << " " << value;
    }
    EXPECT_THAT(ParseError(base + "  " + key + ": 0\n").problem(), HasSubstr("positive")) << key;
  }
  EXPECT_THAT(ParseError(std::string(kMinimal) + "calibration: [1, 2]\n").problem(),
              HasSubstr("expected a map of free, ratio_priors, symmetry, symmetry_weight, "
                        "stature, stature_weight"));
  EXPECT_THAT(ParseError(std::string(kMinimal) + "calibration: {free: hip.a}\n").problem(),
              HasSubstr("expected a list"));
  EXPECT_THAT(ParseError(std::string(kMinimal) + "calibration: {symmetry: hip}\n").problem(),
              HasSubstr("expected a list"));
}

// Every registered number of the section is read from its key and written back under it.
TEST(DhModelFile, EveryRegisteredCalibrationNumberIsReadAndWritten) {
  for (const auto& field : CalibrationSettingFields().fields()) {
    if (field.kind == OptionKind::kStructured) continue;
    const DhModel m =
        ParseDhModel("m.yaml", std::string(kMinimal) + "calibration: {" + field.name + ": 0.77}\n");
    ASSERT_TRUE(m.calibration.has_value()) << field.name;
    EXPECT_EQ(field.ValueText(*m.calibration), "0.77") << field.name;
    EXPECT_THAT(FormatDhModel(m), HasSubstr("  " + field.name + ": 0.77\n")) << field.name;
  }
}

TEST(DhModelFile, WriterRoundTripsTheFixturesExactly) {
  for (const char* fixture : {"dh/golden_right_arm.yaml", "dh/full_body.yaml"}) {
    const DhModel original = ReadDhModelFile(testing::FixturePath(fixture));
    const std::string path = testing::TempDir("dh_round_trip") + "/model.yaml";
    WriteDhModelFile(path, original);
    const DhModel back = ReadDhModelFile(path);
    SCOPED_TRACE(fixture);
    ExpectSameModel(original, back);
    // Writing the re-read model gives the same text.
    EXPECT_EQ(FormatDhModel(original), FormatDhModel(back));
  }
}

TEST(DhModelFile, WriterRoundTripsEditedLengthsLimitsAxesAndModifiedConvention) {
  DhModel m = ParseDhModel("m.yaml", kMinimal);
  m.name = "calibrated \"tiny\"";
  m.convention = DhConvention::kModified;
  m.dofs[1].a = 0.1 + 0.2;  // not representable in few digits
  m.dofs[1].d = -1.0 / 3.0;
  m.dofs[1].limits = DofLimits{-2.0943951023931953, 0.5};
  m.scan_from_model << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // x frontal, y -vertical, z lateral
  m.control_points[0].offset_in_dof = {1e-17, -0.25, 123.456};
  DhCalibrationSettings c;
  c.free = {{1, 'a'}, {0, 'd'}};
  c.ratio_priors.push_back({{{1, 'a'}, {0, 'd'}}, {0.3, 0.7}, 2.5});
  c.symmetry_weight = 3;
  c.stature = 1.75;
  m.calibration = c;
  m.Finalize();
  const std::string path = testing::TempDir("dh_round_trip") + "/edited.yaml";
  WriteDhModelFile(path, m);
  ExpectSameModel(m, ReadDhModelFile(path));
}

TEST(DhModelFile, MissingFileNamesThePath) {
  try {
    ReadDhModelFile("/nonexistent/model.yaml");
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/model.yaml"));
  }
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// kMinimal with `text` in the hip DOF's braces.
std::string WithHipLimits(const std::string& text) {
  std::string out = kMinimal;
  out.replace(out.find("theta: 0.1}"), 11, "theta: 0.1, " + text + "}");
  return out;
}

TEST(DhModelFile, MinMaxLimitsAreReadAndWritten) {
  const DhModel m = ParseDhModel("m.yaml", WithHipLimits("min: -0.5, max: 2.25"));
  ASSERT_TRUE(m.dofs[1].limits.has_value());
  EXPECT_EQ(m.dofs[1].limits->lower, -0.5);
  EXPECT_EQ(m.dofs[1].limits->upper, 2.25);
  EXPECT_THAT(FormatDhModel(m), HasSubstr("min: -0.5, max: 2.25"));
  const DhModel old = ParseDhModel("m.yaml", WithHipLimits("limits: [-0.5, 2.25]"));
  EXPECT_EQ(old.dofs[1].limits->upper, 2.25);
}

TEST(DhModelFile, MalformedLimitsAreErrors) {
  const Error swapped = ParseError(WithHipLimits("min: 1, max: -1"));
  EXPECT_THAT(swapped.problem(), HasSubstr("min must be < max"));
  EXPECT_EQ(swapped.where().file, "m.yaml");
  EXPECT_EQ(swapped.where().line, 4);
  EXPECT_THAT(swapped.where().field, HasSubstr("dof 'hip' min"));
  EXPECT_THAT(ParseError(WithHipLimits("min: 0.2, max: 1")).problem(),
              HasSubstr("exclude the neutral posture"));
  EXPECT_THAT(ParseError(WithHipLimits("limits: [-1, -0.2]")).problem(),
              HasSubstr("exclude the neutral posture"));
  EXPECT_THAT(ParseError(WithHipLimits("min: 0.5, max: 0.5")).problem(), HasSubstr("min must be"));
  EXPECT_THAT(ParseError(WithHipLimits("min: -1")).problem(), HasSubstr("go together"));
  EXPECT_THAT(ParseError(WithHipLimits("max: 1")).where().field, HasSubstr("min"));
  EXPECT_THAT(ParseError(WithHipLimits("min: -1, max: 1, limits: [-1, 1]")).problem(),
              HasSubstr("not both"));
  EXPECT_THAT(ParseError(WithHipLimits("min: x, max: 1")).where().field, HasSubstr("min"));
  EXPECT_THAT(ParseError(WithHipLimits("min: -1, max: .nan")).where().field, HasSubstr("max"));
  EXPECT_THAT(ParseError(WithHipLimits("limits: [-1]")).problem(), HasSubstr("[min, max]"));
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// The `axes:` block in either direction (io/yaml/axes_block.h): the older scan -> file
// spelling of joint maps reads the same model, and the writer uses SPEC 5's direction.
TEST(DhModelFile, AxesInEitherSpellingReadTheSameAndWriteSpecs) {
  const struct {
    const char* spec;
    const char* older;
  } pairs[] = {{"{x: lateral, y: vertical, z: frontal}", "{frontal: z, lateral: x, up: y}"},
               {"{x: frontal, y: lateral, z: vertical}", "{front: x, up: z}"},
               {"{x: -lateral, y: vertical, z: -frontal}", "{frontal: -z, lateral: -x, up: y}"}};
  for (const auto& p : pairs) {
    std::string spec = kMinimal, older = kMinimal;
    spec.insert(spec.find("dofs:"), std::string("axes: ") + p.spec + "\n");
    older.insert(older.find("dofs:"), std::string("axes: ") + p.older + "\n");
    const DhModel a = ParseDhModel("a.yaml", spec), b = ParseDhModel("b.yaml", older);
    EXPECT_EQ(a.scan_from_model, b.scan_from_model) << p.older;
    EXPECT_THAT(FormatDhModel(b), HasSubstr(std::string("\naxes: ") + p.spec + "\n"));
    EXPECT_EQ(FormatDhModel(a), FormatDhModel(b));
  }
}

// Every DH model the project ships still reads, and writes its axes line as before.
TEST(DhModelFile, ShippedModelsWriteTheirAxesUnchanged) {
  for (const char* name : {"full_body.yaml", "golden_right_arm.yaml"}) {
    const std::string path = std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/" + name;
    const DhModel m = ReadDhModelFile(path);
    EXPECT_THAT(FormatDhModel(m), HasSubstr("\naxes: {x: lateral, y: vertical, z: frontal}\n"));
  }
}

}  // namespace
}  // namespace mannequin
