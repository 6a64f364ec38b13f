#include "workflows/ik.h"

#include <optional>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "io/progress.h"
#include "workflows/motion_targets.h"
#include "workflows/shipped_data.h"

namespace mannequin {
namespace {

// The targets as ik frames; errors name the targets file.
std::vector<IkFrameTargets> ReadIkTargets(const IkRequest& request, double& rate_hz) {
  const std::string map = request.map.empty() ? "" : ResolveMap(request.map);
  const MotionControlPoints points =
      ReadMotionControlPoints(request.targets, map, request.frames.value_or(FrameRange::All()));
  rate_hz = points.series.rate_hz;
  try {
    return IkTargetsOfSeries(points.series, points.source_frames, points.missing);
  } catch (const Error& e) {
    throw Error(ErrorLocation{request.targets, 0, e.where().field}, e.problem());
  }
}

}  // namespace

IkWorkflowResult RunIk(const IkRequest& request, const WorkflowLog& log) {
  const DhModel model = ReadDhModelFile(request.model);
  IkWorkflowResult out;
  const std::vector<IkFrameTargets> targets = ReadIkTargets(request, out.rate_hz);
  if (targets.empty()) {
    throw Error(ErrorLocation{request.targets, 0, "frames"}, "no frame in the range");
  }
  IkOptions options = request.options;
  std::optional<ProgressBar> bar;
  if (request.progress && !options.progress) {
    options.progress = [&bar](int done, int total) {
      if (!bar) bar.emplace("ik", total);
      bar->Update(done);
    };
  }
  try {
    out.ik = SolveInverseKinematics(model, targets, options);
  } catch (const Error& e) {
    // Which input is at fault: the model (a joint control point, limits) or the motion.
    const bool motion = e.where().field == "joints";
    throw Error(ErrorLocation{motion ? request.targets : request.model, 0, e.where().field},
                e.problem());
  }
  if (bar) bar->Finish();
  out.ik.history.rate_hz = out.rate_hz;
  out.gate = EvaluateIkGate(out.ik, request.gate);
  out.p99 = JointErrorPercentile(out.ik, 0.99);
  if (out.ik.frames_not_converged > 0) {
    log.Warning(request.targets + ": ik: " + std::to_string(out.ik.frames_not_converged) +
                " frames stopped at the iteration limit");
  }
  const std::string comment = "ik of " + request.targets + " through " + request.model;
  WriteJointAngleHistory(request.out, out.ik.history, comment);
  if (!request.report.empty()) {
    const IkReportInputs inputs{request.model, request.targets, request.map, request.out,
                                out.rate_hz};
    WriteStringAtomically(request.report, IkReportJson(out.ik, model, inputs, request.gate));
  }
  return out;
}

std::vector<WorkflowOutput> IkOutputs(const IkRequest& request) {
  return NonEmptyOutputs({{"angles", request.out}, {"report", request.report}});
}

}  // namespace mannequin
