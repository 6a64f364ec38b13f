#include "calib/link_lengths.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <map>

#include "body/synth_mannequin.h"
#include "core/error.h"
#include "io/model/dh_model_file.h"
#include "kinematics/forward_kinematics.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

constexpr double kDeg = M_PI / 180.0;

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
  EXPECT_LT(result.rms, 1e-6);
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
  options.loss = RobustLoss::kCauchy;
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
  const LinkLengthResult result = CalibrateLinkLengths(model, *model.calibration, scan, options);
  const std::vector<double> closed =
      ClosedFormLinkLengths(model, *model.calibration, scan, options);
  ASSERT_EQ(closed.size(), result.lengths.size());
  // Same equations; the least squares may only differ by the small rotation that trades the
  // priors' conflicts with the data (0.1 mm bound).
  for (size_t k = 0; k < closed.size(); ++k) {
    EXPECT_NEAR(result.lengths[k].fitted, closed[k], 1e-4) << result.lengths[k].name;
    EXPECT_DOUBLE_EQ(result.lengths[k].closed_form, closed[k]);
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
  for (auto& prior : options.offset_prior) prior.sigma *= 2.0;  // same relative weights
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
