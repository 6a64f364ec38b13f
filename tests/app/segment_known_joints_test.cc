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

#include "body/segmentation.h"
#include "body/synth_mannequin.h"
#include "io/mesh/obj.h"
#include "tests/app/landmark_bars.h"
#include "tests/app/segment_checks.h"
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

// The synthetic body with each arm lowered by `degrees` about its true shoulder centre (scan
// axes), blended over the direction seen from the shoulder as the SMPL A-pose test does (full
// from lateral to 10 degrees above it, smoothstep to none straight down and at 170 degrees), so
// the surface stays one closed surface.
Mesh SyntheticBody(double degrees) {
  Mesh body = WeldSegments(GenerateSyntheticMannequin().segments);
  const JointPoints truth = SyntheticJointCentres();
  for (int side = 0; side < kSideCount; ++side) {
    const double lateral = side == 0 ? -1.0 : 1.0;
    const Eigen::Vector3d s = truth[kShoulderJoints[side]];
    const double angle = -lateral * degrees * std::numbers::pi / 180.0;
    auto weight = [&](const Eigen::Vector3d& d) {
      const double phi = std::atan2(lateral * d.y(), -d.z()) * 180.0 / std::numbers::pi;
      auto smooth = [](double x) {
        x = std::clamp(x, 0.0, 1.0);
        return x * x * (3.0 - 2.0 * x);
      };
      if (phi <= 0.0 || phi >= 170.0) return 0.0;
      if (phi < 90.0) return smooth(phi / 90.0);
      if (phi <= 100.0) return 1.0;
      return 1.0 - smooth((phi - 100.0) / 70.0);
    };
    for (Eigen::Vector3d& p : body.nodes) {
      if (lateral * p.y() <= 0.0) continue;
      p = s + Eigen::AngleAxisd(weight(p - s) * angle, Eigen::Vector3d::UnitX()) * (p - s);
    }
  }
  return body;
}

struct Variant {
  const char* name;
  double lowered_deg;         // arms below horizontal
  double scale;               // stature 1.75 m x scale
  Eigen::Matrix3d from_scan;  // file axes from scan axes
};

// segment with no flag beyond --mesh --out on the body of `variant`; its landmarks against the
// generator's true joint centres (scaled) within the issue's bars, every edge one closed loop.
void ExpectVariantWithinBars(const Variant& variant) {
  const std::string dir = TempDir(std::string("segment_known_") + variant.name);
  Mesh body = SyntheticBody(variant.lowered_deg);
  for (Eigen::Vector3d& p : body.nodes) p = variant.scale * (variant.from_scan * p);
  WriteObjFile(dir + "/body.obj", body);
  const auto r = RunCli({"segment", "--mesh", dir + "/body.obj", "--out", dir + "/out", "--report",
                         dir + "/report.json"});
  ASSERT_EQ(r.exit_code, 0) << variant.name << ": " << r.err;
  const nlohmann::json report = ReadJson(dir + "/report.json");
  ExpectSharedLoops(dir + "/out", report);
  JointPoints truth = SyntheticJointCentres();
  for (Eigen::Vector3d& p : truth) p *= variant.scale;
  ExpectWithinIssueBars(ReportLandmarks(report), truth, variant.name);
}

// input x = scan y (left), input y = scan z (up), input z = -scan x: +Y up, facing -Z.
Eigen::Matrix3d YUpFacingMinusZ() {
  Eigen::Matrix3d m;
  m << 0, 1, 0, 0, 0, 1, -1, 0, 0;
  return m;
}

TEST(SegmentKnownJointsCli, SyntheticTPoseRescaledAndTurnedIsWithinTheIssuesBars) {
  ExpectVariantWithinBars({"tpose_yup_1.1", 0.0, 1.1, YUpFacingMinusZ()});
}

TEST(SegmentKnownJointsCli, SyntheticAPoseMirroredAndTurnedIsWithinTheIssuesBars) {
  ExpectVariantWithinBars(
      {"apose_mirrored_0.9", 40.0, 0.9, Eigen::Vector3d(-1, 1, 1).asDiagonal().toDenseMatrix()});
  ExpectVariantWithinBars({"apose_yup_1.05", 40.0, 1.05, YUpFacingMinusZ()});
}

}  // namespace
}  // namespace mannequin
