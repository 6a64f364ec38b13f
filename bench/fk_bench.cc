// DH forward kinematics throughput (time steps per second) on the SPEC 5.1 golden 25-DOF
// chain and on the full-body model (fixtures/dh/full_body.yaml, 51 DOFs in a tree),
// beside Orocos KDL's ChainFkSolverPos_recursive on the same chains in the same run.
//
// Baseline: KDL computing the same frames (every DOF frame; for the tree, one KDL chain per
// branch, which recomputes the shared global/spine links per branch as KDL chains must).
// The *_Ratio benchmarks time both alternately inside one benchmark and report
// `kdl_over_ours` (>1 = ours faster; target >= 2).
#include <benchmark/benchmark.h>

#include <chrono>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <random>

#include "bench/baselines.h"
#include "io/model/dh_model_file.h"
#include "kinematics/forward_kinematics.h"

namespace mannequin {
namespace {

constexpr int kPostures = 256;  // random postures cycled through (defeats constant folding)

const DhModel& Golden() {
  static const DhModel model =
      ReadDhModelFile(std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/golden_right_arm.yaml");
  return model;
}

const DhModel& FullBody() {
  static const DhModel model =
      ReadDhModelFile(std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/dh/full_body.yaml");
  return model;
}

std::vector<std::vector<double>> Postures(const DhModel& model) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-1.0, 1.0);
  std::vector<std::vector<double>> out(kPostures, std::vector<double>(model.DofCount()));
  for (auto& q : out) {
    for (auto& v : q) v = angle(rng);
  }
  return out;
}

// One KDL chain per leaf of the model's tree, with the model indices of its joints.
struct KdlBranch {
  KDL::Chain chain;
  std::vector<int> dofs;
};

std::vector<KdlBranch> KdlBranches(const DhModel& model) {
  std::vector<bool> has_child(model.dofs.size(), false);
  for (const auto& dof : model.dofs) {
    if (dof.parent >= 0) has_child[dof.parent] = true;
  }
  std::vector<KdlBranch> branches;
  for (int leaf = 0; leaf < model.DofCount(); ++leaf) {
    if (has_child[leaf]) continue;
    KdlBranch b;
    for (int i = leaf; i != -1; i = model.dofs[i].parent) b.dofs.insert(b.dofs.begin(), i);
    for (int i : b.dofs) {
      const DhDof& d = model.dofs[i];
      b.chain.addSegment(KDL::Segment(
          KDL::Joint(d.type == DofType::kRevolute ? KDL::Joint::RotZ : KDL::Joint::TransZ),
          KDL::Frame::DH(d.a, d.alpha, d.d, d.theta)));
    }
    branches.push_back(std::move(b));
  }
  return branches;
}

// KDL evaluation of all DOF frames for one posture; returns a value to keep.
struct KdlFk {
  explicit KdlFk(const DhModel& model) : branches(KdlBranches(model)) {
    for (auto& b : branches) {
      solvers.emplace_back(b.chain);
      q.emplace_back(b.chain.getNrOfJoints());
      frames.emplace_back(b.chain.getNrOfSegments());
    }
  }
  double Run(const std::vector<double>& posture) {
    double sum = 0.0;
    for (std::size_t k = 0; k < branches.size(); ++k) {
      for (std::size_t j = 0; j < branches[k].dofs.size(); ++j)
        q[k](j) = posture[branches[k].dofs[j]];
      solvers[k].JntToCart(q[k], frames[k]);
      sum += frames[k].back().p.x();
    }
    return sum;
  }
  std::vector<KdlBranch> branches;
  std::vector<KDL::ChainFkSolverPos_recursive> solvers;
  std::vector<KDL::JntArray> q;
  std::vector<std::vector<KDL::Frame>> frames;
};

struct OurFk {
  explicit OurFk(const DhModel& m) : model(m), frames(m.dofs.size()) {}
  double Run(const std::vector<double>& posture) {
    ComputeDofFrames<double>(model, posture.data(), nullptr, nullptr, frames.data());
    return frames.back().translation.x();
  }
  const DhModel& model;
  std::vector<RigidTransform<double>> frames;
};

template <typename Fk>
void RunFk(benchmark::State& state, const DhModel& model) {
  Fk fk(model);
  const auto postures = Postures(model);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fk.Run(postures[i++ % kPostures]));
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Alternating timed batches of ours and KDL's, so both see the same machine load.
void RunRatio(benchmark::State& state, const DhModel& model) {
  OurFk ours(model);
  KdlFk kdl(model);
  const auto postures = Postures(model);
  using Clock = std::chrono::steady_clock;
  Clock::duration ours_time{}, kdl_time{};
  double sink = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    for (int k = 0; k < kPostures; ++k) sink += ours.Run(postures[k]);
    const auto t1 = Clock::now();
    for (int k = 0; k < kPostures; ++k) sink += kdl.Run(postures[k]);
    const auto t2 = Clock::now();
    ours_time += t1 - t0;
    kdl_time += t2 - t1;
  }
  benchmark::DoNotOptimize(sink);
  const double steps = static_cast<double>(state.iterations()) * kPostures;
  const double ours_s = std::chrono::duration<double>(ours_time).count();
  const double kdl_s = std::chrono::duration<double>(kdl_time).count();
  state.counters["ours_steps_per_s"] = steps / ours_s;
  state.counters["kdl_steps_per_s"] = steps / kdl_s;
  state.counters["kdl_over_ours"] = kdl_s / ours_s;
}

void BM_FkGolden25_Ours(benchmark::State& s) { RunFk<OurFk>(s, Golden()); }
void BM_FkGolden25_Kdl(benchmark::State& s) { RunFk<KdlFk>(s, Golden()); }
void BM_FkGolden25_Ratio(benchmark::State& s) { RunRatio(s, Golden()); }
void BM_FkFullBody51_Ours(benchmark::State& s) { RunFk<OurFk>(s, FullBody()); }
void BM_FkFullBody51_Kdl(benchmark::State& s) { RunFk<KdlFk>(s, FullBody()); }
void BM_FkFullBody51_Ratio(benchmark::State& s) { RunRatio(s, FullBody()); }

// Full-body FK plus the 24 control points in scan axes: the work per step of `mannequin fk`.
void BM_FkFullBody51_ControlPoints(benchmark::State& state) {
  const DhModel& model = FullBody();
  OurFk fk(model);
  const auto postures = Postures(model);
  std::size_t i = 0;
  for (auto _ : state) {
    fk.Run(postures[i++ % kPostures]);
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : model.control_points)
      sum += ControlPointInScan(model, fk.frames.data(), p);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_FkGolden25_Ours);
BENCHMARK(BM_FkGolden25_Kdl);
BENCHMARK(BM_FkGolden25_Ratio);
BENCHMARK(BM_FkFullBody51_Ours);
BENCHMARK(BM_FkFullBody51_Kdl);
BENCHMARK(BM_FkFullBody51_Ratio);
BENCHMARK(BM_FkFullBody51_ControlPoints);
MANNEQUIN_BASELINE({"FK, golden 25-DOF chain, vs Orocos KDL", "BM_FkGolden25_Ours",
                    "BM_FkGolden25_Kdl", bench::Clock::kCpu, 1.0, ">= 2"});
MANNEQUIN_BASELINE({"FK, full body 51 DOFs, vs Orocos KDL (one chain per branch)",
                    "BM_FkFullBody51_Ours", "BM_FkFullBody51_Kdl", bench::Clock::kCpu, 1.0,
                    ">= 2"});

}  // namespace
}  // namespace mannequin
