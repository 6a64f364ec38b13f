#include "calib/link_lengths.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>
#include <numbers>
#include <random>

#include "body/synth_mannequin.h"
#include "core/error.h"
#include "io/model/dh_model_file.h"
#include "kinematics/forward_kinematics.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

DhModel FixtureModel() { return ReadDhModel(testing::FixturePath("dh/full_body.yaml")); }

DhLengthRef Ref(const DhModel& model, const std::string& name) {
  const auto dot = name.find('.');
  return DhLengthRef{model.DofIndex(name.substr(0, dot)), name[dot + 1]};
}

double& Length(DhModel& model, const DhLengthRef& ref) {
  return ref.parameter == 'd' ? model.dofs[ref.dof].d : model.dofs[ref.dof].a;
}

// Joint centres of a model in the neutral posture, scan axes (kJoints order).
std::array<Eigen::Vector3d, kJointCount> NeutralJointCentres(const DhModel& model) {
  const auto frames = DofFrames(model, std::vector<double>(model.DofCount(), 0.0));
  std::array<Eigen::Vector3d, kJointCount> out{};
  for (int j = 0; j < kJointCount; ++j) {
    const DhControlPoint* cp = model.FindControlPoint(kJoints[j].name);
    EXPECT_NE(cp, nullptr) << kJoints[j].name;
    out[j] = ControlPointInScan(model, frames.data(), *cp);
  }
  return out;
}

// The scan "built to the model's lengths" as its edge-centroid joint set: the joint centres
// turned by `scan_from_neutral`, the spinal centroids 3 cm in front of the spinal joints and
// the hip centroids on the hip centres (the means of the default offset priors, so that the
// data agree with the priors exactly).
ScanJoints ScanOf(const DhModel& model, const Eigen::Matrix3d& scan_from_neutral) {
  const auto centres = NeutralJointCentres(model);
  ScanJoints scan;
  for (int j = 0; j < kJointCount; ++j) {
    scan.centroid[j] = scan_from_neutral * centres[j];
    if (j == 0 || j == 1) scan.centroid[j] += Eigen::Vector3d(0.03, 0.0, 0.0);
  }
  return scan;
}

// Calibration settings whose priors hold exactly for every model the test scales: the
// spine ratios are the template's own (the fixture's spine is SPEC 5.1's, not 0.15/.../0.55),
// and each clavicle's lateral `a` and the shoulder's lateral `a`, which only their sum
// observes, get a ratio prior of the template's split too. The hips' vertical pelvis link
// (r/l_pelvis_1.d) trades with the spine base height (global_ty.d), which no centroid sees
// (CollinearLinksWithoutPriorsAreReportedUnobservable): this template keeps it fixed.
DhCalibrationSettings ConsistentSettings(const DhModel& model) {
  DhCalibrationSettings settings = *model.calibration;
  std::erase_if(settings.free, [&](const DhLengthRef& ref) {
    return ref == Ref(model, "r_pelvis_1.d") || ref == Ref(model, "l_pelvis_1.d");
  });
  settings.stature.reset();
  settings.ratio_priors.clear();
  auto own_ratios = [&](std::vector<std::string> names) {
    DhRatioPrior prior;
    for (const std::string& name : names) {
      prior.lengths.push_back(Ref(model, name));
      const DhDof& dof = model.dofs[prior.lengths.back().dof];
      prior.ratios.push_back(std::abs(name.back() == 'd' ? dof.d : dof.a));
    }
    prior.weight = 1.0;
    settings.ratio_priors.push_back(prior);
  };
  own_ratios({"spine_1.d", "spine_4.d", "spine_7.d", "spine_10.d"});
  own_ratios({"r_clavicle_1.a", "r_shoulder_2.a"});
  own_ratios({"l_clavicle_1.a", "l_shoulder_2.a"});
  return settings;
}

// Known scale factors (0.8-1.2). Lengths tied by a prior are scaled together (left = right,
// the spine links by one factor, the clavicle/shoulder lateral pair by one factor) so the
// truth satisfies the priors; everything else gets its own factor.
std::map<std::string, double> KnownFactors() {
  return {{"global_ty.d", 1.05},    {"spine_1.d", 0.9},       {"spine_4.d", 0.9},
          {"spine_7.d", 0.9},       {"spine_10.d", 0.9},      {"neck_1.d", 1.12},
          {"r_clavicle_1.d", 0.85}, {"l_clavicle_1.d", 0.85}, {"r_clavicle_1.a", 1.18},
          {"r_shoulder_2.a", 1.18}, {"l_clavicle_1.a", 1.18}, {"l_shoulder_2.a", 1.18},
          {"r_elbow_2.d", 1.2},     {"l_elbow_2.d", 1.2},     {"r_wrist_2.d", 0.8},
          {"l_wrist_2.d", 0.8},     {"r_pelvis_1.a", 0.93},   {"l_pelvis_1.a", 0.93},
          {"r_hip_3.d", 1.07},      {"l_hip_3.d", 1.07},      {"r_knee_1.a", 0.82},
          {"l_knee_1.a", 0.82}};
}

DhModel ScaledModel(const DhModel& model, const std::map<std::string, double>& factors) {
  DhModel truth = model;
  for (const auto& [name, factor] : factors) Length(truth, Ref(truth, name)) *= factor;
  truth.Finalize();
  return truth;
}

TEST(LinkLengths, ScaledFixtureLengthsRecoveredWithinOneMillimetre) {
  const DhModel model = FixtureModel();
  ASSERT_TRUE(model.calibration.has_value());
  const DhCalibrationSettings settings = ConsistentSettings(model);
  ASSERT_EQ(settings.free.size(), KnownFactors().size());
  const DhModel truth = ScaledModel(model, KnownFactors());
  // Not exactly neutral: the scan stands turned 4 deg about the vertical and leans 2 deg.
  const Eigen::Matrix3d turn = (Eigen::AngleAxisd(4.0 * kDeg, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(2.0 * kDeg, Eigen::Vector3d::UnitY()))
                                   .toRotationMatrix();
  LinkLengthOptions options;
  // The scan stands on z = 0, so the global chain's height is observable.
  options.fit_translation = false;
  const LinkLengthResult result =
      CalibrateLinkLengths(model, settings, ScanOf(truth, turn), options);
  EXPECT_TRUE(result.unobservable.empty()) << result.unobservable.front();
  // Noise-free data that satisfy every prior: the optimum is the truth; 1 mm is the issue's
  // bar (the solver reaches ~1e-9 m).
  constexpr double kLengthTolerance = 0.001;
  for (const FittedLength& length : result.lengths) {
    const double expected =
        truth.dofs[length.ref.dof].*(length.ref.parameter == 'd' ? &DhDof::d : &DhDof::a);
    EXPECT_NEAR(length.fitted, expected, kLengthTolerance) << length.name;
    EXPECT_TRUE(length.observable) << length.name;
    ASSERT_TRUE(length.std_dev.has_value()) << length.name;
    EXPECT_GT(*length.std_dev, 0.0) << length.name;
    EXPECT_LT(*length.std_dev, 0.05) << length.name;
  }
  // The weak length prior towards the start (LinkLengthOptions::length_prior_weight) costs
  // a few micrometres.
  EXPECT_LT(result.rms, 1e-5);
  EXPECT_NEAR(result.rotation_deg.norm(), Eigen::AngleAxisd(turn).angle() / kDeg, 1e-4);
  // The calibrated model carries the fitted lengths and reproduces the truth's joints.
  const auto fitted_centres = NeutralJointCentres(result.calibrated);
  const auto true_centres = NeutralJointCentres(truth);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LT((fitted_centres[j] - true_centres[j]).norm(), kLengthTolerance) << kJoints[j].name;
  }
}

TEST(LinkLengths, RobustLossKeepsTheAnswerOnCleanData) {
  const DhModel model = FixtureModel();
  const DhCalibrationSettings settings = ConsistentSettings(model);
  const DhModel truth = ScaledModel(model, KnownFactors());
  LinkLengthOptions options;
  options.fit_translation = false;
  options.loss.kind = RobustLoss::kCauchy;
  const LinkLengthResult result =
      CalibrateLinkLengths(model, settings, ScanOf(truth, Eigen::Matrix3d::Identity()), options);
  for (const FittedLength& length : result.lengths) {
    const double expected =
        truth.dofs[length.ref.dof].*(length.ref.parameter == 'd' ? &DhDof::d : &DhDof::a);
    EXPECT_NEAR(length.fitted, expected, 0.001) << length.name;
  }
}

TEST(LinkLengths, ClosedFormAgreesWithLeastSquaresOnExactlyNeutralFixture) {
  const DhModel model = FixtureModel();
  // The fixture mannequin's own edge centroids (hip centroids where the cut puts them) and the
  // model file's own priors, SPEC 6.4 spine ratios and stature included.
  const SyntheticMannequin mannequin = GenerateSyntheticMannequin();
  ScanJoints scan;
  scan.centroid = mannequin.joints.edge_centroids;
  LinkLengthOptions options;
  options.fit_translation = false;  // exactly neutral: scan origin = model base
  options.fit_posture = false;      // the closed form's own assumption
  const LinkLengthResult result = CalibrateLinkLengths(model, *model.calibration, scan, options);
  const std::vector<double> closed =
      ClosedFormLinkLengths(model, *model.calibration, scan, options);
  ASSERT_EQ(closed.size(), result.lengths.size());
  // Same equations; the least squares may only differ by the small rotation that trades the
  // priors' conflicts with the data (0.1 mm bound).
  for (size_t k = 0; k < closed.size(); ++k) {
    EXPECT_NEAR(result.lengths[k].fitted, closed[k], 1e-4) << result.lengths[k].name;
    ASSERT_TRUE(result.lengths[k].closed_form.has_value());
    EXPECT_DOUBLE_EQ(*result.lengths[k].closed_form, closed[k]);
  }
  // The links between round edges (centroid = joint centre) are read off the centroids as the
  // fixture has them: upper arm, forearm, shank. (The thigh is not: the hip centroid sits
  // below the hip centre and the default hip offset prior has mean 0.)
  for (const char* name :
       {"r_elbow_2.d", "l_elbow_2.d", "r_wrist_2.d", "l_wrist_2.d", "r_knee_1.a", "l_knee_1.a"}) {
    const auto it = std::find_if(result.lengths.begin(), result.lengths.end(),
                                 [&](const FittedLength& l) { return l.name == name; });
    ASSERT_NE(it, result.lengths.end());
    EXPECT_NEAR(std::abs(it->fitted), std::abs(it->template_value), 0.002) << name;
  }
}

TEST(LinkLengths, CollinearLinksWithoutPriorsAreReportedUnobservable) {
  const DhModel model = FixtureModel();
  DhCalibrationSettings settings = *model.calibration;
  settings.ratio_priors.clear();
  settings.stature.reset();
  LinkLengthOptions options;
  options.default_spine_ratios.clear();
  const DhModel truth = ScaledModel(model, KnownFactors());
  const LinkLengthResult result =
      CalibrateLinkLengths(model, settings, ScanOf(truth, Eigen::Matrix3d::Identity()), options);
  auto unobservable = [&](const std::string& name) {
    return std::find(result.unobservable.begin(), result.unobservable.end(), name) !=
           result.unobservable.end();
  };
  // Seen only through sums: the global height with the translation, the spine links among
  // themselves, the clavicle's lateral a with the shoulder's.
  for (const char* name : {"global_ty.d", "translation.z", "r_pelvis_1.d", "spine_1.d", "spine_4.d",
                           "r_clavicle_1.a", "r_shoulder_2.a"}) {
    EXPECT_TRUE(unobservable(name)) << name;
  }
  for (const FittedLength& length : result.lengths) {
    EXPECT_EQ(length.observable, !unobservable(length.name)) << length.name;
    EXPECT_EQ(length.std_dev.has_value(), length.observable) << length.name;
  }
  // Limbs stay observable and exact.
  for (const char* name : {"r_elbow_2.d", "l_wrist_2.d", "r_hip_3.d", "l_knee_1.a"}) {
    EXPECT_FALSE(unobservable(name)) << name;
    const auto it = std::find_if(result.lengths.begin(), result.lengths.end(),
                                 [&](const FittedLength& l) { return l.name == name; });
    const DhLengthRef ref = it->ref;
    const double expected = ref.parameter == 'd' ? truth.dofs[ref.dof].d : truth.dofs[ref.dof].a;
    EXPECT_NEAR(it->fitted, expected, 0.001) << name;
  }
}

TEST(LinkLengths, StandardDeviationsScaleWithTargetSigmaAndCorrelationsAreReported) {
  const DhModel model = FixtureModel();
  const DhCalibrationSettings settings = ConsistentSettings(model);
  const ScanJoints scan = ScanOf(model, Eigen::Matrix3d::Identity());
  LinkLengthOptions options;
  const LinkLengthResult base = CalibrateLinkLengths(model, settings, scan, options);
  options.target_sigma *= 2.0;
  for (auto& prior : options.offset_prior_in_body) prior.sigma *= 2.0;  // same relative weights
  const LinkLengthResult doubled = CalibrateLinkLengths(model, settings, scan, options);
  ASSERT_EQ(base.lengths.size(), doubled.lengths.size());
  for (size_t k = 0; k < base.lengths.size(); ++k) {
    if (!base.lengths[k].std_dev) continue;
    EXPECT_NEAR(*doubled.lengths[k].std_dev, 2.0 * *base.lengths[k].std_dev,
                1e-6 + 1e-6 * *base.lengths[k].std_dev)
        << base.lengths[k].name;
  }
  // The global height trades with the vertical translation through the stature-free priors
  // only weakly: some pair must exceed |rho| 0.5 in a problem with a free translation.
  EXPECT_FALSE(base.correlated.empty());
  for (const CorrelatedPair& pair : base.correlated) {
    EXPECT_GT(std::abs(pair.correlation), 0.5);
    EXPECT_LE(std::abs(pair.correlation), 1.0 + 1e-9);
  }
}

// Joint centres of `model` at posture q, turned by scan_from_posed and shifted by t.
JointTargets PosedJointCentres(const DhModel& model, const std::vector<double>& q,
                               const Eigen::Matrix3d& scan_from_posed = Eigen::Matrix3d::Identity(),
                               const Eigen::Vector3d& t = Eigen::Vector3d::Zero()) {
  const auto frames = DofFrames(model, q);
  JointTargets out{};
  for (int j = 0; j < kJointCount; ++j) {
    out[j] = scan_from_posed * ControlPointInScan(model, frames.data(),
                                                  *model.FindControlPoint(kJoints[j].name)) +
             t;
  }
  return out;
}

// A body in an A-pose as a scan: arms lowered, elbows bent, legs apart, knees a little bent,
// the spine leaning (degrees per DOF name; every other DOF neutral).
// (Twists about a limb's own axis, the girdle DOFs that move the shoulder centre like the
// clavicle's length does, and a spine bend shared among four levels are not identifiable
// from joint centres; the prior keeps them neutral, and so does this truth.)
const std::map<std::string, double> kAPose = {
    {"r_shoulder_3", 40.0}, {"l_shoulder_3", 40.0}, {"r_elbow_1", 10.0}, {"l_elbow_1", 10.0},
    {"r_wrist_1", 25.0},    {"l_wrist_1", 25.0},    {"r_hip_1", 6.0},    {"l_hip_1", 6.0},
    {"r_hip_2", 4.0},       {"l_hip_2", 4.0},       {"r_knee_1", 5.0},   {"l_knee_1", 5.0},
    {"spine_6", 3.0}};

std::vector<double> PostureOf(const DhModel& model, const std::map<std::string, double>& degrees) {
  std::vector<double> q(model.DofCount(), 0.0);
  for (const auto& [name, deg] : degrees) {
    const int i = model.DofIndex(name);
    EXPECT_GE(i, 0) << name;
    if (i >= 0) q[i] = deg * kDeg;
  }
  return q;
}

// Named tolerances of the issue: angles within 1 degree, lengths within 2 mm.
constexpr double kAngleToleranceDeg = 1.0;
constexpr double kPosedLengthTolerance = 0.002;

TEST(LinkLengths, PosedModelIsCalibratedBackToItsAnglesAndLengths) {
  const DhModel model = FixtureModel();
  const DhCalibrationSettings settings = ConsistentSettings(model);
  const DhModel truth = ScaledModel(model, KnownFactors());
  const std::vector<double> q = PostureOf(truth, kAPose);
  const Eigen::Matrix3d turn =
      Eigen::AngleAxisd(5.0 * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Joint centres (no edge-centroid offsets: a hip offset trades with the pelvis width).
  CalibrationTargets scan;
  scan.edge_centroids = false;
  scan.frames.resize(1);
  scan.frames[0].joints = PosedJointCentres(truth, q, turn);
  LinkLengthOptions options;
  options.fit_translation = false;
  const LinkLengthResult result = CalibrateLinkLengths(model, settings, scan, options);
  // The posture and length priors cost a fraction of a millimetre.
  EXPECT_LT(result.rms, 5e-4);
  for (const FittedLength& length : result.lengths) {
    const double expected =
        truth.dofs[length.ref.dof].*(length.ref.parameter == 'd' ? &DhDof::d : &DhDof::a);
    EXPECT_NEAR(length.fitted, expected, kPosedLengthTolerance) << length.name;
  }
  ASSERT_EQ(result.frames.size(), 1u);
  for (const PostureAngle& angle : result.frames[0].posture) {
    const double expected = q[model.DofIndex(angle.dof)] / kDeg;
    EXPECT_NEAR(angle.angle_deg, expected, kAngleToleranceDeg) << angle.dof;
  }
  for (const auto& [name, deg] : kAPose) {
    EXPECT_EQ(std::count(result.posture_from_prior.begin(), result.posture_from_prior.end(), name),
              0)
        << name << " is set in the truth, the joints must see it";
  }
  // The calibrated model at the fitted posture reproduces the joint centres.
  const JointTargets reproduced = PosedJointCentres(
      result.calibrated, result.frames[0].q,
      Eigen::AngleAxisd(result.rotation_deg.norm() * kDeg, result.rotation_deg.norm() > 0
                                                               ? result.rotation_deg.normalized()
                                                               : Eigen::Vector3d::UnitZ())
          .toRotationMatrix(),
      result.translation);
  for (int j = 0; j < kJointCount; ++j) {
    EXPECT_LT((reproduced[j] - result.joints[j].fitted).norm(), 1e-9) << kJoints[j].name;
    EXPECT_LT((reproduced[j] - result.joints[j].target).norm(), 1e-3) << kJoints[j].name;
  }
  // The neutral-only fit cannot: the old behaviour is far off on this body.
  options.fit_posture = false;
  const LinkLengthResult neutral = CalibrateLinkLengths(model, settings, scan, options);
  EXPECT_GT(neutral.rms, 0.01);
  // The same body as a scan (spinal centroids 3 cm in front of the joints, the offset
  // prior's mean): the limbs' lengths and angles still come back.
  ScanJoints centroids;
  centroids.centroid = scan.frames[0].joints;
  for (int j : {0, 1}) centroids.centroid[j] += Eigen::Vector3d(0.03, 0.0, 0.0);
  options.fit_posture = true;
  const LinkLengthResult from_scan = CalibrateLinkLengths(model, settings, centroids, options);
  for (const char* name : {"r_elbow_2.d", "l_elbow_2.d", "r_wrist_2.d", "l_wrist_2.d", "r_hip_3.d",
                           "l_hip_3.d", "r_knee_1.a", "l_knee_1.a"}) {
    const DhLengthRef ref = Ref(model, name);
    const auto it = std::find_if(from_scan.lengths.begin(), from_scan.lengths.end(),
                                 [&](const FittedLength& l) { return l.ref == ref; });
    ASSERT_NE(it, from_scan.lengths.end());
    EXPECT_NEAR(it->fitted, truth.dofs[ref.dof].*(ref.parameter == 'd' ? &DhDof::d : &DhDof::a),
                kPosedLengthTolerance)
        << name;
  }
  for (const PostureAngle& angle : from_scan.frames[0].posture) {
    if (angle.dof.find("shoulder_3") == std::string::npos &&
        angle.dof.find("wrist_1") == std::string::npos &&
        angle.dof.find("elbow_1") == std::string::npos) {
      continue;
    }
    EXPECT_NEAR(angle.angle_deg, q[model.DofIndex(angle.dof)] / kDeg, kAngleToleranceDeg)
        << angle.dof;
  }
  EXPECT_TRUE(neutral.frames[0].posture.empty());
}

TEST(LinkLengths, MocapSubjectLengthsFromSeveralFramesDespiteAnOutlierFrame) {
  const DhModel model = FixtureModel();
  const DhCalibrationSettings settings = ConsistentSettings(model);
  const DhModel truth = ScaledModel(model, KnownFactors());
  std::mt19937 random(12);
  std::normal_distribution<double> noise(0.0, 0.002);  // 2 mm joint-centre noise
  std::uniform_real_distribution<double> swing(-1.0, 1.0);
  CalibrationTargets targets;
  targets.edge_centroids = false;
  constexpr int kFrames = 6, kOutlier = 3;
  std::vector<std::vector<double>> postures;
  for (int f = 0; f < kFrames; ++f) {
    std::map<std::string, double> pose = kAPose;
    for (auto& [name, deg] : pose) deg += 10.0 * swing(random);  // a different posture per frame
    postures.push_back(PostureOf(truth, pose));
    const Eigen::Matrix3d heading =
        Eigen::AngleAxisd((30.0 * f) * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    CalibrationFrame frame;
    frame.source_frame = 10 + f;
    frame.joints =
        PosedJointCentres(truth, postures.back(), heading, Eigen::Vector3d(0.5 * f, 0.2, 0.0));
    const double sigma = f == kOutlier ? 20.0 : 1.0;  // the outlier frame: 4 cm noise
    for (Eigen::Vector3d& joint : frame.joints) {
      joint += sigma * Eigen::Vector3d(noise(random), noise(random), noise(random));
    }
    targets.frames.push_back(frame);
  }
  // Mocap: joint centres are the joints (no offsets); the outlier weighs less under Cauchy.
  LinkLengthOptions options;
  options.loss.kind = RobustLoss::kCauchy;
  options.loss.scale = 0.01;
  const LinkLengthResult result = CalibrateLinkLengths(model, settings, targets, options);
  ASSERT_EQ(result.frames.size(), static_cast<size_t>(kFrames));
  EXPECT_EQ(result.frames[2].source_frame, 12);
  // Free translation per frame: the global chain's height is unobservable.
  EXPECT_NE(std::find(result.unobservable.begin(), result.unobservable.end(), "global_ty.d"),
            result.unobservable.end());
  // 2 mm noise over five good frames: the limbs within 3 mm (a few standard deviations).
  // (The girdle and spine lengths trade with girdle and spine angles frame by frame: joint
  // centres alone do not tell them apart, the length prior keeps them near the start.)
  constexpr double kMocapLengthTolerance = 0.003;
  for (const FittedLength& length : result.lengths) {
    const std::string limb = length.name.substr(2);
    if (limb != "elbow_2.d" && limb != "wrist_2.d" && limb != "hip_3.d" && limb != "knee_1.a") {
      continue;
    }
    const double expected =
        truth.dofs[length.ref.dof].*(length.ref.parameter == 'd' ? &DhDof::d : &DhDof::a);
    EXPECT_NEAR(length.fitted, expected, kMocapLengthTolerance) << length.name;
  }
  for (int f = 0; f < kFrames; ++f) {
    if (f == kOutlier) {
      EXPECT_GT(result.frames[f].rms, 0.01);
      continue;
    }
    EXPECT_LT(result.frames[f].rms, 0.005) << f;
  }
}

TEST(LinkLengths, TargetsOfSeriesKeepsFramesAndMissingJoints) {
  ControlPointSeries series;
  series.point_count = kControlPointCount;
  series.points.assign(2 * kControlPointCount, Eigen::Vector3d(1.0, 2.0, 3.0));
  std::vector<std::uint8_t> missing(series.points.size(), 0);
  missing[kControlPointCount + 4] = 1;  // frame 1, control point 5 (right_elbow)
  const CalibrationTargets targets = TargetsOfSeries(series, {7, 8}, missing);
  ASSERT_EQ(targets.frames.size(), 2u);
  EXPECT_FALSE(targets.edge_centroids);
  EXPECT_EQ(targets.frames[1].source_frame, 8);
  EXPECT_TRUE(targets.frames[0].present[4]);
  EXPECT_FALSE(targets.frames[1].present[4]);
  series.points[3] = Eigen::Vector3d(std::nan(""), 0.0, 0.0);
  try {
    TargetsOfSeries(series, {7, 8});
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("left_shoulder"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("frame 7"), std::string::npos) << e.what();
  }
}

// The offset priors are in body axes (as alignment's), turned into scan axes by
// body_from_mannequin: priors in body axes with the body turned a quarter about the vertical solve
// as the same priors written in scan axes (mean and sigmas permuted) with no turn.
TEST(LinkLengths, OffsetPriorsInBodyAxesAreTurnedByBodyFromMannequin) {
  const DhModel model = FixtureModel();
  const DhCalibrationSettings settings = ConsistentSettings(model);
  const ScanJoints scan = ScanOf(ScaledModel(model, KnownFactors()), Eigen::Matrix3d::Identity());
  // Body frontal along scan +y, body lateral along scan -x.
  const Eigen::Matrix3d scan_from_body =
      Eigen::AngleAxisd(std::numbers::pi / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  LinkLengthOptions in_body;
  in_body.body_from_mannequin = scan_from_body.transpose().array().round().matrix();
  in_body.fit_posture = false;  // the neutral scan: a cheaper solve, the same priors
  LinkLengthOptions in_scan = in_body;
  in_scan.body_from_mannequin.setIdentity();
  for (int k = 0; k < kOffsetJointCount; ++k) {
    const OffsetPrior& prior = in_body.offset_prior_in_body[k];
    in_scan.offset_prior_in_body[k].mean = in_body.body_from_mannequin.transpose() * prior.mean;
    in_scan.offset_prior_in_body[k].sigma =
        in_body.body_from_mannequin.transpose().cwiseAbs() * prior.sigma;
  }
  const LinkLengthResult turned = CalibrateLinkLengths(model, settings, scan, in_body);
  const LinkLengthResult written = CalibrateLinkLengths(model, settings, scan, in_scan);
  // The same problem up to the order of the prior's residuals: equal to rounding.
  constexpr double kSameProblem = 1e-9;
  ASSERT_EQ(turned.lengths.size(), written.lengths.size());
  for (size_t k = 0; k < turned.lengths.size(); ++k) {
    EXPECT_NEAR(turned.lengths[k].fitted, written.lengths[k].fitted, kSameProblem)
        << turned.lengths[k].name;
  }
  for (int k = 0; k < kOffsetJointCount; ++k) {
    EXPECT_LT((turned.offsets[k] - written.offsets[k]).norm(), kSameProblem)
        << kJoints[kOffsetJoints[k]].name;
  }
  // Not vacuous: the default priors are not symmetric in frontal and lateral, so ignoring
  // body_from_mannequin would solve the unturned priors, not these.
  EXPECT_NE(in_scan.offset_prior_in_body[0].sigma, in_body.offset_prior_in_body[0].sigma);
  LinkLengthOptions mirrored;
  mirrored.body_from_mannequin(1, 1) = -1.0;  // a mirror is no body frame
  EXPECT_THROW(mirrored.Check(), Error);
}

TEST(LinkLengths, BadInputIsAnError) {
  const DhModel model = FixtureModel();
  ScanJoints scan = ScanOf(model, Eigen::Matrix3d::Identity());
  DhCalibrationSettings none = *model.calibration;
  none.free.clear();
  EXPECT_THROW(CalibrateLinkLengths(model, none, scan), Error);
  LinkLengthOptions bad;
  bad.target_sigma = 0.0;
  EXPECT_THROW(CalibrateLinkLengths(model, *model.calibration, scan, bad), Error);
  bad = {};
  bad.joint_weight[3] = -1.0;
  EXPECT_THROW(bad.Check(), Error);
  scan.centroid[5].x() = std::nan("");
  try {
    CalibrateLinkLengths(model, *model.calibration, scan);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("left_elbow"), std::string::npos) << e.what();
  }
  DhCalibrationSettings ratio_on_fixed = *model.calibration;
  ratio_on_fixed.ratio_priors[0].lengths[0] = Ref(model, "spine_2.d");
  EXPECT_THROW(
      CalibrateLinkLengths(model, ratio_on_fixed, ScanOf(model, Eigen::Matrix3d::Identity())),
      Error);
}

}  // namespace
}  // namespace mannequin
