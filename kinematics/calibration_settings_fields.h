// The registration (core/option_registry.h) of the DhCalibrationSettings (kinematics/dh_model.h):
// every key of a DH model file's calibration: section, read through it (io/model), and the
// ones a command sets over the file's (calibrate --stature, --symmetry-weight).
#pragma once

#include "core/option_registry.h"
#include "kinematics/dh_model.h"

namespace mannequin {

// free, ratio_priors, symmetry (structured: lists read by io/model), symmetry_weight (1/m),
// stature (m, may be unset), stature_weight (1/m); every number > 0. File order.
const OptionRegistry<DhCalibrationSettings>& CalibrationSettingFields();

}  // namespace mannequin
