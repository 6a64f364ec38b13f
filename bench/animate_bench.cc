// Rigid three-point-frame animation (retarget/animator.h) on a scan-sized mannequin (~115k
// nodes, ~230k polygons) over 1000 steps, beside the memory-bound reference: a naive single
// loop applying one 3x3 matrix plus translation to the same 3 x N arrays. Also the time to
// write the animated .glb (1000 steps) and the OBJ sequence.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>

#include "bench/baselines.h"
#include "body/body_model.h"
#include "body/synth_mannequin.h"
#include "io/mesh/animation_export.h"
#include "retarget/animator.h"
#include "workflows/animator_frames.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;

constexpr int kBenchSteps = 1000;

// The synthetic mannequin at scan resolution, walking-like motion: every group turns about
// its proximal joint by a few degrees per step (a kinematic tree, so the joint control points
// agree between neighbouring groups).
struct BenchAnimation {
  std::vector<std::string> names;
  std::vector<BodySegment> parts;
  std::vector<std::vector<Eigen::Vector3d>> nodes;
  ControlPointSeries data;
  std::unique_ptr<RigidAnimator> animator;
  long polygons = 0;
  long triangles = 0;  // quads count twice
};

std::unique_ptr<BenchAnimation> MakeBenchAnimation(const SynthOptions& synth, int steps) {
  auto b = std::make_unique<BenchAnimation>();
  const SyntheticMannequin m = GenerateSyntheticMannequin(synth);
  for (int i = 0; i < kSegmentCount; ++i) {
    BodySegment s = m.segments[i];
    s.mesh = s.WorldMesh();
    b->nodes.push_back(s.mesh.nodes);
    b->polygons += static_cast<long>(s.mesh.polygons.size());
    for (const Polygon& p : s.mesh.polygons) b->triangles += p.size == 4 ? 2 : 1;
    b->parts.push_back(std::move(s));
    b->names.emplace_back(kSegmentNames[i]);
  }
  const auto& neutral = m.joints.neutral_control_points;
  auto cp = [&](std::string_view name) { return neutral[*ControlPointNumber(name) - 1]; };
  b->data.point_count = kControlPointCount;
  for (int s = 0; s < steps; ++s) {
    const double phase = 2 * std::numbers::pi * s / 100.0;  // one gait cycle per 100 steps
    auto about = [&](const Eigen::Vector3d& pivot, double angle, const Eigen::Vector3d& axis) {
      const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
      return RigidTransform<double>{r, pivot - r * pivot};
    };
    const Eigen::Vector3d lateral = Eigen::Vector3d::UnitY();
    RigidTransform<double> pelvis{Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.012 * s, 0, 0)};
    std::array<RigidTransform<double>, kGroupCount> g;
    g[1] = pelvis;
    g[0] = pelvis * about(cp("pelvis_torso"), 0.05 * std::sin(phase), lateral);
    const double swing[2] = {0.4 * std::sin(phase), -0.4 * std::sin(phase)};
    for (int side = 0; side < 2; ++side) {
      const std::string prefix = side == 0 ? "right_" : "left_";
      g[2 + side] = g[0] * about(cp(prefix + "shoulder"), -swing[side], Eigen::Vector3d::UnitX());
      g[4 + side] = g[2 + side] *
                    about(cp(prefix + "elbow"), 0.2 + 0.2 * swing[side], Eigen::Vector3d::UnitZ());
      g[6 + side] = pelvis * about(cp(prefix + "hip"), swing[side], lateral);
      g[8 + side] =
          g[6 + side] * about(cp(prefix + "knee"),
                              0.3 * (1 + std::sin(phase + side * std::numbers::pi)), lateral);
    }
    std::array<int, kControlPointCount> mover{};
    mover.fill(-1);
    for (int k = 0; k < kGroupCount; ++k)
      for (int number : kGroups[k].control_points)
        if (mover[number - 1] < 0) mover[number - 1] = k;
    std::vector<Eigen::Vector3d> points(kControlPointCount);
    for (int i = 0; i < kControlPointCount; ++i) points[i] = g[mover[i]] * neutral[i];
    b->data.AppendStep(points);
  }
  std::vector<AnimatedPart> animated;
  for (int i = 0; i < kSegmentCount; ++i)
    animated.push_back({b->names[i], b->parts[i].control_points, b->nodes[i]});
  b->animator = std::make_unique<RigidAnimator>(animated, b->data);
  return b;
}

// ~115k nodes, ~230k triangles (quads count twice; see the counters).
SynthOptions ScanResolution() {
  SynthOptions synth;
  synth.loop_nodes = 128;
  synth.ring_spacing = 0.0055;
  synth.annulus_rings = 6;
  return synth;
}

const BenchAnimation& ScanAnimation() {
  static const auto animation = MakeBenchAnimation(ScanResolution(), kBenchSteps);
  return *animation;
}

void SetCounters(benchmark::State& state, const BenchAnimation& b, int steps) {
  const double updates = double(b.animator->NodeCount()) * steps;
  state.counters["nodes"] = b.animator->NodeCount();
  state.counters["polygons"] = double(b.polygons);
  state.counters["triangles"] = double(b.triangles);
  state.counters["node_updates_per_s"] =
      benchmark::Counter(updates, benchmark::Counter::kIsIterationInvariantRate);
}

// The animator: every used step posed into one reused 3 x N matrix.
void BM_AnimatorPose1000Steps(benchmark::State& state) {
  const BenchAnimation& b = ScanAnimation();
  Eigen::Matrix3Xd positions(3, b.animator->NodeCount());
  for (auto _ : state) {
    for (int k = 0; k < b.animator->StepCount(); ++k) {
      b.animator->Pose(k, positions);
      benchmark::DoNotOptimize(positions.data());
      benchmark::ClobberMemory();
    }
  }
  SetCounters(state, b, b.animator->StepCount());
}
BENCHMARK(BM_AnimatorPose1000Steps)->Unit(benchmark::kMillisecond)->UseRealTime();

// Baseline: one thread, one loop over the same arrays, one 3x3 + translation per step.
void BM_NaiveKernel1000Steps(benchmark::State& state) {
  const BenchAnimation& b = ScanAnimation();
  const Eigen::Matrix3Xd& local = b.animator->LocalCoordinates();
  Eigen::Matrix3Xd positions(3, local.cols());
  std::vector<Eigen::Matrix3d> rotations(kBenchSteps);
  std::vector<Eigen::Vector3d> translations(kBenchSteps);
  for (int k = 0; k < kBenchSteps; ++k) {
    rotations[k] = Eigen::AngleAxisd(0.001 * k, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    translations[k] = Eigen::Vector3d(0.001 * k, 0, 0);
  }
  const long n = local.cols();
  for (auto _ : state) {
    for (int k = 0; k < kBenchSteps; ++k) {
      const Eigen::Matrix3d& r = rotations[k];
      const Eigen::Vector3d& t = translations[k];
      const double* in = local.data();
      double* out = positions.data();
      for (long i = 0; i < n; ++i) {
        const double x = in[3 * i], y = in[3 * i + 1], z = in[3 * i + 2];
        out[3 * i] = t.x() + r(0, 0) * x + r(0, 1) * y + r(0, 2) * z;
        out[3 * i + 1] = t.y() + r(1, 0) * x + r(1, 1) * y + r(1, 2) * z;
        out[3 * i + 2] = t.z() + r(2, 0) * x + r(2, 1) * y + r(2, 2) * z;
      }
      benchmark::DoNotOptimize(positions.data());
      benchmark::ClobberMemory();
    }
  }
  SetCounters(state, b, kBenchSteps);
}
BENCHMARK(BM_NaiveKernel1000Steps)->Unit(benchmark::kMillisecond)->UseRealTime();
MANNEQUIN_BASELINE({"animator, 1000 steps of 118,594 nodes, vs the naive memory-bound loop",
                    "BM_AnimatorPose1000Steps/real_time", "BM_NaiveKernel1000Steps/real_time",
                    bench::Clock::kReal, 1.0, ">= 0.5"});

std::uintmax_t WriteAndMeasure(benchmark::State& state, const BenchAnimation& b,
                               AnimationFormat format, const std::string& tag) {
  const fs::path dir = fs::temp_directory_path() / ("mannequin_bench_" + tag);
  AnimationExportOptions options;
  options.format = format;
  options.show_progress = false;
  std::uintmax_t bytes = 0;
  for (auto _ : state) {
    fs::remove_all(dir);
    bytes = WriteAnimation(dir.string(), AnimatorFrames(*b.animator), b.parts, options).bytes;
  }
  fs::remove_all(dir);
  state.counters["MB_written"] = double(bytes) / 1e6;
  state.counters["steps"] = b.animator->StepCount();
  return bytes;
}

// The .glb of 1000 steps at scan resolution (meshes once, 2 x 1000 keyframes per part).
void BM_WriteGlb1000Steps(benchmark::State& state) {
  const BenchAnimation& b = ScanAnimation();
  WriteAndMeasure(state, b, AnimationFormat::kGltf, "glb");
  state.counters["nodes"] = b.animator->NodeCount();
}
BENCHMARK(BM_WriteGlb1000Steps)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

// The OBJ sequence: 1000 steps at scan resolution would be ~10 GB, so the scan-sized mesh
// writes 10 steps (per-step cost; x100 for 1000 steps) and the fixture-resolution mannequin
// writes all 1000 steps.
void BM_WriteObjSequenceScan10Steps(benchmark::State& state) {
  static const auto b = MakeBenchAnimation(ScanResolution(), 10);
  WriteAndMeasure(state, *b, AnimationFormat::kObj, "obj_scan");
  state.counters["nodes"] = b->animator->NodeCount();
}
BENCHMARK(BM_WriteObjSequenceScan10Steps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
MANNEQUIN_BASELINE({"1000 steps at scan resolution: .glb vs an OBJ sequence (10 steps x 100)",
                    "BM_WriteGlb1000Steps/iterations:1/real_time",
                    "BM_WriteObjSequenceScan10Steps/iterations:1/real_time", bench::Clock::kReal,
                    100.0, ""});

void BM_WriteObjSequenceFixture1000Steps(benchmark::State& state) {
  static const auto b = MakeBenchAnimation(SynthOptions{}, kBenchSteps);
  WriteAndMeasure(state, *b, AnimationFormat::kObj, "obj_fixture");
  state.counters["nodes"] = b->animator->NodeCount();
}
BENCHMARK(BM_WriteObjSequenceFixture1000Steps)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace mannequin
