// CLI tests of `mannequin segment`: the synthetic fixture mannequin welded into one OBJ and cut
// again (synthetic ground truth), the MakeHuman base mesh with its default skeleton (real
// data, SPEC 7 example flags), and malformed inputs (exit 2 with a clear message).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "body/edge_loops.h"
#include "body/patches.h"
#include "body/segmentation.h"
#include "body/synth_mannequin.h"
#include "io/landmarks/landmarks_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/obj.h"
#include "io/text_reader.h"
#include "tests/app/segment_checks.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectAlignsAndWalksTheCmuWalk;
using ::mannequin::testing::ExpectSharedLoops;
using ::mannequin::testing::FixturePath;
using ::mannequin::testing::MapPath;
using ::mannequin::testing::ReadJson;
using ::mannequin::testing::RunCli;
using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;
using ::mannequin::testing::Vec;

// The 15 synthetic segments as one OBJ, nodes with identical coordinates merged.
std::string WriteWeldedSynthetic(const std::string& dir) {
  const Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  const std::string path = dir + "/body.obj";
  WriteObjFile(path, body);
  return path;
}

TEST(SegmentCli, SyntheticMannequinReproducesItsEdgeCentroids) {
  const std::string dir = TempDir("segment_synth");
  const std::string obj = WriteWeldedSynthetic(dir);
  const auto r = RunCli({"segment", "--mesh", obj, "--landmarks",
                         FixturePath("landmarks/synthetic_true_centres.yaml"), "--out",
                         dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  EXPECT_EQ(report["units"], "m");
  const SyntheticMannequin synth = GenerateSyntheticMannequin();
  for (int j = 0; j < kJointCount; ++j) {
    // Same planes through the same points as the generator: 1 mm is the brief's bar.
    EXPECT_LE((Vec(report["joints"][j]["centroid"]) - synth.joints.edge_centroids[j]).norm(), 1e-3)
        << kJoints[j].name;
  }
  EXPECT_TRUE(report["warnings"].empty()) << report["warnings"].dump();
  ExpectSharedLoops(dir + "/out", report);
}

TEST(SegmentCli, MakeHumanBaseMeshWithDefaultSkeleton) {
  const std::string obj = SharedDataPath("makehuman/base.obj");
  const std::string skel = SharedDataPath("makehuman/default.mhskel");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(skel);
  const std::string dir = TempDir("segment_mh");
  const auto r = RunCli({"segment", "--mesh", obj, "--group", "body", "--units", "dm", "--up", "y",
                         "--front", "z", "--landmarks", skel, "--out", dir + "/out", "--report",
                         dir + "/report.json", "--png", dir + "/segmented.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The picture: a PNG of the default render size (IHDR width and height, big-endian).
  std::ifstream png(dir + "/segmented.png", std::ios::binary);
  unsigned char header[24] = {};
  png.read(reinterpret_cast<char*>(header), sizeof header);
  ASSERT_TRUE(png.good());
  EXPECT_EQ(std::string(reinterpret_cast<char*>(header) + 1, 3), "PNG");
  const auto be32 = [&](int at) {
    return (header[at] << 24) | (header[at + 1] << 16) | (header[at + 2] << 8) | header[at + 3];
  };
  EXPECT_EQ(be32(16), 1200);
  EXPECT_EQ(be32(20), 800);
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  for (const auto& s : report["segments"]) EXPECT_GT(s["polygons"].get<int>(), 100) << s["name"];
  ExpectSharedLoops(dir + "/out", report);
  // Round joints: edge centroid within 3 cm of the skeleton's joint centre. Hips and spine
  // joints (neck, pelvis_torso) are offset by design (SPEC 3); their offsets are reported.
  for (const auto& joint : report["joints"]) {
    const std::string name = joint["name"];
    const double distance = joint["distance"];
    if (name == "neck" || name == "pelvis_torso" || name == "right_hip" || name == "left_hip") {
      EXPECT_TRUE(joint.contains("offset"));
      EXPECT_LT(distance, 0.10) << name;
      continue;
    }
    EXPECT_LE(distance, 0.03) << name;
    // Each skeleton joint lies nearer its edge centroid than the skin: on the limb's axis.
    EXPECT_LT(distance, joint["landmark_depth"].get<double>()) << name;
  }
  for (const auto& w : report["warnings"])
    EXPECT_EQ(w.get<std::string>().find("off the limb's axis"), std::string::npos) << w;
  // The A-pose arms were raised by about 45 degrees.
  EXPECT_NEAR(report["arm_rotation_deg"]["left"].get<double>(), 46.7, 2.0);
  EXPECT_NEAR(report["arm_rotation_deg"]["right"].get<double>(), -46.7, 2.0);
}

TEST(SegmentCli, MalformedInputsExitTwoWithAMessage) {
  const std::string dir = TempDir("segment_bad");
  const std::string obj = WriteWeldedSynthetic(dir);
  // Landmarks missing a joint.
  std::string text = ReadTextFile(FixturePath("landmarks/synthetic_true_centres.yaml"));
  text.erase(text.find("  left_knee"),
             text.find('\n', text.find("  left_knee")) + 1 - text.find("  left_knee"));
  std::ofstream(dir + "/missing.yaml") << text;
  auto r = RunCli(
      {"segment", "--mesh", obj, "--landmarks", dir + "/missing.yaml", "--out", dir + "/o1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("left_knee"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/o1"));
  // A plane that misses the mesh (neck landmark far above the head).
  std::string high = ReadTextFile(FixturePath("landmarks/synthetic_true_centres.yaml"));
  high.replace(high.find("neck: [0, 0, 1.5]"), 17, "neck: [0, 0, 9.5]");
  std::ofstream(dir + "/high.yaml") << high;
  r = RunCli({"segment", "--mesh", obj, "--landmarks", dir + "/high.yaml", "--out", dir + "/o2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("does not meet the mesh"), std::string::npos) << r.err;
  // Bad axes and units.
  r = RunCli({"segment", "--mesh", obj, "--up", "z", "--front", "z", "--landmarks",
              FixturePath("landmarks/synthetic_true_centres.yaml"), "--out", dir + "/o3"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("different axes"), std::string::npos) << r.err;
  r = RunCli({"segment", "--mesh", obj, "--units", "inch", "--landmarks",
              FixturePath("landmarks/synthetic_true_centres.yaml"), "--out", dir + "/o4"});
  EXPECT_EQ(r.exit_code, 2);
  // Unknown landmarks format.
  std::ofstream(dir + "/l.txt") << "x";
  r = RunCli({"segment", "--mesh", obj, "--landmarks", dir + "/l.txt", "--out", dir + "/o5"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected landmarks as"), std::string::npos) << r.err;
}

// The reference joints posed as the report says segment posed the mesh: arm joints turned about
// the shoulder landmark, knee and ankle about the hip landmark, each about +x (scan axes).
std::array<Eigen::Vector3d, kJointCount> PoseLikeReport(std::array<Eigen::Vector3d, kJointCount> p,
                                                        const nlohmann::json& report) {
  auto index = [](const std::string& name) {
    for (int j = 0; j < kJointCount; ++j)
      if (kJoints[j].name == name) return j;
    return -1;
  };
  for (const std::string side : {"right", "left"}) {
    const double arm = report["arm_rotation_deg"][side].get<double>() * std::numbers::pi / 180.0;
    const double leg = report["leg_rotation_deg"][side].get<double>() * std::numbers::pi / 180.0;
    const Eigen::Vector3d s = Vec(report["joints"][index(side + "_shoulder")]["landmark"]);
    const Eigen::Vector3d h = Vec(report["joints"][index(side + "_hip")]["landmark"]);
    for (const char* j : {"_elbow", "_wrist"}) {
      Eigen::Vector3d& q = p[index(side + j)];
      q = s + Eigen::AngleAxisd(arm, Eigen::Vector3d::UnitX()) * (q - s);
    }
    for (const char* j : {"_knee", "_ankle"}) {
      Eigen::Vector3d& q = p[index(side + j)];
      q = h + Eigen::AngleAxisd(leg, Eigen::Vector3d::UnitX()) * (q - h);
    }
  }
  return p;
}

// The bar: edge centroids within 3 cm of the reference joints (shoulders, elbows,
// wrists, knees, ankles) and 6 cm (neck, pelvis_torso, hips).
double JointTolerance(std::string_view name) {
  return name == "neck" || name == "pelvis_torso" || name.ends_with("hip") ? 0.06 : 0.03;
}

// Every joint's edge centroid in `report` within JointTolerance of `reference` (scan axes).
void ExpectCentroidsNear(const nlohmann::json& report,
                         const std::array<Eigen::Vector3d, kJointCount>& reference) {
  for (int j = 0; j < kJointCount; ++j) {
    const Eigen::Vector3d centroid = Vec(report["joints"][j]["centroid"]);
    EXPECT_LE((centroid - reference[j]).norm(), JointTolerance(kJoints[j].name))
        << kJoints[j].name << " edge centroid " << centroid.transpose() << " reference "
        << reference[j].transpose();
  }
}

TEST(SegmentCli, MakeHumanWithoutSkeletonGetsAutomaticLandmarksNearItsJoints) {
  const std::string obj = SharedDataPath("makehuman/base.obj");
  const std::string skel = SharedDataPath("makehuman/default.mhskel");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(skel);
  const std::string dir = TempDir("segment_mh_auto");
  const auto r = RunCli({"segment", "--mesh", obj, "--group", "body", "--units", "dm", "--up", "y",
                         "--front", "z", "--out", dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("estimated from the mesh's shape"), std::string::npos) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  ExpectSharedLoops(dir + "/out", report);
  // Reference: the skeleton's joints (means of listed vertices), posed like the mesh.
  const JointLandmarks skeleton = ToScan(ReadLandmarks(skel, obj), MakeInputFrame("dm", "y", "z"));
  std::array<Eigen::Vector3d, kJointCount> reference;
  for (int j = 0; j < kJointCount; ++j) reference[j] = *skeleton.centres[j];
  reference = PoseLikeReport(reference, report);
  ExpectCentroidsNear(report, reference);
  // Knees from the leg's shape, elbows where the flexed arm's axes meet: each limb link within
  // the 3 cm of the skeleton's (measured 2026-12-23: knee-ankle +1.6 cm, +2.4 cm at the
  // share of thigh + leg; shoulder-elbow -2.0 cm, elbow-wrist -2.6 cm, -4.5 cm at the waist).
  EXPECT_NE(r.err.find("midway between the leg's waist below it and the hollow behind it"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("where the flexed arm's forearm and upper arm axes meet"), std::string::npos)
      << r.err;
  constexpr double kLinkTolerance = 0.03;
  for (int side = 0; side < kSideCount; ++side) {
    for (const auto& [a, b] : {std::pair{kKneeJoints[side], kAnkleJoints[side]},
                               std::pair{kShoulderJoints[side], kElbowJoints[side]},
                               std::pair{kElbowJoints[side], kWristJoints[side]}}) {
      EXPECT_NEAR(
          (Vec(report["joints"][a]["centroid"]) - Vec(report["joints"][b]["centroid"])).norm(),
          (reference[a] - reference[b]).norm(), kLinkTolerance)
          << kJoints[a].name << " - " << kJoints[b].name;
    }
  }
  // The neck at its base, as the skeleton's neck01 (7 mm measured; 2.6 cm at the narrowest).
  constexpr double kNeckNearTheSkeleton = 0.015;  // m
  EXPECT_LE((Vec(report["joints"][kNeckJoint]["centroid"]) - reference[kNeckJoint]).norm(),
            kNeckNearTheSkeleton);
  // The A-pose: arms raised, spread legs turned to vertical, mirrored left and right.
  EXPECT_GT(report["arm_rotation_deg"]["left"].get<double>(), 30.0);
  EXPECT_NEAR(report["arm_rotation_deg"]["left"].get<double>(),
              -report["arm_rotation_deg"]["right"].get<double>(), 0.1);
  EXPECT_GT(std::abs(report["leg_rotation_deg"]["left"].get<double>()), 3.0);
  EXPECT_NEAR(report["leg_rotation_deg"]["left"].get<double>(),
              -report["leg_rotation_deg"]["right"].get<double>(), 0.1);
  ExpectAlignsAndWalksTheCmuWalk(dir);
}

// Mirror image in the median plane (scan y).
Eigen::Vector3d Mirrored(Eigen::Vector3d p) {
  p.y() = -p.y();
  return p;
}

TEST(SegmentCli, SmplTPoseWithoutLandmarksSegmentsAlignsAndAnimates) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string dir = TempDir("segment_smpl");
  auto r = RunCli({"segment", "--mesh", obj, "--up", "y", "--front", "z", "--out", dir + "/out",
                   "--report", dir + "/report.json", "--png", dir + "/segmented.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  ExpectSharedLoops(dir + "/out", report);
  // T-pose arms need no rotation; the legs stand vertical already.
  for (const char* side : {"right", "left"}) {
    EXPECT_EQ(report["arm_rotation_deg"][side].get<double>(), 0.0);
    EXPECT_EQ(report["leg_rotation_deg"][side].get<double>(), 0.0);
  }
  // SMPL's template is nearly symmetric: left and right edge centroids mirror each other
  // (1 cm: the mesh is not exactly symmetric). SMPL's joint regressor is not at hand, so the
  // reference is geometric: each landmark at the height Winter's stature fractions give
  // (Drillis & Contini; SPEC 6.4: hip 0.530 H, knee 0.285 H, ankle 0.039 H, shoulder 0.818 H;
  // 6 cm for the spread of real proportions), and each edge centroid within the issue's
  // 3 cm / 6 cm of its landmark. The strict check against real joints is the MakeHuman test.
  const double stature = 1.791;  // the mesh's height (README: feet at y = 0)
  for (int j = 2; j < kJointCount; j += 2) {
    const Eigen::Vector3d right = Vec(report["joints"][j]["centroid"]);
    const Eigen::Vector3d left = Vec(report["joints"][j + 1]["centroid"]);
    EXPECT_LE((right - Mirrored(left)).norm(), 0.01) << kJoints[j].name;
    EXPECT_LT(right.y(), 0.0) << kJoints[j].name;
  }
  const std::map<std::string, double> height = {{"right_shoulder", 0.818},
                                                {"right_hip", 0.530},
                                                {"right_knee", 0.285},
                                                {"right_ankle", 0.039}};
  for (int j = 0; j < kJointCount; ++j) {
    const nlohmann::json& joint = report["joints"][j];
    EXPECT_LE(joint["distance"].get<double>(), JointTolerance(kJoints[j].name)) << kJoints[j].name;
    // Every loop plausible for its joint (the refused 2.7 m "shoulder").
    EXPECT_LE(joint["length"].get<double>(), kMaxLoopLengthPerStature[j] * stature)
        << kJoints[j].name;
    const auto it = height.find(std::string(kJoints[j].name));
    if (it == height.end()) continue;
    EXPECT_NEAR(Vec(joint["landmark"]).z(), it->second * stature, 0.06) << kJoints[j].name;
  }
  // The CMU walk: align to its first frame, then animate to its end.
  ExpectAlignsAndWalksTheCmuWalk(dir);
}

// An A-pose body whose joints are known: SMPL's T-pose with both arms lowered 45 degrees about
// its shoulder landmarks (a rotation about the frontal axis, blended over the direction seen
// from the shoulder: full from lateral to 10 degrees above it, smoothstep to none straight
// down and at 170 degrees, so the mesh stays one surface). segment, with its own automatic
// landmarks, must pose it back and cut each shoulder within the 3 cm of the shoulder
// the arm turned about (and every other joint within its bar), mirrored left and right.
TEST(SegmentCli, SmplWithArmsLoweredIntoAnAPoseCutsItsShouldersAtTheJoints) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const std::string dir = TempDir("segment_smpl_apose");
  auto r = RunCli(
      {"landmarks", "--mesh", obj, "--up", "y", "--front", "z", "--out", dir + "/tpose.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const InputFrame frame = MakeInputFrame("m", "y", "z");
  const JointLandmarks tpose = ToScan(ReadLandmarksYaml(dir + "/tpose.yaml"), frame);
  const double lowered = 45.0 * std::numbers::pi / 180.0;
  Mesh mesh = ReadObjFile(obj);
  std::array<Eigen::Vector3d, kJointCount> reference;
  for (int j = 0; j < kJointCount; ++j) reference[j] = *tpose.centres[j];
  for (int side = 0; side < 2; ++side) {
    const double lateral = side == 0 ? -1.0 : 1.0;  // scan y of the right and left arm
    const std::string prefix = side == 0 ? "right_" : "left_";
    const Eigen::Vector3d s = reference[*ControlPointNumber(prefix + "shoulder") - 1];
    // About +x (scan): lowering the right arm (-y) is positive, the left negative.
    const double angle = -lateral * lowered;
    for (Eigen::Vector3d& p_in_file : mesh.nodes) {
      const Eigen::Vector3d p = frame.ToScan(p_in_file);
      if (lateral * p.y() <= 0.0) continue;
      const Eigen::Vector3d q =
          s + Eigen::AngleAxisd(testing::ArmLoweringWeight(p - s, lateral) * angle,
                                Eigen::Vector3d::UnitX()) *
                  (p - s);
      p_in_file = Eigen::Vector3d(q.y(), q.z(), q.x());  // scan (front, left, up) -> file (x, y, z)
    }
    for (const char* j : {"elbow", "wrist"}) {
      Eigen::Vector3d& e = reference[*ControlPointNumber(prefix + j) - 1];
      e = s + Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()) * (e - s);
    }
  }
  WriteObjFile(dir + "/apose.obj", mesh);
  r = RunCli({"segment", "--mesh", dir + "/apose.obj", "--up", "y", "--front", "z", "--out",
              dir + "/out", "--report", dir + "/report.json", "--png", dir + "/segmented.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ASSERT_EQ(report["segments"].size(), 15u);
  ExpectSharedLoops(dir + "/out", report);
  EXPECT_NEAR(report["arm_rotation_deg"]["left"].get<double>(), 45.0, 3.0);
  EXPECT_NEAR(report["arm_rotation_deg"]["right"].get<double>(), -45.0, 3.0);
  reference = PoseLikeReport(reference, report);
  ExpectCentroidsNear(report, reference);
  for (int j = 2; j < kJointCount; j += 2) {
    const Eigen::Vector3d right = Vec(report["joints"][j]["centroid"]);
    const Eigen::Vector3d left = Vec(report["joints"][j + 1]["centroid"]);
    EXPECT_LE((right - Mirrored(left)).norm(), 0.015) << kJoints[j].name;
  }
}

TEST(LandmarksCli, WritesLandmarksThatSegmentReadsBack) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const std::string dir = TempDir("landmarks_smpl");
  auto r = RunCli({"landmarks", "--mesh", obj, "--up", "y", "--front", "z", "--out",
                   dir + "/l.yaml", "--png", dir + "/l.png"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("T-pose"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/l.png"));
  // The file states its frame (the mesh's), so segment needs no axis flags for it.
  const LandmarkSource source = ReadLandmarksYaml(dir + "/l.yaml");
  EXPECT_EQ(source.up.value_or(""), "y");
  r = RunCli({"segment", "--mesh", obj, "--up", "y", "--front", "z", "--landmarks", dir + "/l.yaml",
              "--out", dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Same landmarks as segment's own estimate: the same cuts.
  r = RunCli({"segment", "--mesh", obj, "--up", "y", "--front", "z", "--out", dir + "/auto",
              "--report", dir + "/auto.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = ReadJson(dir + "/report.json"), b = ReadJson(dir + "/auto.json");
  for (int j = 0; j < kJointCount; ++j) {
    // The YAML keeps 6 significant digits.
    EXPECT_LE((Vec(a["joints"][j]["centroid"]) - Vec(b["joints"][j]["centroid"])).norm(), 1e-3)
        << kJoints[j].name;
  }
}

// `landmarks` reads a body as segment does: a glTF in its format's units and up axis, welded,
// its skin not used; the file it writes gives segment the same cuts as `--landmarks auto`.
TEST(LandmarksCli, ReadsARiggedGlbAsSegmentDoes) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  const std::string dir = TempDir("landmarks_glb");
  auto r = RunCli({"landmarks", "--mesh", glb, "--front", "x", "--out", dir + "/l.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("A-pose"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("welded"), std::string::npos) << r.err;
  const LandmarkSource source = ReadLandmarksYaml(dir + "/l.yaml");
  EXPECT_EQ(source.up.value_or(""), "y");
  EXPECT_EQ(source.units.value_or(""), "m");
  r = RunCli({"segment", "--mesh", glb, "--landmarks", dir + "/l.yaml", "--out", dir + "/out",
              "--report", dir + "/file.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"segment", "--mesh", glb, "--landmarks", "auto", "--front", "x", "--out",
              dir + "/auto", "--report", dir + "/auto.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json a = ReadJson(dir + "/file.json"), b = ReadJson(dir + "/auto.json");
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LE((Vec(a["joints"][j]["centroid"]) - Vec(b["joints"][j]["centroid"])).norm(), 1e-3)
        << kJoints[j].name;
  }
}

TEST(LandmarksCli, RefusesAMeshThatIsNoBody) {
  const std::string dir = TempDir("landmarks_bad");
  // A closed ellipsoid of a person's size: no legs, no arms.
  WriteObjFile(dir + "/blob.obj", EllipsoidMesh(Eigen::Vector3d(0.2, 0.3, 0.9), 32));
  auto r = RunCli({"landmarks", "--mesh", dir + "/blob.obj", "--out", dir + "/l.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("legs"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/l.yaml"));
  r = RunCli({"segment", "--mesh", dir + "/blob.obj", "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

}  // namespace
}  // namespace mannequin
