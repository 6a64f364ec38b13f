// `calibrate` solve (calib/link_lengths.h) on the fixture: full-body DH template (24 free
// lengths) against the synthetic mannequin's edge centroids. Baseline: the closed-form
// linear solve of the same equations (what the solver starts from).
#include <benchmark/benchmark.h>

#include "bench/baselines.h"
#include "body/synth_mannequin.h"
#include "calib/link_lengths.h"
#include "io/model/dh_model_file.h"

namespace mannequin {
namespace {

struct CalibrateFixture {
  DhModel model = ReadDhModel(std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/full_body.yaml");
  ScanJoints scan = [] {
    ScanJoints s;
    s.centroid = GenerateSyntheticMannequin().joints.edge_centroids;
    return s;
  }();
};

const CalibrateFixture& Fixture() {
  static const CalibrateFixture fixture;
  return fixture;
}

void BM_CalibrateLinkLengths(benchmark::State& state) {
  const CalibrateFixture& f = Fixture();
  int iterations = 0;
  for (auto _ : state) {
    const LinkLengthResult result = CalibrateLinkLengths(f.model, *f.model.calibration, f.scan);
    iterations = result.solver.iterations;
    benchmark::DoNotOptimize(result.rms);
  }
  state.counters["solver_iterations"] = iterations;
}
BENCHMARK(BM_CalibrateLinkLengths)->Unit(benchmark::kMillisecond);

void BM_ClosedFormLinkLengths(benchmark::State& state) {
  const CalibrateFixture& f = Fixture();
  for (auto _ : state) {
    benchmark::DoNotOptimize(ClosedFormLinkLengths(f.model, *f.model.calibration, f.scan));
  }
}
BENCHMARK(BM_ClosedFormLinkLengths)->Unit(benchmark::kMillisecond);
// A lower bound rather than a rival: the ratio is the price of the Ceres solve, its rank check
// and covariance over the linear solve it starts from.
MANNEQUIN_BASELINE({"calibrate link lengths vs its closed-form start", "BM_CalibrateLinkLengths",
                    "BM_ClosedFormLinkLengths", bench::Clock::kCpu, 1.0, "< 50 ms per solve"});

}  // namespace
}  // namespace mannequin
