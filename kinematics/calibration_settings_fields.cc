#include "kinematics/calibration_settings_fields.h"

namespace mannequin {
namespace {

// The model file's message for a weight or stature that is not positive.
std::optional<std::string> CheckPositiveNumber(double x) {
  if (!(x > 0.0)) return "expected a positive number";
  return std::nullopt;
}

}  // namespace

const OptionRegistry<DhCalibrationSettings>& CalibrationSettingFields() {
  static const OptionRegistry<DhCalibrationSettings> fields = [] {
    OptionRegistry<DhCalibrationSettings> r;
    r.Structured("free", "Lengths the calibration solves for (<dof>.d or <dof>.a)")
        .Structured("ratio_priors", "Lengths held to given ratios ({lengths, ratios, weight})")
        .Structured("symmetry", "DOF pairs whose lengths are tied ([right, left])")
        .Number(
            "symmetry_weight", "1/m", "Weight of the left/right ties",
            [](DhCalibrationSettings& s) -> double& { return s.symmetry_weight; },
            CheckPositiveNumber)
        .OptionalNumber(
            "stature", "m", "Stature H: enables the Winter ratio priors",
            [](DhCalibrationSettings& s) -> std::optional<double>& { return s.stature; },
            CheckPositiveNumber)
        .Number(
            "stature_weight", "1/m", "Weight of the Winter stature priors",
            [](DhCalibrationSettings& s) -> double& { return s.stature_weight; },
            CheckPositiveNumber)
        .FileOnly();  // the model file's key; calibrate has no flag for it
    return r;
  }();
  return fields;
}

}  // namespace mannequin
