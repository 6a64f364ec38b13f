// `mannequin_bench`: every benchmark of the project (the usual Google Benchmark flags apply),
// then one table of each benchmark against its baseline, timed in the same run.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <map>
#include <thread>
#include <vector>

#include "bench/baselines.h"

namespace mannequin::bench {
namespace {

std::vector<BaselinePair>& Pairs() {
  static std::vector<BaselinePair> pairs;
  return pairs;
}

struct Timing {
  double real_s = 0;  // per iteration
  double cpu_s = 0;
};

// The console output as usual, and every run's time kept for the table.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  // Colours only on a terminal, so that a redirected run is plain text.
  CollectingReporter() : ConsoleReporter(isatty(fileno(stdout)) ? OO_ColorTabular : OO_Tabular) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& run : runs) {
      if (run.run_type != Run::RT_Iteration || run.error_occurred || run.iterations == 0) continue;
      const double n = static_cast<double>(run.iterations);
      timings[run.benchmark_name()] = {run.real_accumulated_time / n, run.cpu_accumulated_time / n};
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, Timing> timings;
};

std::string Duration(double seconds) {
  char buffer[32];
  if (seconds >= 1) {
    std::snprintf(buffer, sizeof buffer, "%.2f s", seconds);
  } else if (seconds >= 1e-3) {
    std::snprintf(buffer, sizeof buffer, "%.2f ms", seconds * 1e3);
  } else if (seconds >= 1e-6) {
    std::snprintf(buffer, sizeof buffer, "%.2f us", seconds * 1e6);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.0f ns", seconds * 1e9);
  }
  return buffer;
}

// Markdown, so the table can go into bench/README.md as it is.
void PrintBaselineTable(const std::map<std::string, Timing>& timings) {
  std::printf(
      "\nAgainst baselines (same run, %u hardware threads; ratio = baseline / ours, above 1: ours "
      "is faster)\n\n",
      std::thread::hardware_concurrency());
  std::printf("| benchmark | clock | ours | baseline | ratio | target |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const BaselinePair& pair : Pairs()) {
    const auto ours = timings.find(pair.ours);
    const auto base = timings.find(pair.baseline);
    if (ours == timings.end() || base == timings.end()) continue;  // filtered out or failed
    const bool real = pair.clock == Clock::kReal;
    const double t_ours = real ? ours->second.real_s : ours->second.cpu_s;
    const double t_base = (real ? base->second.real_s : base->second.cpu_s) * pair.baseline_scale;
    const std::string scaled =
        pair.baseline_scale != 1.0
            ? " (x" + std::to_string(static_cast<int>(pair.baseline_scale)) + ")"
            : "";
    std::printf("| %s | %s | %s | %s%s | %.2f | %s |\n", pair.what.c_str(), real ? "wall" : "CPU",
                Duration(t_ours).c_str(), Duration(t_base).c_str(), scaled.c_str(), t_base / t_ours,
                pair.target.empty() ? "-" : pair.target.c_str());
  }
}

}  // namespace

int RegisterBaseline(BaselinePair pair) {
  Pairs().push_back(std::move(pair));
  return 0;
}

}  // namespace mannequin::bench

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  mannequin::bench::CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  mannequin::bench::PrintBaselineTable(reporter.timings);
  benchmark::Shutdown();
  return 0;
}
