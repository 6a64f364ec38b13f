// Each command's flags are the registry's (core/option_registry.h): for every command, every
// field it binds from a registration is in its --help under the registered flag, with the
// registered help and (where shown) the struct's default, and every other flag it declares is
// one of its inputs, outputs or request-level switches listed here, so that an options field
// bound by hand (a second name, help or default) fails here. (That every command of main.cc's
// table answers its own --help is CliStartup's.)
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "batch/cli_flags.h"
#include "body/patch_option_fields.h"
#include "body/synth_option_fields.h"
#include "calib/option_fields.h"
#include "core/quality_gate.h"
#include "io/mesh/animation_export_fields.h"
#include "io/mocap/mocap_read_fields.h"
#include "io/render/render_option_fields.h"
#include "kinematics/calibration_settings_fields.h"
#include "retarget/option_fields.h"
#include "tests/support/test_support.h"
#include "workflows/align.h"
#include "workflows/animate.h"
#include "workflows/animate_fields.h"
#include "workflows/clearance.h"
#include "workflows/control_point_fields.h"
#include "workflows/demo.h"
#include "workflows/floor_fields.h"
#include "workflows/frame_fields.h"
#include "workflows/landmarks.h"
#include "workflows/patches.h"
#include "workflows/render.h"
#include "workflows/render_fields.h"
#include "workflows/retarget.h"
#include "workflows/run_switch_fields.h"
#include "workflows/segment.h"

namespace mannequin {
namespace {

using testing::RunCli;

// One flag of a --help listing: its description and the default CLI11 shows ("=1200").
struct HelpFlag {
  std::string description;
  std::string default_text;  // "" when none is shown
};

// The flags of `command --help` (CLI11's layout: "  --name TYPE=DEFAULT   description", the
// description on the next line when the name column overflows).
std::map<std::string, HelpFlag> HelpFlags(const std::string& command) {
  const auto r = RunCli({command, "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::map<std::string, HelpFlag> flags;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& line = lines[i];
    if (line.rfind("  -", 0) != 0) continue;
    const std::size_t gap = line.find("  ", 2);
    const std::string name_column = line.substr(2, gap == std::string::npos ? gap : gap - 2);
    HelpFlag flag;
    if (gap != std::string::npos) {
      flag.description = line.substr(line.find_first_not_of(' ', gap));
    } else if (i + 1 < lines.size()) {
      flag.description = lines[i + 1].substr(lines[i + 1].find_first_not_of(' '));
    }
    const std::string first = name_column.substr(0, name_column.find(' '));
    const std::size_t space = name_column.find(' ');
    if (space != std::string::npos) {
      const std::string type = name_column.substr(space + 1, name_column.find(' ', space + 1));
      const std::size_t equals = type.rfind('=');
      if (equals != std::string::npos) flag.default_text = type.substr(equals + 1);
    }
    // "-h,--help": the long name.
    flags[first.substr(first.rfind(',') == std::string::npos ? 0 : first.rfind(',') + 1)] = flag;
  }
  return flags;
}

// A registered field as its command should show it.
struct Bound {
  std::string name;          // registered name
  std::string flag;          // --flag
  std::string help;          // the registered help (the command may append to it)
  std::string default_text;  // the struct's default when the command shows it, else ""
};

template <typename Options>
void Bind(std::vector<Bound>& bound, const OptionRegistry<Options>& fields,
          const std::vector<std::string>& names, bool show_default) {
  for (const std::string& name : names) {
    const auto& field = fields.Get(name);
    std::string value = show_default ? field.ValueText(Options{}) : "";
    if (!value.empty() && field.kind == OptionKind::kLength) value += "m";
    // "-j,--jobs": the long name, as --help lists it.
    const std::string flag = field.Flag();
    bound.push_back({name, flag.substr(flag.rfind(',') + 1), field.HelpText(), value});
  }
}

// Every bound field is declared as registered; every other flag is one of `others`.
void ExpectFlagsAreTheRegistrys(const std::string& command, const std::vector<Bound>& bound,
                                const std::set<std::string>& others) {
  const std::map<std::string, HelpFlag> flags = HelpFlags(command);
  std::set<std::string> registered;
  for (const Bound& b : bound) {
    registered.insert(b.flag);
    const auto it = flags.find(b.flag);
    if (it == flags.end()) {
      ADD_FAILURE() << command << " lacks " << b.flag << " (" << b.name << ")";
      continue;
    }
    EXPECT_EQ(it->second.description.rfind(b.help, 0), 0u)
        << command << " " << b.flag << ": '" << it->second.description << "' is not '" << b.help
        << "...'";
    EXPECT_EQ(it->second.default_text, b.default_text) << command << " " << b.flag;
  }
  for (const auto& [flag, help] : flags) {
    if (flag == "--help" || registered.count(flag) != 0) continue;
    EXPECT_EQ(others.count(flag), 1u)
        << command << " declares " << flag
        << " by hand: register it beside its options struct, or list it here if it is an input, "
           "output or request-level switch";
  }
  for (const std::string& flag : others) EXPECT_EQ(flags.count(flag), 1u) << command << " " << flag;
}

TEST(CommandFlags, RenderAndAnimateAreTheRegistrys) {
  std::vector<Bound> render;
  Bind(render, RenderOptionFields(), {"width", "height"}, true);
  Bind(render, AnimationOptionFields(), {"stride"}, true);
  Bind(render, NodeRateOptionFields(), {"fps"}, false);
  Bind(render, FloorFields<RenderRequest>(), {"floor"}, true);
  Bind(render, FrameSelectionFields(), {"frames", "frame", "rest_frame"}, false);
  Bind(render, RenderSwitchFields(), {"sheet"}, false);
  ExpectFlagsAreTheRegistrys("render", render,
                             {"--mannequin", "--data", "--out", "--patches", "--targets", "--video",
                              "--residuals", "--torques"});
  std::vector<Bound> animate;
  Bind(animate, AnimationExportOptionFields(), {"format", "layout"}, true);
  Bind(animate, AnimationOptionFields(), {"stride"}, false);
  Bind(animate, NodeRateOptionFields(), {"fps", "accelerations"}, false);
  Bind(animate, FloorFields<AnimateRequest>(), {"floor"}, true);
  Bind(animate, FrameSelectionFields(), {"frames", "frame", "rest_frame"}, false);
  Bind(animate, AnimateSwitchFields(), {"velocities"}, false);
  ExpectFlagsAreTheRegistrys(
      "animate", animate,
      {"--mannequin", "--control", "--data", "--out", "--blender-script", "--patches"});
}

TEST(CommandFlags, FittingCommandsAreTheRegistrys) {
  std::vector<Bound> calibrate;
  Bind(calibrate, CalibrationSettingFields(), {"stature", "symmetry_weight"}, false);
  Bind(calibrate, LinkLengthOptionFields(), {"loss", "fixed_origin", "neutral"}, false);
  Bind(calibrate, LinkLengthOptionFields(), {"loss_scale"}, true);
  Bind(calibrate, QualityGateFields(), {"max_rms", "max_error"}, false);
  Bind(calibrate, FrameSelectionFields(), {"frames"}, false);
  Bind(calibrate, CalibrateRunFields(), {"motion_frames"}, true);
  ExpectFlagsAreTheRegistrys(
      "calibrate", calibrate,
      {"--model", "--mannequin", "--targets", "--map", "--out", "--report", "--markdown"});
  std::vector<Bound> align;
  Bind(align, AlignOptionFields(), {"scale_segments", "floor_height", "loss", "loss_scale"}, false);
  Bind(align, QualityGateFields(), {"max_rms", "max_error"}, false);
  Bind(align, FrameSelectionFields(), {"frame"}, false);
  ExpectFlagsAreTheRegistrys("align", align,
                             {"--mannequin", "--map", "--targets", "--out", "--report", "--junit",
                              "--markdown", "--no-scale", "--config"});
  std::vector<Bound> ik;
  Bind(ik, IkOptionFields(), {"loss", "loss_scale"}, true);
  Bind(ik, QualityGateFields(), {"max_rms", "max_error"}, false);
  Bind(ik, FrameSelectionFields(), {"frames", "frame"}, false);
  ExpectFlagsAreTheRegistrys("ik", ik, {"--model", "--targets", "--map", "--out", "--report"});
  std::vector<Bound> retarget;
  Bind(retarget, RetargetOptionFields(), {"feet"}, true);
  Bind(retarget, FrameSelectionFields(), {"frames", "frame"}, false);
  ExpectFlagsAreTheRegistrys(
      "retarget", retarget,
      {"--mocap", "--map", "--mannequin", "--model", "--out", "--angles", "--source-model"});
}

TEST(CommandFlags, BodyCommandsAreTheRegistrys) {
  std::vector<Bound> synth;
  Bind(synth, SynthOptionFields(), {"loop_nodes", "ring_spacing", "annulus_rings"}, true);
  ExpectFlagsAreTheRegistrys("synth", synth, {"--out"});
  std::vector<Bound> segment;
  Bind(segment, SegmentOptionFields(),
       {"group", "part", "units", "up", "front", "height", "scale", "cap_holes", "keep_posture"},
       false);
  ExpectFlagsAreTheRegistrys(
      "segment", segment, {"--mesh", "--landmarks", "--joint-map", "--out", "--report", "--png"});
  std::vector<Bound> landmarks;
  Bind(landmarks, LandmarksOptionFields(),
       {"group", "part", "units", "up", "front", "height", "scale"}, false);
  ExpectFlagsAreTheRegistrys("landmarks", landmarks, {"--mesh", "--out", "--png"});
  std::vector<Bound> patches;
  Bind(patches, PatchOptionFields(),
       {"resolution", "pelvis_torso_vertical_ratio", "hip_vertical_ratio", "hip_medial_shift",
        "skin_tolerance"},
       true);
  Bind(patches, PatchOptionFields(), {"no_skin_fit", "no_placement", "wrists_and_ankles"}, false);
  Bind(patches, FrameSelectionFields(), {"frames", "frame", "rest_frame"}, false);
  Bind(patches, AnimationOptionFields(), {"stride"}, true);
  Bind(patches, JsonOutputFields(), {"json"}, false);
  ExpectFlagsAreTheRegistrys("patches", patches, {"--mannequin", "--out", "--report", "--data"});
  // centroids binds no options struct (its --group is the segment files' reader's).
  std::vector<Bound> centroids;
  Bind(centroids, JsonOutputFields(), {"json"}, false);
  ExpectFlagsAreTheRegistrys("centroids", centroids, {"--group"});
}

TEST(CommandFlags, MotionAndContactCommandsAreTheRegistrys) {
  std::vector<Bound> mocap;
  Bind(mocap, MocapReadOptionFields(), {"units", "rate_hz"}, true);
  Bind(mocap, FrameSelectionFields(), {"frames", "frame"}, false);
  std::vector<Bound> control_points = mocap;
  Bind(mocap, JsonOutputFields(), {"json"}, false);
  ExpectFlagsAreTheRegistrys("inspect", mocap, {"--map"});
  Bind(control_points, ControlPointSwitchFields(), {"from"}, false);
  Bind(control_points, ControlPointSwitchFields(), {"gaps"}, true);
  Bind(control_points, AnimationOptionFields(), {"stride"}, true);
  ExpectFlagsAreTheRegistrys("control-points", control_points,
                             {"--input", "--mocap", "--map", "--model", "--angles", "--out"});
  std::vector<Bound> fk;
  Bind(fk, DhControlPointOptionFields(), {"axes", "stride"}, true);
  Bind(fk, FrameSelectionFields(), {"frames", "frame"}, false);
  Bind(fk, JsonOutputFields(), {"json"}, false);
  ExpectFlagsAreTheRegistrys("fk", fk, {"--model", "--angles", "--out"});
  std::vector<Bound> torques;
  Bind(torques, ContactTorqueOptionFields(), {"fps"}, true);
  ExpectFlagsAreTheRegistrys(
      "torques", torques,
      {"--mannequin", "--forces", "--out", "--report", "--model", "--angles", "--data"});
  std::vector<Bound> clearance;
  Bind(clearance, ClearanceOptionFields(), {"contact_distance", "stiffness"}, true);
  Bind(clearance, FloorFields<ClearanceRequest>(), {"floor"}, true);
  Bind(clearance, FrameSelectionFields(), {"rest_frame"}, false);
  Bind(clearance, ClearanceRunFields(), {"axes"}, true);
  ExpectFlagsAreTheRegistrys(
      "clearance", clearance,
      {"--mannequin", "--data", "--garment", "--garment-mesh", "--out", "--forces", "--patches"});
  std::vector<Bound> demo;
  Bind(demo, ForceFields<DemoRequest>(), {"force"}, false);
  ExpectFlagsAreTheRegistrys("demo", demo, {"--out", "--fixtures"});
  std::vector<Bound> batch;
  Bind(batch, BatchRunFields(), {"jobs"}, false);
  // The default shown is the machine's cores (app/batch.cc sets it before binding).
  batch.back().default_text = std::to_string(std::max(1u, std::thread::hardware_concurrency()));
  Bind(batch, BatchShardFields(), {"shard"}, false);
  Bind(batch, ForceFields<BatchRequest>(), {"force"}, false);
  ExpectFlagsAreTheRegistrys("batch", batch, {"--summary", "--markdown", "--junit"});
}

// The requests' defaults are the registered structs' (what --help shows is what runs).
TEST(CommandFlags, RequestDefaultsAreTheRegisteredStructs) {
  EXPECT_EQ(AnimateRequest{}.format, AnimationExportOptions{}.format);
  EXPECT_EQ(AnimateRequest{}.layout, AnimationExportOptions{}.gltf_layout);
  EXPECT_EQ(RenderRequest{}.stride, AnimationOptions{}.stride);
  EXPECT_EQ(PatchesRequest{}.stride, AnimationOptions{}.stride);
  EXPECT_EQ(ControlPointsRequest{}.stride, AnimationOptions{}.stride);
  EXPECT_EQ(RenderRequest{}.render.width, RenderOptions{}.width);
  // The batch planner passes animate's registered flags.
  EXPECT_EQ(AnimationExportOptionFields().Get("format").Flag(), cli::kFormat);
  EXPECT_EQ(AnimationOptionFields().Get("stride").Flag(), cli::kStride);
}

// animate has always taken glb for gltf; the registry reads it so, names gltf, refuses others.
TEST(CommandFlags, AnimationFormatReadsGlbAsGltf) {
  const auto& format = AnimationExportOptionFields().Get("format");
  AnimationExportOptions options;
  options.format = AnimationFormat::kObj;
  ASSERT_TRUE(format.choose(options, "glb"));
  EXPECT_EQ(options.format, AnimationFormat::kGltf);
  EXPECT_EQ(format.ValueText(options), "gltf");
  EXPECT_FALSE(format.choose(options, "fbx"));
  EXPECT_EQ(OptionChoiceNames(format.choices), "seg, obj, ply or gltf");
  EXPECT_TRUE(format.choose(options, "ply"));
  EXPECT_EQ(options.format, AnimationFormat::kPly);
  // A stride the manifest or the flag gives is checked as a whole number >= 1.
  AnimationOptions animation;
  EXPECT_EQ(AnimationOptionFields().Get("stride").SetNumber(animation, 1.5),
            "expected a whole number >= 1");
  EXPECT_EQ(AnimationOptionFields().Get("stride").SetNumber(animation, 3), std::nullopt);
  EXPECT_EQ(animation.stride, 3);
}

// Each registered check passes its struct's default (a check no stricter than the default).
template <typename Options>
void ExpectDefaultsPassTheirChecks(const OptionRegistry<Options>& fields) {
  for (const auto& field : fields.fields()) {
    if (!field.check) continue;
    Options options;
    const double value = field.kind == OptionKind::kInteger ? field.integer(options)
                         : field.number                     ? field.number(options)
                                        : field.optional_number(options).value_or(1.0);
    EXPECT_EQ(field.check(value), std::nullopt) << field.name << " = " << value;
  }
}

// The request-level switches' checks take their defaults (rest_frame's -1 is "not given").
TEST(CommandFlags, SwitchRegistrationsAcceptTheirDefaults) {
  ExpectDefaultsPassTheirChecks(RenderSwitchFields());
  ExpectDefaultsPassTheirChecks(CalibrateRunFields());
  ExpectDefaultsPassTheirChecks(BatchRunFields());
  EXPECT_EQ(ControlPointSwitchFields().Get("gaps").check_text("fail"), std::nullopt);
  EXPECT_EQ(FrameSelectionFields().Get("rest_frame").check(-1), "frames count from 0, found -1");
}

TEST(CommandFlags, NewRegistrationsAcceptTheirDefaults) {
  ExpectDefaultsPassTheirChecks(RenderOptionFields());
  ExpectDefaultsPassTheirChecks(AnimationOptionFields());
  ExpectDefaultsPassTheirChecks(NodeRateOptionFields());
  ExpectDefaultsPassTheirChecks(StanceOptionFields());
  ExpectDefaultsPassTheirChecks(FootPlantOptionFields());
  ExpectDefaultsPassTheirChecks(SynthOptionFields());
  ExpectDefaultsPassTheirChecks(DhControlPointOptionFields());
  StanceOptions stance;
  EXPECT_NE(StanceOptionFields().Get("floor_quantile").SetNumber(stance, 1.0), std::nullopt);
  FootPlantOptions plant;
  EXPECT_NE(FootPlantOptionFields().Get("blend_s").SetNumber(plant, -0.1), std::nullopt);
}

}  // namespace
}  // namespace mannequin
