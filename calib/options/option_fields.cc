#include "calib/option_fields.h"

#include <cmath>

namespace mannequin {

std::optional<std::string> CheckCount(double n) {
  if (n != std::floor(n) || n < 1 || n > 1e6) return "expected an integer >= 1";
  return std::nullopt;
}

std::optional<std::string> CheckPositive(double x) {
  if (!(x > 0.0)) return "expected a number > 0";
  return std::nullopt;
}

const OptionRegistry<LossOptions>& LossOptionFields() {
  static const OptionRegistry<LossOptions> fields = [] {
    OptionRegistry<LossOptions> r;
    // The scale's check is LossOptions::Check's (run after every field is set).
    r.Choice(
         "loss", "Robust loss", RobustLossNames(),
         [](LossOptions& o, std::string_view name) {
           const auto loss = RobustLossFromName(name);
           if (loss) o.kind = *loss;
           return loss.has_value();
         },
         [](LossOptions& o) { return std::string(RobustLossName(o.kind)); })
        .Number("loss_scale", "m", "Scale of the robust loss",
                [](LossOptions& o) -> double& { return o.scale; });
    return r;
  }();
  return fields;
}

const OptionRegistry<SolverOptions>& SolverOptionFields() {
  static const OptionRegistry<SolverOptions> fields = [] {
    OptionRegistry<SolverOptions> r;
    r.Integer(
         "max_iterations", "Solver iterations at most",
         [](SolverOptions& o) -> int& { return o.max_iterations; }, CheckCount)
        .Number(
            "function_tolerance", "", "Stop when the cost changes by less (relative)",
            [](SolverOptions& o) -> double& { return o.function_tolerance; }, CheckPositive)
        .Number(
            "parameter_tolerance", "", "Stop when the step is smaller (relative)",
            [](SolverOptions& o) -> double& { return o.parameter_tolerance; }, CheckPositive)
        .Number(
            "gradient_tolerance", "", "Stop when the projected gradient is smaller",
            [](SolverOptions& o) -> double& { return o.gradient_tolerance; }, CheckPositive);
    return r;
  }();
  return fields;
}

namespace {

// The solver's iteration limit alone: the align YAML's one solver key.
OptionRegistry<SolverOptions> SolverIterationField() {
  OptionRegistry<SolverOptions> r;
  const auto& all = SolverOptionFields().Get("max_iterations");
  r.Integer(all.name, all.help, all.integer, all.check);
  return r;
}

}  // namespace

const OptionRegistry<AlignOptions>& AlignOptionFields() {
  static const OptionRegistry<AlignOptions> fields = [] {
    OptionRegistry<AlignOptions> r;
    // Keys and flags as SPEC has them: the solve's weights and priors are keys only (FileOnly);
    // scale_segments, loss and loss_scale both; the floor a flag only.
    r.Number("target_sigma", "m", "Expected accuracy of the targets",
             [](AlignOptions& o) -> double& { return o.target_sigma; })
        .FileOnly()
        .Structured("weights", "Weight per joint (SPEC 3 names), 0 = unused")
        .Structured("offset_priors",
                    "Joint centre minus edge centroid per offset joint: mean and sigma (m, body "
                    "axes)")
        .Number("twist_weight", "m per rad", "Penalty on each limb's twist about its long axis",
                [](AlignOptions& o) -> double& { return o.twist_weight; })
        .FileOnly()
        .Number("torso_twist_weight", "m per rad", "Penalty on the torso's twist",
                [](AlignOptions& o) -> double& { return o.torso_twist_weight; })
        .FileOnly()
        .Bool("scale_segments", "Fit per-axis scale factors per group (prior 1)",
              [](AlignOptions& o) -> bool& { return o.scale_segments; })
        .Number("scale_sigma", "", "Prior of the long-axis scale factors at 1",
                [](AlignOptions& o) -> double& { return o.scale_sigma; })
        .FileOnly()
        .Number("across_scale_sigma", "", "Prior of torso/pelvis width, depth, height factors",
                [](AlignOptions& o) -> double& { return o.across_scale_sigma; })
        .FileOnly()
        .Number("floor_weight", "", "Weight of the stance sole's floor contact (m residual)",
                [](AlignOptions& o) -> double& { return o.floor_weight; })
        .FileOnly()
        .Number("foot_height_sigma", "", "Prior of the foot height scale at 1",
                [](AlignOptions& o) -> double& { return o.foot_height_sigma; })
        .FileOnly()
        .Include(LossOptionFields(), [](AlignOptions& o) -> LossOptions& { return o.loss; })
        .Include(SolverIterationField(), [](AlignOptions& o) -> SolverOptions& { return o.solver; })
        .FileOnly()
        .Structured("axes", "The mannequin's frontal and vertical file axes: {front: x, up: z}")
        // The floor depends on the targets (workflows/align.h): a flag, no key.
        .OptionalLength("floor_height",
                        "Floor height (scan z, a length) the soles stand on; --map decides it "
                        "from the file type",
                        [](AlignOptions& o) -> std::optional<double>& { return o.floor_height; })
        .FlagName("--floor")
        .CliOnly();
    return r;
  }();
  return fields;
}

const OptionRegistry<IkOptions>& IkOptionFields() {
  static const OptionRegistry<IkOptions> fields = [] {
    OptionRegistry<IkOptions> r;
    r.Include(LossOptionFields(), [](IkOptions& o) -> LossOptions& { return o.loss; })
        .Number("twist_weight", "m", "Weight of each group's twist residual (0: no twist)",
                [](IkOptions& o) -> double& { return o.twist_weight; })
        .Number("prior_weight", "m per rad", "Prior toward the previous frame on a revolute DOF",
                [](IkOptions& o) -> double& { return o.prior_weight; })
        .Bool("use_limits", "Bound every DOF that has limits in the model file by them",
              [](IkOptions& o) -> bool& { return o.use_limits; })
        .Include(SolverIterationField(), [](IkOptions& o) -> SolverOptions& { return o.solver; });
    return r;
  }();
  return fields;
}

const OptionRegistry<LinkLengthOptions>& LinkLengthOptionFields() {
  static const OptionRegistry<LinkLengthOptions> fields = [] {
    OptionRegistry<LinkLengthOptions> r;
    r.Include(LossOptionFields(), [](LinkLengthOptions& o) -> LossOptions& { return o.loss; })
        .NegatedBool("fixed_origin",
                     "The scan stands on z = 0 at the model base: fit no global translation, so "
                     "the global chain's height is observable",
                     [](LinkLengthOptions& o) -> bool& { return o.fit_translation; })
        .NegatedBool("neutral",
                     "Take every frame as the neutral posture (q = 0) instead of fitting it",
                     [](LinkLengthOptions& o) -> bool& { return o.fit_posture; });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
