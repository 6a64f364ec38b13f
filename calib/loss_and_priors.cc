#include "calib/loss_and_priors.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/loss_function.h>

namespace mannequin {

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

ceres::CostFunction* OffsetPriorCost::Create(const OffsetPrior& prior, double target_sigma,
                                             const Eigen::Matrix3d& body_from_mannequin) {
  return new ceres::AutoDiffCostFunction<OffsetPriorCost, 3, 3>(
      new OffsetPriorCost{body_from_mannequin, prior.mean,
                          Eigen::Vector3d::Constant(target_sigma).cwiseQuotient(prior.sigma)});
}

}  // namespace mannequin
