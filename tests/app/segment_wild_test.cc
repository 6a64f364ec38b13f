// CLI tests of `mannequin segment` on bodies as they come from the wild (issue 25), made at test
// time from the synthetic fixture mannequin (its joints known): turned to +Y up and facing -Z,
// mirrored front to back, rescaled, with a fin on its pelvis (a non-manifold side), with a
// large open sheet and small pieces beside the skin; and the shared SMPL man with no flags.
// Every output is checked with the very function align and calibrate run (FindScanJoints).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "body/patches.h"
#include "body/segmentation.h"
#include "body/synth_mannequin.h"
#include "calib/scan_joints.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/gltf.h"
#include "io/mesh/obj.h"
#include "tests/app/segment_checks.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectSharedLoops;
using ::mannequin::testing::FixturePath;
using ::mannequin::testing::ReadJson;
using ::mannequin::testing::RunCli;
using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;
using ::mannequin::testing::Vec;

bool Contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

// The welded synthetic body in scan axes (x front, y left, z up), metres, 1.75 m tall.
const Mesh& SyntheticBody() {
  static const Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  return body;
}

Mesh Mapped(const Mesh& mesh, const Eigen::Matrix3d& input_from_scan, double scale = 1.0) {
  Mesh out = mesh;
  for (auto& p : out.nodes) p = scale * (input_from_scan * p);
  return out;
}

// What a later command sees: the directory passes align's and calibrate's one check, stands
// 1.4-2.1 m tall, has its left segments at +y and its feet pointing forward (+x: the foot's
// nodes in front of its ankle edge, scan axes).
void ExpectUsableMannequin(const std::string& dir, const nlohmann::json& report) {
  const MannequinSegments segments = ReadMannequinDirectory(dir);
  ScanJoints scan;
  ASSERT_NO_THROW(scan = FindScanJoints(segments));
  EXPECT_GE(scan.stature, 1.4);
  EXPECT_LE(scan.stature, 2.1);
  for (int side = 0; side < kSideCount; ++side) {
    const Mesh foot = segments[kFootSegments[side]].WorldMesh();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : foot.nodes) mean += p;
    mean /= static_cast<double>(foot.nodes.size());
    EXPECT_GT(mean.x(), scan.centroid[kAnkleJoints[side]].x()) << "foot " << side;
  }
  for (int j = 0; j < kJointCount; ++j) {
    const std::string name(kJoints[j].name);
    if (name.starts_with("left_")) {
      EXPECT_GT(scan.centroid[j].y(), 0.0) << name;
    } else if (name.starts_with("right_")) {
      EXPECT_LT(scan.centroid[j].y(), 0.0) << name;
    }
  }
  ExpectSharedLoops(dir, report);
}

// The fixture's true centres (scan axes): the synthetic body is cut where it was built.
const std::string kTrueCentres = "landmarks/synthetic_true_centres.yaml";

TEST(SegmentWildCli, FinOnThePelvisIsDroppedAndTheOutputPassesAlignsCheck) {
  const std::string dir = TempDir("segment_wild_fin");
  Mesh body = SyntheticBody();
  // A fin on a side of the pelvis (between the hips and pelvis_torso heights, at the front):
  // the side is then used three times, an open boundary chain align refuses.
  int best = -1;
  for (int pi = 0; pi < static_cast<int>(body.polygons.size()); ++pi) {
    const Eigen::Vector3d& a = body.nodes[body.polygons[pi].nodes[0]];
    if (a.z() > 0.95 && a.z() < 1.0 && a.x() > 0.05 && std::abs(a.y()) < 0.05) best = pi;
  }
  ASSERT_GE(best, 0);
  const Polygon& p = body.polygons[best];
  const Eigen::Vector3d tip = body.nodes[p.nodes[0]] + Eigen::Vector3d(0.02, 0.0, 0.01);
  body.nodes.push_back(tip);
  body.node_numbers.push_back(static_cast<int>(body.nodes.size()));
  body.polygons.push_back(
      Polygon::Triangle(p.nodes[0], p.nodes[1], static_cast<int>(body.nodes.size()) - 1));
  WriteObjFile(dir + "/fin.obj", body);
  const auto r =
      RunCli({"segment", "--mesh", dir + "/fin.obj", "--landmarks", FixturePath(kTrueCentres),
              "--out", dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "polygons hanging off non-manifold sides")) << r.err;
  ExpectUsableMannequin(dir + "/out", ReadJson(dir + "/report.json"));
}

// A flap the repair cannot peel (its polygon on the shared side has no boundary side of its
// own: triangles a-b-c, a-c-d, b-c-d over the pelvis side a-b leave the open chain a-d-b): the
// cut pelvis fails align's check, so segment exits 2 naming the segment and writes nothing.
TEST(SegmentWildCli, FlapThatCannotBeRepairedIsRefusedNamingThePelvis) {
  const std::string dir = TempDir("segment_wild_flap");
  Mesh body = SyntheticBody();
  int best = -1;
  for (int pi = 0; pi < static_cast<int>(body.polygons.size()); ++pi) {
    const Eigen::Vector3d& a = body.nodes[body.polygons[pi].nodes[0]];
    if (a.z() > 0.95 && a.z() < 1.0 && a.x() > 0.05 && std::abs(a.y()) < 0.05) best = pi;
  }
  ASSERT_GE(best, 0);
  const int a = body.polygons[best].nodes[0], b = body.polygons[best].nodes[1];
  const int c = static_cast<int>(body.nodes.size()), d = c + 1;
  body.nodes.push_back(body.nodes[a] + Eigen::Vector3d(0.02, 0.0, 0.005));
  body.nodes.push_back(body.nodes[b] + Eigen::Vector3d(0.03, 0.0, -0.005));
  body.node_numbers = {};
  body.NumberNodesSequentially();
  body.polygons.push_back(Polygon::Triangle(a, b, c));
  body.polygons.push_back(Polygon::Triangle(a, c, d));
  body.polygons.push_back(Polygon::Triangle(b, c, d));
  WriteObjFile(dir + "/flap.obj", body);
  const auto start = std::chrono::steady_clock::now();
  const auto r = RunCli({"segment", "--mesh", dir + "/flap.obj", "--landmarks",
                         FixturePath(kTrueCentres), "--out", dir + "/out"});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "segment 'pelvis': an edge is not one closed loop")) << r.err;
  EXPECT_TRUE(Contains(r.err, "nothing written")) << r.err;
  EXPECT_LT(seconds, 1.0);  // the bar for a refusal
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(SegmentWildCli, YUpBodyFacingMinusZIsReadFromItsShape) {
  const std::string dir = TempDir("segment_wild_yup");
  // input x = scan y (left), input y = scan z (up), input z = -scan x: faces -Z.
  Eigen::Matrix3d input_from_scan;
  input_from_scan << 0, 1, 0, 0, 0, 1, -1, 0, 0;
  WriteObjFile(dir + "/yup.obj", Mapped(SyntheticBody(), input_from_scan));
  const auto r = RunCli({"segment", "--mesh", dir + "/yup.obj", "--out", dir + "/out", "--report",
                         dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  EXPECT_EQ(report["mesh"]["up"], "y");
  EXPECT_EQ(report["mesh"]["front"], "-z");
  EXPECT_TRUE(Contains(r.err, "from the body's shape")) << r.err;
  ExpectUsableMannequin(dir + "/out", report);
  // The flags stay an override, checked against the body: a warning naming both.
  const auto flagged = RunCli({"segment", "--mesh", dir + "/yup.obj", "--up", "y", "--front", "z",
                               "--out", dir + "/flagged"});
  EXPECT_TRUE(Contains(flagged.err,
                       "warning: up y, front z (from --front) contradict the body's "
                       "shape, which has up y, front -z"))
      << flagged.err;
  EXPECT_FALSE(Contains(flagged.err, "front z from")) << flagged.err;
}

TEST(SegmentWildCli, GlbFacingMinusZWarnsThatTheFormatDisagrees) {
  const std::string dir = TempDir("segment_wild_glb");
  // A half turn about up before the export: in glTF axes the body faces -Z.
  const Mesh turned =
      Mapped(SyntheticBody(), Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  GltfAnimation glb;
  glb.joints.push_back({"body", -1, {Eigen::Quaterniond::Identity()}, {Eigen::Vector3d::Zero()}});
  glb.parts.push_back({"body", &turned, 0});
  glb.times_s = {0.0};
  WriteAnimatedGlb(dir + "/turned.glb", glb);
  const auto r = RunCli({"segment", "--mesh", dir + "/turned.glb", "--out", dir + "/out",
                         "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  EXPECT_EQ(report["mesh"]["front"], "-z");
  EXPECT_TRUE(Contains(r.err,
                       "glTF 2.0 (metres, +Y up, +Z front) says up y, front z, but the body's "
                       "shape has up y, front -z"))
      << r.err;
  ExpectUsableMannequin(dir + "/out", report);
}

TEST(SegmentWildCli, SizeIsCheckedOnEveryRouteAndHeightOrScaleSayWhatTheBodyIs) {
  const std::string dir = TempDir("segment_wild_size");
  // 2.9 times the fixture: 5.08 m in metres.
  WriteObjFile(dir + "/giant.obj", Mapped(SyntheticBody(), Eigen::Matrix3d::Identity(), 2.9));
  const auto start = std::chrono::steady_clock::now();
  auto r =
      RunCli({"segment", "--mesh", dir + "/giant.obj", "--units", "m", "--out", dir + "/refused"});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(Contains(r.err, "5.08 m tall in units m")) << r.err;  // 2.9 x 1.75 m
  EXPECT_TRUE(Contains(r.err, "--height")) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;  // one line
  EXPECT_LT(seconds, 1.0);  // the bar for a refusal (the cut never starts)
  EXPECT_FALSE(std::filesystem::exists(dir + "/refused"));
  // The landmarks file route (no shape estimate) is held to the same rule.
  r = RunCli({"segment", "--mesh", dir + "/giant.obj", "--units", "m", "--landmarks",
              FixturePath(kTrueCentres), "--out", dir + "/refused"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  // --height scales it to what it is.
  r = RunCli({"segment", "--mesh", dir + "/giant.obj", "--units", "m", "--height", "175cm", "--out",
              dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectUsableMannequin(dir + "/out", ReadJson(dir + "/report.json"));
  // Inches, through the one units table.
  WriteObjFile(dir + "/inches.obj",
               Mapped(SyntheticBody(), Eigen::Matrix3d::Identity(), 1.0 / 0.0254));
  r = RunCli({"segment", "--mesh", dir + "/inches.obj", "--units", "in", "--out", dir + "/in",
              "--report", dir + "/in.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectUsableMannequin(dir + "/in", ReadJson(dir + "/in.json"));
}

// A cube of side `size` at `centre`, outward.
Mesh Cube(const Eigen::Vector3d& centre, double size) {
  Mesh m;
  for (int i = 0; i < 8; ++i) {
    m.nodes.push_back(centre +
                      0.5 * size * Eigen::Vector3d(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1));
  }
  const int f[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : f) m.polygons.push_back(Polygon::Quad(q[0], q[1], q[2], q[3]));
  m.NumberNodesSequentially();
  return m;
}

// A glTF scene whose largest closed surface is a plinth, not the body: --part names the skin's
// node (as --group does for OBJ); a name no node has lists the nodes.
TEST(SegmentWildCli, PartSelectsTheSkinNodeOfAGltfScene) {
  const std::string dir = TempDir("segment_wild_part");
  const Mesh body = SyntheticBody();
  Mesh plinth = Cube(Eigen::Vector3d(0, 0, -0.3), 1.0);
  for (auto& p : plinth.nodes) p.z() = p.z() * 0.5 - 0.1;  // 1 x 1 x 0.5 m below the feet
  GltfAnimation glb;
  glb.joints.push_back({"root", -1, {Eigen::Quaterniond::Identity()}, {Eigen::Vector3d::Zero()}});
  glb.parts.push_back({"body", &body, 0});
  glb.parts.push_back({"plinth", &plinth, 0});
  glb.times_s = {0.0};
  WriteAnimatedGlb(dir + "/statue.glb", glb);
  auto r = RunCli({"segment", "--mesh", dir + "/statue.glb", "--part", "body", "--out",
                   dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectUsableMannequin(dir + "/out", ReadJson(dir + "/report.json"));
  r = RunCli({"segment", "--mesh", dir + "/statue.glb", "--part", "skin", "--out", dir + "/no"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "no mesh node named 'skin'; the mesh nodes are 'body', 'plinth'"))
      << r.err;
}

// --part for Collada (and FBX, the same plugin route): a name that is no mesh node exits 2
// listing the mesh nodes, in well under a second.
TEST(SegmentWildCli, PartNotInAColladaSceneIsRefusedListingItsNodes) {
  const std::string dir = TempDir("segment_wild_part_dae");
  const auto r = RunCli({"segment", "--mesh", FixturePath("mesh/skin_and_eye.dae"), "--part",
                         "nose", "--out", dir + "/out"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err, "no mesh node named 'nose'; the mesh nodes are 'skin', 'eye'"))
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/out"));
}

TEST(SegmentWildCli, SkinAmongPiecesAndAnOpenSheetIsTheLargestClosedSurface) {
  const std::string dir = TempDir("segment_wild_pieces");
  Mesh all = SyntheticBody();
  // A ground sheet 3 m square (open, larger than the body in area) and joint cubes.
  Mesh sheet;
  sheet.nodes = {{-1.5, -1.5, -0.01}, {1.5, -1.5, -0.01}, {1.5, 1.5, -0.01}, {-1.5, 1.5, -0.01}};
  sheet.polygons = {Polygon::Quad(0, 1, 2, 3)};
  sheet.NumberNodesSequentially();
  all.Append(sheet);
  for (const Eigen::Vector3d& c : SyntheticJointCentres())
    all.Append(Cube(c + Eigen::Vector3d(0, 0, 0), 0.02));
  WriteObjFile(dir + "/pieces.obj", all);
  const auto r =
      RunCli({"segment", "--mesh", dir + "/pieces.obj", "--landmarks", FixturePath(kTrueCentres),
              "--out", dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "the largest closed surface spanning the mesh")) << r.err;
  EXPECT_TRUE(Contains(r.err, "left out")) << r.err;
  ExpectUsableMannequin(dir + "/out", ReadJson(dir + "/report.json"));
}

TEST(SegmentWildCli, LandmarksOfAMultiPartMeshRoundTripThroughSegment) {
  const std::string dir = TempDir("segment_wild_roundtrip");
  Mesh all = SyntheticBody();
  all.Append(Cube(Eigen::Vector3d(0.08, 0.03, 1.65), 0.01));  // an eye
  all.Append(Cube(Eigen::Vector3d(0.08, -0.03, 1.65), 0.01));
  WriteObjFile(dir + "/eyes.obj", all);
  auto r = RunCli({"landmarks", "--mesh", dir + "/eyes.obj", "--out", dir + "/l.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"segment", "--mesh", dir + "/eyes.obj", "--landmarks", dir + "/l.yaml", "--out",
              dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectUsableMannequin(dir + "/out", ReadJson(dir + "/report.json"));
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// The distance between two joints' `key` points ("centroid": edge centroids; "landmark").
double Distance(const nlohmann::json& report, const std::string& a, const std::string& b,
                const std::string& key = "centroid") {
  Eigen::Vector3d pa = Eigen::Vector3d::Zero(), pb = Eigen::Vector3d::Zero();
  for (const auto& j : report["joints"]) {
    if (j["name"] == a) pa = Vec(j[key]);
    if (j["name"] == b) pb = Vec(j[key]);
  }
  return (pa - pb).norm();
}

Eigen::Vector3d Landmark(const nlohmann::json& report, const std::string& name) {
  for (const auto& j : report["joints"]) {
    if (j["name"] == name) return Vec(j["landmark"]);
  }
  ADD_FAILURE() << "no joint " << name;
  return Eigen::Vector3d::Zero();
}

// male_base_mesh.glb treated as skeleton-less (`--landmarks auto`), its rig's joints as the
// truth: the knee found from the leg's shape (midway between the leg's waist and the popliteal
// hollow; the share of thigh + leg put it 5.1 cm below the rig's knee) and the knee-ankle link
// within the 3 cm of the rig's (measured 2026-12-23: knee 1.3 cm off, link -0.6 cm).
TEST(SegmentWildCli, GlbWithoutItsSkeletonFindsItsKneesFromTheLegsShape) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  const std::string dir = TempDir("segment_wild_glb_knees");
  auto r = RunCli({"segment", "--mesh", glb, "--out", dir + "/rig", "--report", dir + "/rig.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"segment", "--mesh", glb, "--landmarks", "auto", "--out", dir + "/auto", "--report",
              dir + "/auto.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "right knee")) << r.err;
  EXPECT_TRUE(Contains(r.err, "midway between the leg's waist below it and the hollow behind it"))
      << r.err;
  const nlohmann::json rig = ReadJson(dir + "/rig.json"), automatic = ReadJson(dir + "/auto.json");
  constexpr double kLinkTolerance = 0.03;   // the bar for limb links
  constexpr double kJointTolerance = 0.03;  // and for round joints
  for (const std::string side : {"right_", "left_"}) {
    EXPECT_NEAR(Distance(automatic, side + "knee", side + "ankle"),
                Distance(rig, side + "knee", side + "ankle", "landmark"), kLinkTolerance)
        << side;
    EXPECT_LE((Landmark(automatic, side + "knee") - Landmark(rig, side + "knee")).norm(),
              kJointTolerance)
        << side;
  }
}

// The shared SMPL man (+Y up, +Z front, no skeleton) from `--mesh --out` alone: axes from its
// shape, usable by align (CMU 131_01 frame 0 at RMS <= 5 mm), and its elbows where SMPL's own
// part segmentation puts them. The OBJ carries no part labels; issue 25 measured SMPL's
// upper-arm/forearm ring 0.22-0.24 m from its shoulder ring and 0.28-0.29 m from its wrist
// ring on this body: each link within the 3 cm of the middle of those.
TEST(SegmentWildCli, SmplFromMeshAndOutAloneStandsAlignsAndBendsAtItsOwnElbows) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string dir = TempDir("segment_wild_smpl");
  auto r =
      RunCli({"segment", "--mesh", obj, "--out", dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  EXPECT_EQ(report["mesh"]["up"], "y");
  EXPECT_EQ(report["mesh"]["front"], "z");
  ExpectUsableMannequin(dir + "/out", report);
  constexpr double kLinkTolerance = 0.03;  // the bar for limb links
  for (const std::string side : {"right_", "left_"}) {
    EXPECT_NEAR(Distance(report, side + "shoulder", side + "elbow"), 0.23, kLinkTolerance) << side;
    EXPECT_NEAR(Distance(report, side + "elbow", side + "wrist"), 0.285, kLinkTolerance) << side;
    // Knees from the leg's shape; SMPL's own knee ring is not at hand here, so the reference is
    // Winter's leg (knee-ankle) length, 0.246 x the stature of 1.791 m (measured 0.428 m).
    EXPECT_NEAR(Distance(report, side + "knee", side + "ankle"), 0.246 * 1.791, kLinkTolerance)
        << side;
  }
  EXPECT_TRUE(Contains(r.err, "midway between the leg's waist below it and the hollow behind it"))
      << r.err;
  r = RunCli({"align", "--mannequin", dir + "/out", "--targets", bvh, "--map", "cmu", "--frame",
              "0", "--out", dir + "/aligned", "--report", dir + "/align.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_LE(ReadJson(dir + "/align.json")["rms"].get<double>(), 0.005);
}

// The SMPL man (file axes: +Y up, +Z front, feet at y = 0) with the feet of the chosen sides
// (right: x < 0) turned back to front about their shin's centre (nodes below 5 % of the
// height): a foot pointing backwards.
Mesh SmplWithFeetTurnedBack(const std::string& obj, bool right, bool left) {
  Mesh mesh = ReadObjFile(obj);
  double top = 0.0;
  for (const auto& p : mesh.nodes) top = std::max(top, p.y());
  std::array<double, 2> shin_z{}, count{};
  for (const auto& p : mesh.nodes) {
    if (p.y() > 0.08 * top && p.y() < 0.14 * top) {
      shin_z[p.x() > 0.0] += p.z();
      ++count[p.x() > 0.0];
    }
  }
  for (int side = 0; side < 2; ++side) shin_z[side] /= count[side];
  for (auto& p : mesh.nodes) {
    const int side = p.x() > 0.0;
    if (p.y() < 0.05 * top && (side == 0 ? right : left)) p.z() = 2.0 * shin_z[side] - p.z();
  }
  return mesh;
}

// Facing from the face as well as the feet (issue 25): the SMPL man turned to face +X (both
// cues agree), with one foot turned back (the feet no longer tell; the face does), and with both
// feet turned back (the cues disagree: a warning; in a glb glTF's +Z front breaks the tie, in an
// OBJ the default x is wrong and the refusal carries the warning).
TEST(SegmentWildCli, FacingComesFromTheFaceAsWellAsTheFeet) {
  const std::string obj = SharedDataPath("bodies/smpl_man_tpose.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const std::string dir = TempDir("segment_wild_face");
  Mesh turned = ReadObjFile(obj);
  for (auto& p : turned.nodes) p = Eigen::Vector3d(p.z(), p.y(), -p.x());  // front +Z -> +X
  WriteObjFile(dir + "/turned.obj", turned);
  auto r = RunCli({"landmarks", "--mesh", dir + "/turned.obj", "--out", dir + "/turned.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(
      Contains(r.err, "front x from the body's shape (the feet and the face point that way)"))
      << r.err;
  WriteObjFile(dir + "/one_foot.obj", SmplWithFeetTurnedBack(obj, true, false));
  r = RunCli({"landmarks", "--mesh", dir + "/one_foot.obj", "--out", dir + "/one_foot.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "front z from the body's shape (the face looks that way)")) << r.err;
  // Both feet back in an OBJ: no format to break the tie, the default x is wrong and the body
  // is refused; the refusal says why.
  Mesh both = SmplWithFeetTurnedBack(obj, true, true);
  WriteObjFile(dir + "/feet_back.obj", both);
  r = RunCli({"landmarks", "--mesh", dir + "/feet_back.obj", "--out", dir + "/feet_back.yaml"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(Contains(r.err,
                       "warning: the body's feet point -z but its face looks z; front x from the "
                       "defaults (--front decides)"))
      << r.err;
  // As a glb (scan axes in, glTF's +Y up, +Z front out): glTF's front breaks the tie.
  for (auto& p : both.nodes) p = Eigen::Vector3d(p.z(), p.x(), p.y());  // file -> scan axes
  GltfAnimation glb;
  glb.joints.push_back({"body", -1, {Eigen::Quaterniond::Identity()}, {Eigen::Vector3d::Zero()}});
  glb.parts.push_back({"body", &both, 0});
  glb.times_s = {0.0};
  WriteAnimatedGlb(dir + "/feet_back.glb", glb);
  r = RunCli({"landmarks", "--mesh", dir + "/feet_back.glb", "--out", dir + "/feet_back.yaml"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(Contains(r.err, "the body's feet point -z but its face looks z; front z from glTF"))
      << r.err;
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// The MakeHuman base mesh whole (154 parts: the skin, clothes helpers, joint cubes), in
// decimetres, +Y up, +Z front, with no flag beyond --mesh --out: skin, units and axes are read
// from the body; align to CMU 131_01 frame 0 at RMS <= 5 mm (measured 2026-12-24: 1.7 mm).
TEST(SegmentWildCli, MakeHumanWholeObjFromMeshAndOutAlone) {
  const std::string obj = SharedDataPath("makehuman/base.obj");
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string dir = TempDir("segment_wild_makehuman");
  const auto r =
      RunCli({"segment", "--mesh", obj, "--out", dir + "/out", "--report", dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  EXPECT_EQ(report["mesh"]["input_units"], "dm");
  EXPECT_EQ(report["mesh"]["up"], "y");
  EXPECT_EQ(report["mesh"]["front"], "z");
  ExpectUsableMannequin(dir + "/out", report);
  const auto aligned =
      RunCli({"align", "--mannequin", dir + "/out", "--targets", bvh, "--map", "cmu", "--frame",
              "0", "--out", dir + "/aligned", "--report", dir + "/align.json"});
  ASSERT_EQ(aligned.exit_code, 0) << aligned.err;
  EXPECT_LE(ReadJson(dir + "/align.json")["rms"].get<double>(), 0.005);
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

// Issue 25's "must reach" on the rigged glb as a user runs it, with no flag beyond --mesh --out:
// its own rig, and without it (--landmarks auto); each output usable (stature, feet +x, left +y,
// every joint edge one closed loop shared by its two segments) and aligned to CMU 131_01 frame 0
// at RMS <= 5 mm (measured 2026-12-24: rig 3.0 mm with its off-axis shoulders cut at the
// estimate, 2.6 mm at the rig's own; auto 2.6 mm).
TEST(SegmentWildCli, GlbFromMeshAndOutAloneIsUsableAndAlignsToTheCmuWalk) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string dir = TempDir("segment_wild_glb_user");
  for (const std::string route : {"rig", "auto"}) {
    std::vector<std::string> args = {"segment",
                                     "--mesh",
                                     glb,
                                     "--out",
                                     dir + "/" + route,
                                     "--report",
                                     dir + "/" + route + ".json"};
    if (route == "auto") args.insert(args.end(), {"--landmarks", "auto"});
    auto r = RunCli(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ExpectUsableMannequin(dir + "/" + route, ReadJson(dir + "/" + route + ".json"));
    r = RunCli({"align", "--mannequin", dir + "/" + route, "--targets", bvh, "--map", "cmu",
                "--frame", "0", "--out", dir + "/" + route + "_aligned", "--report",
                dir + "/" + route + "_align.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_LE(ReadJson(dir + "/" + route + "_align.json")["rms"].get<double>(), 0.005) << route;
  }
}

// The refusals a user meets (issue 25): an open clothed shell (the synthetic body without the
// top of its head: a 56 cm hole) and a statue in a dress (a person-sized ellipsoid: no two
// legs) exit 2 in under a second with one line saying what is expected, writing nothing; open
// soles are accepted.
TEST(SegmentWildCli, OpenShellAndBodyWithoutLegsAreRefusedInOneLine) {
  const std::string dir = TempDir("segment_wild_refusals");
  const Mesh& body = SyntheticBody();
  Mesh open = body;
  open.polygons.clear();
  for (const Polygon& p : body.polygons) {
    bool top = true;
    for (int k = 0; k < p.size; ++k) top = top && body.nodes[p.nodes[k]].z() > 1.62;
    if (!top) open.polygons.push_back(p);
  }
  WriteObjFile(dir + "/open.obj", open);
  Mesh dress = EllipsoidMesh(Eigen::Vector3d(0.2, 0.3, 0.85), 48);
  for (Eigen::Vector3d& p : dress.nodes) p.z() += 0.85;
  WriteObjFile(dir + "/dress.obj", dress);
  for (const auto& [name, expected] :
       {std::pair<std::string, std::string>{"open", "a closed body surface is expected"},
        std::pair<std::string, std::string>{"dress", "no two legs"}}) {
    const auto start = std::chrono::steady_clock::now();
    const auto r =
        RunCli({"segment", "--mesh", dir + "/" + name + ".obj", "--out", dir + "/" + name});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_TRUE(Contains(r.err, expected)) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_LT(seconds, 1.0) << name;  // the bar for a refusal
    EXPECT_FALSE(std::filesystem::exists(dir + "/" + name)) << name;
  }
  // Open soles (a scan that did not see under the feet, 52 cm holes) are no open shell: below
  // the sections the estimate uses, they are reported as holes of the feet.
  Mesh soles = body;
  soles.polygons.clear();
  for (const Polygon& p : body.polygons) {
    bool floor = true;
    for (int k = 0; k < p.size; ++k) floor = floor && body.nodes[p.nodes[k]].z() < 0.005;
    if (!floor) soles.polygons.push_back(p);
  }
  WriteObjFile(dir + "/soles.obj", soles);
  const auto r = RunCli({"segment", "--mesh", dir + "/soles.obj", "--out", dir + "/soles",
                         "--report", dir + "/soles.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json report = ReadJson(dir + "/soles.json");
  EXPECT_EQ(report["holes"].size(), 2u) << report["holes"];
  ExpectUsableMannequin(dir + "/soles", report);
}

}  // namespace
}  // namespace mannequin
