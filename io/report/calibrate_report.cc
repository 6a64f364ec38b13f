#include "io/report/calibrate_report.h"

#include <cstdio>
#include <nlohmann/json.hpp>

namespace mannequin {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

std::string Mm(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", metres * 1000.0);
  return buffer;
}

std::string M(double metres) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6f", metres);
  return buffer;
}

nlohmann::json JointsJson(const std::vector<LinkLengthJointFit>& fits) {
  nlohmann::json joints = nlohmann::json::array();
  for (const LinkLengthJointFit& joint : fits) {
    if (!joint.in_model) continue;
    joints.push_back({{"name", joint.name},
                      {"centroid", Vec(joint.centroid)},
                      {"target", Vec(joint.target)},
                      {"fitted", Vec(joint.fitted)},
                      {"residual", Vec(joint.residual)},
                      {"error", joint.error},
                      {"offset_joint", joint.offset_joint},
                      {"weight", joint.weight}});
  }
  return joints;
}

nlohmann::json PostureJson(const LinkLengthFrameFit& frame) {
  nlohmann::json posture = nlohmann::json::object();
  for (const PostureAngle& angle : frame.posture) posture[angle.dof] = angle.angle_deg;
  return posture;
}

nlohmann::json GlobalJson(const LinkLengthFrameFit& frame) {
  return {{"rotation_deg", Vec(frame.rotation_deg)}, {"translation", Vec(frame.translation)}};
}

nlohmann::json FramesJson(const LinkLengthResult& result) {
  nlohmann::json frames = nlohmann::json::array();
  for (const LinkLengthFrameFit& frame : result.frames) {
    frames.push_back({{"frame", frame.source_frame},
                      {"rms", frame.rms},
                      {"max", frame.max},
                      {"global", GlobalJson(frame)},
                      {"posture", PostureJson(frame)},
                      {"joints", JointsJson(frame.joints)}});
  }
  return frames;
}

std::string Deg(double degrees) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", degrees);
  return buffer;
}

}  // namespace

QualityGateResult EvaluateCalibrateGate(const LinkLengthResult& result, const QualityGate& gate) {
  QualityGateResult out;
  out.rms_failed = gate.RmsFails(result.rms);
  for (const LinkLengthFrameFit& frame : result.frames) {
    for (const LinkLengthJointFit& joint : frame.joints) {
      if (!joint.in_model || joint.weight <= 0.0 || !gate.ErrorFails(joint.error)) continue;
      const std::optional<int> source_frame =
          result.frames.size() > 1 ? std::optional<int>(frame.source_frame) : std::nullopt;
      out.failed.push_back({joint.name, joint.error, source_frame});
    }
  }
  out.Decide();
  return out;
}

std::string CalibrateGateFailureText(const GateFailure& failure) {
  const std::string frame =
      failure.frame ? "frame " + std::to_string(*failure.frame) + " " : std::string();
  return frame + failure.joint + " " + M(failure.error) + " m";
}

std::string CalibrateReportJson(const LinkLengthResult& result, const CalibrateReportInputs& inputs,
                                double correlation_threshold, const QualityGate& gate) {
  nlohmann::json report;
  report["units"] = "m";
  report["angle_units"] = "deg";
  report["model"] = inputs.model;
  report["mannequin"] = inputs.mannequin;
  report["targets"] = inputs.targets;
  report["map"] = inputs.map;
  report["out"] = inputs.out;
  report["joints"] = JointsJson(result.joints);
  report["rms"] = result.rms;
  report["max"] = result.max;
  nlohmann::json lengths = nlohmann::json::array();
  for (const FittedLength& length : result.lengths) {
    nlohmann::json entry = {{"name", length.name},
                            {"dof", result.calibrated.dofs[length.ref.dof].name},
                            {"parameter", std::string(1, length.ref.parameter)},
                            {"template", length.template_value},
                            {"fitted", length.fitted},
                            {"observable", length.observable}};
    entry["closed_form"] =
        length.closed_form ? nlohmann::json(*length.closed_form) : nlohmann::json(nullptr);
    entry["closed_form_difference"] = length.closed_form
                                          ? nlohmann::json(length.fitted - *length.closed_form)
                                          : nlohmann::json(nullptr);
    entry["std_dev"] = length.std_dev ? nlohmann::json(*length.std_dev) : nlohmann::json(nullptr);
    lengths.push_back(entry);
  }
  report["lengths"] = lengths;
  nlohmann::json correlated = nlohmann::json::array();
  for (const CorrelatedPair& pair : result.correlated) {
    correlated.push_back(
        {{"first", pair.first}, {"second", pair.second}, {"correlation", pair.correlation}});
  }
  report["correlated"] = correlated;
  report["correlation_threshold"] = correlation_threshold;
  report["unobservable"] = result.unobservable;
  nlohmann::json offsets = nlohmann::json::object();
  for (int k = 0; k < kOffsetJointCount; ++k) {
    const LinkLengthJointFit& joint = result.joints[kOffsetJoints[k]];
    if (joint.in_model && joint.weight > 0.0) offsets[joint.name] = Vec(result.offsets[k]);
  }
  report["offsets"] = offsets;
  report["global"] = {{"rotation_deg", Vec(result.rotation_deg)},
                      {"translation", Vec(result.translation)}};
  report["posture"] =
      result.frames.empty() ? nlohmann::json::object() : PostureJson(result.frames[0]);
  report["posture_from_prior"] = result.posture_from_prior;
  report["frames"] = FramesJson(result);
  const QualityGateResult verdict = EvaluateCalibrateGate(result, gate);
  std::vector<std::string> failed;
  for (const GateFailure& failure : verdict.failed)
    failed.push_back(CalibrateGateFailureText(failure));
  report["gate"] = {
      {"max_rms", gate.max_rms ? nlohmann::json(*gate.max_rms) : nlohmann::json(nullptr)},
      {"max_error", gate.max_error ? nlohmann::json(*gate.max_error) : nlohmann::json(nullptr)},
      {"passed", verdict.passed},
      {"rms_failed", verdict.rms_failed},
      {"failed", failed}};
  nlohmann::json priors = nlohmann::json::array();
  for (const LinkLengthPriorInfo& prior : result.priors) {
    priors.push_back({{"kind", prior.kind},
                      {"what", prior.what},
                      {"weight", prior.weight},
                      {"residual", prior.residual}});
  }
  report["priors"] = priors;
  report["solver"] = {
      {"iterations", result.solver.iterations}, {"initial_cost", result.solver.initial_cost},
      {"final_cost", result.solver.final_cost}, {"termination", result.solver.termination},
      {"message", result.solver.message},       {"time_s", result.solver.time_s},
      {"residuals", result.solver.residuals},   {"parameters", result.solver.parameters}};
  return report.dump(2) + "\n";
}

std::string CalibrateReportMarkdown(const LinkLengthResult& result,
                                    const CalibrateReportInputs& inputs) {
  std::string out = "# Link-length calibration\n\n";
  const std::string source = inputs.targets.empty() ? "mannequin `" + inputs.mannequin + "`"
                                                    : "targets `" + inputs.targets + "`";
  out += "Template `" + inputs.model + "`, " + source + ", model written to `" + inputs.out +
         "`. Lengths in m, residuals in mm, angles in degrees.\n\n";
  out += "Joint residual RMS " + Mm(result.rms) + " mm, max " + Mm(result.max) + " mm; solver " +
         result.solver.termination + " after " + std::to_string(result.solver.iterations) +
         " iterations.\n\n";
  out += "| joint | error (mm) | residual x, y, z (mm) |\n|---|---:|---|\n";
  for (const LinkLengthJointFit& joint : result.joints) {
    if (!joint.in_model || joint.weight <= 0.0) continue;
    out += "| " + joint.name + (joint.offset_joint ? " (offset)" : "") + " | " + Mm(joint.error) +
           " | " + Mm(joint.residual.x()) + ", " + Mm(joint.residual.y()) + ", " +
           Mm(joint.residual.z()) + " |\n";
  }
  out += "\n| length | template | fitted | std dev | closed form |\n|---|---:|---:|---:|---:|\n";
  for (const FittedLength& length : result.lengths) {
    out += "| " + length.name + " | " + M(length.template_value) + " | " + M(length.fitted) +
           " | " + (length.std_dev ? M(*length.std_dev) : std::string("unobservable")) + " | " +
           (length.closed_form ? M(*length.closed_form) : std::string("-")) + " |\n";
  }
  if (!result.frames.empty() && !result.frames[0].posture.empty()) {
    out += "\nPosture of frame " + std::to_string(result.frames[0].source_frame) +
           " (degrees from neutral; * = decided by the neutral prior, the joints do not see it):";
    for (const PostureAngle& angle : result.frames[0].posture) {
      out += " " + angle.dof + " " + Deg(angle.angle_deg) + (angle.from_prior ? "*" : "");
    }
    out += "\n";
  }
  if (result.frames.size() > 1) {
    out += "\n| frame | RMS (mm) | max (mm) |\n|---:|---:|---:|\n";
    for (const LinkLengthFrameFit& frame : result.frames) {
      out += "| " + std::to_string(frame.source_frame) + " | " + Mm(frame.rms) + " | " +
             Mm(frame.max) + " |\n";
    }
  }
  if (!result.correlated.empty()) {
    out += "\n| correlated pair | correlation |\n|---|---:|\n";
    for (const CorrelatedPair& pair : result.correlated) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.3f", pair.correlation);
      out += "| " + pair.first + " / " + pair.second + " | " + buffer + " |\n";
    }
  }
  if (!result.unobservable.empty()) {
    out += "\nUnobservable (decided by no residual or prior; template or closed-form value kept):";
    for (const std::string& name : result.unobservable) out += " `" + name + "`";
    out += "\n";
  }
  return out;
}

}  // namespace mannequin
