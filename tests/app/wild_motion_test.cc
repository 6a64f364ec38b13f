// Motion files from the wild (issue 24), through the CLI: every humanoid BVH here maps itself
// with `--map auto` and fits the fixture mannequin; the Plug-in Gait markers map fits a C3D
// whose labels carry a declared subject prefix and a MOTEK-style TRC (synonyms); `inspect
// --map` prints the matched table; a skeleton that is no human is refused.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/mocap/c3d_reader.h"
#include "tests/io/mocap/c3d_writer.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using testing::RunCli;

nlohmann::json ReadJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// The fit's figures the issue asks for: RMS <= 10 mm, no scale at a bound.
void ExpectGoodFit(const std::string& targets, const std::string& map, const std::string& tag) {
  SCOPED_TRACE(targets);
  const std::string root = testing::TempDir(tag);
  const std::string report = root + "/report.json";
  const auto r = RunCli({"align", "--mannequin", testing::FixturePath("mannequin"), "--targets",
                         targets, "--map", map, "--out", root + "/aligned", "--report", report});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto json = ReadJson(report);
  const double max_rms_m = 0.010;
  EXPECT_LE(json["rms"].get<double>(), max_rms_m);
  for (const auto& warning : json["warnings"]) {
    EXPECT_THAT(warning.get<std::string>(), ::testing::Not(HasSubstr("bound"))) << warning;
  }
  EXPECT_THAT(r.err, ::testing::Not(HasSubstr("bound")));
  std::cout << fs::path(targets).filename().string() << " --map " << map << ": rms "
            << json["rms"].get<double>() * 1000.0 << " mm\n";
}

TEST(WildMotion, EveryHumanoidBvhFitsWithMapAuto) {
  std::vector<std::string> paths;
  for (const char* name :
       {"mixamo_cm_joint_positions.bvh", "vrm_m_root_offset.bvh", "unreal_in.bvh"}) {
    paths.push_back(testing::FixturePath("motion/" + std::string(name)));
  }
  const std::string cmu = testing::SharedDataPath("cmu/131_01.bvh");
  if (fs::exists(cmu)) paths.push_back(cmu);
  const char* const assimp = "/usr/share/assimp/models/BVH";
  if (fs::is_directory(assimp)) {
    for (const auto& entry : fs::directory_iterator(assimp)) {
      if (entry.path().extension() == ".bvh") paths.push_back(entry.path().string());
    }
  }
  int k = 0;
  for (const std::string& path : paths)
    ExpectGoodFit(path, "auto", "wild_bvh_" + std::to_string(k++));
}

TEST(WildMotion, InspectPrintsTheMatchedTableAndRefusesNonHumans) {
  const auto r = RunCli({"inspect", testing::FixturePath("motion/unreal_in.bvh"), "--map", "auto"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("left_knee        <- calf_l"));
  EXPECT_THAT(r.out, HasSubstr("pelvis_torso     <- pelvis"));
  EXPECT_THAT(r.out, HasSubstr("missing: none"));
  EXPECT_THAT(r.err, HasSubstr("guessed in"));
  const auto bones =
      RunCli({"inspect", testing::FixturePath("motion/three_bones.bvh"), "--map", "auto"});
  EXPECT_EQ(bones.exit_code, 2);
  EXPECT_THAT(bones.err, HasSubstr("not a humanoid skeleton"));
  const auto align = RunCli({"align", "--mannequin", testing::FixturePath("mannequin"), "--targets",
                             testing::FixturePath("motion/three_bones.bvh"), "--map", "auto",
                             "--out", testing::TempDir("wild_bones") + "/out", "--report",
                             testing::TempDir("wild_bones") + "/report.json"});
  EXPECT_EQ(align.exit_code, 2);
  EXPECT_THAT(align.err, HasSubstr("not a humanoid skeleton"));
}

// A fitted scale that stops at its bound is a warning on stderr and in the report: the VRM
// fixture with thighs 3 times their length (the upper legs' scale stops at 2).
TEST(WildMotion, ScaleAtItsBoundIsAWarning) {
  std::ifstream in(testing::FixturePath("motion/vrm_m_root_offset.bvh"));
  std::stringstream text;
  text << in.rdbuf();
  std::string bvh = text.str();
  for (const std::string knee : {"JOINT LowerLeg_L", "JOINT LowerLeg_R"}) {
    const std::size_t offset = bvh.find("OFFSET ", bvh.find(knee)) + 7;
    const std::size_t end = bvh.find('\n', offset);
    std::istringstream values(bvh.substr(offset, end - offset));
    double x, y, z;
    values >> x >> y >> z;
    bvh.replace(offset, end - offset,
                std::to_string(3 * x) + " " + std::to_string(3 * y) + " " + std::to_string(3 * z));
  }
  const std::string root = testing::TempDir("wild_bound");
  std::ofstream(root + "/long_thighs.bvh") << bvh;
  const auto r = RunCli({"align", "--mannequin", testing::FixturePath("mannequin"), "--targets",
                         root + "/long_thighs.bvh", "--map", "auto", "--out", root + "/aligned",
                         "--report", root + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.err, HasSubstr("upper_leg length 2.0000 is at its upper bound 2"));
  const std::string report = ReadJson(root + "/report.json")["warnings"].dump();
  EXPECT_THAT(report, HasSubstr("upper_leg length 2.0000 is at its upper bound 2"));
  EXPECT_THAT(report, HasSubstr("tall"));  // the stature warning
}

// The first frames of BTK's Plug-in Gait walk, relabelled as other labs write them.
struct Relabelled {
  std::string c3d_path;
  std::string trc_path;
};

Relabelled WriteRelabelledTrials(const std::string& root) {
  const std::string source = testing::SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  const MocapRecording walk = SliceFrames(ReadC3dFile(source), 0, 4);
  // Vicon: every label "Jane:" + label, the prefix declared in SUBJECTS:LABEL_PREFIXES.
  testing::SyntheticC3d c3d;
  c3d.units = walk.units;
  c3d.rate = walk.rate_hz;
  c3d.frames = walk.frame_count;
  c3d.label_prefix = "Jane:";
  for (const std::string& label : walk.labels) c3d.labels.push_back("Jane:" + label);
  for (int f = 0; f < walk.frame_count; ++f) {
    for (int l = 0; l < walk.LabelCount(); ++l) {
      c3d.positions.push_back(walk.At(f, l));
      c3d.residuals.push_back(walk.IsMissing(f, l) ? -1.0 : 1.0);
    }
  }
  Relabelled out{root + "/prefixed.c3d", root + "/motek.trc"};
  std::ofstream(out.c3d_path, std::ios::binary) << testing::WriteSyntheticC3d(c3d);
  // MOTEK-style TRC: front and back waist markers, shank markers; header values two tabs apart.
  const std::map<std::string, std::string> motek = {{"LASI", "LFWT"}, {"RASI", "RFWT"},
                                                    {"LPSI", "LBWT"}, {"RPSI", "RBWT"},
                                                    {"LTIB", "LSHN"}, {"RTIB", "RSHN"}};
  std::vector<int> kept;
  for (int l = 0; l < walk.LabelCount(); ++l) {
    if (walk.labels[l].find(':') == std::string::npos && walk.labels[l].size() <= 4) {
      kept.push_back(l);
    }
  }
  std::ofstream trc(out.trc_path);
  trc << "PathFileType\t4\t(X/Y/Z)\tmotek.trc\n"
      << "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\n"
      << walk.rate_hz << "\t\t" << walk.rate_hz << "\t\t" << walk.frame_count << ".0\t\t"
      << kept.size() << "\t\tmm\n"
      << "Frame#\tTime";
  for (int l : kept) {
    const auto it = motek.find(walk.labels[l]);
    trc << "\t" << (it == motek.end() ? walk.labels[l] : it->second) << "\t\t";
  }
  trc << "\n\t";
  for (std::size_t k = 1; k <= kept.size(); ++k) trc << "\tX" << k << "\tY" << k << "\tZ" << k;
  trc << "\n\n";
  for (int f = 0; f < walk.frame_count; ++f) {
    trc << f + 1 << "\t" << f / walk.rate_hz;
    for (int l : kept) {
      for (int a = 0; a < 3; ++a) {
        trc << "\t";
        if (!walk.IsMissing(f, l)) trc << walk.At(f, l)[a];
      }
    }
    trc << "\n";
  }
  return out;
}

TEST(WildMotion, PlugInGaitMarkersFitPrefixedC3dAndMotekTrc) {
  const std::string source = testing::SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(source);
  const Relabelled trials = WriteRelabelledTrials(testing::TempDir("wild_pig"));
  ExpectGoodFit(trials.c3d_path, "plugin-gait-markers", "wild_pig_c3d");
  ExpectGoodFit(trials.trc_path, "plugin-gait-markers", "wild_pig_trc");
  const auto table = RunCli({"inspect", trials.trc_path, "--map", "plugin-gait-markers"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  EXPECT_THAT(table.out, HasSubstr("LFWT (the map's synonym)"));
}

}  // namespace
}  // namespace mannequin
