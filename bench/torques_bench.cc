// Clothing loads through the kinematics (retarget/contact_loads.h): generalised forces on the
// 51 DOFs of the fixture skeleton from a force on every node of a scan-sized mannequin
// (~118k nodes) at each of 1000 frames, against the rigid animation of the same nodes over
// the same frames in the same run (the step a contact model runs beside). Also the node
// velocities of that animation (retarget/node_rates.h).
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "bench/baselines.h"
#include "body/body_model.h"
#include "body/synth_mannequin.h"
#include "io/model/dh_model_file.h"
#include "retarget/animator.h"
#include "retarget/contact_loads.h"
#include "retarget/dh_control_points.h"
#include "retarget/node_rates.h"

namespace mannequin {
namespace {

constexpr int kFrames = 1000;

struct TorqueBench {
  DhModel model;
  JointAngleHistory history;
  std::vector<BodySegment> segments;
  ControlPointSeries motion;
  std::unique_ptr<ContactBody> body;
  std::unique_ptr<RigidAnimator> animator;
  std::vector<NodalForce> forces;  // one force on every node, applied at every frame
};

const TorqueBench& Bench() {
  static const std::unique_ptr<TorqueBench> bench = [] {
    auto b = std::make_unique<TorqueBench>();
    b->model = ReadDhModelFile(std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/full_body.yaml");
    // A smooth motion: every DOF a sine of its own phase (1 Hz, 0.2 rad / 2 cm), 100 Hz.
    const int n = b->model.DofCount();
    b->history.dof_count = n;
    for (int k = 0; k < kFrames; ++k) {
      for (int i = 0; i < n; ++i) {
        const double amplitude = b->model.dofs[i].type == DofType::kPrismatic ? 0.02 : 0.2;
        b->history.values.push_back(amplitude * std::sin(2 * std::numbers::pi * k / 100.0 + i));
      }
    }
    SynthOptions synth;  // scan resolution, as bench/animate_bench.cc: ~118k nodes
    synth.loop_nodes = 128;
    synth.ring_spacing = 0.0055;
    synth.annulus_rings = 6;
    const SyntheticMannequin m = GenerateSyntheticMannequin(synth);
    std::vector<AnimatedPart> parts;
    for (int s = 0; s < kSegmentCount; ++s) {
      BodySegment segment = m.segments[s];
      segment.mesh = segment.WorldMesh();
      b->segments.push_back(std::move(segment));
    }
    for (int s = 0; s < kSegmentCount; ++s)
      parts.push_back({std::string(kSegmentNames[s]), b->segments[s].control_points,
                       b->segments[s].mesh.nodes});
    b->motion = DhControlPoints(b->model, b->history).series;
    b->body = std::make_unique<ContactBody>(b->segments, b->motion);
    b->animator = std::make_unique<RigidAnimator>(parts, b->motion);
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int s = 0; s < kSegmentCount; ++s) {
      for (int i = 0; i < static_cast<int>(b->segments[s].mesh.nodes.size()); ++i)
        b->forces.push_back({0, s, i, Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 1e-3});
    }
    return b;
  }();
  return *bench;
}

void SetCounters(benchmark::State& state, const TorqueBench& b) {
  state.counters["nodes"] = static_cast<double>(b.forces.size());
  state.counters["frames"] = kFrames;
  state.counters["node_frames_per_s"] = benchmark::Counter(
      double(b.forces.size()) * kFrames, benchmark::Counter::kIsIterationInvariantRate);
}

// tau per frame for every DOF, power and work: the whole `torques` computation after reading.
void BM_TorquesEveryNode1000Frames(benchmark::State& state) {
  const TorqueBench& b = Bench();
  const std::span<const NodalForce> forces(b.forces);
  for (auto _ : state) {
    const ContactTorques t =
        ComputeContactTorques(b.model, b.history, *b.body, [&](int) { return forces; });
    benchmark::DoNotOptimize(t.work.data());
  }
  SetCounters(state, b);
}
BENCHMARK(BM_TorquesEveryNode1000Frames)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Baseline: posing the same nodes at the same 1000 frames (the animation itself).
void BM_AnimateSameNodes1000Frames(benchmark::State& state) {
  const TorqueBench& b = Bench();
  Eigen::Matrix3Xd positions(3, b.animator->NodeCount());
  for (auto _ : state) {
    for (int k = 0; k < b.animator->StepCount(); ++k) {
      b.animator->Pose(k, positions);
      benchmark::DoNotOptimize(positions.data());
      benchmark::ClobberMemory();
    }
  }
  SetCounters(state, b);
}
BENCHMARK(BM_AnimateSameNodes1000Frames)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Node velocities of the same animation, every frame (twists, then v = v_O + w x r).
void BM_NodeVelocities1000Frames(benchmark::State& state) {
  const TorqueBench& b = Bench();
  Eigen::Matrix3Xd velocities(3, b.animator->NodeCount());
  for (auto _ : state) {
    const NodeRates rates(*b.animator, b.motion);
    for (int k = 0; k < b.animator->StepCount(); ++k) {
      rates.Velocities(k, velocities);
      benchmark::DoNotOptimize(velocities.data());
      benchmark::ClobberMemory();
    }
  }
  SetCounters(state, b);
}
BENCHMARK(BM_NodeVelocities1000Frames)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Wall time (the target's clock) and, beside it, the CPU of every thread of the process: on a
// machine shared by other work the wall ratio of two threaded loops is whatever share of the
// cores each got, the CPU ratio is the work's.
MANNEQUIN_BASELINE({"torques, a force on each of ~118k nodes x 1000 frames, vs animating them",
                    "BM_TorquesEveryNode1000Frames/process_time/real_time",
                    "BM_AnimateSameNodes1000Frames/process_time/real_time", bench::Clock::kReal,
                    1.0, ">= 0.5 (at most 2x the animation)"});
MANNEQUIN_BASELINE({"torques vs animating, by CPU (all threads)",
                    "BM_TorquesEveryNode1000Frames/process_time/real_time",
                    "BM_AnimateSameNodes1000Frames/process_time/real_time", bench::Clock::kCpu, 1.0,
                    "-"});
MANNEQUIN_BASELINE({"node velocities, ~118k nodes x 1000 frames, vs animating them",
                    "BM_NodeVelocities1000Frames/process_time/real_time",
                    "BM_AnimateSameNodes1000Frames/process_time/real_time", bench::Clock::kReal,
                    1.0, ">= 0.67 (at most 1.5x the animation)"});
MANNEQUIN_BASELINE({"node velocities vs animating, by CPU (all threads)",
                    "BM_NodeVelocities1000Frames/process_time/real_time",
                    "BM_AnimateSameNodes1000Frames/process_time/real_time", bench::Clock::kCpu, 1.0,
                    "-"});

}  // namespace
}  // namespace mannequin
