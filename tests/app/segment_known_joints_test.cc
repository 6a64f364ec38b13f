// `mannequin segment --mesh X --out D` (no other flag) on bodies whose joints are known, held to
// issue 25's bars (tests/app/landmark_bars.h): the synthetic fixture mannequin made at test
// time in a T-pose and with its arms lowered into an A-pose, rescaled, mirrored front to back
// and turned to +Y up facing -Z; and the shared bodies with a skeleton (MakeHuman's, the glb's
// rig) treated as skeleton-less.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "body/part_boundaries.h"
#include "body/segmentation.h"
#include "body/synth_mannequin.h"
#include "io/mesh/gltf.h"
#include "io/mesh/obj.h"
#include "tests/app/landmark_bars.h"
#include "tests/app/segment_checks.h"
#include "tests/app/skin_part_boundaries.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectSharedLoops;
using ::mannequin::testing::ExpectWithinIssueBars;
using ::mannequin::testing::JointPoints;
using ::mannequin::testing::ReadJson;
using ::mannequin::testing::ReportLandmarks;
using ::mannequin::testing::RunCli;
using ::mannequin::testing::TempDir;

// The synthetic body's true joint centres with its build (scan axes) scaled by `build`.
JointPoints SyntheticCentres(const Eigen::Vector3d& build) {
  JointPoints truth = SyntheticJointCentres();
  for (Eigen::Vector3d& p : truth) p = build.cwiseProduct(p);
  return truth;
}

// The T-pose arm of side `lateral` (scan y sign) flexed forward by `degrees` about the vertical
// through its elbow centre: the nodes beyond the elbow turned in full, blended by smoothstep
// over 3 cm either side of it (the inside of the elbow is pressed, the surface stays closed).
void FlexElbow(Mesh& body, const Eigen::Vector3d& elbow, double lateral, double degrees) {
  if (degrees == 0.0) return;
  const double angle = -lateral * degrees * std::numbers::pi / 180.0;  // forearm towards +x
  constexpr double kBlend = 0.03;                                      // m either side
  for (Eigen::Vector3d& p : body.nodes) {
    double x = std::clamp((lateral * (p.y() - elbow.y()) + kBlend) / (2.0 * kBlend), 0.0, 1.0);
    x = x * x * (3.0 - 2.0 * x);
    if (x == 0.0) continue;
    p = elbow + Eigen::AngleAxisd(x * angle, Eigen::Vector3d::UnitZ()) * (p - elbow);
  }
}

// The synthetic body, its build (scan axes) scaled by `build`, each elbow flexed by
// `flexed_deg` (FlexElbow), then each arm lowered by
// `degrees` about its true shoulder centre, blended over the direction seen from the shoulder
// as the SMPL A-pose test does (full from lateral to 10 degrees above it, smoothstep to none
// straight down and at 170 degrees), so the surface stays one closed surface.
Mesh SyntheticBody(double degrees, const Eigen::Vector3d& build, double flexed_deg = 0.0) {
  Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  for (Eigen::Vector3d& p : body.nodes) p = build.cwiseProduct(p);
  const JointPoints truth = SyntheticCentres(build);
  for (int side = 0; side < kSideCount; ++side) {
    const double lateral = side == 0 ? -1.0 : 1.0;
    FlexElbow(body, truth[kElbowJoints[side]], lateral, flexed_deg);
    const Eigen::Vector3d s = truth[kShoulderJoints[side]];
    const double angle = -lateral * degrees * std::numbers::pi / 180.0;
    for (Eigen::Vector3d& p : body.nodes) {
      if (lateral * p.y() <= 0.0) continue;
      p = s + Eigen::AngleAxisd(testing::ArmLoweringWeight(p - s, lateral) * angle,
                                Eigen::Vector3d::UnitX()) *
                  (p - s);
    }
  }
  return body;
}

struct Variant {
  const char* name;
  double lowered_deg;         // arms below horizontal
  Eigen::Vector3d build;      // front-back, across, up factors before the arms are lowered
  double scale;               // stature 1.75 m x scale
  Eigen::Matrix3d from_scan;  // file axes from scan axes
  double flexed_deg = 0.0;    // elbows flexed forward (FlexElbow)
};

// segment with no flag beyond --mesh --out on the body of `variant`; its landmarks against the
// generator's true joint centres (scaled) within the issue's bars, every edge one closed loop.
void ExpectVariantWithinBars(const Variant& variant) {
  const std::string dir = TempDir(std::string("segment_known_") + variant.name);
  Mesh body = SyntheticBody(variant.lowered_deg, variant.build, variant.flexed_deg);
  for (Eigen::Vector3d& p : body.nodes) p = variant.scale * (variant.from_scan * p);
  WriteObjFile(dir + "/body.obj", body);
  const auto r = RunCli({"segment", "--mesh", dir + "/body.obj", "--out", dir + "/out", "--report",
                         dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << variant.name << ": " << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ExpectSharedLoops(dir + "/out", report);
  JointPoints truth = SyntheticCentres(variant.build);
  for (Eigen::Vector3d& p : truth) p *= variant.scale;
  ExpectWithinIssueBars(ReportLandmarks(report), truth, variant.name);
}

// input x = scan y (left), input y = scan z (up), input z = -scan x: +Y up, facing -Z.
Eigen::Matrix3d YUpFacingMinusZ() {
  Eigen::Matrix3d m;
  m << 0, 1, 0, 0, 0, 1, -1, 0, 0;
  return m;
}

const Eigen::Vector3d kAsBuilt(1, 1, 1);

TEST(SegmentKnownJointsCli, SyntheticTPoseRescaledAndTurnedIsWithinTheIssuesBars) {
  ExpectVariantWithinBars({"tpose_yup_1.1", 0.0, kAsBuilt, 1.1, YUpFacingMinusZ()});
}

TEST(SegmentKnownJointsCli, SyntheticAPoseMirroredAndTurnedIsWithinTheIssuesBars) {
  ExpectVariantWithinBars({"apose_mirrored_0.9", 40.0, kAsBuilt, 0.9,
                           Eigen::Vector3d(-1, 1, 1).asDiagonal().toDenseMatrix()});
  ExpectVariantWithinBars({"apose_yup_1.05", 40.0, kAsBuilt, 1.05, YUpFacingMinusZ()});
}

// Elbows flexed 35 deg forward (where a flexed arm's forearm and upper arm axes meet), in a
// T-pose and an A-pose (40 deg). Measured: elbow-wrist -0.7 and -1.7 cm, shoulder-elbow +0.4,
// +0.8 cm (15-50 deg flexion all within the bars, -2.3 cm the worst at 50 deg).
TEST(SegmentKnownJointsCli, SyntheticFlexedElbowsAreWithinTheIssuesBars) {
  const Eigen::Matrix3d z_up = Eigen::Matrix3d::Identity();
  ExpectVariantWithinBars({"flexed_tpose", 0.0, kAsBuilt, 1.0, z_up, 35.0});
  ExpectVariantWithinBars({"flexed_apose", 40.0, kAsBuilt, 1.0, z_up, 35.0});
}

// Other builds: slender (0.8 front to back, 0.9 across: its straight T-pose arm was taken for a
// bent one, 23 deg, before each of ElbowBend's lines had to span a third of a forearm, and the
// shoulder cut then enclosed the elbow) and broad (1.3 front to back, 1.15 across), in a T-pose
// and an A-pose (45 deg).
TEST(SegmentKnownJointsCli, SyntheticSlenderAndBroadBuildsAreWithinTheIssuesBars) {
  const Eigen::Matrix3d z_up = Eigen::Matrix3d::Identity();
  for (const double lowered : {0.0, 45.0}) {
    ExpectVariantWithinBars({"slender", lowered, Eigen::Vector3d(0.8, 0.9, 1.0), 1.0, z_up});
    ExpectVariantWithinBars({"broad", lowered, Eigen::Vector3d(1.3, 1.15, 1.0), 1.0, z_up});
  }
}

// The synthetic T-pose body as a rigged glTF (one skinned mesh, weighted to the root) whose
// skeleton has the Rigify metarig's names at the true joint centres but for the shoulders,
// `shoulder_rise` above them (m): a rig whose upper_arm.head lies under the top of the
// shoulder, as male_base_mesh.glb's does.
std::string WriteRiggedSyntheticBody(const std::string& dir, double shoulder_rise) {
  static const Mesh body = SyntheticBody(0.0, kAsBuilt);
  JointPoints at = SyntheticCentres(kAsBuilt);
  for (int j : kShoulderJoints) at[j].z() += shoulder_rise;
  GltfAnimation glb;
  glb.joints.push_back({"spine", -1, {Eigen::Quaterniond::Identity()}, {Eigen::Vector3d::Zero()}});
  const std::array<std::pair<int, const char*>, kJointCount> names = {
      {{kNeckJoint, "spine.004"},
       {kPelvisTorsoJoint, "spine.001"},
       {kRightShoulderJoint, "upper_arm.R"},
       {kLeftShoulderJoint, "upper_arm.L"},
       {kRightElbowJoint, "forearm.R"},
       {kLeftElbowJoint, "forearm.L"},
       {kRightWristJoint, "hand.R"},
       {kLeftWristJoint, "hand.L"},
       {kRightHipJoint, "thigh.R"},
       {kLeftHipJoint, "thigh.L"},
       {kRightKneeJoint, "shin.R"},
       {kLeftKneeJoint, "shin.L"},
       {kRightAnkleJoint, "foot.R"},
       {kLeftAnkleJoint, "foot.L"}}};
  for (const auto& [j, name] : names) {
    glb.joints.push_back({name, 0, {Eigen::Quaterniond::Identity()}, {at[j]}});
  }
  glb.parts.push_back({"body", &body, 0});
  glb.times_s = {0.0};
  GltfExportOptions options;
  options.layout = GltfLayout::kSkinned;
  const std::string path = dir + "/rigged.glb";
  WriteAnimatedGlb(path, glb, options);
  return path;
}

// segment --mesh --out alone on a rigged body: a skin's shoulder placed off the arm's axis
// (4 cm above the true centre) is cut at the estimate's instead, a warning naming each, and
// the landmarks are within the issue's bars of the true centres; at the true centres nothing
// is replaced. Measured (2026-12-24), raised 4 cm: links +0.3 / 0.0 / 0.0 cm, shoulders 0.7,
// neck 0.4, pelvis_torso 0.3, hips 0.3 (cut at the rig's, the shoulders would be 4 cm off).
TEST(SegmentKnownJointsCli, RigJointsOffTheLimbsAxisAreCutWhereTheBodyBends) {
  const std::string dir = TempDir("segment_known_rigged");
  for (const double rise : {0.0, 0.04}) {
    const std::string glb = WriteRiggedSyntheticBody(dir, rise);
    const auto r =
        RunCli({"segment", "--mesh", glb, "--out", dir + "/out", "--report", dir + "/report.json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json report = ReadJson(dir + "/report.json");
    int replaced = 0;
    for (const auto& w : report["warnings"]) {
      replaced += w.get<std::string>().find("cut at the centre estimated from the body's shape") !=
                  std::string::npos;
    }
    EXPECT_EQ(replaced, rise == 0.0 ? 0 : 2) << rise << ": " << report["warnings"];
    ExpectWithinIssueBars(
        ReportLandmarks(report), SyntheticCentres(kAsBuilt),
        "rigged synthetic, shoulders raised (cm) " + std::to_string(std::lround(100 * rise)));
  }
}

}  // namespace
}  // namespace mannequin

namespace mannequin {
namespace {

using ::mannequin::testing::SharedDataPath;

// segment on `mesh` with its own joints (`truth_flags`, e.g. a skeleton file; none: the skin)
// and with `--landmarks auto`: the estimate against the body's own joints within the bars.
// Returns the report of the run with the body's own joints.
nlohmann::json ExpectSharedBodyWithinBars(const std::string& mesh,
                                          const std::vector<std::string>& truth_flags,
                                          const std::string& what) {
  const std::string dir = TempDir("segment_known_" + what);
  std::vector<std::string> own = {"segment",  "--mesh",         mesh, "--out", dir + "/own",
                                  "--report", dir + "/own.json"};
  own.insert(own.end(), truth_flags.begin(), truth_flags.end());
  auto r = RunCli(own);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"segment", "--mesh", mesh, "--landmarks", "auto", "--out", dir + "/auto", "--report",
              dir + "/auto.json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return nlohmann::json();
  const nlohmann::json truth = ReadJson(dir + "/own.json");
  ExpectWithinIssueBars(ReportLandmarks(ReadJson(dir + "/auto.json")), ReportLandmarks(truth),
                        what);
  return truth;
}

TEST(SegmentKnownJointsCli, MakeHumanWithoutItsSkeletonIsWithinTheIssuesBars) {
  const std::string obj = SharedDataPath("makehuman/base.obj");
  const std::string skel = SharedDataPath("makehuman/default.mhskel");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  MANNEQUIN_REQUIRE_SHARED_DATA(skel);
  ExpectSharedBodyWithinBars(obj, {"--landmarks", skel}, "makehuman");
}

// The glb against its own part boundaries, the rings where its skin's dominant segment changes
// (tests/app/skin_part_boundaries.h: its JOINTS_0/WEIGHTS_0 summed by segment under the rigify
// metarig map), with no joint excused. Its skin is low-polygon with weights of 1 and 0 (a
// forearm of two rings of nodes), so a ring is known only within the band of its crossing sides
// (body/part_boundaries.h): wrist 11.1 cm wide, pelvis_torso 9.8, ankle 7.4, neck 6.2, hip 6.0,
// knee 5.7, shoulder 5.4, elbow 3.3. Measured (2026-12-24), estimate against the bands: links
// shoulder-elbow 0.0, elbow-wrist 0.0 (at the band's long end), knee-ankle 0.0 cm; neck 2.0,
// pelvis_torso 1.0, shoulders 0.9, hips 2.3 cm. Against the equal-weight rings' centroids alone
// (the middle of each band): elbow-wrist +7.1 cm, the ring 5.4 cm proximal of the rig's
// hand.head and of the forearm's narrowest section, in the middle of the forearm's 10 cm long
// last sides, so that is a measure of the mesh, not of the estimate. The rig's own joints against
// the bands: shoulders 5.4 cm (upper_arm.head 6.3 cm above the arm's axis, 2.2 cm under the skin,
// less than the humeral head's radius, 24 mm, Iannotti et al., JBJS 1992; segment warns that it
// is off the limb's axis), pelvis_torso 2.8 (spine.001.head within its band); the rig route
// therefore cuts the shoulders at the estimate's (workflows/segment.cc).
TEST(SegmentKnownJointsCli, GlbWithoutItsRigIsWithinTheIssuesBarsOfItsSkinsPartBoundaries) {
  const std::string glb = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  Mesh mesh;
  const std::vector<SegmentWeights> weights = testing::GlbSegmentWeights(glb, mesh);
  const auto boundaries = PartBoundaries(mesh, weights);
  testing::JointBands bands;
  JointPoints rings;
  for (int j = 0; j < kJointCount; ++j) {
    ASSERT_TRUE(boundaries[j]) << kJoints[j].name;
    bands.from[j] = boundaries[j]->proximal_side;
    bands.to[j] = boundaries[j]->distal_side;
    rings[j] = boundaries[j]->centroid;
  }
  const std::string dir = TempDir("segment_known_glb");
  auto r = RunCli({"segment", "--mesh", glb, "--landmarks", "auto", "--out", dir + "/auto",
                   "--report", dir + "/auto.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const JointPoints estimated = ReportLandmarks(ReadJson(dir + "/auto.json"));
  ExpectWithinIssueBars(estimated, bands, "glb against its skin's part boundaries");
  testing::PrintBars(testing::MeasureBars(estimated, testing::AtPoints(rings)),
                     "glb against its equal-weight rings' centroids (not held)");

  // The rig route (no flag beyond --mesh --out): its shoulders, found off the limb's axis, are
  // replaced by the estimate's and said so; the rest are the rig's. Measured against the bands:
  // shoulders 1.4 cm (the rig's own 5.4), links 0.0, neck 0.9, pelvis_torso 1.9, hips 2.6; the
  // shoulder edges' centroids 2.3 cm (6.2 when cut at the rig's joints).
  r = RunCli({"segment", "--mesh", glb, "--out", dir + "/own", "--report", dir + "/own.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json rig = ReadJson(dir + "/own.json");
  ExpectWithinIssueBars(ReportLandmarks(rig), bands,
                        "glb's rig route against its skin's boundaries");
  int replaced = 0;
  for (const auto& w : rig["warnings"]) {
    const std::string text = w.get<std::string>();
    replaced += text.find(
                    "_shoulder: the skin's joint lies 2.2 cm under the skin, off the limb's "
                    "axis") != std::string::npos &&
                text.find("cut at the centre estimated from the body's shape") != std::string::npos;
  }
  EXPECT_EQ(replaced, 2) << rig["warnings"];
}

}  // namespace
}  // namespace mannequin
