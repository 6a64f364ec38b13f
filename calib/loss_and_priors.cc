#include "calib/loss_and_priors.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/loss_function.h>

#include <cmath>
#include <utility>

#include "core/error.h"

namespace mannequin {
namespace {

constexpr std::array<std::pair<RobustLoss, std::string_view>, 3> kRobustLossNames = {{
    {RobustLoss::kNone, "none"},
    {RobustLoss::kHuber, "huber"},
    {RobustLoss::kCauchy, "cauchy"},
}};

}  // namespace

std::optional<RobustLoss> RobustLossFromName(std::string_view name) {
  for (const auto& [loss, loss_name] : kRobustLossNames) {
    if (loss_name == name) return loss;
  }
  return std::nullopt;
}

std::string_view RobustLossName(RobustLoss loss) {
  for (const auto& [kind, name] : kRobustLossNames) {
    if (kind == loss) return name;
  }
  return "none";
}

std::vector<std::string> RobustLossNames() {
  std::vector<std::string> names;
  for (const auto& [kind, name] : kRobustLossNames) names.emplace_back(name);
  return names;
}

void LossOptions::Check(const std::string& what) const {
  if (!std::isfinite(scale) || !(scale > 0.0)) {
    throw Error(what + " options: loss_scale must be > 0 (m)");
  }
}

ceres::LossFunction* MakeRobustLoss(const LossOptions& loss) {
  switch (loss.kind) {
    case RobustLoss::kNone:
      return nullptr;
    case RobustLoss::kHuber:
      return new ceres::HuberLoss(loss.scale);
    case RobustLoss::kCauchy:
      return new ceres::CauchyLoss(loss.scale);
  }
  return nullptr;
}

bool IsValidOffsetPrior(const OffsetPrior& prior) {
  return prior.mean.allFinite() && prior.sigma.allFinite() && (prior.sigma.array() > 0.0).all();
}

ceres::CostFunction* OffsetPriorCost::Create(const OffsetPrior& prior, double target_sigma,
                                             const Eigen::Matrix3d& body_from_mannequin) {
  return new ceres::AutoDiffCostFunction<OffsetPriorCost, 3, 3>(
      new OffsetPriorCost{body_from_mannequin, prior.mean,
                          Eigen::Vector3d::Constant(target_sigma).cwiseQuotient(prior.sigma)});
}

}  // namespace mannequin
