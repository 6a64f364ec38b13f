// The quality gate of a fit (align, calibrate, ik, a batch manifest's `gates:`): the largest
// RMS and the largest error of any joint a run may end with (exit 1 above them), and what a
// run made of it. Registered once (QualityGateFields) so that --max-rms/--max-error and the
// YAML `gates:` keys bind from the same fields; each command's evaluator (on its own result
// type) shares the comparisons below and the writers print the outcome as that command always
// has. Core: data only.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/option_registry.h"

namespace mannequin {

struct QualityGate {
  std::optional<double> max_rms;    // m; the fit's RMS over its gated joints (unset: no gate)
  std::optional<double> max_error;  // m; every gated joint's error (unset: no gate)

  bool RmsFails(double rms) const { return max_rms && rms > *max_rms; }
  bool ErrorFails(double error) const { return max_error && error > *max_error; }
};

// A joint over max_error: its name, its error (m) and, where the command says, the frame.
struct GateFailure {
  std::string joint;
  double error = 0.0;
  std::optional<int> frame;  // the source frame (from 0); unset where the fit has one
};

struct QualityGateResult {
  bool passed = true;
  bool rms_failed = false;
  std::vector<GateFailure> failed;  // in the evaluator's order (joints, frames)

  // passed from what failed: call once the evaluator has filled the rest.
  void Decide() { passed = !rms_failed && failed.empty(); }
};

// "a residual gate must be > 0" unless positive (a gate of 0 m fails every real fit).
inline std::optional<std::string> CheckResidualGate(double metres) {
  if (!(metres > 0.0)) return "a residual gate must be > 0";
  return std::nullopt;
}

// A gate typed without a unit: above 1 m it is surely millimetres (--max-rms 5).
inline std::optional<std::string> CheckBareResidualGate(std::string_view text, double metres) {
  if (metres <= 1.0) return std::nullopt;
  const std::string typed(text);
  return "a residual gate of " + typed + " m is probably meant in millimetres: write " + typed +
         "mm (bare numbers are metres)";
}

// max_rms, max_error: lengths (10mm, 0.01m, 1cm on the CLI; metres in YAML), each > 0.
inline const OptionRegistry<QualityGate>& QualityGateFields() {
  static const OptionRegistry<QualityGate> fields = [] {
    OptionRegistry<QualityGate> r;
    r.OptionalLength(
         "max_rms", "Gate: largest joint RMS",
         [](QualityGate& g) -> std::optional<double>& { return g.max_rms; }, CheckResidualGate)
        .BareNumberCheck(CheckBareResidualGate)
        .OptionalLength(
            "max_error", "Gate: largest error of any joint",
            [](QualityGate& g) -> std::optional<double>& { return g.max_error; }, CheckResidualGate)
        .BareNumberCheck(CheckBareResidualGate);
    return r;
  }();
  return fields;
}

}  // namespace mannequin
