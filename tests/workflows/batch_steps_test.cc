// The batch manifest cannot drift from the CLI: every registered field a batch step's command
// declares as a flag is a key of that step's manifest block under the same name, read with the
// same check (a value the CLI's flag refuses is refused when the manifest is read, with the
// same message), and becomes that flag with a value the flag reads back exactly.
#include "workflows/batch_steps.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "batch/cli_flags.h"
#include "batch/plan.h"
#include "body/patch_option_fields.h"
#include "body/segment_option_fields.h"
#include "calib/option_fields.h"
#include "core/error.h"
#include "core/quality_gate.h"
#include "io/batch/manifest_file.h"
#include "io/config/align_options_file.h"
#include "io/mesh/animation_export_fields.h"
#include "io/mocap/mocap_read_fields.h"
#include "io/render/render_option_fields.h"
#include "kinematics/calibration_settings_fields.h"
#include "retarget/option_fields.h"
#include "workflows/animate_fields.h"
#include "workflows/control_point_fields.h"
#include "workflows/frame_fields.h"
#include "workflows/render_fields.h"
#include "workflows/retarget.h"
#include "workflows/segment.h"

namespace mannequin {
namespace {

const char* kSubjectsAndMotions = R"(subjects:
  - {name: mh, mesh: base.obj, landmarks: default.mhskel%SEGMENT%}
motions:
  - {name: walk, mocap: walk.bvh, map: cmu%MOTION%}
)";

// A manifest with `block` at the top level, or as a subject's `segment:` block, or as the
// mocap motion's `control_points:` block.
std::string ManifestWith(const std::string& step, const std::string& block) {
  std::string text = kSubjectsAndMotions;
  const std::string segment = step == "segment" ? ",\n     segment: " + block : "";
  text.replace(text.find("%SEGMENT%"), 9, segment);
  const std::string motion = step == "control-points" ? ", control_points: " + block : "";
  text.replace(text.find("%MOTION%"), 8, motion);
  const bool nested = step == "segment" || step == "control-points";
  return "steps: [segment, control-points, align, patches, animate]\n" +
         (nested ? "" : step + ": " + block + "\n") + text;
}

const std::vector<std::string>& FlagsOfStep(const BatchManifest& m, const std::string& step) {
  if (step == "segment") return m.subjects.at(0).segment_flags;
  if (step == "control-points") return m.motions.at(0).control_point_args;
  return m.FlagsOf(step);
}

BatchManifest Parse(const std::string& text) {
  return ParseManifest("m.yaml", text, "/base", BatchStepOptionKeys());
}

// A value the field takes, as YAML, and the flag's text of it: a number its default (which
// the struct's checks take), an unset one 0.7 (a stature, height or factor), a text "cm" or
// "z".
struct Sample {
  std::string yaml, flag_value;
};

template <typename Options>
Sample ValidSample(const OptionField<Options>& field) {
  Options defaults{};
  switch (field.kind) {
    case OptionKind::kChoice:
      return {field.choices.back(), field.choices.back()};
    case OptionKind::kText:
      // A name, a group, units, an axis, a frame range, a frame or a gap policy: the first its
      // registered check takes (quoted: "2:5" is a text in YAML).
      for (const char* text : {"cm", "z", "2:5", "3", "fill:5"})
        if (!field.check_text || !field.check_text(text))
          return {"\"" + std::string(text) + "\"", text};
      return {"", ""};
    case OptionKind::kInteger:
      // The default, unless it is the field's "not given" (rest_frame -1): then 2.
      if (field.check && field.check(field.integer(defaults))) return {"2", "2"};
      return {field.ValueText(defaults), field.ValueText(defaults)};
    case OptionKind::kBool:
      return {"true", ""};
    default:
      if (field.optional_number) return {"0.7", "0.7"};
      return {ExactNumberText(field.number(defaults)), ExactNumberText(field.number(defaults))};
  }
}

// A value the field's own check refuses (nullopt when none of the candidates is refused).
template <typename Options>
std::optional<double> RefusedValue(const OptionField<Options>& field) {
  if (!field.check) return std::nullopt;
  for (double v : {-1.0, 0.0, 0.5, 1e9}) {
    if (field.check(v)) return v;
  }
  return std::nullopt;
}

// A text the field's check refuses, and the check's message (nullopt when it has no check).
template <typename Options>
std::optional<std::pair<std::string, std::string>> RefusedText(const OptionField<Options>& field) {
  if (field.kind != OptionKind::kText || !field.check_text) return std::nullopt;
  const std::string bad = "not_a_value";
  const auto why = field.check_text(bad);
  if (!why) return std::nullopt;
  return std::make_pair(bad, *why);
}

// Every field of `fields` (or those `only`) the CLI has a flag for is a key of `step`'s block.
template <typename Options>
void ExpectEveryFieldIsAKey(const std::string& step, const OptionRegistry<Options>& fields,
                            const std::vector<std::string>& only = {}) {
  const StepOptionKeys& keys = BatchStepOptionKeys().at(step);
  for (const auto& field : fields.fields()) {
    if (!field.OnCli()) continue;
    if (!only.empty() && std::find(only.begin(), only.end(), field.name) == only.end()) continue;
    SCOPED_TRACE(step + "." + field.name);
    const auto& names = keys.Names();
    ASSERT_NE(std::find(names.begin(), names.end(), field.name), names.end());
    const Sample sample = ValidSample(field);
    const BatchManifest m = Parse(ManifestWith(step, "{" + field.name + ": " + sample.yaml + "}"));
    std::vector<std::string> expected = {field.Flag()};
    if (!sample.flag_value.empty()) expected.push_back(sample.flag_value);
    if (step == cli::kAnimateCommand && (field.name == "format" || field.name == "stride")) {
      // The planner passes these itself, from the manifest's values.
      EXPECT_TRUE(FlagsOfStep(m, step).empty());
      EXPECT_EQ(field.name == "format" ? m.animate_format : std::to_string(m.animate_stride),
                sample.flag_value);
    } else if (step == cli::kRenderCommand && field.name == "sheet") {
      EXPECT_TRUE(FlagsOfStep(m, step).empty());
      EXPECT_EQ(std::to_string(m.render_sheet), sample.flag_value);
    } else {
      EXPECT_EQ(FlagsOfStep(m, step), expected);
    }
    if (const auto bad = RefusedValue(field)) {
      const std::string why = *field.check(*bad);  // the CLI's message after "--flag: "
      try {
        Parse(ManifestWith(step, "{" + field.name + ": " + ExactNumberText(*bad) + "}"));
        ADD_FAILURE() << "accepted " << *bad;
      } catch (const Error& e) {
        EXPECT_EQ(e.problem(), why);
        EXPECT_EQ(e.where().file, "m.yaml");
        EXPECT_GT(e.where().line, 0);
        EXPECT_NE(e.where().field.find(field.name), std::string::npos) << e.where().field;
      }
    }
    if (field.kind == OptionKind::kText && !field.check_text) {
      // A text a manifest gives is checked at load as its flag checks it; only free names
      // (an OBJ group, a glTF node) take any text.
      EXPECT_TRUE(field.name == "group" || field.name == "part") << "no check_text";
    }
    if (const auto bad = RefusedText(field)) {
      try {
        Parse(ManifestWith(step, "{" + field.name + ": " + bad->first + "}"));
        ADD_FAILURE() << "accepted " << bad->first;
      } catch (const Error& e) {
        EXPECT_EQ(e.problem(), bad->second);  // the flag's message (the shared parser's)
        EXPECT_EQ(e.where().file, "m.yaml");
        EXPECT_GT(e.where().line, 0);
        EXPECT_NE(e.where().field.find(field.name), std::string::npos) << e.where().field;
      }
    }
    if (field.kind == OptionKind::kChoice) {
      EXPECT_THROW(Parse(ManifestWith(step, "{" + field.name + ": no_such_choice}")), Error);
    }
  }
}

TEST(BatchStepKeys, EveryRegisteredFlagOfEachStepIsAManifestKeyWithTheSameCheck) {
  ExpectEveryFieldIsAKey(cli::kSegmentCommand, SegmentOptionFields());
  ExpectEveryFieldIsAKey(cli::kCalibrateCommand, CalibrationSettingFields());
  ExpectEveryFieldIsAKey(cli::kCalibrateCommand, LinkLengthOptionFields());
  ExpectEveryFieldIsAKey(cli::kRetargetCommand, RetargetOptionFields());
  ExpectEveryFieldIsAKey(cli::kAlignCommand, AlignOptionFields());
  ExpectEveryFieldIsAKey(cli::kPatchesCommand, PatchOptionFields());
  ExpectEveryFieldIsAKey(cli::kSegmentCommand, SegmentCutOptionFields());
  ExpectEveryFieldIsAKey(cli::kAnimateCommand, AnimationExportOptionFields());
  ExpectEveryFieldIsAKey(cli::kAnimateCommand, AnimationOptionFields());
  ExpectEveryFieldIsAKey(cli::kAnimateCommand, NodeRateOptionFields());
  ExpectEveryFieldIsAKey(cli::kRenderCommand, RenderOptionFields());
  ExpectEveryFieldIsAKey(cli::kControlPointsCommand, MocapReadOptionFields());
  // The frame selection where the step's command takes it (not calibrate: batch calibrates to
  // the scan, which takes no frames).
  const auto& frames = FrameSelectionFields();
  ExpectEveryFieldIsAKey(cli::kControlPointsCommand, frames, {"frames", "frame"});
  ExpectEveryFieldIsAKey(cli::kRetargetCommand, frames, {"frames", "frame"});
  ExpectEveryFieldIsAKey(cli::kAlignCommand, frames, {"frame"});
  ExpectEveryFieldIsAKey(cli::kPatchesCommand, frames);
  ExpectEveryFieldIsAKey(cli::kAnimateCommand, frames);
  ExpectEveryFieldIsAKey(cli::kRenderCommand, frames);
  // The request-level switches (the planner passes control-points' --from itself).
  ExpectEveryFieldIsAKey(cli::kControlPointsCommand, ControlPointSwitchFields(), {"gaps"});
  ExpectEveryFieldIsAKey(cli::kControlPointsCommand, AnimationOptionFields());
  ExpectEveryFieldIsAKey(cli::kPatchesCommand, AnimationOptionFields());
  ExpectEveryFieldIsAKey(cli::kAnimateCommand, AnimateSwitchFields());
  ExpectEveryFieldIsAKey(cli::kRenderCommand, RenderSwitchFields());
}

// control-points' gaps in a mocap motion's block: checked at load with --gaps' parser.
TEST(BatchStepKeys, BadGapsAreRefusedAtLoadNamingFileLineAndKey) {
  try {
    Parse(ManifestWith("control-points", "{gaps: \"fill:0\"}"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).rfind("m.yaml:5: motions.walk.control_points.gaps: ", 0), 0u)
        << e.what();
    EXPECT_EQ(e.problem(), "fill length must be 1 or more frames");
  }
  const BatchManifest m = Parse(ManifestWith("control-points", "{gaps: drop, stride: 2}"));
  EXPECT_EQ(m.motions[0].control_point_args,
            (std::vector<std::string>{"--gaps", "drop", "--stride", "2"}));
}

// A flag the planner passes itself (render's --sheet, animate's --format and --stride) is its
// block's key, the planner's value; in args it is refused at load, naming the key.
TEST(BatchStepKeys, PlannerFlagsAreKeysAndRefusedInArgs) {
  std::string text = ManifestWith("render", "{sheet: 4}");
  text.replace(text.find("animate]"), 8, "animate, render]");
  const BatchManifest m = Parse(text);
  EXPECT_EQ(m.render_sheet, 4);
  for (const auto& job : PlanBatch(m)) {
    const auto& args = job.steps.back().args;
    const auto sheet = std::find(args.begin(), args.end(), std::string(cli::kSheet));
    ASSERT_NE(sheet, args.end());
    EXPECT_EQ(*(sheet + 1), "4");
    EXPECT_EQ(std::count(args.begin(), args.end(), std::string(cli::kSheet)), 1);
  }
  try {
    Parse(ManifestWith("render", "{args: [--sheet, \"4\"]}"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "render.args");
    EXPECT_EQ(e.problem(), "--sheet: the planner passes it; give the key 'sheet'");
  }
  EXPECT_THROW(Parse(ManifestWith("animate", "{args: [--stride=2]}")), Error);
  // control-points' --from is the motion's kind: no key, and refused in a motion's args.
  std::string from = ManifestWith("control-points", "{gaps: drop}");
  from.replace(from.find("map: cmu"), 8, "map: cmu, args: [--from, dh]");
  try {
    Parse(from);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.where().field, "motions.walk.args");
    EXPECT_EQ(e.problem(), "--from: the planner passes it");
  }
}

// A malformed frame selection in a step block stops the manifest at load, naming the file,
// line and key, with the message `--frames`/`--frame`/`--rest-frame` give.
TEST(BatchStepKeys, BadFrameSelectionIsRefusedAtLoadNamingFileLineAndKey) {
  const auto problem = [](const std::string& text) -> std::string {
    try {
      Parse(text);
    } catch (const Error& e) {
      return e.where().file + ":" + std::to_string(e.where().line) + ": " + e.where().field + ": " +
             e.problem();
    }
    return "accepted";
  };
  EXPECT_EQ(problem(ManifestWith("render", "{frames: \"5:2\"}")),
            "m.yaml:2: render.frames: the range '5:2' holds no frame (B is exclusive)");
  EXPECT_EQ(problem(ManifestWith("align", "{frame: -3}")),
            "m.yaml:2: align.frame: frames count from 0, found -3");
  EXPECT_EQ(problem(ManifestWith("animate", "{rest_frame: -1}")),
            "m.yaml:2: animate.rest_frame: frames count from 0, found -1");
  EXPECT_EQ(problem(ManifestWith("control-points", "{frames: \"a:b\"}"))
                .rfind("m.yaml:5: motions.walk.control_points.frames: ", 0),
            0u);
  EXPECT_EQ(problem(ManifestWith("patches", "{frames: \"0:10\", frame: 3}")),
            "m.yaml:2: patches.frame: excludes frames (one frame K or a range A:B)");
  EXPECT_EQ(problem(ManifestWith("retarget", "{args: [--frames, \"3\"]}"))
                .rfind("m.yaml:2: retarget.args: --frames: expected A:B", 0),
            0u);
  EXPECT_EQ(problem(ManifestWith("render", "{frames: \"10:\", rest_frame: 4}")), "accepted");
}

// Align's file-only keys (target_sigma, weights, max_iterations, ...) are read by align's own
// file reader at load (its messages) and handed to align as its --config in the job's folder.
TEST(BatchStepKeys, AlignFileKeysBecomeItsOptionsFile) {
  const BatchManifest m = Parse(ManifestWith(
      "align", "{loss: huber, target_sigma: 0.004, max_iterations: 30, weights: {neck: 0.5}}"));
  EXPECT_EQ(m.FlagsOf("align"), (std::vector<std::string>{"--loss", "huber"}));
  const AlignOptions read = ParseAlignOptionsFile("file", m.step_files.at("align"));
  EXPECT_DOUBLE_EQ(read.target_sigma, 0.004);
  EXPECT_EQ(read.solver.max_iterations, 30);
  for (const auto& job : PlanBatch(m)) {
    const BatchStep& align = job.steps.at(2);
    ASSERT_EQ(align.name, "align");
    ASSERT_EQ(align.files.size(), 1u);
    const auto config = std::find(align.args.begin(), align.args.end(), cli::kConfig);
    ASSERT_NE(config, align.args.end());
    EXPECT_EQ(*(config + 1), align.files[0].first);
    EXPECT_EQ(align.files[0].second, m.step_files.at("align"));
  }
  for (const auto& field : AlignOptionFields().fields()) {
    if (!field.InFile() || field.OnCli() || field.kind == OptionKind::kStructured) continue;
    SCOPED_TRACE(field.name);
    const std::string value = field.kind == OptionKind::kInteger ? "7" : "0.5";
    EXPECT_NO_THROW(Parse(ManifestWith("align", "{" + field.name + ": " + value + "}")));
    if (const auto bad = RefusedValue(field)) {
      try {
        Parse(ManifestWith("align", "{" + field.name + ": " + ExactNumberText(*bad) + "}"));
        ADD_FAILURE() << "accepted " << *bad;
      } catch (const Error& e) {
        EXPECT_EQ(e.problem(), *field.check(*bad));
        EXPECT_EQ(e.where().file, "m.yaml");
        EXPECT_EQ(e.where().line, 2);
      }
    }
  }
}

// The manifest's gates are align's --max-rms/--max-error (QualityGateFields): the same names
// and checks, a bare number over 1 m refused as the CLI refuses it (the planner passes it so).
TEST(BatchStepKeys, GatesAreTheRegisteredGateFieldsWithTheCliChecks) {
  const auto problem = [](const std::string& gates) -> std::string {
    try {
      Parse("gates: " + gates + "\n" + ManifestWith("align", "{}"));
    } catch (const Error& e) {
      return e.where().field + ": " + e.problem();
    }
    return "accepted";
  };
  for (const auto& field : QualityGateFields().fields()) {
    EXPECT_EQ(problem("{" + field.name + ": 0.01}"), "accepted");
    EXPECT_EQ(problem("{" + field.name + ": 0}"), "gates." + field.name + ": " + *field.check(0));
    EXPECT_EQ(problem("{" + field.name + ": 5}"),
              "gates." + field.name + ": " + *field.check_bare("5", 5.0));
  }
  EXPECT_NE(problem("{max_rmss: 0.01}").find("unknown key"), std::string::npos);
}

// animate's format and stride are the manifest's values, which the planner passes (glb is
// read as gltf, as animate --format reads it); the other keys follow them as flags.
TEST(BatchStepKeys, AnimateFormatAndStrideAreThePlannersValues) {
  const BatchManifest m =
      Parse(ManifestWith("animate", "{format: glb, stride: 3, layout: skinned, fps: 50}"));
  EXPECT_EQ(m.animate_format, "gltf");
  EXPECT_EQ(m.animate_stride, 3);
  EXPECT_EQ(m.FlagsOf("animate"), (std::vector<std::string>{"--layout", "skinned", "--fps", "50"}));
  for (const auto& job : PlanBatch(m)) {
    const auto& args = job.steps.back().args;
    EXPECT_EQ(std::count(args.begin(), args.end(), std::string(cli::kFormat)), 1);
    EXPECT_EQ(std::count(args.begin(), args.end(), std::string(cli::kStride)), 1);
  }
}

// Keys no registration has are refused naming the file, line and key; a value's own check
// (PatchOptions::Check: an even resolution) refuses at load, not when the job runs.
TEST(BatchStepKeys, UnknownKeyOrBadValueIsRefusedAtLoad) {
  try {
    Parse(ManifestWith("align", "{los: huber}"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("m.yaml:2: align.los: unknown key 'los'"),
              std::string::npos)
        << e.what();
  }
  try {
    Parse(ManifestWith("segment", "{unit: dm}"));
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("subjects.mh.segment.unit: unknown key"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(Parse(ManifestWith("patches", "{resolution: 5}")), Error);
  // fk reads a joint-angle history: no mocap reading options for it.
  std::string angles = ManifestWith("control-points", "{units: cm}");
  angles.replace(angles.find("mocap: walk.bvh, map: cmu"), 25, "angles: walk.angles");
  EXPECT_THROW(Parse(angles), Error);
  EXPECT_THROW(Parse(ManifestWith("retarget", "{feet: flying}")), Error);
}

// The keys become the step's flags in the planned command line, before the block's args;
// scale_segments false is align's --no-scale (its default depends on the targets).
TEST(BatchStepKeys, PlannedStepsCarryTheFlagsThenTheArgs) {
  const BatchManifest m = Parse(ManifestWith(
      "align", "{loss: huber, loss_scale: 0.02, scale_segments: false, args: [--frame, 3]}"));
  const std::vector<std::string> expected = {cli::kNoScale, "--loss",  "huber", "--loss-scale",
                                             "0.02",        "--frame", "3"};
  EXPECT_EQ(m.FlagsOf("align"), expected);
  const BatchManifest seg = Parse(ManifestWith("segment", "{group: body, units: dm, up: y}"));
  EXPECT_EQ(seg.subjects[0].segment_flags,
            (std::vector<std::string>{"--group", "body", "--units", "dm", "--up", "y"}));
}

// A registered flag in a block's args is checked as the CLI checks it (the CLI's message
// after the flag: app/option_flags.h), and refused when the block gives its key too; other
// flags pass as they are.
TEST(BatchStepKeys, RegisteredFlagsInArgsAreCheckedAsTheCliChecksThem) {
  const auto problem = [](const std::string& text) -> std::string {
    try {
      Parse(text);
    } catch (const Error& e) {
      return e.where().field + ": " + e.problem();
    }
    return "accepted";
  };
  EXPECT_EQ(problem(ManifestWith("align", "{args: [--loss, l2]}")),
            "align.args: --loss: expected none, huber or cauchy, got 'l2'");
  EXPECT_EQ(problem(ManifestWith("align", "{loss: huber, args: [--loss=cauchy]}")),
            "align.args: --loss given twice: as the key 'loss' and in args");
  EXPECT_EQ(problem(ManifestWith("align", "{scale_segments: true, args: [--no-scale]}")),
            "align.args: --no-scale given twice: as the key 'scale_segments' and in args");
  EXPECT_EQ(problem("steps: [segment]\nsubjects:\n  - {name: mh, mesh: b.obj, landmarks: l.yaml, "
                    "segment_args: [--scale, \"-1\"]}\nmotions: [{name: w, data: w.dat}]\n"),
            "subjects.mh.segment_args: --scale: expected a factor > 0");
  EXPECT_EQ(problem(ManifestWith("patches", "{args: [--resolution]}")),
            "patches.args: --resolution: expected a value after it");
  EXPECT_EQ(problem(ManifestWith("retarget", "{feet: free, args: [--frames, \"0:300\"]}")),
            "accepted");
}

TEST(BatchStepKeys, StatureInTheCalibrateBlockAndASubjectIsRefused) {
  const std::string text =
      "steps: [calibrate]\ncalibrate: {stature: 1.8}\nsubjects:\n"
      "  - {name: a, mannequin: m, model: d.yaml, stature: 1.7}\n"
      "motions:\n  - {name: w, angles: w.angles}\n";
  EXPECT_THROW(Parse(text), Error);
}

}  // namespace
}  // namespace mannequin
