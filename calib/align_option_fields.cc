#include "calib/align_option_fields.h"

#include <cmath>

namespace mannequin {

const OptionRegistry<AlignOptions>& AlignOptionFields() {
  static const OptionRegistry<AlignOptions> fields = [] {
    OptionRegistry<AlignOptions> r;
    r.Number("target_sigma", "m", "Expected accuracy of the targets",
             [](AlignOptions& o) -> double& { return o.target_sigma; })
        .Number("twist_weight", "m per rad", "Penalty on each limb's twist about its long axis",
                [](AlignOptions& o) -> double& { return o.twist_weight; })
        .Number("torso_twist_weight", "m per rad", "Penalty on the torso's twist",
                [](AlignOptions& o) -> double& { return o.torso_twist_weight; })
        .Bool("scale_segments", "Fit per-axis scale factors per group (prior 1)",
              [](AlignOptions& o) -> bool& { return o.scale_segments; })
        .Number("scale_sigma", "", "Prior of the long-axis scale factors at 1",
                [](AlignOptions& o) -> double& { return o.scale_sigma; })
        .Number("across_scale_sigma", "", "Prior of torso/pelvis width, depth, height factors",
                [](AlignOptions& o) -> double& { return o.across_scale_sigma; })
        .Number("floor_weight", "", "Weight of the stance sole's floor contact (m residual)",
                [](AlignOptions& o) -> double& { return o.floor_weight; })
        .Number("foot_height_sigma", "", "Prior of the foot height scale at 1",
                [](AlignOptions& o) -> double& { return o.foot_height_sigma; })
        .Choice("loss", "Robust loss", {"none", "huber", "cauchy"},
                [](AlignOptions& o, std::string_view name) {
                  const auto loss = RobustLossFromName(name);
                  if (loss) o.loss.kind = *loss;
                  return loss.has_value();
                })
        .Number("loss_scale", "m", "Scale of the robust loss",
                [](AlignOptions& o) -> double& { return o.loss.scale; })
        .Integer(
            "max_iterations", "Solver iterations at most",
            [](AlignOptions& o) -> int& { return o.solver.max_iterations; },
            [](double n) -> std::optional<std::string> {
              if (n != std::floor(n) || n < 1 || n > 1e6) return "expected an integer >= 1";
              return std::nullopt;
            });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
