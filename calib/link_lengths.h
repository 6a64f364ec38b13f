// DH link lengths from a scan's edge centroids (SPEC 6.4) as one Ceres problem, plus the
// closed-form lengths of the same section.
//
// Model. In the neutral posture (all q = 0) the template's joint control points (SPEC 3
// joints 1-14, kinematics/forward_kinematics.h with Jets) are mapped to scan axes by the
// model's `axes:` and then by a fitted global rigid transform (angle-axis R, translation t):
//   joint_in_scan = R * scan_from_model * FK_j(L) + t.
// L are the free lengths the model's `calibration:` section declares (each `d` or `a` of a
// DOF, one parameter block of size 1 each). Ten joints are matched to their edge centroid;
// neck, pelvis_torso and the hips to centroid + offset, the offset a free 3-vector (scan
// axes) with the Gaussian prior of alignment (AlignOptions::offset_prior): the spinal joints
// lie behind the neck / pelvis_torso centroids, the hip centres lateral of the hip centroids.
//
// Residuals (all in metres, so that the model file's prior weights in 1/m are relative to a
// joint residual of weight 1):
//   joint j:     w_j * (R scan_from_model FK_j(L) + t - (c_j + o_j))            (3, robust loss)
//   offset k:    (o_k - mean_k) * target_sigma / sigma_k                        (3)
//   ratio prior: w * (s_i L_i - r_i / sum(r) * sum_k s_k L_k) for each member  (n)
//   symmetry:    w * (s_r L_r - s_l L_l) for each free d / a of a left/right pair (1)
//   stature:     w * (measure(FK(L)) - ratio * H), the Winter table of SPEC 6.4 (1 each)
// s = sign of the template's value (the mirrored left arm has negative d), so priors act
// on the anatomical length |L|.
//
// Observability. Collinear links (the spine links; a clavicle's lateral `a` and the
// shoulder's lateral `a`) are seen only through their sum, and the global chain's vertical
// length only through the global translation: such directions are decided by priors or not
// at all. After the solve the Jacobian's null space (relative singular value below
// rank_tolerance) names the parameters it touches as unobservable; they keep (about) their
// template value and get no standard deviation. The standard deviations of the rest come
// from ceres::Covariance (DENSE_SVD, pseudo-inverse; a parameter outside the null space has
// the same marginal variance under every gauge), scaled by target_sigma^2.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "calib/alignment.h"
#include "calib/scan_joints.h"
#include "kinematics/dh_model.h"

namespace mannequin {

struct LinkLengthOptions {
  // Weight of each joint's residual (kJoints order); 0 leaves a joint out of the fit.
  std::array<double, kJointCount> joint_weight = [] {
    std::array<double, kJointCount> w;
    w.fill(1.0);
    return w;
  }();
  // Expected accuracy of the edge centroids (m): scales the offset priors and the reported
  // standard deviations (covariance = target_sigma^2 (J^T J)^-1).
  double target_sigma = 0.003;
  // Offset priors for neck, pelvis_torso, right_hip, left_hip (scan axes), as in alignment.
  std::array<OffsetPrior, kOffsetJointCount> offset_prior = AlignOptions{}.offset_prior;
  // Spine ratios used when the model declares no ratio prior: applied to the free `d` of
  // the DOFs named spine_* in file order (SPEC 6.4 default); ignored if counts differ.
  std::vector<double> default_spine_ratios = {0.15, 0.15, 0.15, 0.55};
  // Weight (1/m) of that default spine prior.
  double default_spine_ratio_weight = 1.0;
  // Fit the global rotation / translation between model and scan. Without the translation
  // the scan's origin is the model's base (the scan stands on z = 0), which makes the
  // global chain's vertical length observable.
  bool fit_rotation = true;
  bool fit_translation = true;
  // Robust loss on the joint residuals and its scale (m).
  RobustLoss loss = RobustLoss::kNone;
  double loss_scale = 0.02;
  // Pairs of fitted parameters whose |correlation| exceeds this are reported.
  double correlation_threshold = 0.5;
  // Singular values of the Jacobian below rank_tolerance * largest span the null space.
  double rank_tolerance = 1e-7;
  // Solver limits.
  int max_iterations = 100;
  double function_tolerance = 1e-14;
  double parameter_tolerance = 1e-12;
  double gradient_tolerance = 1e-14;

  void Check() const;
};

// One free length of the template.
struct FittedLength {
  DhLengthRef ref;
  std::string name;               // "<dof>.<d|a>", as in the model file's `free:` list
  double template_value = 0.0;    // m
  double fitted = 0.0;            // m (least squares)
  double closed_form = 0.0;       // m (ClosedFormLinkLengths)
  bool observable = true;         // false: in the Jacobian's null space, no std dev
  std::optional<double> std_dev;  // m, from ceres::Covariance
};

struct LinkLengthJointFit {
  std::string name;                                    // joint name (SPEC 3)
  bool in_model = false;                               // the model has this control point
  double weight = 0.0;                                 // 0: not in the fit
  bool offset_joint = false;                           // neck, pelvis_torso, hips
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();  // the scan's edge centroid
  Eigen::Vector3d target = Eigen::Vector3d::Zero();    // centroid + fitted offset
  Eigen::Vector3d fitted = Eigen::Vector3d::Zero();    // R scan_from_model FK + t
  Eigen::Vector3d residual = Eigen::Vector3d::Zero();  // fitted - target
  double error = 0.0;                                  // |residual|
};

struct CorrelatedPair {
  std::string first, second;  // parameter names
  double correlation = 0.0;
};

struct LinkLengthSolverSummary {
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::string termination;  // Ceres termination type, e.g. CONVERGENCE
  std::string message;
  double time_s = 0.0;
  int residuals = 0;
  int parameters = 0;  // varying scalar parameters
};

// A prior that entered the problem, for the report.
struct LinkLengthPriorInfo {
  std::string kind;  // "ratio", "symmetry", "stature", "offset"
  std::string what;  // e.g. "spine_1.d:spine_4.d:... = 0.15:...", "right upper arm = 0.186 H"
  double weight = 0.0;
  double residual = 0.0;  // final weighted residual norm
};

struct LinkLengthResult {
  std::vector<FittedLength> lengths;       // in the model's `free:` order
  std::vector<LinkLengthJointFit> joints;  // kJoints order
  double rms = 0.0;                        // over the fitted joints
  double max = 0.0;
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();    // global angle-axis (deg)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();     // global translation (m)
  std::array<Eigen::Vector3d, kOffsetJointCount> offsets{};  // joint - centroid, scan axes
  std::vector<std::string> unobservable;                     // every parameter in the null space
  std::vector<CorrelatedPair> correlated;  // |correlation| > threshold, observable only
  std::vector<LinkLengthPriorInfo> priors;
  LinkLengthSolverSummary solver;
  DhModel calibrated;  // the template with the fitted lengths, finalized
};

// Fits the free lengths of `model` (its calibration settings: free lengths and priors) to
// the scan's edge centroids. Throws Error when options or settings are invalid, the model
// declares no free length or has fewer than three joint control points, a centroid is not
// finite, or Ceres' solution is not usable.
LinkLengthResult CalibrateLinkLengths(const DhModel& model, const DhCalibrationSettings& settings,
                                      const ScanJoints& scan,
                                      const LinkLengthOptions& options = {});

// Closed-form lengths (SPEC 6.4): the scan taken as exactly neutral (no rotation, its origin
// the model base). Then every joint equation FK_j(L) = c_j + o_j is linear in L and the
// offsets o (successive centroid differences along one axis give one d or a; a clavicle's
// two components come from two axes), and with the same priors as linear rows (offsets,
// ratios that split collinear links, symmetry, stature along the neutral directions) the
// lengths follow from one linear least-squares solve; directions nothing decides keep the
// template's value (minimum-norm change). Same order as settings.free.
std::vector<double> ClosedFormLinkLengths(const DhModel& model,
                                          const DhCalibrationSettings& settings,
                                          const ScanJoints& scan,
                                          const LinkLengthOptions& options = {});

// "<dof>.<d|a>".
std::string LengthName(const DhModel& model, const DhLengthRef& ref);

}  // namespace mannequin
