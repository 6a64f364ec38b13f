// CLI tests of `mannequin calibrate` on the fixture mannequin and DH template.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "body/synth_mannequin.h"
#include "io/legacy/mannequin_directory.h"
#include "io/model/dh_model_file.h"
#include "kinematics/forward_kinematics.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using testing::FixturePath;
using testing::MapPath;
using testing::RunCli;
using testing::SharedDataPath;
using testing::TempDir;

std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The committed fixture mannequin, or (until it is committed) the same synthetic mannequin
// written to a temporary folder.
std::string FixtureMannequin() {
  const std::string committed = FixturePath("mannequin");
  if (std::filesystem::exists(committed + "/torso.seg")) return committed;
  const std::string dir = TempDir("calibrate_mannequin");
  const SyntheticMannequin synth = GenerateSyntheticMannequin();
  MannequinSegments segments;
  for (int s = 0; s < kSegmentCount; ++s) segments[s] = synth.segments[s];
  WriteMannequinDirectory(dir, segments);
  return dir;
}

TEST(CalibrateCli, FixtureGivesAModelThatLoadsAndRunsFk) {
  const std::string dir = TempDir("calibrate_cli");
  const std::string out = dir + "/model.yaml", report = dir + "/r.json", md = dir + "/r.md";
  const auto result = RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"),
                              "--mannequin", FixtureMannequin(), "--out", out, "--report", report,
                              "--markdown", md, "--stature", "1.75", "--symmetry-weight", "10"});
  ASSERT_EQ(result.exit_code, 0) << result.err;
  const DhModel calibrated = ReadDhModel(out);
  const DhModel tmpl = ReadDhModel(FixturePath("dh/full_body.yaml"));
  ASSERT_EQ(calibrated.DofCount(), tmpl.DofCount());
  // The fixture mannequin is built to the template's limbs: forearm and shank within 2 mm
  // (their centroids are the joint centres; the priors only touch them weakly).
  for (const char* name : {"r_wrist_2", "l_wrist_2"}) {
    const int i = calibrated.DofIndex(name);
    EXPECT_NEAR(std::abs(calibrated.dofs[i].d), std::abs(tmpl.dofs[i].d), 0.002) << name;
  }
  for (const char* name : {"r_knee_1", "l_knee_1"}) {
    const int i = calibrated.DofIndex(name);
    EXPECT_NEAR(calibrated.dofs[i].a, tmpl.dofs[i].a, 0.002) << name;
  }
  const auto frames = DofFrames(calibrated, std::vector<double>(calibrated.DofCount(), 0.0));
  EXPECT_EQ(frames.size(), static_cast<size_t>(calibrated.DofCount()));

  const std::string json = ReadText(report);
  for (const char* key : {"\"units\"", "\"joints\"", "\"rms\"", "\"max\"", "\"lengths\"",
                          "\"std_dev\"", "\"closed_form\"", "\"correlated\"", "\"unobservable\"",
                          "\"offsets\"", "\"solver\"", "\"iterations\"", "\"termination\""}) {
    EXPECT_NE(json.find(key), std::string::npos) << key;
  }
  EXPECT_NE(ReadText(md).find("| r_elbow_2.d |"), std::string::npos);

  // fk accepts the calibrated model (a zero history of the model's DOF count).
  const std::string angles = dir + "/zero.angles";
  {
    std::ofstream a(angles);
    for (int i = 0; i < calibrated.DofCount(); ++i) a << (i ? " " : "") << 0;
    a << "\n";
  }
  const auto fk = RunCli({"fk", "--model", out, "--angles", angles, "--out", dir + "/cp.dat"});
  if (fk.err.find("not implemented") != std::string::npos) {
    GTEST_SKIP() << "fk is not implemented yet; the model was checked in-process";
  }
  EXPECT_EQ(fk.exit_code, 0) << fk.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/cp.dat"));
}

TEST(CalibrateCli, MalformedTemplateExitsTwoWithFileAndLine) {
  const std::string dir = TempDir("calibrate_bad");
  const std::string bad = dir + "/bad.yaml";
  std::string text = ReadText(FixturePath("dh/full_body.yaml"));
  const auto at = text.find("d: 0.08663");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 10, "d: nope");
  { std::ofstream(bad) << text; }
  const auto result = RunCli({"calibrate", "--model", bad, "--mannequin", FixtureMannequin(),
                              "--out", dir + "/m.yaml", "--report", dir + "/r.json"});
  EXPECT_EQ(result.exit_code, 2);
  EXPECT_NE(result.err.find(bad + ":"), std::string::npos) << result.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/r.json"));
}

TEST(CalibrateCli, MissingMannequinAndBadFlagsExitTwo) {
  const std::string dir = TempDir("calibrate_missing");
  auto run = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = {
        "calibrate", "--model",      FixturePath("dh/full_body.yaml"), "--out", dir + "/m.yaml",
        "--report",  dir + "/r.json"};
    args.insert(args.end(), extra.begin(), extra.end());
    return RunCli(args);
  };
  const auto missing = run({"--mannequin", dir + "/nowhere"});
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("nowhere"), std::string::npos) << missing.err;
  EXPECT_EQ(run({"--mannequin", FixtureMannequin(), "--loss", "square"}).exit_code, 2);
  EXPECT_EQ(run({"--mannequin", FixtureMannequin(), "--stature", "-1"}).exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/m.yaml"));
}

// Issue 12: the MakeHuman body segmented from its skeleton (docs/real_body.md). Joint RMS
// <= 10 mm; upper arm, forearm, thigh and shank of the calibrated model (q = 0) within 5 mm
// (ISO 20685) of the scan's distances between edge centroids; the gates exit 1.
TEST(CalibrateCli, MakeHumanBodyPostureAwareLengths) {
  const std::string obj = testing::SharedDataPath("makehuman/base.obj");
  const std::string skel = testing::SharedDataPath("makehuman/default.mhskel");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(skel);
  const std::string dir = TempDir("calibrate_mh");
  const auto seg = RunCli({"segment", "--mesh", obj, "--group", "body", "--units", "dm", "--up",
                           "y", "--front", "z", "--landmarks", skel, "--out", dir + "/mannequin"});
  ASSERT_EQ(seg.exit_code, 0) << seg.err;
  const std::string report = dir + "/r.json";
  const auto run = RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"), "--mannequin",
                           dir + "/mannequin", "--out", dir + "/model.yaml", "--report", report,
                           "--max-rms", "10mm"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // The Winter priors take the scan's own stature (head top to sole), not the template's.
  EXPECT_NE(run.err.find("the scan's stature"), std::string::npos) << run.err;
  const nlohmann::json r = nlohmann::json::parse(ReadText(report));
  EXPECT_LE(r["rms"].get<double>(), 0.010);
  EXPECT_FALSE(r["posture"].empty());
  std::map<std::string, Eigen::Vector3d> centroid;
  for (const auto& joint : r["joints"]) {
    const auto& c = joint["centroid"];
    centroid[joint["name"]] = Eigen::Vector3d(c[0], c[1], c[2]);
  }
  std::map<std::string, double> length;
  for (const auto& l : r["lengths"]) length[l["name"]] = std::abs(l["fitted"].get<double>());
  constexpr double kIso20685 = 0.005;
  for (const std::string side : {"right", "left"}) {
    const std::string p = side.substr(0, 1) + "_";
    auto dist = [&](const char* a, const char* b) {
      return (centroid[side + "_" + a] - centroid[side + "_" + b]).norm();
    };
    EXPECT_NEAR(length[p + "elbow_2.d"], dist("shoulder", "elbow"), kIso20685) << side;
    EXPECT_NEAR(length[p + "wrist_2.d"], dist("elbow", "wrist"), kIso20685) << side;
    EXPECT_NEAR(length[p + "hip_3.d"], dist("hip", "knee"), kIso20685) << side;
    EXPECT_NEAR(length[p + "knee_1.a"], dist("knee", "ankle"), kIso20685) << side;
  }
  const auto gated = RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"),
                             "--mannequin", dir + "/mannequin", "--out", dir + "/m2.yaml",
                             "--report", dir + "/r2.json", "--max-error", "0.1mm"});
  EXPECT_EQ(gated.exit_code, 1) << gated.err;
  EXPECT_NE(gated.err.find("quality gate failed"), std::string::npos) << gated.err;
  EXPECT_EQ(RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"), "--mannequin",
                    dir + "/mannequin", "--out", dir + "/m3.yaml", "--report", dir + "/r3.json",
                    "--max-rms", "10"})
                .exit_code,
            2);
}

// Lengths from joint centres: the fixture model's own walking motion through fk, several
// frames; the limbs come back to the template.
TEST(CalibrateCli, TargetsFromAnimationDataGiveTheTemplatesLimbs) {
  const std::string dir = TempDir("calibrate_targets");
  const auto fk = RunCli({"fk", "--model", FixturePath("dh/full_body.yaml"), "--angles",
                          FixturePath("dh/walking.angles"), "--out", dir + "/walk.dat"});
  ASSERT_EQ(fk.exit_code, 0) << fk.err;
  const auto run = RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"), "--targets",
                           dir + "/walk.dat", "--frames", "0:4", "--out", dir + "/model.yaml",
                           "--report", dir + "/r.json"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(ReadText(dir + "/r.json"));
  EXPECT_EQ(r["frames"].size(), 4u);
  EXPECT_LT(r["rms"].get<double>(), 0.002);
  const DhModel tmpl = ReadDhModel(FixturePath("dh/full_body.yaml"));
  for (const auto& l : r["lengths"]) {
    const std::string name = l["name"];
    if (name.find("elbow_2.d") == std::string::npos &&
        name.find("wrist_2.d") == std::string::npos && name.find("hip_3.d") == std::string::npos &&
        name.find("knee_1.a") == std::string::npos) {
      continue;
    }
    EXPECT_NEAR(l["fitted"].get<double>(), l["template"].get<double>(), 0.002) << name;
  }
  EXPECT_EQ(RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"), "--targets",
                    dir + "/walk.dat", "--frames", "0:100000", "--out", dir + "/m.yaml", "--report",
                    dir + "/r2.json"})
                .exit_code,
            2);
}

// A whole motion (CMU 131_01, 994 frames) over an evenly spread subset, postures started from
// ik's: every frame fitted, and the limb lengths (observable) those of the motion's first frames.
TEST(CalibrateCli, WholeMotionOverASpreadSubsetStartedFromIk) {
  constexpr double kJointRmsBar = 0.010;  // m (issue 23)
  constexpr double kLengthBar = 0.005;    // m, against a frames 0:5 calibration
  constexpr int kSubset = 15;             // --motion-frames: a few seconds of CI
  const std::string dir = TempDir("calibrate_motion");
  const std::string data = SharedDataPath("cmu/131_01.bvh");
  const auto run = [&](std::vector<std::string> extra, const std::string& report) {
    std::vector<std::string> args = {"calibrate",
                                     "--model",
                                     FixturePath("dh/full_body.yaml"),
                                     "--targets",
                                     data,
                                     "--map",
                                     MapPath("cmu_bvh.yaml"),
                                     "--out",
                                     dir + "/" + report + ".yaml",
                                     "--report",
                                     dir + "/" + report + ".json"};
    args.insert(args.end(), extra.begin(), extra.end());
    const auto r = RunCli(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(ReadText(dir + "/" + report + ".json"));
  };
  const nlohmann::json whole = run({"--motion-frames", std::to_string(kSubset)}, "whole");
  const nlohmann::json start = run({"--frames", "0:5"}, "start");
  ASSERT_EQ(whole["frames"].size(), static_cast<size_t>(kSubset));
  EXPECT_EQ(whole["frames"][0]["frame"].get<int>(), 0);
  EXPECT_GT(whole["frames"][kSubset - 1]["frame"].get<int>(), 900);  // spread to the end
  EXPECT_LT(whole["rms"].get<double>(), kJointRmsBar);
  for (const auto& f : whole["frames"])
    EXPECT_LT(f["rms"].get<double>(), kJointRmsBar) << f["frame"];
  std::map<std::string, double> first;
  for (const auto& l : start["lengths"]) first[l["name"]] = l["fitted"];
  int limbs = 0;
  for (const auto& l : whole["lengths"]) {
    const std::string name = l["name"];
    if (name.find("elbow_2.d") == std::string::npos &&
        name.find("wrist_2.d") == std::string::npos && name.find("hip_3.d") == std::string::npos &&
        name.find("knee_1.a") == std::string::npos) {
      continue;
    }
    ++limbs;
    EXPECT_NEAR(l["fitted"].get<double>(), first[name], kLengthBar) << name;
  }
  EXPECT_EQ(limbs, 8);
}

// The three shared walks over a spread subset: Ceres converges (the lengths no standing
// posture sees are held, calib/link_lengths.h) and the trunk is a trunk. Before, CMU, the
// Plug-in Gait and the OpenSim walk ran to the iteration limit with a negative neck and
// clavicle height and an upper spine up to 0.9 m long.
TEST(CalibrateCli, SharedWalksConvergeWithAPlausibleTrunk) {
  constexpr int kSubset = 12;  // --motion-frames (the CLI default is 40: docs/retargeting.md)
  struct Trial {
    const char* data;
    const char* map;
  };
  const std::string dir = TempDir("calibrate_walks");
  const DhModel tmpl = ReadDhModel(FixturePath("dh/full_body.yaml"));
  auto template_value = [&](const std::string& name) {
    const DhDof& dof = tmpl.dofs[tmpl.DofIndex(name.substr(0, name.size() - 2))];
    return name.back() == 'd' ? dof.d : dof.a;
  };
  for (const Trial& trial : {Trial{"cmu/131_01.bvh", "cmu_bvh.yaml"},
                             Trial{"btk/PiG_Motion-FlatFoot-Full.c3d", "vicon_plugin_gait.yaml"},
                             Trial{"opensim/subject01_walk1.trc", "opensim_trc.yaml"}}) {
    MANNEQUIN_REQUIRE_SHARED_DATA(SharedDataPath(trial.data));
    const auto run = RunCli({"calibrate", "--model", FixturePath("dh/full_body.yaml"), "--targets",
                             SharedDataPath(trial.data), "--map", MapPath(trial.map), "--out",
                             dir + "/model.yaml", "--report", dir + "/r.json", "--motion-frames",
                             std::to_string(kSubset)});
    ASSERT_EQ(run.exit_code, 0) << trial.data << ": " << run.err;
    const nlohmann::json r = nlohmann::json::parse(ReadText(dir + "/r.json"));
    EXPECT_EQ(r["solver"]["termination"], "CONVERGENCE") << trial.data;
    for (const auto& l : r["lengths"]) {
      const std::string name = l["name"];
      const bool trunk = name.rfind("spine_", 0) == 0 || name == "neck_1.d" ||
                         name.find("clavicle_1.d") != std::string::npos;
      if (!trunk) continue;
      // The template's direction, and not twice its length (the subjects are 1.6-1.9 m).
      const double fitted = l["fitted"].get<double>(), expected = template_value(name);
      EXPECT_GT(fitted / expected, 0.0) << trial.data << " " << name << " " << fitted;
      EXPECT_LT(fitted / expected, 2.0) << trial.data << " " << name << " " << fitted;
    }
    for (const char* side : {"r_", "l_"}) {
      // Clavicle and shoulder lateral parts: each positive, together half a shoulder width.
      double clavicle = 0.0, shoulder = 0.0;
      for (const auto& l : r["lengths"]) {
        if (l["name"] == std::string(side) + "clavicle_1.a") clavicle = l["fitted"];
        if (l["name"] == std::string(side) + "shoulder_2.a") shoulder = l["fitted"];
      }
      EXPECT_GT(clavicle, 0.0) << trial.data << " " << side;
      EXPECT_GT(shoulder, 0.0) << trial.data << " " << side;
      EXPECT_GT(clavicle + shoulder, 0.12) << trial.data << " " << side;
      EXPECT_LT(clavicle + shoulder, 0.25) << trial.data << " " << side;
    }
  }
}

// A template with joint limits (the AAOS ranges its comments give, added on a copy where the
// template has none): the motion's solve still converges, every fitted posture inside the
// limits, and the joints within the 10 mm RMS.
TEST(CalibrateCli, WholeMotionWithJointLimitsConvergesInsideThem) {
  constexpr double kJointRmsBar = 0.010;  // m (issue 23)
  constexpr int kSubset = 12;
  const std::string data = SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(data);
  const std::string dir = TempDir("calibrate_limits");
  const std::map<std::string, std::pair<double, double>> limits = {
      {"knee_1", {-0.174533, 2.356194}},
      {"hip_2", {-0.523599, 2.094395}},
      {"hip_1", {-0.523599, 0.785398}},
      {"hip_3", {-0.785398, 0.785398}},
      {"elbow_1", {-0.261799, 2.617994}}};
  std::istringstream in(ReadText(FixturePath("dh/full_body.yaml")));
  std::ofstream out(dir + "/limited.yaml");
  for (std::string line; std::getline(in, line);) {
    for (const auto& [dof, range] : limits) {
      for (const char* side : {"r_", "l_"}) {
        if (line.find("{name: " + std::string(side) + dof + ",") == std::string::npos ||
            line.find("min:") != std::string::npos) {
          continue;  // not this DOF, or limited already (the shipped template is, since ik)
        }
        line.pop_back();  // the closing brace
        line += ", min: " + std::to_string(range.first) + ", max: " + std::to_string(range.second) +
                "}";
      }
    }
    out << line << "\n";
  }
  out.close();
  const auto run =
      RunCli({"calibrate", "--model", dir + "/limited.yaml", "--targets", data, "--map",
              MapPath("vicon_plugin_gait.yaml"), "--out", dir + "/m.yaml", "--report",
              dir + "/r.json", "--motion-frames", std::to_string(kSubset)});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json r = nlohmann::json::parse(ReadText(dir + "/r.json"));
  EXPECT_EQ(r["solver"]["termination"], "CONVERGENCE");
  EXPECT_LT(r["rms"].get<double>(), kJointRmsBar);
  constexpr double kDegPerRad = 57.29577951308232;
  constexpr double kRoundingDeg = 1e-3;  // the limits above are written to 6 decimals
  for (const auto& f : r["frames"]) {
    for (const auto& [dof, range] : limits) {
      for (const char* side : {"r_", "l_"}) {
        const double angle = f["posture"][std::string(side) + dof].get<double>();
        EXPECT_GE(angle, range.first * kDegPerRad - kRoundingDeg) << side << dof << f["frame"];
        EXPECT_LE(angle, range.second * kDegPerRad + kRoundingDeg) << side << dof << f["frame"];
      }
    }
  }
}

}  // namespace
}  // namespace mannequin
