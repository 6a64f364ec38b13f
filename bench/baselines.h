// Each benchmark file names the baseline its benchmark is compared with; bench/main.cc runs
// everything, then prints every pair with the ratio from that same run.
#pragma once

#include <string>

namespace mannequin::bench {

enum class Clock { kCpu, kReal };  // kReal for multi-threaded or process-spawning benchmarks

struct BaselinePair {
  std::string what;      // one line for the table, e.g. "FK, golden 25-DOF chain"
  std::string ours;      // full benchmark name, e.g. "BM_FkGolden25_Ours"
  std::string baseline;  // full benchmark name of the baseline
  Clock clock = Clock::kCpu;
  double baseline_scale =
      1.0;             // the baseline stands for this many of its runs (e.g. 10 -> 1000 steps)
  std::string target;  // the target, e.g. "speed-up >= 2"; empty when none
};

// Adds a pair to the report; returns a dummy so that it can run at static initialisation.
int RegisterBaseline(BaselinePair pair);

}  // namespace mannequin::bench

#define MANNEQUIN_BENCH_CONCAT_(a, b) a##b
#define MANNEQUIN_BENCH_CONCAT(a, b) MANNEQUIN_BENCH_CONCAT_(a, b)
// MANNEQUIN_BASELINE({"what", "BM_Ours", "BM_Baseline", Clock::kCpu, 1.0, "speed-up >= 2"});
#define MANNEQUIN_BASELINE(...)                                                        \
  [[maybe_unused]] static const int MANNEQUIN_BENCH_CONCAT(baseline_pair_, __LINE__) = \
      ::mannequin::bench::RegisterBaseline(::mannequin::bench::BaselinePair __VA_ARGS__)
