#include "io/report/ik_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>

#include "core/angle_units.h"

namespace mannequin {
namespace {

// NaN (not measured) as JSON null.
nlohmann::json Number(double x) { return std::isnan(x) ? nlohmann::json() : nlohmann::json(x); }

nlohmann::json DofsJson(const IkResult& result, const DhModel& model) {
  nlohmann::json dofs = nlohmann::json::array();
  for (int i = 0; i < model.DofCount(); ++i) {
    const IkDofSummary& d = result.dofs[i];
    const bool revolute = model.dofs[i].type == DofType::kRevolute;
    nlohmann::json entry = {{"name", d.name},
                            {"type", revolute ? "revolute" : "prismatic"},
                            {"unit", revolute ? "rad" : "m"},
                            {"max_step", d.max_step},
                            {"max_step_frame", d.max_step_frame},
                            {"frames_at_limit", d.frames_at_limit},
                            {"frames_held_by_prior", d.frames_held_by_prior},
                            {"moves_nothing", d.moves_nothing}};
    if (revolute) entry["max_step_deg"] = d.max_step * kDegreesPerRadian;
    if (model.dofs[i].limits) {
      entry["min"] = model.dofs[i].limits->lower;
      entry["max"] = model.dofs[i].limits->upper;
    }
    dofs.push_back(entry);
  }
  return dofs;
}

nlohmann::json PerFrameJson(const IkResult& result) {
  nlohmann::json frames = nlohmann::json::array();
  for (const IkFrameFit& f : result.frames) {
    nlohmann::json twist = nlohmann::json::object();
    for (int g = 0; g < kGroupCount; ++g) {
      twist[std::string(kGroups[g].name)] = Number(f.twist_error_deg[g]);
    }
    frames.push_back({{"frame", f.source_frame},
                      {"rms", f.rms},
                      {"max", f.max},
                      {"twist_deg", twist},
                      {"iterations", f.iterations},
                      {"termination", f.termination}});
  }
  return frames;
}

// A DOF the prior holds in at least half the frames is redundant in this model and motion
// (the twelve spine DOFs between a few joint centres), not a singular pose.
bool HeldThroughout(const IkResult& result, int dof) {
  return 2 * result.dofs[dof].frames_held_by_prior >= static_cast<int>(result.frames.size());
}

// The number of directions the targets do not see in a typical frame of the motion.
size_t MedianHeldCount(const IkResult& result) {
  std::vector<size_t> counts;
  for (const IkFrameFit& f : result.frames) counts.push_back(f.held_by_prior.size());
  if (counts.empty()) return 0;
  std::nth_element(counts.begin(), counts.begin() + counts.size() / 2, counts.end());
  return counts[counts.size() / 2];
}

// Frames that lose more directions than the motion's median (a limb straight, a point
// missing): a singular pose.
nlohmann::json SingularJson(const IkResult& result) {
  nlohmann::json frames = nlohmann::json::array();
  const size_t usual = MedianHeldCount(result);
  for (const IkFrameFit& f : result.frames) {
    if (f.held_by_prior.size() <= usual) continue;
    nlohmann::json names = nlohmann::json::array();
    for (const int i : f.held_by_prior) {
      if (!result.dofs[i].moves_nothing && !HeldThroughout(result, i)) {
        names.push_back(result.dofs[i].name);
      }
    }
    if (!names.empty()) frames.push_back({{"frame", f.source_frame}, {"dofs", names}});
  }
  return frames;
}

nlohmann::json GateJson(const QualityGate& gate, const QualityGateResult& verdict) {
  std::vector<std::string> failed;
  for (const GateFailure& failure : verdict.failed) failed.push_back(IkGateFailureText(failure));
  return {{"max_rms", gate.max_rms ? nlohmann::json(*gate.max_rms) : nlohmann::json()},
          {"max_error", gate.max_error ? nlohmann::json(*gate.max_error) : nlohmann::json()},
          {"passed", verdict.passed},
          {"failed", failed}};
}

}  // namespace

QualityGateResult EvaluateIkGate(const IkResult& result, const QualityGate& gate) {
  QualityGateResult out;
  out.rms_failed = gate.RmsFails(result.rms);
  for (const IkJointError& j : result.joints) {
    if (gate.ErrorFails(j.max)) out.failed.push_back({j.name, j.max, j.max_frame});
  }
  out.Decide();
  return out;
}

std::string IkGateFailureText(const GateFailure& failure) {
  char text[160];
  std::snprintf(text, sizeof text, "%s %.4f m at frame %d", failure.joint.c_str(), failure.error,
                failure.frame.value_or(0));
  return text;
}

double JointErrorPercentile(const IkResult& result, double fraction) {
  std::vector<double> errors;
  for (const IkFrameFit& f : result.frames) {
    for (const double e : f.joint_error) {
      if (!std::isnan(e)) errors.push_back(e);
    }
  }
  if (errors.empty()) return 0.0;
  const size_t k =
      std::min(errors.size() - 1, static_cast<size_t>(std::ceil(fraction * errors.size())) - 1);
  std::nth_element(errors.begin(), errors.begin() + k, errors.end());
  return errors[k];
}

std::string IkReportJson(const IkResult& result, const DhModel& model, const IkReportInputs& inputs,
                         const QualityGate& gate) {
  nlohmann::json report;
  report["units"] = "m";
  report["angle_units"] = "deg";
  report["model"] = inputs.model;
  report["targets"] = inputs.targets;
  report["map"] = inputs.map;
  report["out"] = inputs.out;
  report["rate_hz"] = inputs.rate_hz;
  report["frames"] = result.frames.size();
  if (!result.source_frames.empty()) {
    report["first_frame"] = result.source_frames.front();
    report["last_frame"] = result.source_frames.back();
  }
  report["rms"] = result.rms;
  report["max"] = result.max;
  report["p99"] = JointErrorPercentile(result, 0.99);
  report["twist_rms_deg"] = result.twist_rms_deg;
  nlohmann::json joints = nlohmann::json::array();
  for (const IkJointError& j : result.joints) {
    joints.push_back({{"name", j.name},
                      {"rms", j.rms},
                      {"max", j.max},
                      {"max_frame", j.max_frame},
                      {"frames", j.frames}});
  }
  report["joints"] = joints;
  nlohmann::json twist = nlohmann::json::array();
  for (const IkTwistError& t : result.twist) {
    twist.push_back({{"group", t.name},
                     {"offset_deg", t.offset_deg},
                     {"rms_deg", t.rms_deg},
                     {"max_deg", t.max_deg},
                     {"frames", t.frames}});
  }
  report["twist"] = twist;
  report["twist_offset_fitted"] = result.twist_offset_fitted;
  report["dofs"] = DofsJson(result, model);
  nlohmann::json at_limits = nlohmann::json::array(), nothing = nlohmann::json::array();
  for (const IkDofSummary& d : result.dofs) {
    if (d.frames_at_limit > 0) at_limits.push_back(d.name);
    if (d.moves_nothing) nothing.push_back(d.name);
  }
  report["at_limits"] = at_limits;
  report["moves_nothing"] = nothing;
  nlohmann::json throughout = nlohmann::json::array();
  for (int i = 0; i < static_cast<int>(result.dofs.size()); ++i) {
    if (!result.dofs[i].moves_nothing && HeldThroughout(result, i)) {
      throughout.push_back(result.dofs[i].name);
    }
  }
  report["held_by_prior_throughout"] = throughout;
  report["singular_frames"] = SingularJson(result);
  report["per_frame"] = PerFrameJson(result);
  report["gate"] = GateJson(gate, EvaluateIkGate(result, gate));
  const SolveSummary& s = result.solver;
  report["solver"] = {{"iterations", s.iterations},
                      {"initial_cost", s.initial_cost},
                      {"final_cost", s.final_cost},
                      {"termination", s.termination},
                      {"message", s.message},
                      {"time_s", s.time_s},
                      {"frames_per_s", s.time_s > 0 ? result.frames.size() / s.time_s : 0.0},
                      {"frames_not_converged", result.frames_not_converged},
                      {"residuals", s.residuals},
                      {"parameters", s.parameters}};
  return report.dump(2) + "\n";
}

}  // namespace mannequin
