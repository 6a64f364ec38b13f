#include "workflows/motion_calibration.h"

#include <algorithm>

#include "calib/inverse_kinematics.h"
#include "core/error.h"

namespace mannequin {
namespace {

// Relative cost change at which the motion's solve stops.
constexpr double kMotionFunctionTolerance = 1e-10;

// The steps `steps` of the series as a series of their own (with their labels and gaps).
struct SeriesSubset {
  ControlPointSeries series;
  std::vector<int> source_frames;
  std::vector<std::uint8_t> missing;
};

SeriesSubset SubsetOf(const ControlPointSeries& series, const std::vector<int>& source_frames,
                      const std::vector<std::uint8_t>& missing, const std::vector<int>& steps) {
  SeriesSubset out;
  out.series.point_count = series.point_count;
  out.series.rate_hz = series.rate_hz;
  for (int s : steps) {
    out.source_frames.push_back(source_frames.empty() ? s : source_frames[s]);
    for (int n = 1; n <= series.point_count; ++n) {
      out.series.points.push_back(series.At(s, n));
      if (!missing.empty()) {
        out.missing.push_back(missing[static_cast<std::size_t>(s) * series.point_count + n - 1]);
      }
    }
  }
  return out;
}

CalibrationTargets TargetsOf(const SeriesSubset& subset, const std::string& file) {
  try {
    return TargetsOfSeries(subset.series, subset.source_frames, subset.missing);
  } catch (const Error& e) {
    throw Error(ErrorLocation{file, 0, e.where().field}, e.problem());
  }
}

// ik over every step with `subject` (step 2).
IkResult IkOverMotion(const DhModel& subject, const ControlPointSeries& series,
                      const std::vector<int>& source_frames,
                      const std::vector<std::uint8_t>& missing, const std::string& file) {
  std::vector<IkFrameTargets> targets;
  try {
    targets = IkTargetsOfSeries(series, source_frames, missing);
    return SolveInverseKinematics(subject, targets, IkOptions{});
  } catch (const Error& e) {
    throw Error(ErrorLocation{file, 0, e.where().field}, e.problem());
  }
}

}  // namespace

std::vector<int> EvenlySpreadCompleteSteps(const ControlPointSeries& series,
                                           const std::vector<std::uint8_t>& missing, int count,
                                           const std::string& file) {
  std::vector<int> complete;
  for (int s = 0; s < series.StepCount(); ++s) {
    bool all = true;
    for (int n = 1; n <= kJointCount && all; ++n) {
      all =
          missing.empty() || missing[static_cast<std::size_t>(s) * series.point_count + n - 1] == 0;
    }
    if (all) complete.push_back(s);
  }
  if (complete.empty()) {
    throw Error(ErrorLocation{file, 0, "joints"},
                "no frame of the range holds all 14 joint centres (ik and calibration need one)");
  }
  if (static_cast<int>(complete.size()) <= count) return complete;
  std::vector<int> out;
  for (int k = 0; k < count; ++k) {
    out.push_back(complete[(k * (complete.size() - 1)) / std::max(1, count - 1)]);
  }
  return out;
}

LinkLengthResult CalibrateOverMotion(const DhModel& model, const DhCalibrationSettings& settings,
                                     const ControlPointSeries& series,
                                     const std::vector<int>& source_frames,
                                     const std::vector<std::uint8_t>& missing,
                                     LinkLengthOptions options, int max_frames,
                                     const std::string& file) {
  const std::vector<int> complete =
      EvenlySpreadCompleteSteps(series, missing, series.StepCount(), file);
  std::vector<int> all(series.StepCount());
  for (int s = 0; s < series.StepCount(); ++s) all[s] = s;
  if (!options.fit_posture) {
    return CalibrateLinkLengths(
        model, settings, TargetsOf(SubsetOf(series, source_frames, missing, all), file), options);
  }
  const bool short_motion = static_cast<int>(complete.size()) <= kShortCalibrationFrames;
  const std::vector<int> first(
      complete.begin(),
      complete.begin() + (short_motion ? complete.size() : kShortCalibrationFrames));
  const LinkLengthResult short_fit = CalibrateFromNeutral(
      model, settings, TargetsOf(SubsetOf(series, source_frames, missing, first), file), options);
  const IkResult ik = IkOverMotion(short_fit.calibrated, series, source_frames, missing, file);
  const std::vector<int> subset =
      short_motion ? all : EvenlySpreadCompleteSteps(series, missing, max_frames, file);
  // 1e-14 (the default) asks more of 60 frames' cost than double sums of 5,000 residuals
  // give: the solve ran to its iteration limit. 1e-10 of the cost is far below a joint's mm.
  options.solver.function_tolerance =
      std::max(options.solver.function_tolerance, kMotionFunctionTolerance);
  options.start_postures.clear();
  options.start_lengths.clear();
  for (const FittedLength& length : short_fit.lengths)
    options.start_lengths.push_back(length.fitted);
  for (int s : subset) {
    const double* row = ik.history.Step(s);
    options.start_postures.emplace_back(row, row + model.DofCount());
  }
  return CalibrateLinkLengths(
      model, settings, TargetsOf(SubsetOf(series, source_frames, missing, subset), file), options);
}

LinkLengthResult CalibrateFromNeutral(const DhModel& model, const DhCalibrationSettings& settings,
                                      const CalibrationTargets& targets,
                                      const LinkLengthOptions& options) {
  DhModel unbounded = model;
  for (DhDof& dof : unbounded.dofs) dof.limits.reset();
  LinkLengthResult fit = CalibrateLinkLengths(unbounded, settings, targets, options);
  for (int i = 0; i < model.DofCount(); ++i) fit.calibrated.dofs[i].limits = model.dofs[i].limits;
  return fit;
}

}  // namespace mannequin
