// The vocabulary the calibration problems share (alignment, link lengths): the joint targets
// and their weights, the robust loss on the joint residuals, and the Gaussian priors on the
// offsets of the joints whose edge centroid is not the joint centre.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "body/body_model.h"

namespace ceres {
class CostFunction;
class LossFunction;
}  // namespace ceres

namespace mannequin {

// Joint centres of one frame, kJoints order (scan axes, m).
using JointTargets = std::array<Eigen::Vector3d, kJointCount>;

// Weight of each joint's residual, kJoints order; 0 leaves a joint out of the fit.
using JointWeights = std::array<double, kJointCount>;
// Every joint at weight 1.
constexpr JointWeights AllJointsWeighted() {
  JointWeights w{};
  for (double& x : w) x = 1.0;
  return w;
}

enum class RobustLoss { kNone, kHuber, kCauchy };

// Reads a name of RobustLossName; nullopt for anything else.
std::optional<RobustLoss> RobustLossFromName(std::string_view name);

// Names used by reports and configuration.
std::string_view RobustLossName(RobustLoss loss);
// Every RobustLossName, in the enum's order ("none", "huber", "cauchy"): --loss's choices.
std::vector<std::string> RobustLossNames();

// The robust loss on the joint residuals.
struct LossOptions {
  RobustLoss kind = RobustLoss::kNone;  // none: plain squares
  double scale = 0.02;                  // residual (m) where the loss leaves the square

  // Throws Error ("<what> options: ...") when the scale is not finite and > 0.
  void Check(const std::string& what) const;
};

// The Ceres loss for `loss` (nullptr: plain squares); the problem that receives it takes
// ownership.
ceres::LossFunction* MakeRobustLoss(const LossOptions& loss);

// The joints whose edge centroid is not the joint centre: kOffsetJoints (body/body_model.h).

// Gaussian prior on an offset (joint centre minus edge centroid), per component, in the
// group's own frame (its neutral body axes: frontal, lateral, vertical), metres.
struct OffsetPrior {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // expected joint - centroid (m)
  Eigen::Vector3d sigma{0.01, 0.01, 0.01};         // standard deviation per component (m)
};

// The default offset priors for neck, pelvis_torso, right_hip, left_hip (kOffsetJoints
// order). Spinal joints: 3 cm behind the cross-section centroid, on its lateral and vertical
// position. Hips: no expected shift but a loose lateral one (the centroid sits nearer the
// median plane by an amount that depends on the cut).
inline std::array<OffsetPrior, kOffsetJointCount> DefaultOffsetPriors() {
  return {{
      {{-0.03, 0.0, 0.0}, {0.01, 0.002, 0.01}},
      {{-0.03, 0.0, 0.0}, {0.01, 0.002, 0.01}},
      {{0.0, 0.0, 0.0}, {0.005, 0.03, 0.01}},
      {{0.0, 0.0, 0.0}, {0.005, 0.03, 0.01}},
  }};
}

// A finite mean and finite sigmas > 0.
bool IsValidOffsetPrior(const OffsetPrior& prior);

// The offset prior as a residual, for the alignment and the link lengths alike: the offset o
// is in the mannequin's axes and its prior in the axes of B = body_from_mannequin (the identity
// when the prior is in the mannequin's axes too), r_k = (target_sigma / sigma_k) (B_k . o -
// mean_k), B_k the k-th row. Block: o [3].
struct OffsetPriorCost {
  Eigen::Matrix3d body_from_mannequin;
  Eigen::Vector3d mean;
  Eigen::Vector3d scale;  // target_sigma / sigma_k

  template <typename T>
  bool operator()(const T* o, T* residual) const {
    using Vec3T = Eigen::Matrix<T, 3, 1>;
    const Vec3T in_body = body_from_mannequin.cast<T>() * Eigen::Map<const Vec3T>(o);
    for (int k = 0; k < 3; ++k) residual[k] = T(scale[k]) * (in_body[k] - T(mean[k]));
    return true;
  }
  // The problem that receives the cost takes ownership.
  static ceres::CostFunction* Create(
      const OffsetPrior& prior, double target_sigma,
      const Eigen::Matrix3d& body_from_mannequin = Eigen::Matrix3d::Identity());
};

}  // namespace mannequin
