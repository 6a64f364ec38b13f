// The commands declare their option flags from the registrations (core/option_registry.h):
// every field a command binds is in its --help with the registered help, and the flags the
// batch planner passes (batch/cli_flags.h) are the registered names.
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "batch/cli_flags.h"
#include "body/patch_option_fields.h"
#include "calib/option_fields.h"
#include "core/quality_gate.h"
#include "io/mocap/mocap_read_fields.h"
#include "kinematics/calibration_settings_fields.h"
#include "retarget/option_fields.h"
#include "tests/support/test_support.h"
#include "workflows/landmarks.h"
#include "workflows/retarget.h"

namespace mannequin {
namespace {

using testing::RunCli;

template <typename Options>
void ExpectInHelp(const std::string& command, const OptionRegistry<Options>& fields,
                  const std::vector<std::string>& names) {
  const auto r = RunCli({command, "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const std::string& name : names) {
    const auto& field = fields.Get(name);
    EXPECT_NE(r.out.find(field.Flag()), std::string::npos) << command << " " << name;
    EXPECT_NE(r.out.find(field.HelpText()), std::string::npos) << command << " " << name;
  }
}

TEST(OptionFlags, CalibrateIkRetargetDeclareTheRegisteredFlags) {
  ExpectInHelp("calibrate", CalibrationSettingFields(), {"stature", "symmetry_weight"});
  ExpectInHelp("calibrate", LinkLengthOptionFields(),
               {"loss", "loss_scale", "fixed_origin", "neutral"});
  ExpectInHelp("ik", IkOptionFields(), {"loss", "loss_scale"});
  ExpectInHelp("retarget", RetargetOptionFields(), {"feet"});
  ExpectInHelp("landmarks", LandmarksOptionFields(),
               {"group", "part", "units", "up", "front", "height", "scale"});
  ExpectInHelp("clearance", ClearanceOptionFields(), {"contact_distance", "stiffness"});
  ExpectInHelp("torques", ContactTorqueOptionFields(), {"fps"});
  ExpectInHelp("control-points", MocapReadOptionFields(), {"units", "rate_hz"});
  ExpectInHelp("inspect", MocapReadOptionFields(), {"units", "rate_hz"});
  EXPECT_EQ(CalibrationSettingFields().Get("stature").Flag(), cli::kStature);
}

// The one gate registration gives align, calibrate and ik their --max-rms/--max-error, under
// the names the batch planner passes; a bare gate above 1 m and a gate of 0 are refused.
TEST(OptionFlags, GateFlagsAreTheRegisteredOnes) {
  for (const char* command : {"align", "calibrate", "ik"}) {
    ExpectInHelp(command, QualityGateFields(), {"max_rms", "max_error"});
  }
  EXPECT_EQ(QualityGateFields().Get("max_rms").Flag(), cli::kMaxRms);
  EXPECT_EQ(QualityGateFields().Get("max_error").Flag(), cli::kMaxError);
  for (const char* value : {"0", "-1mm", "25"}) {
    const auto r = RunCli({"ik", "--max-error", value});
    EXPECT_EQ(r.exit_code, 2) << value;
    EXPECT_NE(r.err.find("--max-error"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("residual gate"), std::string::npos) << r.err;
  }
}

// The calibration settings' checks are the model file's (one registration): a flag refuses
// what the file refuses.
TEST(OptionFlags, CalibrationSettingFlagsCheckAsTheModelFileDoes) {
  for (const char* flag : {"--symmetry-weight", "--stature"}) {
    const auto r = RunCli({"calibrate", flag, "0"});
    EXPECT_EQ(r.exit_code, 2) << flag;
    EXPECT_NE(r.err.find(std::string(flag) + ": expected a positive number"), std::string::npos)
        << r.err;
  }
}

// PatchOptions is registered under patches' flag names (app/patches.cc still binds them by
// hand, its lane's to move): every registered flag is one patches declares, and a negated
// field clears its member.
TEST(OptionFlags, PatchOptionsAreRegisteredUnderPatchesFlags) {
  const auto r = RunCli({"patches", "--help"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& field : PatchOptionFields().fields()) {
    EXPECT_NE(r.out.find("  " + field.Flag()), std::string::npos) << field.name;
  }
  PatchOptions patches;
  EXPECT_EQ(PatchOptionFields().Get("resolution").ValueText(patches), "16");
  PatchOptionFields().Get("no_skin_fit").SetYes(patches, true);
  EXPECT_FALSE(patches.keep_under_skin);
}

// A choice outside the registered names is a usage error naming the flag and the choices.
TEST(OptionFlags, ChoiceOutsideTheNamesIsRefused) {
  const auto r = RunCli({"retarget", "--angles", testing::FixturePath("dh/walking.angles"),
                         "--model", testing::FixturePath("dh/full_body.yaml"), "--out",
                         testing::TempDir("option_flags") + "/r.dat", "--feet", "flying"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--feet: expected planted or free, got 'flying'"), std::string::npos)
      << r.err;
  const auto ik = RunCli({"ik", "--model", testing::FixturePath("dh/full_body.yaml"), "--targets",
                          testing::FixturePath("mannequin/control_points.dat"), "--out",
                          testing::TempDir("option_flags") + "/h.angles", "--report",
                          testing::TempDir("option_flags") + "/r.json", "--loss", "l2"});
  EXPECT_EQ(ik.exit_code, 2);
  EXPECT_NE(ik.err.find("--loss: expected none, huber or cauchy, got 'l2'"), std::string::npos)
      << ik.err;
}

// A registered check refuses before anything is read: the flag named, exit 2.
TEST(OptionFlags, CheckedValueIsRefusedNamingTheFlag) {
  const auto r = RunCli({"landmarks", "--mesh", testing::FixturePath("mannequin/head.seg"),
                         "--scale", "-1", "--out", testing::TempDir("option_flags") + "/l.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--scale: expected a factor > 0"), std::string::npos) << r.err;
}

// --up/--front and --units have their registered checks (io/axis_name.h, core/units.h): a bad
// value is refused at the flag, in a manifest's step key and in its args with one message, before
// anything is read or run.
TEST(OptionFlags, AxesAndUnitsAreCheckedAtTheFlagAndInAManifest) {
  const std::string axes = "expected one of x, y, z, -x, -y, -z, got 'w'";
  const std::string units = "expected one of m, dm, cm, mm, in, ft, got 'parsec'";
  const std::filesystem::path dir = testing::TempDir("option_flags_frame");
  const std::string mesh = testing::FixturePath("mannequin/head.seg");
  for (const auto& [flag, value, problem] : std::vector<std::array<std::string, 3>>{
           {"--up", "w", axes}, {"--front", "w", axes}, {"--units", "parsec", units}}) {
    const auto cli =
        RunCli({"segment", "--mesh", mesh, flag, value, "--out", (dir / "s").string()});
    EXPECT_EQ(cli.exit_code, 2) << flag;
    EXPECT_NE(cli.err.find(flag + ": " + problem), std::string::npos) << cli.err;
    const std::string key = flag.substr(2);
    std::ofstream(dir / "m.yaml") << "steps: [segment]\nsubjects:\n  - {name: a, mesh: " << mesh
                                  << ", landmarks: auto,\n     segment: {" << key << ": " << value
                                  << "}}\nmotions: [{name: w, data: w.dat}]\n";
    const auto manifest = RunCli({"batch", (dir / "m.yaml").string()});
    EXPECT_EQ(manifest.exit_code, 2) << key;
    EXPECT_NE(manifest.err.find("m.yaml:4: subjects.a.segment." + key + ": " + problem),
              std::string::npos)
        << manifest.err;
    std::ofstream(dir / "a.yaml") << "steps: [segment]\nsubjects:\n  - {name: a, mesh: " << mesh
                                  << ", landmarks: auto,\n     segment_args: [" << flag << ", "
                                  << value << "]}\nmotions: [{name: w, data: w.dat}]\n";
    const auto args = RunCli({"batch", (dir / "a.yaml").string()});
    EXPECT_EQ(args.exit_code, 2) << flag;
    EXPECT_NE(args.err.find(flag + ": " + problem), std::string::npos) << args.err;
  }
  const auto mocap = RunCli({"control-points", "--units", "parsec"});
  EXPECT_EQ(mocap.exit_code, 2);
  EXPECT_NE(mocap.err.find("--units: " + units), std::string::npos) << mocap.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "s"));
}

}  // namespace
}  // namespace mannequin
