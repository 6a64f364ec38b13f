#include "kinematics/calibration_settings_fields.h"

namespace mannequin {

const OptionRegistry<DhCalibrationSettings>& CalibrationSettingFields() {
  static const OptionRegistry<DhCalibrationSettings> fields = [] {
    OptionRegistry<DhCalibrationSettings> r;
    r.OptionalNumber("stature", "m", "Stature H: enables the Winter ratio priors",
                     [](DhCalibrationSettings& s) -> std::optional<double>& { return s.stature; })
        .Number("symmetry_weight", "1/m", "Weight of the left/right ties",
                [](DhCalibrationSettings& s) -> double& { return s.symmetry_weight; });
    return r;
  }();
  return fields;
}

}  // namespace mannequin
