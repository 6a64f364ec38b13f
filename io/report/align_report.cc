#include "io/report/align_report.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/xml_escape.h"

namespace mannequin {
namespace {

nlohmann::json Vec(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json Residuals(const JointResidualSummary& s) {
  return {{"rms", s.rms},
          {"max", s.max},
          {"rms_non_offset", s.rms_non_offset},
          {"max_non_offset", s.max_non_offset}};
}

bool Gated(const JointFit& fit) { return fit.weight > 0.0; }

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, format, a, b, c);
  return buffer;
}

std::string Mm(double metres) { return Format("%.2f", metres * 1000.0); }

}  // namespace

QualityGateResult EvaluateAlignGate(const AlignmentResult& result, const QualityGate& gate) {
  QualityGateResult out;
  out.rms_failed = gate.RmsFails(result.final.rms);
  for (int j = 0; j < kJointCount; ++j) {
    const JointFit& fit = result.final.joints[j];
    if (Gated(fit) && gate.ErrorFails(fit.error)) {
      out.failed.push_back({std::string(kJoints[j].name), fit.error, std::nullopt});
    }
  }
  out.Decide();
  return out;
}

namespace {

// The targets reader's warnings, then the fit's own (a parameter at its bound), once each.
std::vector<std::string> ReportWarnings(const AlignReportInput& input) {
  std::vector<std::string> out = input.warnings;
  for (const std::string& w : input.result->warnings) {
    if (std::find(out.begin(), out.end(), w) == out.end()) out.push_back(w);
  }
  return out;
}

// joints[]: target, fit and residual of every joint, final and initial.
nlohmann::json JointsJson(const AlignmentResult& r) {
  nlohmann::json joints = nlohmann::json::array();
  for (int j = 0; j < kJointCount; ++j) {
    const JointFit& f = r.final.joints[j];
    joints.push_back({{"name", std::string(kJoints[j].name)},
                      {"target", Vec(f.target)},
                      {"fitted", Vec(f.fitted)},
                      {"residual", Vec(f.residual)},
                      {"error", f.error},
                      {"centroid", Vec(f.centroid)},
                      {"centroid_error", f.centroid_error},
                      {"offset_joint", f.offset_joint},
                      {"weight", f.weight},
                      {"initial_error", r.initial.joints[j].error},
                      {"initial_residual", Vec(r.initial.joints[j].residual)}});
  }
  return joints;
}

// offsets: joint centre minus edge centroid of the offset joints (and the shoulders).
nlohmann::json OffsetsJson(const AlignmentResult& r) {
  nlohmann::json offsets = nlohmann::json::object();
  for (int k = 0; k < kOffsetJointCount; ++k) {
    offsets[std::string(kJoints[kOffsetJoints[k]].name)] = Vec(r.offsets[k]);
  }
  offsets["right_shoulder"] = Vec(r.shoulder_offsets[0]);  // fitted only with scaling
  offsets["left_shoulder"] = Vec(r.shoulder_offsets[1]);
  return offsets;
}

// groups[]: each group's rotation and its scale factors (which were fitted).
nlohmann::json GroupsJson(const AlignmentResult& r) {
  nlohmann::json groups = nlohmann::json::array();
  for (int g = 0; g < kGroupCount; ++g) {
    const GroupFit& fit = r.groups[g];
    nlohmann::json scales = nlohmann::json::object();
    nlohmann::json fitted = nlohmann::json::array();
    for (int k = 0; k < 3; ++k) {
      const std::string axis(fit.scale_axis_names[k]);
      if (axis.empty() || scales.contains(axis)) continue;  // limbs: one girth factor
      scales[axis] = fit.scale_axes[k];
      if (fit.scale_fitted[k]) fitted.push_back(axis);
    }
    groups.push_back({{"name", std::string(kGroups[g].name)},
                      {"rotation_deg", Vec(fit.rotation_deg)},
                      {"angle_deg", fit.angle_deg},
                      {"twist_deg", fit.twist_deg},
                      {"scale", fit.scale},
                      {"scales", scales},
                      {"scales_fitted", fitted}});
  }
  return groups;
}

nlohmann::json FloorJson(const AlignReportInput& input) {
  const AlignmentResult& r = *input.result;
  const FloorFit& fl = r.floor;
  auto per_foot = [&](const std::array<double, 2>& v) {
    return fl.measured ? nlohmann::json{{"right_foot", v[0]}, {"left_foot", v[1]}}
                       : nlohmann::json();
  };
  return {{"used", fl.used},
          {"stance_foot", fl.stance_foot == 0 ? "right_foot" : "left_foot"},
          {"height", input.options.floor_height ? nlohmann::json(*input.options.floor_height)
                                                : nlohmann::json()},
          {"foot_height_scale", fl.foot_height_scale},
          {"sole_height", input.options.floor_height ? per_foot(fl.sole_height) : nlohmann::json()},
          {"lowest_sole_z", per_foot(fl.lowest_sole_z)}};
}

nlohmann::json GateJson(const AlignReportInput& input) {
  const QualityGateResult gate = EvaluateAlignGate(*input.result, input.gate);
  nlohmann::json failed = nlohmann::json::array();
  for (const GateFailure& f : gate.failed) failed.push_back(f.joint);
  return {{"max_rms", input.gate.max_rms ? nlohmann::json(*input.gate.max_rms) : nlohmann::json()},
          {"max_error",
           input.gate.max_error ? nlohmann::json(*input.gate.max_error) : nlohmann::json()},
          {"passed", gate.passed},
          {"rms_failed", gate.rms_failed},
          {"failed_joints", failed}};
}

}  // namespace

std::string AlignReportJson(const AlignReportInput& input) {
  const AlignmentResult& r = *input.result;
  nlohmann::json out = {
      {"units", "m"},
      {"angle_units", "deg"},
      {"mannequin", input.mannequin},
      {"targets", input.targets},
      {"frame", input.frame},
      {"target_kind", input.target_kind},
      {"target_source", input.target_source},
      {"joints", JointsJson(r)},
      {"rms", r.final.rms},
      {"max", r.final.max},
      {"rms_non_offset", r.final.rms_non_offset},
      {"max_non_offset", r.final.max_non_offset},
      {"initial", Residuals(r.initial)},
      {"offsets", OffsetsJson(r)},
      {"offsets_frame",
       "joint centre minus edge centroid in the group's own neutral frame (frontal, lateral, "
       "vertical)"},
      {"groups", GroupsJson(r)},
      {"floor", FloorJson(input)},
      {"solver",
       {{"iterations", r.solver.iterations},
        {"initial_cost", r.solver.initial_cost},
        {"final_cost", r.solver.final_cost},
        {"termination", r.solver.termination},
        {"time_s", r.solver.time_s},
        {"message", r.solver.message},
        {"loss", std::string(RobustLossName(input.options.loss.kind))},
        {"loss_scale", input.options.loss.scale},
        {"scale_segments", input.options.scale_segments}}},
      {"gate", GateJson(input)},
      {"warnings", ReportWarnings(input)}};
  return out.dump(2) + "\n";
}

std::string AlignJunitXml(const AlignReportInput& input) {
  const AlignmentResult& r = *input.result;
  const QualityGateResult gate = EvaluateAlignGate(r, input.gate);
  int tests = 0, skipped = 0;
  std::ostringstream cases;
  for (int j = 0; j < kJointCount; ++j) {
    const JointFit& f = r.final.joints[j];
    ++tests;
    cases << "    <testcase classname=\"align.joints\" name=\"" << kJoints[j].name
          << "\" time=\"0\">\n";
    if (!Gated(f)) {
      ++skipped;
      cases << "      <skipped message=\"weight 0: not part of the fit\"/>\n";
    } else if (input.gate.ErrorFails(f.error)) {
      const std::string message = Format("error %.3f mm exceeds --max-error %.3f mm",
                                         f.error * 1000.0, *input.gate.max_error * 1000.0);
      cases << "      <failure type=\"max-error\" message=\"" << XmlEscape(message) << "\">"
            << XmlEscape(std::string(kJoints[j].name) + ": residual (m) " +
                         Format("%.6f %.6f %.6f", f.residual.x(), f.residual.y(), f.residual.z()))
            << "</failure>\n";
    }
    cases << "      <system-out>"
          << XmlEscape("error_m=" + Format("%.6g", f.error) +
                       " initial_error_m=" + Format("%.6g", r.initial.joints[j].error))
          << "</system-out>\n";
    cases << "    </testcase>\n";
  }
  if (input.gate.max_rms) {
    ++tests;
    cases << "    <testcase classname=\"align\" name=\"rms\" time=\"0\">\n";
    if (gate.rms_failed) {
      cases << "      <failure type=\"max-rms\" message=\""
            << XmlEscape(Format("rms %.3f mm exceeds --max-rms %.3f mm", r.final.rms * 1000.0,
                                *input.gate.max_rms * 1000.0))
            << "\"/>\n";
    }
    cases << "    </testcase>\n";
  }
  const int failures = static_cast<int>(gate.failed.size()) + (gate.rms_failed ? 1 : 0);
  std::ostringstream out;
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites tests=\"" << tests << "\" failures=\"" << failures << "\">\n"
      << "  <testsuite name=\"mannequin align\" tests=\"" << tests << "\" failures=\"" << failures
      << "\" errors=\"0\" skipped=\"" << skipped << "\" time=\"" << Format("%.6f", r.solver.time_s)
      << "\">\n"
      << cases.str() << "  </testsuite>\n</testsuites>\n";
  return out.str();
}

std::string AlignMarkdown(const AlignReportInput& input) {
  const AlignmentResult& r = *input.result;
  const QualityGateResult gate = EvaluateAlignGate(r, input.gate);
  std::ostringstream out;
  out << "# Alignment of " << input.mannequin << " to " << input.targets << "\n\n"
      << "RMS " << Mm(r.final.rms) << " mm, max " << Mm(r.final.max) << " mm (initial RMS "
      << Mm(r.initial.rms) << " mm); non-offset joints RMS " << Mm(r.final.rms_non_offset)
      << " mm. Gate: " << (gate.passed ? "passed" : "FAILED") << ".\n\n"
      << "| joint | target (m) | fitted (m) | error (mm) | initial (mm) | gate |\n"
      << "|---|---|---|---:|---:|---|\n";
  for (int j = 0; j < kJointCount; ++j) {
    const JointFit& f = r.final.joints[j];
    const bool failed =
        std::any_of(gate.failed.begin(), gate.failed.end(),
                    [j](const GateFailure& failure) { return failure.joint == kJoints[j].name; });
    out << "| " << kJoints[j].name << (f.offset_joint ? " (offset)" : "") << " | "
        << Format("%.4f %.4f %.4f", f.target.x(), f.target.y(), f.target.z()) << " | "
        << Format("%.4f %.4f %.4f", f.fitted.x(), f.fitted.y(), f.fitted.z()) << " | "
        << Mm(f.error) << " | " << Mm(r.initial.joints[j].error) << " | "
        << (!Gated(f) ? "skipped"
            : failed  ? "FAIL"
                      : "ok")
        << " |\n";
  }
  out << "\n| offset (group frame) | frontal (mm) | lateral (mm) | vertical (mm) |\n"
      << "|---|---:|---:|---:|\n";
  for (int k = 0; k < kOffsetJointCount; ++k) {
    out << "| " << kJoints[kOffsetJoints[k]].name << " | " << Mm(r.offsets[k].x()) << " | "
        << Mm(r.offsets[k].y()) << " | " << Mm(r.offsets[k].z()) << " |\n";
  }
  for (int side = 0; side < 2; ++side) {
    const Eigen::Vector3d& o = r.shoulder_offsets[side];
    out << "| " << (side == 0 ? "right_shoulder" : "left_shoulder") << " | " << Mm(o.x()) << " | "
        << Mm(o.y()) << " | " << Mm(o.z()) << " |\n";
  }
  out << "\n| group | rotation (deg, angle-axis) | angle (deg) | twist (deg) | scale per axis |\n"
      << "|---|---|---:|---:|---|\n";
  for (int g = 0; g < kGroupCount; ++g) {
    const GroupFit& fit = r.groups[g];
    std::string scales =
        std::string(fit.scale_axis_names[0]) + " " + Format("%.4f", fit.scale_axes[0]) + ", " +
        std::string(fit.scale_axis_names[1]) + " " + Format("%.4f", fit.scale_axes[1]);
    if (fit.scale_axis_names[2] != fit.scale_axis_names[1]) {
      scales +=
          ", " + std::string(fit.scale_axis_names[2]) + " " + Format("%.4f", fit.scale_axes[2]);
    }
    out << "| " << kGroups[g].name << " | "
        << Format("%.2f %.2f %.2f", fit.rotation_deg.x(), fit.rotation_deg.y(),
                  fit.rotation_deg.z())
        << " | " << Format("%.2f", fit.angle_deg) << " | " << Format("%.2f", fit.twist_deg) << " | "
        << scales << " |\n";
  }
  if (r.floor.measured && input.options.floor_height) {
    out << "\nFloor at z = " << Format("%.4f", *input.options.floor_height)
        << " m: sole height right " << Mm(r.floor.sole_height[0]) << " mm, left "
        << Mm(r.floor.sole_height[1]) << " mm, foot height scale "
        << Format("%.4f", r.floor.foot_height_scale)
        << (r.floor.used ? "" : " (not fitted: scaling off)") << ".\n";
  }
  out << "\nSolver: " << r.solver.termination << ", " << r.solver.iterations << " iterations, cost "
      << Format("%.3g", r.solver.initial_cost) << " -> " << Format("%.3g", r.solver.final_cost)
      << ", " << Format("%.1f", r.solver.time_s * 1000.0) << " ms.\n";
  return out.str();
}

namespace {

// One line per group with its scale factors per axis, and the feet against the floor.
void PrintScalesAndFloor(const AlignmentResult& result, std::ostream& out) {
  out << "scales:";
  for (int g = 0; g < kGroupCount; ++g) {
    const GroupFit& fit = result.groups[g];
    out << " " << kGroups[g].name << " " << fit.scale_axis_names[0] << " " << fit.scale_axes[0];
    if (fit.scale_fitted[1]) {
      out << " " << fit.scale_axis_names[1] << " " << fit.scale_axes[1] << " "
          << fit.scale_axis_names[2] << " " << fit.scale_axes[2];
    }
    out << (g + 1 < kGroupCount ? ";" : "\n");
  }
  const FloorFit& floor = result.floor;
  if (floor.measured && floor.used) {
    out << "floor: z " << floor.floor_height << " m, sole height right "
        << floor.sole_height[0] * 1000.0 << " mm, left " << floor.sole_height[1] * 1000.0
        << " mm, foot height scale " << floor.foot_height_scale << "\n";
  } else if (floor.measured) {
    out << "floor: not fitted; lowest sole z right " << floor.lowest_sole_z[0] << " m, left "
        << floor.lowest_sole_z[1] << " m\n";
  }
}

}  // namespace

std::string AlignSummaryText(const AlignmentResult& result) {
  std::ostringstream out;
  out << "align: rms " << result.final.rms * 1000.0 << " mm, max " << result.final.max * 1000.0
      << " mm (initial rms " << result.initial.rms * 1000.0 << " mm), " << result.solver.iterations
      << " iterations, " << result.solver.termination << "\n";
  PrintScalesAndFloor(result, out);
  return out.str();
}

std::string AlignGateFailureText(const AlignmentResult& result, const QualityGate& limits,
                                 const QualityGateResult& gate) {
  std::ostringstream out;
  out << "mannequin: align: quality gate failed:";
  if (gate.rms_failed) out << " rms " << result.final.rms << " m > " << *limits.max_rms << " m";
  for (const GateFailure& failure : gate.failed)
    out << " " << failure.joint << " " << failure.error << " m";
  out << "\n";
  return out.str();
}

}  // namespace mannequin
