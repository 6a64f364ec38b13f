#include "retarget/dh_control_points.h"

#include "body/body_model.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {

void DhControlPointOptions::Check() const {
  if (stride < 1) throw Error("stride must be at least 1, got " + std::to_string(stride));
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
  const FrameRange::Resolved range = options.frames.Resolve(step_count);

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
  result.series.rate_hz = history.rate_hz / options.stride;
  result.series.source = MotionSource::kDh;
  const int used = (range.count() - 1) / options.stride + 1;
  result.series.points.reserve(static_cast<std::size_t>(used) * point_count);
  result.steps.reserve(used);
  std::vector<RigidTransform<double>> frames(model.dofs.size());
  const Eigen::Matrix3d axes =
      options.scan_axes ? model.scan_from_model : Eigen::Matrix3d::Identity();
  for (int step = range.begin; step < range.end; step += options.stride) {
    ComputeDofFrames<double>(model, history.Step(step), nullptr, nullptr, frames.data());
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
