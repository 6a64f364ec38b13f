// The registration (core/option_registry.h) of the DhCalibrationSettings (kinematics/dh_model.h)
// that a command sets over the model file's calibration: section (calibrate --stature,
// --symmetry-weight).
#pragma once

#include "core/option_registry.h"
#include "kinematics/dh_model.h"

namespace mannequin {

// stature (m, may be unset), symmetry_weight (1/m).
const OptionRegistry<DhCalibrationSettings>& CalibrationSettingFields();

}  // namespace mannequin
