// The checks of the calibration options and the robust loss's names, declared beside their
// structs (calib/alignment.h, calib/loss_and_priors.h, calib/solver.h) and defined here, with no
// Ceres: the align options file (io/config) and the reports (io/report) need them, not the solves.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "calib/alignment.h"
#include "calib/loss_and_priors.h"
#include "calib/solver.h"
#include "core/error.h"

namespace mannequin {
namespace {

constexpr std::array<std::pair<RobustLoss, std::string_view>, 3> kRobustLossNames = {{
    {RobustLoss::kNone, "none"},
    {RobustLoss::kHuber, "huber"},
    {RobustLoss::kCauchy, "cauchy"},
}};

// An offset prior of `joint` that IsValidOffsetPrior refuses, as align's options error.
void CheckAlignOffsetPrior(const OffsetPrior& prior, int joint) {
  if (!IsValidOffsetPrior(prior)) {
    throw Error("align options: offset prior of '" + std::string(kJoints[joint].name) +
                "' needs a finite mean and sigmas > 0 (m)");
  }
}

}  // namespace

std::optional<RobustLoss> RobustLossFromName(std::string_view name) {
  for (const auto& [loss, loss_name] : kRobustLossNames) {
    if (loss_name == name) return loss;
  }
  return std::nullopt;
}

std::vector<std::string> RobustLossNames() {
  std::vector<std::string> names;
  for (const auto& [kind, name] : kRobustLossNames) names.emplace_back(name);
  return names;
}

std::string_view RobustLossName(RobustLoss loss) {
  for (const auto& [kind, name] : kRobustLossNames) {
    if (kind == loss) return name;
  }
  return "none";
}

void LossOptions::Check(const std::string& what) const {
  if (!std::isfinite(scale) || !(scale > 0.0)) {
    throw Error(what + " options: loss_scale must be > 0 (m)");
  }
}

bool IsValidOffsetPrior(const OffsetPrior& prior) {
  return prior.mean.allFinite() && prior.sigma.allFinite() && (prior.sigma.array() > 0.0).all();
}

void SolverOptions::Check(const std::string& what) const {
  if (max_iterations < 1) throw Error(what + " options: max_iterations must be >= 1");
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  if (!positive(function_tolerance) || !positive(parameter_tolerance) ||
      !positive(gradient_tolerance)) {
    throw Error(what + " options: solver tolerances must be > 0");
  }
}

void AlignOptions::Check() const {
  auto positive = [](double x) { return std::isfinite(x) && x > 0.0; };
  for (int j = 0; j < kJointCount; ++j) {
    if (!std::isfinite(joint_weight[j]) || joint_weight[j] < 0.0) {
      throw Error("align options: weight of joint '" + std::string(kJoints[j].name) +
                  "' must be a finite number >= 0");
    }
  }
  if (!positive(target_sigma)) throw Error("align options: target_sigma must be > 0 (m)");
  // The offset joints (spine, hips), then the shoulders: the alignment's model order.
  for (int k = 0; k < kOffsetJointCount; ++k)
    CheckAlignOffsetPrior(offset_prior_in_body[k], kOffsetJoints[k]);
  for (int side = 0; side < kSideCount; ++side)
    CheckAlignOffsetPrior(shoulder_offset_prior_in_body[side], kShoulderJoints[side]);
  if (!std::isfinite(twist_weight) || twist_weight < 0.0 || !std::isfinite(torso_twist_weight) ||
      torso_twist_weight < 0.0) {
    throw Error("align options: twist weights must be finite and >= 0 (m/rad)");
  }
  if (!positive(scale_sigma) || !positive(across_scale_sigma)) {
    throw Error("align options: scale_sigma and across_scale_sigma must be > 0");
  }
  if (floor_height && !std::isfinite(*floor_height)) {
    throw Error("align options: floor_height must be finite (m)");
  }
  if (!std::isfinite(floor_weight) || floor_weight < 0.0) {
    throw Error("align options: floor_weight must be finite and >= 0");
  }
  if (!positive(foot_height_sigma)) throw Error("align options: foot_height_sigma must be > 0");
  loss.Check("align");
  solver.Check("align");
  // A signed permutation: every entry 0 or +-1, orthogonal, right-handed.
  const bool entries_ok =
      ((body_from_mannequin.array() == 0.0) || (body_from_mannequin.array().abs() == 1.0)).all();
  if (!entries_ok || !(body_from_mannequin.transpose() * body_from_mannequin).isIdentity(1e-12) ||
      body_from_mannequin.determinant() < 0.0) {
    throw Error(
        "align options: axes must map front, lateral (left) and up onto distinct scan axes "
        "(x, y, z, -x, -y, -z) forming a right-handed frame");
  }
  if (!std::isfinite(rank_tolerance) || !(rank_tolerance > 0.0) || rank_tolerance >= 1.0) {
    throw Error("align options: rank_tolerance must be in (0, 1)");
  }
}

}  // namespace mannequin
