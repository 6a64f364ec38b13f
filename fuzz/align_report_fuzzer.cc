// libFuzzer target: the align report reader (io/report/align_report_reader.h), which render
// and batch use on align.json, must throw mannequin::Error on bad input and never crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "io/report/align_report_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const mannequin::AlignReportSummary report = mannequin::ParseAlignReport("fuzz.json", text);
    if (report.joints.empty()) std::abort();  // the reader promises at least one joint
    for (const auto& joint : report.joints) {
      if (!std::isfinite(joint.error) || joint.error < 0) std::abort();
    }
  } catch (const mannequin::Error&) {
  }
  return 0;
}
