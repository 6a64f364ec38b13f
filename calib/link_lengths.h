// DH link lengths from joint targets (SPEC 6.4) as one Ceres problem: a scan's edge
// centroids, or joint centres from mocap over one or more frames; plus the closed-form
// lengths of the same section.
//
// Model. At frame f the template's joint control points (SPEC 3 joints 1-14,
// kinematics/forward_kinematics.h with Jets) at the posture q_f are mapped to scan axes by
// the model's `axes:` and then by a fitted global rigid transform (angle-axis R_f,
// translation t_f):
//   joint_in_scan = R_f * scan_from_model * FK_j(L, q_f) + t_f.
// L are the free lengths the model's `calibration:` section declares (each `d` or `a` of a
// DOF, one parameter block of size 1 each), shared by every frame. q_f holds one angle per
// posture DOF: the revolute DOFs that move some fitted joint relative to another (DOFs on
// the chain every joint shares are the global transform's business; DOFs no joint sees are
// left at 0). With fit_posture false q = 0 (the neutral posture SPEC 6.4's closed form
// assumes). For a scan (edge_centroids) neck, pelvis_torso and the hips are matched to
// centroid + offset, the offset a free 3-vector (scan axes) with the Gaussian prior of
// alignment in body axes (offset_prior_in_body, through body_from_mannequin B, as
// AlignOptions::offset_prior_in_body): the spinal joints lie behind the neck /
// pelvis_torso centroids, the hip centres lateral of the hip centroids. Mocap joint centres
// are matched as they are.
//
// Residuals (all in metres, so that the model file's prior weights in 1/m are relative to a
// joint residual of weight 1):
//   joint j, frame f: w_j * (R_f scan_from_model FK_j(L, q_f) + t_f - (c_fj + o_j))  (3, robust)
//   posture prior:    w_i * q_fi for each posture DOF i (towards neutral; w_i by where the
//                     DOF turns: about a joint centre or inside a segment)             (1)
//   offset k:    (B o_k - mean_k) * target_sigma / sigma_k (body axes)           (3)
//   ratio prior: w * (s_i L_i - r_i / sum(r) * sum_k s_k L_k) for each member  (n)
//                (w sqrt(F) for F frames of joint centres with postures, as `unobserved`)
//   symmetry:    w * (s_r L_r - s_l L_l) for each free d / a of a left/right pair (1)
//   length:      w_L * (L_k - L_k,start), L_start the template at the subject's size (1)
//                (or LinkLengthOptions::start_lengths)
//   stature:     w * (measure(FK(L, 0)) - ratio * H), the Winter table of SPEC 6.4 (1 each)
//   unobserved:  w sqrt(F) N^T (L - L_start), N the lengths' neutral null space   (dim N)
//                (LinkLengthOptions::unobserved_length_weight; mocap targets with postures)
// s = sign of the template's value (the mirrored left arm has negative d), so priors act
// on the anatomical length |L|. The solve runs in two stages from a rigid (Kabsch) start:
// posture and global transforms with the lengths held, then everything.
//
// Observability. Collinear links (the spine links; a clavicle's lateral `a` and the
// shoulder's lateral `a`) are seen only through their sum, and the global chain's vertical
// length only through the global translation: such directions are decided by priors or not
// at all. After the solve the per-frame parameters (posture; the global transform when
// there are several frames) are eliminated from the normal equations (Schur complement
// S = H_ss - sum_f H_sf H_ff^+ H_fs of H = J^T J); S's null space (eigenvalue below
// rank_tolerance^2 * largest) names the shared parameters it touches as unobservable; they
// keep (about) their start value and get no standard deviation. The rest get standard
// deviations from S^+ (the marginal covariance; the same under every gauge for a parameter
// outside the null space), scaled by target_sigma^2. A posture DOF whose angle the joints do
// not see at the fitted lengths (null space of its frame's H_ff without the posture prior:
// a twist of a straight limb, a spine bend that trades with another) is reported as decided
// by the prior.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "body/body_model.h"
#include "body/control_points.h"
#include "calib/loss_and_priors.h"
#include "calib/scan_joints.h"
#include "calib/solver.h"
#include "kinematics/dh_model.h"

namespace mannequin {

struct LinkLengthOptions {
  // Weight of each joint's residual (kJoints order); 0 leaves a joint out of the fit.
  JointWeights joint_weight = AllJointsWeighted();
  // Expected accuracy of the edge centroids (m): scales the offset priors and the reported
  // standard deviations (covariance = target_sigma^2 (J^T J)^-1).
  double target_sigma = 0.003;
  // Offset priors for neck, pelvis_torso, right_hip, left_hip in body axes (frontal, lateral,
  // vertical), as alignment's (AlignOptions::offset_prior_in_body).
  std::array<OffsetPrior, kOffsetJointCount> offset_prior_in_body = DefaultOffsetPriors();
  // The mannequin's body axes: row k is body axis k (frontal, lateral, vertical) in the
  // mannequin's axes (core/input_frame.h), a rotation. The identity for a mannequin in SPEC 2's
  // scan axes (calibrate's: the neutral posture has its body axes on them); the priors are
  // turned into the mannequin's axes with it once (MakeSetup).
  Eigen::Matrix3d body_from_mannequin = Eigen::Matrix3d::Identity();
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
  // Fit the posture of each frame (see above); false keeps every frame neutral.
  bool fit_posture = true;
  // Weight (m/rad) of the posture prior towards q = 0 on a DOF that turns about a joint
  // centre (its axis passes within joint_axis_tolerance of the nearest fitted joint on its
  // chain: shoulder, elbow, hip, knee, the spine at pelvis_torso): weak beside a joint
  // residual (a limb of 0.3 m turns its far joint 0.3 m/rad), strong enough to decide what no
  // joint sees (a twist about a straight limb).
  double posture_prior_weight = 0.001;
  // The same for a DOF inside a segment (a shoulder girdle, the pelvis link, the spine between
  // joint centres): such a turn moves a joint centre as a length would (the shoulder drops as
  // the clavicle lengthens), so it is kept stiffer and the joints turn first.
  double segment_posture_prior_weight = 0.03;
  // Weight of the prior of each free length towards its start (the template at the
  // subject's size): w * (L - L_start). Decides what the joints do not (with a posture to fit,
  // collinear links are no longer exactly collinear, and could trade without bound); such
  // lengths are reported unobservable. 0.01: a 10 cm change weighs as 1 mm of joint residual.
  double length_prior_weight = 0.01;
  // Weight (1/m, per frame) of the prior that holds at their start the directions of the
  // lengths a standing posture does not observe (joint centres, applied to mocap targets):
  // the null space of the neutral joints' Jacobian in the lengths with the global transform
  // and the ratio and symmetry ties (a whole spine longer with the neck and clavicles
  // shorter; clavicle against shoulder `a`; global_ty.d against the translation). A bent
  // posture sees them only through its bends, which trade with the posture priors: over
  // many frames the lengths drifted along them to nonsense (a 0.9 m upper spine, a negative
  // neck) and the solve never converged. 1: a 1 cm move along such a direction weighs as a
  // 1 cm joint residual in every frame (the residual is scaled by sqrt(frames)), so no
  // posture can buy it; the observable combinations (sums along a collinear chain) stay
  // free. 0 turns it off.
  double unobserved_length_weight = 1.0;
  // Distance (m) from a DOF's axis to a joint centre within which it turns about that joint.
  double joint_axis_tolerance = 0.005;
  // Robust loss on the joint residuals and its scale (m): a noisy frame or a bad joint
  // weighs less (e.g. kCauchy over many mocap frames).
  LossOptions loss;
  // Pairs of fitted parameters whose |correlation| exceeds this are reported.
  double correlation_threshold = 0.5;
  // Singular values of the Jacobian below rank_tolerance * largest span the null space.
  double rank_tolerance = 1e-7;
  // Start postures, one per target frame, each the model's DofCount() values (e.g. ik's
  // history rows): the posture DOFs start there (clamped to their limits) and each frame's
  // global transform starts from the rigid fit of that posture to the frame's joints. Empty:
  // the neutral posture and the similarity start. A far-off start lets a limb fall into
  // another IK branch (an elbow bent backwards) in frames far from neutral.
  std::vector<std::vector<double>> start_postures;
  // Start lengths (m, the settings' `free` order), e.g. those of a shorter calibration of the
  // same subject that gave the start postures; also the length prior's L_start. Empty: the
  // template at the subject's size.
  std::vector<double> start_lengths;
  // Solver limits (sparse is chosen per problem: several frames).
  SolverOptions solver = {.function_tolerance = 1e-14};

  void Check() const;
};

// One free length of the template.
struct FittedLength {
  DhLengthRef ref;
  std::string name;                   // "<dof>.<d|a>", as in the model file's `free:` list
  double template_value = 0.0;        // m
  double fitted = 0.0;                // m (least squares)
  std::optional<double> closed_form;  // m (ClosedFormLinkLengths; scans only)
  bool observable = true;             // false: in the Jacobian's null space, no std dev
  std::optional<double> std_dev;      // m, from ceres::Covariance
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

// The posture of one frame, per posture DOF.
struct PostureAngle {
  std::string dof;          // DOF name
  double angle_deg = 0.0;   // fitted q (degrees)
  bool from_prior = false;  // the joints do not see it: the neutral prior decided it
};

// One frame of the fit.
struct LinkLengthFrameFit {
  int source_frame = 0;                    // frame number in the source (0 for a scan)
  std::vector<LinkLengthJointFit> joints;  // kJoints order
  double rms = 0.0, max = 0.0;             // over this frame's fitted joints
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();  // global angle-axis (deg)
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();   // global translation (m)
  std::vector<double> q;              // the model's DofCount() values (posture; 0 elsewhere)
  std::vector<PostureAngle> posture;  // the posture DOFs, file order
};

struct CorrelatedPair {
  std::string first, second;  // parameter names
  double correlation = 0.0;
};

// A prior that entered the problem, for the report.
struct LinkLengthPriorInfo {
  std::string kind;  // "ratio", "symmetry", "stature", "offset", "posture", "unobserved"
  std::string what;  // e.g. "spine_1.d:spine_4.d:... = 0.15:...", "right upper arm = 0.186 H"
  double weight = 0.0;
  double residual = 0.0;  // final weighted residual norm
};

struct LinkLengthResult {
  std::vector<FittedLength> lengths;       // in the model's `free:` order
  std::vector<LinkLengthFrameFit> frames;  // one per target frame
  std::vector<LinkLengthJointFit> joints;  // frames[0].joints
  double rms = 0.0;                        // over the fitted joints of every frame
  double max = 0.0;
  Eigen::Vector3d rotation_deg = Eigen::Vector3d::Zero();    // frames[0]'s global angle-axis
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();     // frames[0]'s translation (m)
  std::array<Eigen::Vector3d, kOffsetJointCount> offsets{};  // joint - centroid, scan axes
  std::vector<std::string> unobservable;        // every shared parameter in the null space
  std::vector<std::string> posture_from_prior;  // posture DOFs the prior decided (any frame)
  std::vector<CorrelatedPair> correlated;       // |correlation| > threshold, observable only
  std::vector<LinkLengthPriorInfo> priors;
  SolveSummary solver;
  DhModel calibrated;  // the template with the fitted lengths, finalized
};

// One frame of joint targets.
struct CalibrationFrame {
  int source_frame = 0;   // frame number in the source, for reports
  JointTargets joints{};  // kJoints order, scan axes (m)
  std::array<bool, kJointCount> present = [] {
    std::array<bool, kJointCount> p;
    p.fill(true);
    return p;
  }();  // false: missing in this frame (left out of it)
};

struct CalibrationTargets {
  std::vector<CalibrationFrame> frames;
  // true: a scan's edge centroids (neck, pelvis_torso and hips are centroid + offset);
  // false: joint centres (mocap), each its own target.
  bool edge_centroids = true;
  // The subject's stature when the targets measure it (a scan: head top to sole), for the
  // Winter ratio priors in place of the template's (the model file's `stature`).
  std::optional<double> stature;
};

// The scan's edge centroids as one frame of targets.
CalibrationTargets TargetsOfScan(const ScanJoints& scan);

// Joint centres (control points 1-14) of every step of a control-point series, step k
// labelled source_frames[k] (empty: k). `missing` (series layout, 1 = missing; empty: none)
// leaves a joint out of its frame. Throws Error when the series has fewer than 14 points per
// step or a present joint is not finite (naming joint and frame).
CalibrationTargets TargetsOfSeries(const ControlPointSeries& series,
                                   const std::vector<int>& source_frames = {},
                                   const std::vector<std::uint8_t>& missing = {});

// Fits the free lengths of `model` (its calibration settings: free lengths and priors) and
// the posture of every frame to the targets. Throws Error when options or settings are
// invalid, the model declares no free length or has fewer than three joint control points,
// a target is not finite, or Ceres' solution is not usable.
LinkLengthResult CalibrateLinkLengths(const DhModel& model, const DhCalibrationSettings& settings,
                                      const CalibrationTargets& targets,
                                      const LinkLengthOptions& options = {});
// The same for a scan (TargetsOfScan).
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
