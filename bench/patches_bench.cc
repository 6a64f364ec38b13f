// Joint patches through a motion (body/patches.h, SPEC 6.6, issue 13) on the synthetic fixture
// mannequin: GeneratePatches with a 120-frame walking-like motion (hips +-25 degrees, knees
// 0-60, shoulders +-20, elbows 0-45, about the fixture's true joint centres), i.e.
// PlaceThroughMotion of all 16 patches (12 candidate centres each, fitted and scored, then the
// best fitted on every frame). Baseline: the same patches only shrunk about SPEC 6.6's centres
// (`--no-placement`, FitUnderSkinThroughMotion once per patch). Counters: frames, patches.
// And the queries both spend their time in, on the fixture's torso (open loops, caps):
// SurfaceIndex (a box hierarchy) against the brute-force DistanceToSurface and RayCrossings
// over every face, the same answers bit for bit (tests/body/skin_surface_test.cc).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "bench/baselines.h"
#include "body/distance_grid.h"
#include "body/patches.h"
#include "body/skin_surface.h"
#include "body/synth_mannequin.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

constexpr int kFrames = 120;

const SyntheticMannequin& Body() {
  static const SyntheticMannequin body = GenerateSyntheticMannequin();
  return body;
}

// Each limb swung about its proximal joint's true centre (y is lateral on the fixture), the
// distal group carried by the proximal one.
GroupMotion WalkOf(const SyntheticMannequin& body, int frames = kFrames) {
  const auto& centres = body.joints.joint_centres;
  auto about = [&](int joint, double degrees) {
    const Eigen::Matrix3d r =
        Eigen::AngleAxisd(degrees * std::numbers::pi / 180.0, Vector3d::UnitY()).toRotationMatrix();
    return RigidTransform<double>{r, centres[joint] - r * centres[joint]};
  };
  GroupMotion m;
  for (int k = 0; k < frames; ++k) {
    const double phase = 2.0 * std::numbers::pi * k / frames;
    std::array<RigidTransform<double>, kGroupCount> pose;
    for (int side = 0; side < 2; ++side) {
      const double s = side == 0 ? 1.0 : -1.0, swing = std::sin(phase) * s;
      const double bend = 0.5 * (1.0 - std::cos(phase + side * std::numbers::pi));
      const int hip = side == 0 ? kRightHipJoint : kLeftHipJoint;
      const int knee = side == 0 ? kRightKneeJoint : kLeftKneeJoint;
      const int shoulder = side == 0 ? kRightShoulderJoint : kLeftShoulderJoint;
      const int elbow = side == 0 ? kRightElbowJoint : kLeftElbowJoint;
      const int upper_leg = side == 0 ? kRightUpperLegGroup : kLeftUpperLegGroup;
      const int lower_leg = side == 0 ? kRightLowerLegGroup : kLeftLowerLegGroup;
      const int upper_arm = side == 0 ? kRightUpperArmGroup : kLeftUpperArmGroup;
      const int lower_arm = side == 0 ? kRightLowerArmGroup : kLeftLowerArmGroup;
      pose[upper_leg] = about(hip, 25.0 * swing);
      pose[lower_leg] = pose[upper_leg] * about(knee, -60.0 * bend);
      pose[upper_arm] = about(shoulder, -20.0 * swing);
      pose[lower_arm] = pose[upper_arm] * about(elbow, 45.0 * bend);
    }
    m.world_from_rest.push_back(pose);
  }
  return m;
}
const GroupMotion& Walk() {
  static const GroupMotion motion = WalkOf(Body());
  return motion;
}

void RunPatches(benchmark::State& state, bool place) {
  PatchOptions options;
  options.place_through_motion = place;
  std::size_t patches = 0;
  for (auto _ : state) {
    const std::vector<JointPatch> p = GeneratePatches(Body().segments, options, nullptr, &Walk());
    patches = p.size();
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["frames"] = kFrames;
  state.counters["patches"] = static_cast<double>(patches);
}

void BM_PlaceThroughMotion(benchmark::State& state) { RunPatches(state, true); }
void BM_ShrinkThroughMotionBaseline(benchmark::State& state) { RunPatches(state, false); }

// Wall time: the fit runs on threads (body/patches.cc, ForEachIndex), which a CPU clock of the
// main thread would not count.
BENCHMARK(BM_PlaceThroughMotion)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ShrinkThroughMotionBaseline)->Unit(benchmark::kMillisecond)->UseRealTime();
// The same at scan resolution (the animation benchmarks' body: 128 nodes per edge loop, 5.5 mm
// rings; ~117k polygons), placed, once.
// state.range(0): the walk's frames (120, or 994 as CMU 131_01, issue 27).
void BM_PlaceThroughMotionScanResolution(benchmark::State& state) {
  SynthOptions synth;
  synth.loop_nodes = 128;
  synth.ring_spacing = 0.0055;
  synth.annulus_rings = 6;
  const SyntheticMannequin body = GenerateSyntheticMannequin(synth);
  const int frames = static_cast<int>(state.range(0));
  const GroupMotion walk = WalkOf(body, frames);
  std::size_t polygons = 0;
  for (const BodySegment& s : body.segments) polygons += s.mesh.polygons.size();
  for (auto _ : state) {
    const std::vector<JointPatch> p = GeneratePatches(body.segments, {}, nullptr, &walk);
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["frames"] = frames;
  state.counters["polygons"] = static_cast<double>(polygons);
}
BENCHMARK(BM_PlaceThroughMotionScanResolution)
    ->Arg(kFrames)
    ->Arg(994)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
MANNEQUIN_BASELINE({"16 patches through 120 frames: placed (12 candidates each) vs shrunk only",
                    "BM_PlaceThroughMotion/real_time", "BM_ShrinkThroughMotionBaseline/real_time",
                    bench::Clock::kReal, 1.0, ""});

// 1000 query points (and rays to another such point) in the torso's box, fixed seed.
struct Queries {
  ClosedSkin solid;
  std::vector<Vector3d> points, directions;
};
const Queries& TorsoQueries() {
  static const Queries q = [] {
    Queries q;
    q.solid = CloseSkin(Body().segments[*SegmentIndex("torso")].WorldMesh());
    Eigen::AlignedBox3d box;
    for (const auto& t : q.solid.skin) {
      for (const Vector3d& p : t) box.extend(p);
    }
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    auto point = [&] {
      return Vector3d(
          box.center() +
          0.6 * Vector3d(unit(random), unit(random), unit(random)).cwiseProduct(box.sizes()));
    };
    for (int i = 0; i < 1000; ++i) {
      q.points.push_back(point());
      q.directions.push_back(point() - q.points.back());
    }
    return q;
  }();
  return q;
}

void BM_SurfaceDistanceIndexed(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  const SurfaceIndex index(q.solid);
  for (auto _ : state) {
    for (const Vector3d& p : q.points) benchmark::DoNotOptimize(index.Distance(p));
  }
  state.counters["faces"] = static_cast<double>(q.solid.skin.size() + q.solid.caps.size());
}
void BM_SurfaceDistanceBruteForceBaseline(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  for (auto _ : state) {
    for (const Vector3d& p : q.points) benchmark::DoNotOptimize(DistanceToSurface(q.solid, p));
  }
}
void BM_RayCrossingsIndexed(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  const SurfaceIndex index(q.solid);
  for (auto _ : state) {
    for (std::size_t i = 0; i < q.points.size(); ++i)
      benchmark::DoNotOptimize(index.Crossings(q.points[i], q.directions[i], 1.0).size());
  }
}
void BM_RayCrossingsBruteForceBaseline(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  for (auto _ : state) {
    for (std::size_t i = 0; i < q.points.size(); ++i)
      benchmark::DoNotOptimize(RayCrossings(q.solid, q.points[i], q.directions[i], 1.0).size());
  }
}

// The walks' distance query (body/patches.cc, NearerWithin): 1000 points outside the torso
// within 1.5 tolerances of its skin, as the re-anchoring walks ask them, read from the torso's
// DistanceGrid (the patch fit's spacing and reach; its nodes measured in the first pass, as a
// fit measures them on first use) vs SurfaceIndex::DistanceWithin the same reach.
constexpr double kWalkTolerance = 0.005;  // m, PatchOptions::skin_tolerance's default
const std::vector<Vector3d>& NearTorsoPoints() {
  static const std::vector<Vector3d> points = [] {
    const Queries& q = TorsoQueries();
    const SurfaceIndex index(q.solid);
    std::mt19937 random(13);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<Vector3d> near;
    while (near.size() < 1000) {
      const auto& face = q.solid.skin[random() % q.solid.skin.size()];
      const Vector3d u(unit(random), unit(random), unit(random));
      const Vector3d p = face[0] + 0.75 * kWalkTolerance * std::abs(unit(random)) * u.normalized();
      if (!index.Inside(p)) near.push_back(p);
    }
    return near;
  }();
  return points;
}
void BM_WalkDistanceGrid(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  const SurfaceIndex index(q.solid);
  const DistanceGrid grid(index, q.solid.box, kPatchGridSpacingPerTolerance * kWalkTolerance,
                          kPatchGridReachPerTolerance * kWalkTolerance);
  for (const Vector3d& p : NearTorsoPoints()) benchmark::DoNotOptimize(grid.Distance(p));
  for (auto _ : state) {
    for (const Vector3d& p : NearTorsoPoints()) benchmark::DoNotOptimize(grid.Distance(p));
  }
}
void BM_WalkDistanceIndexedBaseline(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  const SurfaceIndex index(q.solid);
  const double within = kPatchGridReachPerTolerance * kWalkTolerance;
  for (auto _ : state) {
    for (const Vector3d& p : NearTorsoPoints())
      benchmark::DoNotOptimize(index.DistanceWithin(p, within));
  }
}
BENCHMARK(BM_WalkDistanceGrid)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WalkDistanceIndexedBaseline)->Unit(benchmark::kMicrosecond);
MANNEQUIN_BASELINE({"the walks' distance, 1000 points near the torso: DistanceGrid vs SurfaceIndex",
                    "BM_WalkDistanceGrid", "BM_WalkDistanceIndexedBaseline", bench::Clock::kCpu,
                    1.0, "within 0.15 spacing of the exact distance"});

// The inside test: the hierarchical winding number (SurfaceIndex::Inside) vs the exact sum over
// every face (IsInside), the same 1000 points (the same answers off the surface,
// SkinSurface.FastWindingNumberAgreesWithTheExactSum).
void BM_InsideIndexed(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  const SurfaceIndex index(q.solid);
  for (auto _ : state) {
    for (const Vector3d& p : q.points) benchmark::DoNotOptimize(index.Inside(p));
  }
}
void BM_InsideEveryFaceBaseline(benchmark::State& state) {
  const Queries& q = TorsoQueries();
  for (auto _ : state) {
    for (const Vector3d& p : q.points) benchmark::DoNotOptimize(IsInside(q.solid, p));
  }
}

BENCHMARK(BM_InsideIndexed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_InsideEveryFaceBaseline)->Unit(benchmark::kMicrosecond);
MANNEQUIN_BASELINE({"inside the torso, 1000 points: fast winding number vs every face",
                    "BM_InsideIndexed", "BM_InsideEveryFaceBaseline", bench::Clock::kCpu, 1.0,
                    "same answers off the surface"});
BENCHMARK(BM_SurfaceDistanceIndexed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SurfaceDistanceBruteForceBaseline)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RayCrossingsIndexed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RayCrossingsBruteForceBaseline)->Unit(benchmark::kMicrosecond);
MANNEQUIN_BASELINE({"distance to the torso's surface, 1000 points: SurfaceIndex vs every face",
                    "BM_SurfaceDistanceIndexed", "BM_SurfaceDistanceBruteForceBaseline",
                    bench::Clock::kCpu, 1.0, "same answers"});
MANNEQUIN_BASELINE({"ray crossings of the torso, 1000 rays: SurfaceIndex vs every face",
                    "BM_RayCrossingsIndexed", "BM_RayCrossingsBruteForceBaseline",
                    bench::Clock::kCpu, 1.0, "same answers"});

}  // namespace
}  // namespace mannequin
