// `ik` (calib/inverse_kinematics.h) on the fixture walk: the full-body template (51 DOFs),
// 201 frames of fixtures/dh/walking.angles through forward kinematics with 2 mm noise on every
// control point. Baseline: calibrate's per-frame posture fit (calib/link_lengths.h: a posture
// per frame, the lengths shared, as `calibrate --targets --frames`) on 10 of the frames,
// scaled to the 201.
#include <benchmark/benchmark.h>

#include <random>

#include "bench/baselines.h"
#include "calib/inverse_kinematics.h"
#include "calib/link_lengths.h"
#include "io/model/dh_model_file.h"
#include "io/model/joint_angle_history_file.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {
namespace {

constexpr int kBaselineFrames = 10;

struct IkFixture {
  DhModel model = ReadDhModel(std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/full_body.yaml");
  ControlPointSeries series = [this] {
    const JointAngleHistory history = ReadJointAngleHistory(
        std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/walking.angles", model);
    ControlPointSeries out;
    out.point_count = kControlPointCount;
    std::vector<RigidTransform<double>> frames(model.dofs.size());
    std::mt19937 rng(11);
    std::normal_distribution<double> noise(0.0, 0.002 / std::sqrt(3.0));
    for (int s = 0; s < history.StepCount(); ++s) {
      ComputeDofFrames<double>(model, history.Step(s), nullptr, nullptr, frames.data());
      for (int n = 1; n <= kControlPointCount; ++n) {
        const DhControlPoint* p = model.FindControlPoint(ControlPointName(n));
        out.points.push_back(ControlPointInScan(model, frames.data(), *p) +
                             Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
      }
    }
    return out;
  }();
  std::vector<IkFrameTargets> targets = IkTargetsOfSeries(series);
};

const IkFixture& Fixture() {
  static const IkFixture fixture;
  return fixture;
}

void BM_IkWalk(benchmark::State& state) {
  const IkFixture& f = Fixture();
  double rms = 0.0;
  for (auto _ : state) {
    const IkResult result = SolveInverseKinematics(f.model, f.targets);
    rms = result.rms;
    benchmark::DoNotOptimize(result.history.values.data());
  }
  state.counters["joint_rms_mm"] = rms * 1e3;
  state.counters["frames_per_s"] = benchmark::Counter(
      static_cast<double>(f.targets.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_IkWalk)->Unit(benchmark::kMillisecond);

void BM_CalibratePostureWalk(benchmark::State& state) {
  const IkFixture& f = Fixture();
  ControlPointSeries some = f.series;
  some.points.resize(static_cast<size_t>(kBaselineFrames) * some.point_count);
  const CalibrationTargets targets = TargetsOfSeries(some);
  LinkLengthOptions options;
  options.loss.kind = RobustLoss::kCauchy;  // as calibrate --targets over several frames
  for (auto _ : state) {
    const LinkLengthResult result =
        CalibrateLinkLengths(f.model, *f.model.calibration, targets, options);
    benchmark::DoNotOptimize(result.rms);
  }
}
BENCHMARK(BM_CalibratePostureWalk)->Unit(benchmark::kMillisecond);
MANNEQUIN_BASELINE({"ik, 201 walk frames, 51 DOFs, vs calibrate's per-frame posture fit",
                    "BM_IkWalk", "BM_CalibratePostureWalk", bench::Clock::kCpu,
                    201.0 / kBaselineFrames, ">= 1,000 frames/s (201 frames < 201 ms)"});

}  // namespace
}  // namespace mannequin
