#include "calib/alignment.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <numbers>
#include <random>

#include "body/edge_loops.h"
#include "body/synth_mannequin.h"
#include "core/error.h"

namespace mannequin {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const SyntheticMannequin& Fixture() {
  static const SyntheticMannequin m = GenerateSyntheticMannequin();
  return m;
}

// The fixture mannequin's edge centroids (what FindScanJoints measures on its segments).
ScanJoints FixtureScan() {
  ScanJoints scan;
  scan.centroid = Fixture().joints.edge_centroids;
  return scan;
}

// The fixture's true offsets (joint centre minus edge centroid), kOffsetJoints order.
std::array<Eigen::Vector3d, kOffsetJointCount> FixtureOffsets() {
  std::array<Eigen::Vector3d, kOffsetJointCount> out;
  for (int k = 0; k < kOffsetJointCount; ++k) {
    const int j = kOffsetJoints[k];
    out[k] = Fixture().joints.joint_centres[j] - Fixture().joints.edge_centroids[j];
  }
  return out;
}

// Options whose offset priors are centred on `offsets`.
AlignOptions OptionsWithPriorsAt(const std::array<Eigen::Vector3d, kOffsetJointCount>& offsets) {
  AlignOptions options;
  for (int k = 0; k < kOffsetJointCount; ++k) options.offset_prior_in_body[k].mean = offsets[k];
  return options;
}

// An independent forward model of SPEC 6.5's tree: every group's world transform composed
// from its relative rotation (and length scale) about its true proximal joint centre.
struct KnownPose {
  Eigen::Matrix3d root = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  // where the pelvis_torso centroid goes
  std::array<Eigen::Matrix3d, kGroupCount> relative;      // kGroups order; pelvis unused
  std::array<double, kGroupCount> scale;                  // along the long axis
  // Across it: along the frontal axis made orthogonal to the long one, and along their cross
  // product (torso depth and width, pelvis depth and height).
  std::array<Eigen::Vector2d, kGroupCount> across;
  KnownPose() {
    relative.fill(Eigen::Matrix3d::Identity());
    scale.fill(1.0);
    across.fill(Eigen::Vector2d::Ones());
  }
};

// The tree (parents, pivots, long axes) is body/body_model.h's; the forward model is this
// test's own.
Eigen::Vector3d LongAxis(const ScanJoints& scan, int g) {
  return (scan.centroid[AxisJoints(g)[1]] - scan.centroid[AxisJoints(g)[0]]).normalized();
}

JointTargets PoseJoints(const ScanJoints& scan,
                        const std::array<Eigen::Vector3d, kOffsetJointCount>& offsets,
                        const KnownPose& pose) {
  std::array<Eigen::Vector3d, kJointCount> centre = scan.centroid;
  for (int k = 0; k < kOffsetJointCount; ++k) centre[kOffsetJoints[k]] += offsets[k];
  // Per group: world rotation w, and world(x) = a x + b of its own points, where
  // world_g(x) = world_parent(pivot_g) + w_parent R_g S_g (x - pivot_g), w_g = w_parent R_g.
  std::array<Eigen::Matrix3d, kGroupCount> w, a;
  std::array<Eigen::Vector3d, kGroupCount> b;
  auto stretch = [&](int g) {
    const Eigen::Vector3d axis = LongAxis(scan, g);
    const Eigen::Vector3d frontal =
        (Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(axis) * axis).normalized();
    const Eigen::Vector3d third = axis.cross(frontal);
    return Eigen::Matrix3d(pose.scale[g] * axis * axis.transpose() +
                           pose.across[g].x() * frontal * frontal.transpose() +
                           pose.across[g].y() * third * third.transpose());
  };
  w[kRootGroup] = pose.root;
  a[kRootGroup] = pose.root * stretch(kRootGroup);
  b[kRootGroup] = pose.translation - a[kRootGroup] * scan.centroid[kPelvisTorsoJoint];
  for (int g = 0; g < kGroupCount; ++g) {  // parents first (kGroups order)
    if (g == kRootGroup) continue;
    const Eigen::Vector3d& pivot = centre[PivotJoint(g)];
    const int parent = ParentGroup(g);
    w[g] = w[parent] * pose.relative[g];
    a[g] = w[parent] * pose.relative[g] * stretch(g);
    b[g] = a[parent] * pivot + b[parent] - a[g] * pivot;
  }
  JointTargets out;
  for (int j = 0; j < kJointCount; ++j)
    out[j] = a[CarrierGroup(j)] * centre[j] + b[CarrierGroup(j)];
  return out;
}

// A rotation of up to `max_angle` about a random axis perpendicular to `long_axis` (no twist).
Eigen::Matrix3d RandomSwing(std::mt19937& rng, const Eigen::Vector3d& long_axis, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::Vector3d axis(u(rng), u(rng), u(rng));
  axis = (axis - axis.dot(long_axis) * long_axis).normalized();
  return Eigen::AngleAxisd(u(rng) * max_angle, axis).toRotationMatrix();
}

Eigen::Matrix3d RandomRotation(std::mt19937& rng, double max_angle) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  return Eigen::AngleAxisd(u(rng) * max_angle, axis).toRotationMatrix();
}

// Up to 40 degrees per group (SPEC 6.5 assumes no limb twist: limbs only swing; the torso,
// whose twist the shoulders observe, turns freely), a 40-degree global rotation and a shift.
KnownPose RandomPose(std::mt19937& rng, const ScanJoints& scan) {
  KnownPose pose;
  pose.root = RandomRotation(rng, 40 * kDeg);
  pose.translation = Eigen::Vector3d(0.4, -0.3, 0.05);
  pose.relative[kTorsoGroup] = RandomRotation(rng, 40 * kDeg);
  for (int g = 2; g < kGroupCount; ++g) {
    pose.relative[g] = RandomSwing(rng, LongAxis(scan, g), 40 * kDeg);
  }
  return pose;
}

double AngleBetweenDeg(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  return Eigen::AngleAxisd(a.transpose() * b).angle() / kDeg;
}

Eigen::Matrix3d FittedRelative(const AlignmentResult& r, int g) {
  const Eigen::Vector3d v = r.groups[g].rotation_deg * kDeg;
  if (v.norm() == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(v.norm(), v.normalized()).toRotationMatrix();
}

// Largest rotation error over the groups (global rotation for the pelvis, relative for the
// others), degrees.
double WorstRotationErrorDeg(const AlignmentResult& r, const KnownPose& pose) {
  double worst = AngleBetweenDeg(r.groups[kRootGroup].world_rotation, pose.root);
  for (int g = 0; g < kGroupCount; ++g) {
    if (g != kRootGroup)
      worst = std::max(worst, AngleBetweenDeg(FittedRelative(r, g), pose.relative[g]));
  }
  return worst;
}

TEST(Alignment, FixtureScanMatchesMeasuredCentroids) {
  const ScanJoints measured = FindScanJoints(Fixture().segments);
  for (int j = 0; j < kJointCount; ++j) {
    // The fixture stores coordinates rounded to 1e-8 m; the designed centroids of round
    // edges agree with the measured ones to well below a micrometre.
    EXPECT_LT((measured.centroid[j] - Fixture().joints.edge_centroids[j]).norm(), 1e-6)
        << kJoints[j].name;
  }
}

TEST(Alignment, NoiseFreePoseIsRecoveredExactly) {
  std::mt19937 rng(7);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  AlignOptions options = OptionsWithPriorsAt(offsets);
  // The torso turns freely in these poses; its twist is observed by the shoulders, so an
  // exact answer needs no torso twist penalty.
  options.torso_twist_weight = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    const KnownPose pose = RandomPose(rng, scan);
    const AlignmentResult r = Align(scan, PoseJoints(scan, offsets, pose), options);
    // Exact data, zero-residual optimum: only the solver's tolerances remain.
    EXPECT_LT(r.final.max, 1e-6) << "trial " << trial;
    EXPECT_LT(WorstRotationErrorDeg(r, pose), 1e-4) << "trial " << trial;
    for (int k = 0; k < kOffsetJointCount; ++k) {
      EXPECT_LT((r.offsets[k] - offsets[k]).norm(), 1e-6) << kJoints[kOffsetJoints[k]].name;
    }
    EXPECT_LE(r.solver.final_cost, r.solver.initial_cost);
    EXPECT_EQ(r.solver.termination, "CONVERGENCE");
  }
}

Eigen::Vector3d RotationErrorDeg(const Eigen::Matrix3d& truth, const Eigen::Matrix3d& fitted) {
  const Eigen::AngleAxisd e(truth.transpose() * fitted);
  return e.axis() * e.angle() / kDeg;
}

// 2 mm Gaussian noise per target coordinate, 40 fixed-seed poses.
//
// Tolerance. 0.5 degrees is the bound on the estimator's bias: the mean rotation error vector
// per group over the poses. A single pose cannot do better than its noise allows: a group
// whose ends are 2 mm-noisy targets L apart is off by about sqrt(2) sigma / L per axis
// (0.7 degrees for the 0.23 m forearm), and the pelvis and torso pitch are set by the offset
// priors against noisy spine and hip targets, so per pose only a gross bound (6 degrees)
// is checked.
TEST(Alignment, NoisyPoseRecoversRotationsWithinHalfADegree) {
  std::mt19937 rng(11);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  const AlignOptions options = OptionsWithPriorsAt(offsets);
  const double sigma = 0.002;
  std::normal_distribution<double> noise(0.0, sigma);
  double rms_sq_sum = 0.0;
  const int trials = 40;
  std::array<Eigen::Vector3d, kGroupCount> bias;
  bias.fill(Eigen::Vector3d::Zero());
  for (int trial = 0; trial < trials; ++trial) {
    const KnownPose pose = RandomPose(rng, scan);
    JointTargets targets = PoseJoints(scan, offsets, pose);
    for (auto& t : targets) t += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    const AlignmentResult r = Align(scan, targets, options);
    EXPECT_LT(WorstRotationErrorDeg(r, pose), 6.0) << "trial " << trial;
    for (int g = 0; g < kGroupCount; ++g) {
      bias[g] += (g == kRootGroup ? RotationErrorDeg(pose.root, r.groups[g].world_rotation)
                                  : RotationErrorDeg(pose.relative[g], FittedRelative(r, g))) /
                 trials;
    }
    // The closed-form start is already near the optimum; the solve only improves it.
    EXPECT_LE(r.final.rms, r.initial.rms + 1e-12);
    rms_sq_sum += r.final.rms * r.final.rms;
  }
  for (int g = 0; g < kGroupCount; ++g) EXPECT_LT(bias[g].norm(), 0.5) << kGroups[g].name;
  // RMS bound. 42 target coordinates against p ~ 35 effective parameters (6 global, 3 torso,
  // 2 swing per limb x 8, 12 offsets less the 2 pitch directions only the priors decide), so
  // E[sum |r_j|^2] = sigma^2 (42 - p) and E[rms^2] = sigma^2 (42 - p) / 14 ~ (1.4 mm)^2:
  // far below the raw noise per joint (sqrt(3) sigma = 3.5 mm), since the model absorbs most
  // of it. Over 40 trials the mean of rms^2 must lie within a factor 2 of that value
  // (p = 35 +- 2 and the chi-square spread over 280 residual degrees of freedom).
  const double expected_rms_sq = sigma * sigma * (42.0 - 35.0) / 14.0;
  const double mean_rms_sq = rms_sq_sum / trials;
  EXPECT_GT(mean_rms_sq, 0.5 * expected_rms_sq);
  EXPECT_LT(mean_rms_sq, 2.0 * expected_rms_sq);
  EXPECT_LT(std::sqrt(mean_rms_sq), std::sqrt(3.0) * sigma);
}

// Known hip and spine offsets, different from the default priors' means where the data
// observe them (hip lateral and vertical, spine vertical; see calib/alignment.h for the two
// frontal directions only priors decide), are recovered.
TEST(Alignment, InjectedOffsetsAreRecoveredWithin2mm) {
  std::mt19937 rng(23);
  const ScanJoints scan = FixtureScan();
  std::array<Eigen::Vector3d, kOffsetJointCount> offsets = {
      {{-0.03, 0.0, 0.012}, {-0.03, 0.0, -0.010}, {0.0, -0.025, 0.008}, {0.0, 0.018, 0.004}}};
  const AlignOptions options;  // default priors: spine (-0.03, 0, 0), hips 0 (loose laterally)
  std::normal_distribution<double> noise(0.0, 0.002);
  for (bool noisy : {false, true}) {
    std::array<Eigen::Vector3d, kOffsetJointCount> mean{};
    mean.fill(Eigen::Vector3d::Zero());
    const int trials = noisy ? 20 : 3;
    for (int trial = 0; trial < trials; ++trial) {
      const KnownPose pose = RandomPose(rng, scan);
      JointTargets targets = PoseJoints(scan, offsets, pose);
      if (noisy) {
        for (auto& t : targets) t += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      }
      const AlignmentResult r = Align(scan, targets, options);
      for (int k = 0; k < kOffsetJointCount; ++k) {
        mean[k] += r.offsets[k] / trials;
        // Noise-free: only the priors' pull on the observed components remains (< 2 mm).
        if (!noisy) {
          EXPECT_LT((r.offsets[k] - offsets[k]).norm(), 0.002) << kJoints[kOffsetJoints[k]].name;
        }
      }
    }
    // With 2 mm noise a hip offset is read off essentially one noisy target, so a single
    // estimate scatters by ~sqrt(3) x 2 mm; the 2 mm bound applies to the estimator's bias,
    // the mean over 20 poses (its own scatter ~3.5 / sqrt(20) = 0.8 mm).
    for (int k = 0; k < kOffsetJointCount; ++k) {
      EXPECT_LT((mean[k] - offsets[k]).norm(), 0.002)
          << kJoints[kOffsetJoints[k]].name << (noisy ? " (noisy mean)" : "");
    }
  }
}

TEST(Alignment, TwistWithoutPenaltyIsARankDeficiencyNamingTheGroup) {
  std::mt19937 rng(3);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  AlignOptions options = OptionsWithPriorsAt(offsets);
  options.twist_weight = 0.0;  // nothing observes a limb's twist about its long axis
  const JointTargets targets = PoseJoints(scan, offsets, RandomPose(rng, scan));
  try {
    Align(scan, targets, options);
    FAIL() << "expected a rank-deficiency error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("rank-deficient"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("the rotation of group"), std::string::npos) << e.what();
  }
}

TEST(Alignment, UnweightedArmKeepsItsNeutralPose) {
  std::mt19937 rng(5);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  AlignOptions options = OptionsWithPriorsAt(offsets);
  options.joint_weight[kRightElbowJoint] = 0.0;  // right elbow and wrist (e.g. markers missing)
  options.joint_weight[kRightWristJoint] = 0.0;
  KnownPose pose = RandomPose(rng, scan);
  const AlignmentResult r = Align(scan, PoseJoints(scan, offsets, pose), options);
  EXPECT_EQ(r.groups[kRightLowerArmGroup].angle_deg, 0.0);  // right lower arm: nothing observes it
  EXPECT_LT(r.final.max, 2e-4);                             // the remaining joints still fit
}

TEST(Alignment, NonFiniteTargetNamesTheJoint) {
  JointTargets targets = FixtureScan().centroid;
  targets[kRightWristJoint].y() = std::numeric_limits<double>::quiet_NaN();
  try {
    Align(FixtureScan(), targets);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("right_wrist"), std::string::npos) << e.what();
  }
}

TEST(Alignment, CoincidentTargetsAreAnError) {
  JointTargets targets = FixtureScan().centroid;
  targets[kRightWristJoint] =
      targets[kRightElbowJoint];  // right wrist on the right elbow: the lower arm has no direction
  EXPECT_THROW(Align(FixtureScan(), targets), Error);
}

TEST(Alignment, RobustLossLimitsAnOutliersPull) {
  std::mt19937 rng(13);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  const KnownPose pose = RandomPose(rng, scan);
  JointTargets targets = PoseJoints(scan, offsets, pose);
  targets[kNeckJoint] += Eigen::Vector3d(0.0, 0.08, 0.0);  // a neck target 8 cm off (a bad marker)
  AlignOptions plain = OptionsWithPriorsAt(offsets);
  AlignOptions cauchy = plain;
  cauchy.loss.kind = RobustLoss::kCauchy;
  cauchy.loss.scale = 0.005;
  const AlignmentResult r_plain = Align(scan, targets, plain);
  const AlignmentResult r_cauchy = Align(scan, targets, cauchy);
  // Shoulders share the torso with the neck: least squares drags them, Cauchy much less.
  const double plain_shoulder = std::max(r_plain.final.joints[kRightShoulderJoint].error,
                                         r_plain.final.joints[kLeftShoulderJoint].error);
  const double cauchy_shoulder = std::max(r_cauchy.final.joints[kRightShoulderJoint].error,
                                          r_cauchy.final.joints[kLeftShoulderJoint].error);
  EXPECT_LT(cauchy_shoulder, 0.5 * plain_shoulder);
  EXPECT_GT(r_cauchy.final.joints[kNeckJoint].error, 0.05);  // the outlier stays an outlier
}

TEST(Alignment, ScaleFactorsRetargetLimbLengths) {
  std::mt19937 rng(17);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  KnownPose pose = RandomPose(rng, scan);
  pose.scale[kRightUpperArmGroup] = 1.10;  // right upper arm 10 % longer
  pose.scale[kRightLowerLegGroup] = 0.92;  // right lower leg 8 % shorter
  const JointTargets targets = PoseJoints(scan, offsets, pose);
  AlignOptions options = OptionsWithPriorsAt(offsets);
  const AlignmentResult rigid = Align(scan, targets, options);
  options.scale_segments = true;
  const AlignmentResult scaled = Align(scan, targets, options);
  EXPECT_GT(rigid.final.max, 0.01);
  // The prior at 1 (weight target_sigma / scale_sigma = 0.02 m against a far-joint residual
  // of L per unit scale, L the group's length) keeps the fraction w^2 / (L^2 + w^2) of the
  // deviation: s = 1 + (s_true - 1) L^2 / (L^2 + w^2). 2e-3 covers the small coupling with
  // the neighbours' rotations.
  auto expected = [&](int g, double truth) {
    const double length =
        (scan.centroid[AxisJoints(g)[1]] - scan.centroid[AxisJoints(g)[0]]).norm();
    const double w = options.target_sigma / options.scale_sigma;
    return 1.0 + (truth - 1.0) * length * length / (length * length + w * w);
  };
  EXPECT_NEAR(scaled.groups[kRightUpperArmGroup].scale, expected(kRightUpperArmGroup, 1.10), 0.002);
  EXPECT_NEAR(scaled.groups[kRightLowerLegGroup].scale, expected(kRightLowerLegGroup, 0.92), 0.002);
  EXPECT_NEAR(scaled.groups[kLeftUpperArmGroup].scale, 1.0, 0.002);
  EXPECT_LT(scaled.final.max, 0.003);
}

// Issue 12's ground truth: the fixture posed with known rotations and per-axis scales (torso
// 1.1 wide and 0.95 long, limbs 0.9-1.12 long), 2 mm noise per target coordinate, 10 poses.
// Tolerances. Every scale within 0.02 of the truth is checked on the estimator's bias, the
// mean over the poses: a single pose cannot do better than its noise allows, sqrt(2) x 2 mm
// over the 0.23 m forearm is 0.012 per pose (so per pose only a gross 0.06 is checked). The
// prior (sigma 0.15 against sigma_target 3 mm) pulls a 10 % deviation by < 0.005. Joints
// within 3 mm per pose: a chain's end absorbs most of its noise (sqrt(3) x 2 mm raw).
// Torso depth and the pelvis' three scales are 1 in the truth: the joints hardly see them
// (depth trades with the spinal offsets, the pelvis width with the hips' loose lateral
// offsets), so their priors decide; the test checks they stay there.
TEST(Alignment, PerAxisScalesAreRecoveredFromNoisyTargets) {
  std::mt19937 rng(29);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  AlignOptions options = OptionsWithPriorsAt(offsets);
  options.scale_segments = true;
  std::normal_distribution<double> noise(0.0, 0.002);
  const int trials = 10;
  std::array<Eigen::Vector3d, kGroupCount> mean_error;
  mean_error.fill(Eigen::Vector3d::Zero());
  AlignmentResult r;
  for (int trial = 0; trial < trials; ++trial) {
    KnownPose pose = RandomPose(rng, scan);
    pose.scale = {0.95, 1.0, 1.08, 1.05, 1.12, 0.9, 1.06, 0.94, 0.92, 1.1};
    pose.across[kTorsoGroup] = Eigen::Vector2d(1.0, 1.1);  // torso depth 1, width 1.1
    JointTargets targets = PoseJoints(scan, offsets, pose);
    for (auto& t : targets) t += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    r = Align(scan, targets, options);
    for (int g = 0; g < kGroupCount; ++g) {
      const Eigen::Vector3d truth(pose.scale[g], pose.across[g].x(), pose.across[g].y());
      const Eigen::Vector3d error = r.groups[g].scale_axes - truth;
      mean_error[g] += error / trials;
      for (int k = 0; k < 3; ++k) {
        EXPECT_LT(std::abs(error[k]), 0.06) << "trial " << trial << " " << kGroups[g].name;
      }
    }
    for (int j = 0; j < kJointCount; ++j) {
      if (r.final.joints[j].offset_joint) continue;
      EXPECT_LT(r.final.joints[j].error, 0.003) << "trial " << trial << " " << kJoints[j].name;
    }
  }
  EXPECT_TRUE(r.groups[kTorsoGroup].scale_fitted[2]);  // the torso's width is fitted
  for (int g = 0; g < kGroupCount; ++g) {
    for (int k = 0; k < 3; ++k) {
      if (!r.groups[g].scale_fitted[k]) continue;
      EXPECT_LT(std::abs(mean_error[g][k]), 0.02)
          << kGroups[g].name << " " << r.groups[g].scale_axis_names[k];
    }
  }
}

// The feet: a floor below the fixture's soles by 2 cm more than the scan's ankle height
// allows is reached through the foot height scale, and the stance sole lands on it.
TEST(Alignment, FloorContactPutsTheStanceSoleOnTheFloor) {
  ScanJoints scan = FindScanJoints(Fixture().segments);
  ASSERT_FALSE(scan.sole[0].empty());
  double sole_z = 1e9;
  for (const auto& p : scan.sole[0]) sole_z = std::min(sole_z, p.z());
  AlignOptions options = OptionsWithPriorsAt(FixtureOffsets());
  options.scale_segments = true;
  options.floor_height = sole_z - 0.02;
  KnownPose neutral;  // the scan where it stands
  neutral.translation = scan.centroid[kPelvisTorsoJoint];
  const AlignmentResult r = Align(scan, PoseJoints(scan, FixtureOffsets(), neutral), options);
  EXPECT_TRUE(r.floor.used);
  EXPECT_LT(std::abs(r.floor.sole_height[r.floor.stance_foot]), 5e-4);
  const double ankle_height = scan.centroid[kRightAnkleJoint].z() - sole_z;
  EXPECT_NEAR(r.floor.foot_height_scale, (ankle_height + 0.02) / ankle_height, 0.01);
  EXPECT_LT(r.final.max, 1e-3);  // the joints do not pay for it
  // Without scaling the feet keep the scan's height: the floor is reported, not fitted.
  options.scale_segments = false;
  const AlignmentResult rigid = Align(scan, PoseJoints(scan, FixtureOffsets(), neutral), options);
  EXPECT_FALSE(rigid.floor.used);
  EXPECT_NEAR(rigid.floor.sole_height[0], 0.02, 1e-3);
}

TEST(Alignment, AppliedSegmentsReproduceTheFittedJoints) {
  std::mt19937 rng(19);
  const ScanJoints scan = FixtureScan();
  const auto offsets = FixtureOffsets();
  const AlignmentResult r =
      Align(scan, PoseJoints(scan, offsets, RandomPose(rng, scan)), OptionsWithPriorsAt(offsets));
  const auto aligned = ApplyAlignment(Fixture().segments, r);
  // Rigid groups open gaps at the joints, so each joint's edge is looked up on its proximal
  // segment (the group that carries the fitted centroid), through the file's R and t.
  for (int j = 0; j < kJointCount; ++j) {
    const BodySegment& seg = aligned[*SegmentIndex(kJoints[j].proximal_segment)];
    double nearest = 1e9;
    for (const EdgeLoop& loop : FindEdgeLoops(seg.WorldMesh()).loops) {
      nearest = std::min(nearest, (loop.centroid - r.final.joints[j].centroid).norm());
    }
    EXPECT_LT(nearest, 1e-6) << kJoints[j].name;
  }
}

TEST(Alignment, OptionsAreChecked) {
  AlignOptions options;
  options.loss.scale = 0.0;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.body_from_mannequin(0, 0) = 0.5;
  EXPECT_THROW(options.Check(), Error);
  options = {};
  options.joint_weight[kLeftShoulderJoint] = -1.0;
  EXPECT_THROW(options.Check(), Error);
  EXPECT_EQ(RobustLossFromName("huber"), RobustLoss::kHuber);
  EXPECT_EQ(RobustLossFromName("l2"), std::nullopt);
}

}  // namespace
}  // namespace mannequin
