#include "retarget/dh_control_points.h"

#include "body/body_model.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {

void DhControlPointOptions::Check() const {
  if (stride < 1) throw Error("stride must be at least 1, got " + std::to_string(stride));
  if (first_step < 1) throw Error("steps: the first step is 1, got " + std::to_string(first_step));
  if (last_step != 0 && last_step < first_step) {
    throw Error("steps: range " + std::to_string(first_step) + ":" + std::to_string(last_step) +
                " is empty (last before first)");
  }
}

DhControlPointResult DhControlPoints(const DhModel& model, const JointAngleHistory& history,
                                     const DhControlPointOptions& options) {
  options.Check();
  if (!model.finalized()) throw Error("DH model '" + model.name + "' is not finalized");
  if (history.dof_count != model.DofCount()) {
    throw Error("joint-angle history has " + std::to_string(history.dof_count) +
                " values per step, DH model '" + model.name + "' has " +
                std::to_string(model.DofCount()) + " DOFs");
  }
  const int step_count = history.StepCount();
  const int last = options.last_step == 0 ? step_count : options.last_step;
  if (options.first_step > step_count || last > step_count) {
    throw Error("steps: range " + std::to_string(options.first_step) + ":" + std::to_string(last) +
                " is outside the history's " + std::to_string(step_count) + " steps");
  }

  DhControlPointResult result;
  std::vector<const DhControlPoint*> points;
  for (int number = 1; number <= kControlPointCount; ++number) {
    const std::string_view name = ControlPointName(number);
    const DhControlPoint* p = model.FindControlPoint(name);
    if (p == nullptr) {
      if (options.points == DhPointSelection::kAll) {
        throw Error(model.control_points_location,
                    "DH model '" + model.name + "' defines no control point '" + std::string(name) +
                        "' (an animation data file needs all 24 of SPEC 3; use only the "
                        "defined points to write fewer)");
      }
      continue;
    }
    points.push_back(p);
    result.names.emplace_back(name);
  }
  if (points.empty()) {
    throw Error(model.control_points_location,
                "DH model '" + model.name + "' defines no control points");
  }

  const int point_count = static_cast<int>(points.size());
  result.series.point_count = point_count;
  const int used = (last - options.first_step) / options.stride + 1;
  result.series.points.reserve(static_cast<std::size_t>(used) * point_count);
  result.steps.reserve(used);
  std::vector<RigidTransform<double>> frames(model.dofs.size());
  const Eigen::Matrix3d axes =
      options.scan_axes ? model.scan_from_model : Eigen::Matrix3d::Identity();
  for (int step = options.first_step; step <= last; step += options.stride) {
    ComputeDofFrames<double>(model, history.Step(step - 1), nullptr, nullptr, frames.data());
    for (const DhControlPoint* p : points) {
      result.series.points.push_back(axes * ControlPointInModel(frames.data(), *p));
    }
    result.steps.push_back(step);
    // Every 4096 steps: a callback per step would cost more than the step itself.
    if (options.progress && result.steps.size() % 4096 == 0) {
      options.progress(static_cast<int>(result.steps.size()), used);
    }
  }
  if (options.progress) options.progress(used, used);
  return result;
}

}  // namespace mannequin
