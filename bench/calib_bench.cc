// `align` solve (calib/alignment.h, SPEC 6.5) on the fixture mannequin's edge centroids: all
// ten groups, targets posed by known rotations (up to 40 degrees, fixed seed) with 2 mm noise.
// Baseline: the same problem started from the neutral posture instead of SPEC 6.5's
// closed-form sequence. Counters: Ceres iterations per solve. Target: < 20 ms per solve.
// (The calibrate solve has its own file, calibrate_bench.cc.)
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <numbers>
#include <random>

#include "bench/baselines.h"
#include "body/synth_mannequin.h"
#include "calib/alignment.h"

namespace mannequin {
namespace {

struct AlignFixture {
  ScanJoints scan;
  JointTargets targets;
};

// Targets: the fixture's true joint centres, every group turned by up to 40 degrees about
// its proximal joint (composed from the root outwards), the body turned and moved, noise.
const AlignFixture& Fixture() {
  static const AlignFixture fixture = [] {
    AlignFixture f;
    const SyntheticMannequin m = GenerateSyntheticMannequin();
    f.scan.centroid = m.joints.edge_centroids;
    std::mt19937 rng(29);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto rotation = [&] {
      const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
      return Eigen::AngleAxisd(u(rng) * 40.0 * std::numbers::pi / 180.0, axis).toRotationMatrix();
    };
    // A rough pose is enough for timing: align a rigid copy, then swing each limb chain.
    std::array<Eigen::Vector3d, kJointCount> c = m.joints.joint_centres;
    auto swing = [&](int pivot, std::initializer_list<int> distal) {
      const Eigen::Matrix3d r = rotation();
      for (int j : distal) c[j] = c[pivot] + r * (c[j] - c[pivot]);
    };
    swing(2, {4, 6});
    swing(3, {5, 7});
    swing(4, {6});
    swing(5, {7});
    swing(8, {10, 12});
    swing(9, {11, 13});
    swing(10, {12});
    swing(11, {13});
    const Eigen::Matrix3d root = rotation();
    std::normal_distribution<double> noise(0.0, 0.002);
    for (int j = 0; j < kJointCount; ++j) {
      f.targets[j] = root * c[j] + Eigen::Vector3d(0.4, -0.3, 0.05) +
                     Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    }
    return f;
  }();
  return fixture;
}

void RunAlign(benchmark::State& state, bool closed_form_start) {
  const AlignFixture& f = Fixture();
  AlignOptions options;
  options.closed_form_start = closed_form_start;
  int iterations = 0;
  double rms = 0.0;
  for (auto _ : state) {
    const AlignmentResult r = Align(f.scan, f.targets, options);
    iterations = r.solver.iterations;
    rms = r.final.rms;
    benchmark::DoNotOptimize(r.final.rms);
  }
  state.counters["ceres_iterations"] = iterations;
  state.counters["rms_mm"] = rms * 1000.0;
}

void BM_AlignTenGroups(benchmark::State& state) { RunAlign(state, true); }
void BM_AlignTenGroupsFromNeutralBaseline(benchmark::State& state) { RunAlign(state, false); }

BENCHMARK(BM_AlignTenGroups)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_AlignTenGroupsFromNeutralBaseline)->Unit(benchmark::kMillisecond);
MANNEQUIN_BASELINE({"align ten groups: closed-form start vs the neutral posture",
                    "BM_AlignTenGroups", "BM_AlignTenGroupsFromNeutralBaseline", bench::Clock::kCpu,
                    1.0, "< 20 ms per solve"});

}  // namespace
}  // namespace mannequin
