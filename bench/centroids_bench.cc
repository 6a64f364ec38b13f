// Centroid resolution (SPEC 6.1): parse a legacy segment file, find its boundary loops and
// measure them, on generated open meshes of 2k, 32k and 230k quads (a raw scan has ~230,000
// polygons). Next to it, a QUADRATIC BASELINE written here only: all-pairs side matching as
// the method's own program does it (every side compared with every other side, then the
// boundary sides chained by searching all of them for the next one), run on the sizes where
// it finishes in reasonable time. Target: 230k polygons in < 100 ms including parsing.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "batch/runner.h"
#include "bench/baselines.h"
#include "body/edge_loops.h"
#include "io/atomic_file.h"
#include "io/legacy/segment_file.h"
#include "io/mesh/load_mesh.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

// An open tube (two boundary loops) of `around` x `rings` quads, radius 0.1 m, 1 m long, with
// an irregular radius so that the loops are not trivially symmetric.
BodySegment Tube(int around, int rings) {
  BodySegment seg;
  seg.title = "GENERATED TUBE";
  seg.control_points = {1, 2, 3};
  Mesh& mesh = seg.mesh;
  for (int j = 0; j <= rings; ++j) {
    for (int i = 0; i < around; ++i) {
      const double a = 2 * std::numbers::pi * i / around;
      const double r = 0.1 * (1 + 0.2 * std::sin(3 * a) + 0.1 * std::cos(7.0 * j / rings));
      mesh.nodes.emplace_back(r * std::cos(a), r * std::sin(a), static_cast<double>(j) / rings);
    }
  }
  mesh.NumberNodesSequentially();
  const auto id = [&](int i, int j) { return j * around + i % around; };
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < around; ++i) {
      Polygon p = Polygon::Quad(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      p.number = static_cast<int>(mesh.polygons.size()) + 1;
      mesh.polygons.push_back(p);
    }
  }
  return seg;
}

// Sizes: 2,000 = 50 x 40; 8,000 = 100 x 80; 32,000 = 200 x 160; 230,000 = 500 x 460. Each text is
// generated once, on first use.
const std::string& TubeText(int polygons) {
  switch (polygons) {
    case 2000: {
      static const std::string text = FormatSegmentFile(Tube(50, 40));
      return text;
    }
    case 8000: {
      static const std::string text = FormatSegmentFile(Tube(100, 80));
      return text;
    }
    case 32000: {
      static const std::string text = FormatSegmentFile(Tube(200, 160));
      return text;
    }
    default: {
      static const std::string text = FormatSegmentFile(Tube(500, 460));
      return text;
    }
  }
}

// The project's method: linear time (sides bucketed by node, no all-pairs comparison). It
// takes the file's text by value, as ReadSegmentFile hands it over (moved, not copied).
EdgeLoopResult Resolve(std::string text) {
  const BodySegment seg = ParseSegmentFile("bench.seg", std::move(text));
  return FindEdgeLoops(seg.mesh);  // FindEdgeLoops measures every loop (MeasureLoop)
}

// QUADRATIC BASELINE (bench only): the method's program. Every polygon side is compared with
// every side of every other polygon; a side nobody else has is a boundary side. The boundary
// sides are then chained by scanning all of them for one that starts where the chain ends.
std::vector<Eigen::Vector3d> QuadraticBaselineCentroids(const Mesh& mesh) {
  struct Side {
    int a, b;
  };
  std::vector<Side> sides;
  for (const Polygon& p : mesh.polygons) {
    for (int k = 0; k < p.size; ++k) sides.push_back({p.nodes[k], p.nodes[(k + 1) % p.size]});
  }
  std::vector<Side> boundary;
  for (std::size_t s = 0; s < sides.size(); ++s) {
    bool shared = false;
    for (std::size_t t = 0; t < sides.size() && !shared; ++t) {
      shared = t != s && ((sides[s].a == sides[t].a && sides[s].b == sides[t].b) ||
                          (sides[s].a == sides[t].b && sides[s].b == sides[t].a));
    }
    if (!shared) boundary.push_back(sides[s]);
  }
  std::vector<char> used(boundary.size(), 0);
  std::vector<Eigen::Vector3d> centroids;
  for (std::size_t start = 0; start < boundary.size(); ++start) {
    if (used[start]) continue;
    used[start] = 1;
    Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
    double length = 0;
    int first = boundary[start].a, end = boundary[start].b;
    auto add = [&](int a, int b) {
      const double l = (mesh.nodes[b] - mesh.nodes[a]).norm();
      weighted += l * 0.5 * (mesh.nodes[a] + mesh.nodes[b]);
      length += l;
    };
    add(first, end);
    while (end != first) {
      bool found = false;
      for (std::size_t s = 0; s < boundary.size() && !found; ++s) {
        if (used[s]) continue;
        if (boundary[s].a == end || boundary[s].b == end) {
          used[s] = 1;
          const int next = boundary[s].a == end ? boundary[s].b : boundary[s].a;
          add(end, next);
          end = next;
          found = true;
        }
      }
      if (!found) break;
    }
    centroids.push_back(weighted / length);
  }
  return centroids;
}

void BM_CentroidsLinear(benchmark::State& state) {
  const int polygons = static_cast<int>(state.range(0));
  const std::string& text = TubeText(polygons);
  for (auto _ : state) {
    state.PauseTiming();  // the copy stands for reading the file, which is not parsing
    std::string copy = text;
    state.ResumeTiming();
    EdgeLoopResult result = Resolve(std::move(copy));
    benchmark::DoNotOptimize(result);
    if (result.loops.size() != 2) state.SkipWithError("expected two loops");
  }
  state.counters["polygons"] = polygons;
  state.SetItemsProcessed(state.iterations() * polygons);
}
BENCHMARK(BM_CentroidsLinear)
    ->Arg(2000)
    ->Arg(8000)
    ->Arg(32000)
    ->Arg(230000)
    ->Unit(benchmark::kMillisecond);

// Times the baseline (parse included, like the method) and, for the ratio, the linear method
// on the same input; counters baseline_ms, linear_ms (CPU time) and ratio = baseline / linear.
void BM_CentroidsQuadraticBaseline(benchmark::State& state) {
  const int polygons = static_cast<int>(state.range(0));
  const std::string& text = TubeText(polygons);
  for (auto _ : state) {
    const BodySegment seg = ParseSegmentFile("bench.seg", text);
    auto centroids = QuadraticBaselineCentroids(seg.mesh);
    benchmark::DoNotOptimize(centroids);
    if (centroids.size() != 2) state.SkipWithError("expected two loops");
  }
  // CPU time of this process (single-threaded work), so that a loaded machine does not skew
  // the ratio.
  const auto cpu_ms = [] { return 1e3 * static_cast<double>(std::clock()) / CLOCKS_PER_SEC; };
  const int reps = 20;
  const double t0 = cpu_ms();
  for (int r = 0; r < reps; ++r) benchmark::DoNotOptimize(Resolve(text));
  const double linear_ms = (cpu_ms() - t0) / reps;
  // The baseline's own time per iteration is only known after the loop: re-time one run.
  const double t1 = cpu_ms();
  {
    const BodySegment seg = ParseSegmentFile("bench.seg", text);
    benchmark::DoNotOptimize(QuadraticBaselineCentroids(seg.mesh));
  }
  const double baseline_ms = cpu_ms() - t1;
  state.counters["polygons"] = polygons;
  state.counters["baseline_ms"] = baseline_ms;
  state.counters["linear_ms"] = linear_ms;
  state.counters["ratio"] = baseline_ms / linear_ms;
}
BENCHMARK(BM_CentroidsQuadraticBaseline)->Arg(2000)->Arg(8000)->Unit(benchmark::kMillisecond);
MANNEQUIN_BASELINE({"edge loops + centroids, 2,000 polygons, vs all-pairs matching",
                    "BM_CentroidsLinear/2000", "BM_CentroidsQuadraticBaseline/2000",
                    bench::Clock::kCpu, 1.0, ""});
MANNEQUIN_BASELINE({"edge loops + centroids, 8,000 polygons, vs all-pairs matching",
                    "BM_CentroidsLinear/8000", "BM_CentroidsQuadraticBaseline/8000",
                    bench::Clock::kCpu, 1.0,
                    "230k polygons < 100 ms (see BM_CentroidsLinear/230000)"});
// The tubes as files, and the whole `mannequin centroids` on them: reading the file and
// starting the process are most of the command (the in-process figures above leave them out).
const std::string& TubeFile(int polygons) {
  static std::map<int, std::string> paths;
  std::string& path = paths[polygons];
  if (path.empty()) {
    path = (std::filesystem::temp_directory_path() /
            ("mannequin_bench_tube" + std::to_string(polygons / 1000) + "k.seg"))
               .string();
    WriteStringAtomically(path, TubeText(polygons));
  }
  return path;
}
const std::string& TubeFile() { return TubeFile(230000); }

// As the command reads it (io/mesh/load_mesh.h: the file mapped into the parser).
void BM_CentroidsFromFile(benchmark::State& state) {
  const std::string& path = TubeFile();
  for (auto _ : state) {
    LoadedMesh loaded = LoadMeshFileWithNotes(path, MeshLoadOptions{});
    EdgeLoopResult result = FindEdgeLoops(loaded.mesh);
    benchmark::DoNotOptimize(result);
    if (result.loops.size() != 2) state.SkipWithError("expected two loops");
  }
}
BENCHMARK(BM_CentroidsFromFile)->Unit(benchmark::kMillisecond);

// BASELINE: the reading the command did before (the whole file read into a zero-filled
// string, then parsed).
void BM_CentroidsFromFileCopied(benchmark::State& state) {
  const std::string& path = TubeFile();
  for (auto _ : state) {
    const BodySegment seg = ParseSegmentFile(path, ReadTextFile(path));
    const Mesh mesh = seg.WorldMesh();
    EdgeLoopResult result = FindEdgeLoops(mesh);
    benchmark::DoNotOptimize(result);
    if (result.loops.size() != 2) state.SkipWithError("expected two loops");
  }
}
BENCHMARK(BM_CentroidsFromFileCopied)->Unit(benchmark::kMillisecond);
MANNEQUIN_BASELINE({"edge loops + centroids from the 230k-polygon file: mapped vs copied read",
                    "BM_CentroidsFromFile", "BM_CentroidsFromFileCopied", bench::Clock::kCpu, 1.0,
                    ""});

// The whole command, one process per run (wall clock, start-up included); counter child_cpu_ms
// is the command's own CPU time (user + system), which a loaded machine does not inflate.
void BM_CentroidsCommand(benchmark::State& state) {
  const std::string& path = TubeFile(static_cast<int>(state.range(0)));
  const auto children_cpu_ms = [] {
    rusage usage{};
    getrusage(RUSAGE_CHILDREN, &usage);
    const auto ms = [](const timeval& t) { return 1e3 * t.tv_sec + 1e-3 * t.tv_usec; };
    return ms(usage.ru_utime) + ms(usage.ru_stime);
  };
  const double before = children_cpu_ms();
  for (auto _ : state) {
    if (RunProcess(MANNEQUIN_BIN, {"centroids", path}, "/dev/null") != 0) {
      state.SkipWithError("the command failed");
      break;
    }
  }
  state.counters["child_cpu_ms"] =
      (children_cpu_ms() - before) / std::max<double>(1, state.iterations());
}
BENCHMARK(BM_CentroidsCommand)
    ->Arg(32000)
    ->Arg(230000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// QUADRATIC BASELINE on the 32k file as the method's program runs: read the file, match every
// side against every other, chain the boundary (one run: ~5 s).
void BM_CentroidsQuadraticFromFile(benchmark::State& state) {
  const std::string& path = TubeFile(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const Mesh mesh = ReadSegmentFile(path).WorldMesh();
    auto centroids = QuadraticBaselineCentroids(mesh);
    benchmark::DoNotOptimize(centroids);
    if (centroids.size() != 2) state.SkipWithError("expected two loops");
  }
}
BENCHMARK(BM_CentroidsQuadraticFromFile)
    ->Arg(32000)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
MANNEQUIN_BASELINE(
    {"`mannequin centroids` on the 32k-polygon file (a process) vs the quadratic "
     "method reading it",
     "BM_CentroidsCommand/32000/real_time",
     "BM_CentroidsQuadraticFromFile/32000/iterations:1/real_time", bench::Clock::kReal, 1.0,
     ">= 200"});
MANNEQUIN_BASELINE({"`mannequin centroids` on the 230k-polygon file (a process) vs in-process",
                    "BM_CentroidsCommand/230000/real_time", "BM_CentroidsFromFile",
                    bench::Clock::kReal, 1.0, "command < 100 ms"});

// Not run at 32k and beyond: 16x the 8k time per quadrupling (about 4.5 s CPU at 32k, 4 min
// at 230k), which is the point of the comparison.

}  // namespace
}  // namespace mannequin
