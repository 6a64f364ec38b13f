// Reading back what `mannequin align --report` wrote (AlignReportJson, SPEC 7): the per-joint
// errors and the overall RMS and maximum that `render --residuals` charts and `batch`
// summarises. One reader, so that both refuse the same malformed reports with the same
// messages.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace mannequin {

struct AlignReportJoint {
  std::string name;
  double error = 0.0;  // metres, finite, >= 0
};

struct AlignReportSummary {
  std::vector<AlignReportJoint> joints;  // as listed in the report; never empty
  std::optional<double> rms;             // metres; unset when the report has none (or null)
  std::optional<double> max;
};

// Parses the report's "joints" (each {"name", "error"}), "rms", "max" and "units" (must be
// "m" when present); other keys are the report's own and ignored. Throws Error{name, 0,
// field} naming the first key that is missing or of the wrong type.
AlignReportSummary ParseAlignReport(const std::string& name, const std::string& json_text);
AlignReportSummary ReadAlignReport(const std::string& path);

}  // namespace mannequin
