// The registrations (core/option_registry.h) of the calibration options users set from a flag
// or a YAML key: each field once, with its name, kind and unit, help and check. The align YAML
// reads its keys through AlignOptionFields (io/config/align_options_file.cc) and `align`
// declares its flags from it (app/align.cc); LossOptions and SolverOptions register once and
// the structs that hold them include them.
#pragma once

#include "calib/alignment.h"
#include "calib/inverse_kinematics.h"
#include "calib/link_lengths.h"
#include "calib/loss_and_priors.h"
#include "calib/solver.h"
#include "core/option_registry.h"

namespace mannequin {

// loss (none, huber, cauchy), loss_scale (m).
const OptionRegistry<LossOptions>& LossOptionFields();
// max_iterations, function_tolerance, parameter_tolerance, gradient_tolerance.
const OptionRegistry<SolverOptions>& SolverOptionFields();
// The align YAML's keys (weights, offset_priors, axes: structured, their readers in io/config)
// in the order its messages list them, then the flag-only floor_height (--floor).
const OptionRegistry<AlignOptions>& AlignOptionFields();
// loss, loss_scale, twist_weight, prior_weight, use_limits, max_iterations.
const OptionRegistry<IkOptions>& IkOptionFields();
// loss, loss_scale, fixed_origin (!fit_translation), neutral (!fit_posture).
const OptionRegistry<LinkLengthOptions>& LinkLengthOptionFields();

// "expected an integer >= 1" for a count that is not one (at most 1e6).
std::optional<std::string> CheckCount(double n);
// "expected a number > 0" unless positive.
std::optional<std::string> CheckPositive(double x);

}  // namespace mannequin
