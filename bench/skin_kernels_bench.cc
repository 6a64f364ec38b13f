// The inner kernels of the patch fit (issue 27), on the synthetic fixture's torso with queries
// shaped as the fit asks them (body/patches.cc):
// - the walks' neighbour crossings: segments of 74 mm (the mean cast of MakeHuman x CMU 131_01)
//   from 1000 points outside the torso within 3.75 mm of a skin face's centroid, by the index
//   walk (SurfaceIndex::Crossings) and over the faces near a segment 5 mm away
//   (FacesNearSegment once, CrossingsOfFaces), as a chunk of 8 frames asks them;
// - the grid's node measures: a fresh DistanceGrid (the fit's spacing and reach) asked the same
//   points, so that every node it reads is measured (FacesNear + DistanceWithinFaces), vs the
//   same points asked SurfaceIndex::DistanceWithin; and the same points asked again once their
//   nodes are measured (the walks' lookups).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "bench/baselines.h"
#include "body/distance_grid.h"
#include "body/patches.h"
#include "body/skin_surface.h"
#include "body/synth_mannequin.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

constexpr double kTolerance = 0.005;    // m, PatchOptions::skin_tolerance's default
constexpr double kCast = 0.074;         // m, a walk's mean neighbour cast (bench/README.md)
constexpr double kChunkRadius = 0.005;  // m, how far a ray moves through a chunk of frames

struct KernelQueries {
  ClosedSkin solid;
  SurfaceIndex index;
  std::vector<Vector3d> points, directions;  // near the skin; directions kCast long
  std::vector<std::vector<int>> near;        // FacesNearSegment of each segment
};
const KernelQueries& Queries() {
  static const KernelQueries q = [] {
    KernelQueries q;
    const SyntheticMannequin body = GenerateSyntheticMannequin();
    q.solid = CloseSkin(body.segments[*SegmentIndex("torso")].WorldMesh());
    q.index = SurfaceIndex(q.solid, false);
    const SurfaceIndex whole(q.solid);
    std::mt19937 random(27);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    while (q.points.size() < 1000) {
      const auto& face = q.solid.skin[random() % q.solid.skin.size()];
      const Vector3d u = Vector3d(unit(random), unit(random), unit(random)).normalized();
      const Vector3d p =
          (face[0] + face[1] + face[2]) / 3.0 + 0.75 * kTolerance * std::abs(unit(random)) * u;
      if (whole.Inside(p)) continue;
      q.points.push_back(p);
      q.directions.push_back(kCast *
                             Vector3d(unit(random), unit(random), unit(random)).normalized());
      q.near.emplace_back();
      q.index.FacesNearSegment(p, q.directions.back(), 1.0, kChunkRadius, q.near.back());
    }
    return q;
  }();
  return q;
}

void BM_WalkCrossingsIndexed(benchmark::State& state) {
  const KernelQueries& q = Queries();
  std::vector<SurfaceCrossing> crossings;
  for (auto _ : state) {
    for (std::size_t i = 0; i < q.points.size(); ++i) {
      q.index.Crossings(q.points[i], q.directions[i], 1.0, crossings);
      benchmark::DoNotOptimize(crossings.data());
    }
  }
}
void BM_WalkCrossingsOfNearFaces(benchmark::State& state) {
  const KernelQueries& q = Queries();
  std::vector<SurfaceCrossing> crossings;
  double faces = 0.0;
  for (const auto& n : q.near) faces += static_cast<double>(n.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < q.points.size(); ++i) {
      q.index.CrossingsOfFaces(q.points[i], q.directions[i], 1.0, q.near[i], crossings);
      benchmark::DoNotOptimize(crossings.data());
    }
  }
  state.counters["faces_per_ray"] = faces / static_cast<double>(q.near.size());
}
void BM_WalkFacesNearSegment(benchmark::State& state) {
  const KernelQueries& q = Queries();
  std::vector<int> faces;
  for (auto _ : state) {
    for (std::size_t i = 0; i < q.points.size(); ++i) {
      q.index.FacesNearSegment(q.points[i], q.directions[i], 1.0, kChunkRadius, faces);
      benchmark::DoNotOptimize(faces.data());
    }
  }
}
BENCHMARK(BM_WalkCrossingsIndexed)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WalkCrossingsOfNearFaces)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_WalkFacesNearSegment)->Unit(benchmark::kMicrosecond);
MANNEQUIN_BASELINE(
    {"the walks' neighbour casts, 1000 segments of 74 mm near the torso: over the "
     "faces near each (a chunk's list) vs the index walk",
     "BM_WalkCrossingsOfNearFaces", "BM_WalkCrossingsIndexed", bench::Clock::kCpu, 1.0,
     "the same crossings"});

void BM_GridNodesMeasured(benchmark::State& state) {
  const KernelQueries& q = Queries();
  for (auto _ : state) {
    const DistanceGrid grid(q.index, q.solid.box, kPatchGridSpacingPerTolerance * kTolerance,
                            kPatchGridReachPerTolerance * kTolerance);
    for (const Vector3d& p : q.points) benchmark::DoNotOptimize(grid.Distance(p));
  }
}
void BM_GridNodesIndexedBaseline(benchmark::State& state) {
  const KernelQueries& q = Queries();
  const double within = kPatchGridReachPerTolerance * kTolerance;
  for (auto _ : state) {
    for (const Vector3d& p : q.points) benchmark::DoNotOptimize(q.index.DistanceWithin(p, within));
  }
}
// The same points asked again of a grid whose nodes they need are measured: the walks' lookups.
void BM_GridLookups(benchmark::State& state) {
  const KernelQueries& q = Queries();
  const DistanceGrid grid(q.index, q.solid.box, kPatchGridSpacingPerTolerance * kTolerance,
                          kPatchGridReachPerTolerance * kTolerance);
  for (const Vector3d& p : q.points) benchmark::DoNotOptimize(grid.Distance(p));
  for (auto _ : state) {
    for (const Vector3d& p : q.points) benchmark::DoNotOptimize(grid.Distance(p));
  }
}
BENCHMARK(BM_GridLookups)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GridNodesMeasured)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_GridNodesIndexedBaseline)->Unit(benchmark::kMicrosecond);
MANNEQUIN_BASELINE(
    {"a fresh distance grid asked 1000 points near the torso (every node measured) "
     "vs the index asked the same points",
     "BM_GridNodesMeasured", "BM_GridNodesIndexedBaseline", bench::Clock::kCpu, 1.0, ""});

}  // namespace
}  // namespace mannequin
