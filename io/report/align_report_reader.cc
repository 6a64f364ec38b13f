#include "io/report/align_report_reader.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

using Json = nlohmann::json;

[[noreturn]] void Fail(const std::string& name, const std::string& field, const std::string& what) {
  throw Error(ErrorLocation{name, 0, field}, what);
}

AlignReportJoint Joint(const std::string& name, const Json& joint, const std::string& field) {
  if (!joint.is_object() || !joint.contains("name") || !joint["name"].is_string())
    Fail(name, field + ".name", "expected a string");
  if (!joint.contains("error") || !joint["error"].is_number())
    Fail(name, field + ".error", "expected a number (metres)");
  const double error = joint["error"].get<double>();
  if (!std::isfinite(error) || error < 0)
    Fail(name, field + ".error", "expected a finite number >= 0");
  return {joint["name"].get<std::string>(), error};
}

// "rms" and "max": a number, or null / absent (align writes null for a residual it could
// not compute).
std::optional<double> Metric(const std::string& name, const Json& report, const char* key) {
  if (!report.contains(key) || report[key].is_null()) return std::nullopt;
  if (!report[key].is_number()) Fail(name, key, "expected a number (metres)");
  return report[key].get<double>();
}

}  // namespace

AlignReportSummary ParseAlignReport(const std::string& name, const std::string& json_text) {
  Json report;
  try {
    report = Json::parse(json_text);
  } catch (const Json::exception& e) {
    Fail(name, "json", std::string("not valid JSON: ") + e.what());
  }
  if (!report.is_object() || !report.contains("joints") || !report["joints"].is_array())
    Fail(name, "joints", "expected an array of {name, error} objects");
  AlignReportSummary out;
  const Json& joints = report["joints"];
  for (std::size_t i = 0; i < joints.size(); ++i) {
    out.joints.push_back(Joint(name, joints[i], "joints[" + std::to_string(i) + "]"));
  }
  if (out.joints.empty()) Fail(name, "joints", "is empty");
  out.rms = Metric(name, report, "rms");
  out.max = Metric(name, report, "max");
  if (report.contains("units") &&
      (!report["units"].is_string() || report["units"].get<std::string>() != "m")) {
    Fail(name, "units", "expected \"m\"");
  }
  return out;
}

AlignReportSummary ReadAlignReport(const std::string& path) {
  return ParseAlignReport(path, ReadTextFile(path));
}

}  // namespace mannequin
