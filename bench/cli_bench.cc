// The CLI as a batch uses it: one process per step. Baselines: the same commands with OpenCV's
// imgcodecs and videoio preloaded into every process (LD_PRELOAD), which is what each start
// cost while the CLI linked them (before PNGs went through zlib and video through a plugin).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "batch/runner.h"
#include "bench/baselines.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using bench::Clock;

// Runs the CLI as the batch runner does, `state.iterations()` times; the baseline preloads
// imgcodecs and videoio into each child through the environment it inherits.
void Spawn(benchmark::State& state, const std::vector<std::string>& args, bool preload_codecs) {
  if (preload_codecs) {
    setenv("LD_PRELOAD", MANNEQUIN_OPENCV_IMGCODECS ":" MANNEQUIN_OPENCV_VIDEOIO, 1);
  }
  for (auto _ : state) {
    if (RunProcess(MANNEQUIN_BIN, args, "/dev/null") != 0) {
      state.SkipWithError("the command failed");
      break;
    }
  }
  if (preload_codecs) unsetenv("LD_PRELOAD");
}

void BM_CliStart(benchmark::State& s) { Spawn(s, {"--version"}, false); }
void BM_CliStartLoadingCodecs(benchmark::State& s) { Spawn(s, {"--version"}, true); }
BENCHMARK(BM_CliStart)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CliStartLoadingCodecs)->Unit(benchmark::kMillisecond)->UseRealTime();
MANNEQUIN_BASELINE({"CLI start (`mannequin --version`)", "BM_CliStart/real_time",
                    "BM_CliStartLoadingCodecs/real_time", Clock::kReal, 1.0, ""});

const std::string kDemoOut = (fs::temp_directory_path() / "mannequin_bench_demo").string();
void BM_Demo(benchmark::State& s) { Spawn(s, {"demo", "--out", kDemoOut, "--force"}, false); }
void BM_DemoLoadingCodecs(benchmark::State& s) {
  Spawn(s, {"demo", "--out", kDemoOut, "--force"}, true);
}
BENCHMARK(BM_Demo)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
BENCHMARK(BM_DemoLoadingCodecs)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);
// Since session 12 the steps are forks of the demo's process: the baseline's preloaded codecs
// are loaded once, not per step, so this ratio no longer measures the start-up saved.
MANNEQUIN_BASELINE({"`mannequin demo` (6 steps, forks of one CLI)",
                    "BM_Demo/iterations:5/real_time", "BM_DemoLoadingCodecs/iterations:5/real_time",
                    Clock::kReal, 1.0, ""});

// bench/batch20.yaml: 4 subjects x 5 motions (real data from ../shared/data), every step.
void Batch20(benchmark::State& state, bool preload) {
  const std::string manifest = std::string(MANNEQUIN_SOURCE_DIR) + "/bench/batch20.yaml";
  if (!fs::exists(std::string(MANNEQUIN_SOURCE_DIR) + "/../shared/data/cmu/131_01.bvh")) {
    state.SkipWithError("../shared/data is missing (bench/batch20.yaml uses it)");
    return;
  }
  const std::string jobs = std::to_string(std::max(1u, std::thread::hardware_concurrency()));
  Spawn(state, {"batch", manifest, "-j", jobs, "--force"}, preload);
}
void BM_Batch20(benchmark::State& s) { Batch20(s, false); }
void BM_Batch20LoadingCodecs(benchmark::State& s) { Batch20(s, true); }
BENCHMARK(BM_Batch20)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_Batch20LoadingCodecs)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
MANNEQUIN_BASELINE({"`mannequin batch bench/batch20.yaml` (20 jobs, 115 steps, -j cores)",
                    "BM_Batch20/iterations:1/real_time",
                    "BM_Batch20LoadingCodecs/iterations:1/real_time", Clock::kReal, 1.0, ""});

}  // namespace
}  // namespace mannequin
