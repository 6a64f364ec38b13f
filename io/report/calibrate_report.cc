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

}  // namespace

std::string CalibrateReportJson(const LinkLengthResult& result, const CalibrateReportInputs& inputs,
                                double correlation_threshold) {
  nlohmann::json report;
  report["units"] = "m";
  report["model"] = inputs.model;
  report["mannequin"] = inputs.mannequin;
  report["out"] = inputs.out;
  nlohmann::json joints = nlohmann::json::array();
  for (const LinkLengthJointFit& joint : result.joints) {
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
  report["joints"] = joints;
  report["rms"] = result.rms;
  report["max"] = result.max;
  nlohmann::json lengths = nlohmann::json::array();
  for (const FittedLength& length : result.lengths) {
    nlohmann::json entry = {{"name", length.name},
                            {"dof", result.calibrated.dofs[length.ref.dof].name},
                            {"parameter", std::string(1, length.ref.parameter)},
                            {"template", length.template_value},
                            {"fitted", length.fitted},
                            {"closed_form", length.closed_form},
                            {"closed_form_difference", length.fitted - length.closed_form},
                            {"observable", length.observable}};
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
  out += "Template `" + inputs.model + "`, mannequin `" + inputs.mannequin +
         "`, model written to `" + inputs.out + "`. Lengths in m, residuals in mm.\n\n";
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
           M(length.closed_form) + " |\n";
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
