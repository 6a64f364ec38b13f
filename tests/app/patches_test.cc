// `mannequin patches` on the committed fixture mannequin.
#include "body/patches.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "body/edge_loops.h"
#include "body/skin_surface.h"
#include "io/legacy/data_file.h"
#include "io/legacy/mannequin_directory.h"
#include "io/legacy/segment_file.h"
#include "io/text_reader.h"
#include "retarget/animator.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

namespace fs = std::filesystem;
using testing::RunCli;

// How far a patch node may stand out of its two segments (PatchOptions::skin_tolerance) plus
// the measuring slack of a polygonal surface (the patch is fitted on the neutral posture and
// posed by fitted three-point frames, which are rigid to ~0.1 mm).
constexpr double kSkinTolerance = 0.005;
constexpr double kPoseSlack = 0.001;

// The joint a patch file stem names: patch_<joint>[_<group>] (longest matching joint name).
int JointOfPatch(const std::string& stem) {
  int best = -1;
  std::size_t best_length = 0;
  for (int j = 0; j < kJointCount; ++j) {
    const std::string prefix = "patch_" + std::string(kJoints[j].name);
    const bool match =
        stem.rfind(prefix, 0) == 0 && (stem.size() == prefix.size() || stem[prefix.size()] == '_');
    if (match && prefix.size() > best_length) {
      best = j;
      best_length = prefix.size();
    }
  }
  return best;
}

struct WorstStandOut {
  double mm = 0.0;             // over all steps checked
  double first_step_mm = 0.0;  // at the step the mannequin is aligned to (the patches' pose)
  std::string where;           // patch and data step
  int steps = 0;               // steps checked
  // The gaps the motion opens: at each joint with patches, the midpoint of every pair of edge
  // nodes (shared at rest) that the step pulls more than kOpenGap apart. Its "hole depth" is
  // its distance to the nearest posed solid (segments, and patches when counted): how far a
  // cloth lying across the gap could sink into it.
  int gap_points = 0;
  double hole_mm_without_patches = 0.0;  // mean depth, segments alone
  double hole_mm_with_patches = 0.0;     // mean depth, segments and the joint's patches
  // The gap between the two posed caps of each joint, as CountGapFill samples it (body/
  // patches.h), and how much of it the joint's posed patches fill, summed over the steps.
  std::array<GapFill, kJointCount> gap_fill;
  GapFill all_gaps;
};

// A patch file's ellipsoid: semi-axes = its nodes' extents in the file frame (the mesh has
// nodes on every axis), placed by R and t.
PlacedEllipsoid EllipsoidOfPatch(const BodySegment& patch) {
  Eigen::Vector3d semi = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : patch.mesh.nodes) semi = semi.cwiseMax(p.cwiseAbs());
  return {patch.world_from_file.translation, patch.world_from_file.linear, semi};
}

// Mean of a mesh's nodes.
Eigen::Vector3d MeanNode(const Mesh& mesh) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : mesh.nodes) sum += p;
  return sum / static_cast<double>(mesh.nodes.size());
}

// Distance from p to the solid (0 inside), by its index.
double DepthOutside(const SurfaceIndex& solid, const Eigen::Vector3d& p) {
  return solid.Inside(p) ? 0.0 : solid.Distance(p);
}

// Poses the mannequin and its patches by every `stride`-th step of `data` (the rigid animator,
// SPEC 6.2) and measures how far each patch stands out of its joint's two posed segments.
WorstStandOut StandOutThroughMotion(const std::string& mannequin, const std::string& patches,
                                    const std::string& data, int stride) {
  const MannequinSegments segments = ReadMannequinDirectory(mannequin);
  std::vector<BodySegment> patch_files;
  std::vector<std::string> stems;
  for (const auto& entry : fs::directory_iterator(patches)) {
    patch_files.push_back(ReadSegmentFile(entry.path().string()));
    stems.push_back(entry.path().stem().string());
  }
  std::vector<Mesh> world;  // segments, then patches
  std::vector<AnimatedPart> parts;
  for (const BodySegment& s : segments) world.push_back(s.WorldMesh());
  for (const BodySegment& p : patch_files) world.push_back(p.WorldMesh());
  for (std::size_t i = 0; i < world.size(); ++i) {
    const BodySegment& s = i < segments.size() ? segments[i] : patch_files[i - segments.size()];
    parts.push_back({"part" + std::to_string(i), s.control_points, world[i].nodes});
  }
  AnimationOptions options;
  options.stride = stride;
  const RigidAnimator animator(parts, ReadDataFile(data), options);
  WorstStandOut worst;
  // Each joint's edge as node pairs: proximal node index, distal node index (the same place
  // at rest).
  std::array<std::vector<std::pair<int, int>>, kJointCount> edge_pairs;
  // Each joint's cap normal at rest, out of the proximal segment (towards the distal one).
  std::array<Eigen::Vector3d, kJointCount> proximal_out;
  for (int j = 0; j < kJointCount; ++j) {
    const int a = *SegmentIndex(kJoints[j].proximal_segment);
    const int b = *SegmentIndex(kJoints[j].distal_segment);
    // The joint's edge: the proximal and distal loops with the nearest centroids (the same
    // nodes at rest; `align` places each segment by its own fit, so on MakeHuman through the
    // PiG walk the two copies of a hip edge are 1.8 mm apart).
    const std::vector<EdgeLoop> loops_a = FindEdgeLoops(world[a]).loops;
    const std::vector<EdgeLoop> loops_b = FindEdgeLoops(world[b]).loops;
    const EdgeLoop* edge_a = nullptr;
    const EdgeLoop* edge_b = nullptr;
    for (const EdgeLoop& la : loops_a) {
      for (const EdgeLoop& lb : loops_b) {
        if (edge_a == nullptr ||
            (la.centroid - lb.centroid).norm() < (edge_a->centroid - edge_b->centroid).norm()) {
          edge_a = &la;
          edge_b = &lb;
        }
      }
    }
    constexpr double kSameEdge = 0.01;  // m, the two loops of one joint edge
    if (edge_a == nullptr || (edge_a->centroid - edge_b->centroid).norm() > kSameEdge) continue;
    proximal_out[j] = edge_a->plane_normal.normalized();
    if ((MeanNode(world[b]) - MeanNode(world[a])).dot(proximal_out[j]) < 0.0)
      proximal_out[j] = -proximal_out[j];
    for (int u : edge_a->nodes) {
      int best = edge_b->nodes.front();
      for (int v : edge_b->nodes) {
        if ((world[b].nodes[v] - world[a].nodes[u]).norm() <
            (world[b].nodes[best] - world[a].nodes[u]).norm())
          best = v;
      }
      edge_pairs[j].push_back({u, best});
    }
  }
  // Every step is measured on its own (threads over the steps), then the steps are summed in
  // order, as one loop over them would.
  std::vector<int> joint_of_patch;
  for (const std::string& stem : stems) {
    joint_of_patch.push_back(JointOfPatch(stem));
    EXPECT_GE(joint_of_patch.back(), 0) << stem;
  }
  // Every part is rigid: its solid is built once at rest and asked in the rest coordinates of
  // each step (distances and inside-ness do not change under a rigid motion).
  std::vector<ClosedSkin> rest_solids(world.size());
  std::vector<SurfaceIndex> rest_indices(world.size());
  for (std::size_t i = 0; i < world.size(); ++i) {
    rest_solids[i] = CloseSkin(world[i]);
    rest_indices[i] = SurfaceIndex(rest_solids[i]);
  }
  struct Step {
    double worst_mm = 0.0;
    int worst_patch = -1;
    std::array<GapFill, kJointCount> gap_fill;
    std::vector<std::pair<double, double>> holes;  // depth without, with patches, per point
  };
  std::vector<Step> steps(animator.StepCount());
  auto measure = [&](int k) {
    Step& step = steps[k];
    Eigen::Matrix3Xd posed;
    animator.Pose(k, posed);
    auto node = [&](int part, int n) -> Eigen::Vector3d {
      return posed.col(animator.PartNodeBegin(part) + n);
    };
    std::vector<RigidTransform<double>> rest_from_world(world.size());
    for (std::size_t i = 0; i < world.size(); ++i)
      rest_from_world[i] = animator.WorldFromRest(static_cast<int>(i), k).Inverse();
    auto depth_outside = [&](int part, const Eigen::Vector3d& p) {
      return DepthOutside(rest_indices[part], rest_from_world[part] * p);
    };
    for (std::size_t p = 0; p < patch_files.size(); ++p) {
      const int joint = joint_of_patch[p];
      if (joint < 0) continue;
      const int part = static_cast<int>(segments.size() + p);
      const Eigen::Vector3d centre =
          animator.WorldFromRest(part, k) * patch_files[p].world_from_file.translation;
      const int a = *SegmentIndex(kJoints[joint].proximal_segment);
      const int b = *SegmentIndex(kJoints[joint].distal_segment);
      std::vector<Eigen::Vector3d> nodes(animator.PartNodeCount(part));
      for (int n = 0; n < animator.PartNodeCount(part); ++n) nodes[n] = node(part, n);
      const StandOut out =
          MeasureStandOut(nodes, centre, rest_solids[a], rest_indices[a], rest_from_world[a],
                          rest_solids[b], rest_indices[b], rest_from_world[b]);
      if (1000.0 * out.max > step.worst_mm) {
        step.worst_mm = 1000.0 * out.max;
        step.worst_patch = static_cast<int>(p);
      }
    }
    for (int j = 0; j < kJointCount; ++j) {
      std::vector<int> patch_parts;
      for (std::size_t p = 0; p < patch_files.size(); ++p) {
        if (joint_of_patch[p] == j) patch_parts.push_back(static_cast<int>(segments.size() + p));
      }
      if (patch_parts.empty()) continue;
      const int a = *SegmentIndex(kJoints[j].proximal_segment);
      const int b = *SegmentIndex(kJoints[j].distal_segment);
      PosedRim rim_a, rim_b;
      for (const auto& [u, v] : edge_pairs[j]) {
        rim_a.nodes.push_back(node(a, u));
        rim_b.nodes.push_back(node(b, v));
      }
      rim_a.out = animator.WorldFromRest(a, k).rotation * proximal_out[j];
      rim_b.out = -(animator.WorldFromRest(b, k).rotation * proximal_out[j]);
      std::vector<PlacedEllipsoid> placed;
      for (std::size_t p = 0; p < patch_files.size(); ++p) {
        if (joint_of_patch[p] != j) continue;
        const int part = static_cast<int>(segments.size() + p);
        PlacedEllipsoid e = EllipsoidOfPatch(patch_files[p]);
        const RigidTransform<double> m = animator.WorldFromRest(part, k);
        e.centre = m * e.centre;
        e.world_from_patch = m.rotation * e.world_from_patch;
        placed.push_back(e);
      }
      step.gap_fill[j] = CountGapFill(rim_a, rim_b, placed, kOpenGap);
      for (const auto& [u, v] : edge_pairs[j]) {
        const Eigen::Vector3d pa = node(a, u), pb = node(b, v);
        if ((pa - pb).norm() <= kOpenGap) continue;
        const Eigen::Vector3d m = 0.5 * (pa + pb);
        const double without = std::min(depth_outside(a, m), depth_outside(b, m));
        double with = without;
        for (int patch : patch_parts) with = std::min(with, depth_outside(patch, m));
        step.holes.push_back({without, with});
      }
    }
  };
  {
    std::atomic<int> next{0};
    const int workers = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
    std::vector<std::thread> threads;
    for (int w = 0; w < workers; ++w) {
      threads.emplace_back([&] {
        for (int k = next++; k < animator.StepCount(); k = next++) measure(k);
      });
    }
    for (std::thread& t : threads) t.join();
  }
  double hole_without = 0.0, hole_with = 0.0;
  for (int k = 0; k < animator.StepCount(); ++k) {
    const Step& step = steps[k];
    if (k == 0) worst.first_step_mm = step.worst_mm;
    if (step.worst_mm > worst.mm) {
      worst.mm = step.worst_mm;
      worst.where =
          stems[step.worst_patch] + " at data step " + std::to_string(animator.DataStep(k));
    }
    for (int j = 0; j < kJointCount; ++j) {
      worst.gap_fill[j].Add(step.gap_fill[j]);
      worst.all_gaps.Add(step.gap_fill[j]);
    }
    for (const auto& [without, with] : step.holes) {
      hole_without += without;
      hole_with += with;
      ++worst.gap_points;
    }
    ++worst.steps;
  }
  if (worst.gap_points > 0) {
    worst.hole_mm_without_patches = 1000.0 * hole_without / worst.gap_points;
    worst.hole_mm_with_patches = 1000.0 * hole_with / worst.gap_points;
  }
  return worst;
}

TEST(PatchesCommand, WritesClosedPatchesAndAReport) {
  const std::string root = testing::TempDir("cli_patches");
  const std::string out = root + "/patches", report = root + "/patches.json";
  const auto r = RunCli({"patches", "--mannequin", testing::FixturePath("mannequin"), "--out", out,
                         "--report", report, "--resolution", "12"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("patch_right_hip"), std::string::npos) << r.out;  // the table
  int files = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    ++files;
    const BodySegment seg = ReadSegmentFile(entry.path().string());
    EXPECT_EQ(FindEdgeLoops(seg.mesh).loops.size(), 0u) << entry.path();
    EXPECT_EQ(seg.mesh.nodes.size(), 2u + 5u * 12u) << entry.path();
  }
  EXPECT_EQ(files, 16);  // 12 spheres + 4 ellipsoids
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(report));
  EXPECT_EQ(j["units"], "m");
  EXPECT_EQ(j["counts"]["spheres"], 12);
  EXPECT_EQ(j["counts"]["ellipsoids"], 4);
  EXPECT_EQ(j["patches"].size(), 16u);
  // The right elbow sphere following the lower arm: fixture elbow edge radius 0.038, centre
  // at the elbow; its file carries the lower arm's control points and places it by t.
  bool found = false;
  for (const auto& p : j["patches"]) {
    if (p["name"] != "patch_right_elbow_right_lower_arm") continue;
    found = true;
    EXPECT_EQ(p["shape"], "sphere");
    EXPECT_NEAR(p["axes"][0].get<double>(), 0.076, 1e-7);
    EXPECT_NEAR(p["centre"][1].get<double>(), -0.461847, 1e-8);
    EXPECT_EQ(p["control_points"], nlohmann::json::array({5, 7, 19}));
    const BodySegment seg = ReadSegmentFile(out + "/" + p["file"].get<std::string>());
    EXPECT_EQ(seg.control_points, (std::array<int, 3>{5, 7, 19}));
    EXPECT_NEAR(seg.world_from_file.translation.y(), -0.461847, 1e-8);
  }
  EXPECT_TRUE(found);
}

TEST(PatchesCommand, BadInputExitsTwo) {
  const std::string root = testing::TempDir("cli_patches_bad");
  auto r = RunCli({"patches", "--mannequin", testing::FixturePath("mannequin"), "--out",
                   root + "/p", "--resolution", "7"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("resolution"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(root + "/p"));
  r = RunCli({"patches", "--mannequin", root, "--out", root + "/p"});  // no segment files
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing segment files"), std::string::npos) << r.err;
}

// The fixture mannequin aligned to the DH walk: no patch node stands out of its two segments
// by more than the tolerance, in the neutral posture (step 0) or any 10th step of the walk;
// fitted against the walk (--data), in every step of it.
TEST(PatchesCommand, StayUnderTheSkinOfTheFixtureThroughTheDhWalk) {
  const std::string root = testing::TempDir("cli_patches_skin_fixture");
  const std::string data = root + "/walking.dat", aligned = root + "/aligned";
  ASSERT_EQ(RunCli({"fk", "--model", testing::FixturePath("dh/full_body.yaml"), "--angles",
                    testing::FixturePath("dh/walking.angles"), "--out", data})
                .exit_code,
            0);
  ASSERT_EQ(RunCli({"align", "--mannequin", testing::FixturePath("mannequin"), "--targets", data,
                    "--out", aligned, "--report", root + "/align.json"})
                .exit_code,
            0);
  auto r = RunCli({"patches", "--mannequin", aligned, "--out", root + "/patches"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  WorstStandOut worst = StandOutThroughMotion(aligned, root + "/patches", data, 10);
  EXPECT_GT(worst.steps, 10);
  EXPECT_LE(worst.mm, 1000.0 * (kSkinTolerance + kPoseSlack)) << worst.where;
  // Fitted against the walk itself: every frame.
  r = RunCli({"patches", "--mannequin", aligned, "--data", data, "--out", root + "/walk"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  worst = StandOutThroughMotion(aligned, root + "/walk", data, 1);
  EXPECT_LE(worst.mm, 1000.0 * (kSkinTolerance + kPoseSlack)) << worst.where;
}

// A body aligned to a motion, its patches fitted against that motion (`patches --data`), and
// the unfitted SPEC 6.6 sizes for comparison.
struct FittedToMotion {
  std::string aligned, data, patches, unfitted, report;
  std::string shrunk_only, shrunk_only_report;  // `--no-placement`: SPEC 6.6's centres kept
};
// `shrunk_only`: also fit with --no-placement, for the comparison (one more fit and check).
FittedToMotion FitToMotion(const std::string& root, const std::string& body,
                           const std::vector<std::string>& control_points_args,
                           bool shrunk_only = true) {
  FittedToMotion f{root + "/aligned",         root + "/motion.dat",   root + "/patches",
                   root + "/unfitted",        root + "/patches.json", root + "/shrunk_only",
                   root + "/shrunk_only.json"};
  std::vector<std::string> args = {"control-points"};
  args.insert(args.end(), control_points_args.begin(), control_points_args.end());
  args.insert(args.end(), {"--out", f.data});
  auto r = RunCli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"align", "--mannequin", body, "--targets", f.data, "--out", f.aligned, "--report",
              root + "/align.json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"patches", "--mannequin", f.aligned, "--data", f.data, "--out", f.patches, "--report",
              f.report});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (shrunk_only) {
    r = RunCli({"patches", "--mannequin", f.aligned, "--data", f.data, "--no-placement", "--out",
                f.shrunk_only, "--report", f.shrunk_only_report});
    EXPECT_EQ(r.exit_code, 0) << r.err;
  } else {
    f.shrunk_only.clear();
  }
  r = RunCli({"patches", "--mannequin", f.aligned, "--no-skin-fit", "--out", f.unfitted});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return f;
}

// Patches fitted against a motion stay under the skin in EVERY frame of it, and still fill the
// gaps the motion opens: the mean hole depth at the open edges is at most kHoleLeft of what it
// is without patches. Measured on MakeHuman through the PiG walk: 3.2 mm without patches,
// 2.2 mm fitted (0.69), 0.4 mm with SPEC 6.6's unfitted sizes, which stand out by 118 mm.
constexpr double kHoleLeft = 0.8;
// Returns the measures of the placed patches and of those only shrunk (--no-placement).
std::pair<WorstStandOut, WorstStandOut> ExpectUnderTheSkinAndFillingTheGaps(
    const FittedToMotion& f, const std::string& body) {
  const WorstStandOut worst = StandOutThroughMotion(f.aligned, f.patches, f.data, 1);
  const WorstStandOut unfitted = StandOutThroughMotion(f.aligned, f.unfitted, f.data, 1);
  std::printf(
      "%s: %d frames; stand-out fitted %.1f mm (%s), unfitted %.1f mm (%s); hole depth at %d "
      "open edge points: %.1f mm without patches, %.1f mm fitted, %.1f mm unfitted\n",
      body.c_str(), worst.steps, worst.mm, worst.where.c_str(), unfitted.mm, unfitted.where.c_str(),
      worst.gap_points, worst.hole_mm_without_patches, worst.hole_mm_with_patches,
      unfitted.hole_mm_with_patches);
  EXPECT_LE(worst.mm, 1000.0 * (kSkinTolerance + kPoseSlack)) << worst.where;
  EXPECT_GT(unfitted.mm, 3.0 * worst.mm);
  EXPECT_GT(worst.gap_points, 0);
  EXPECT_LE(worst.hole_mm_with_patches, kHoleLeft * worst.hole_mm_without_patches);
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(f.report));
  EXPECT_EQ(j["fitted_to"]["frames"].get<int>(), worst.steps);
  if (f.shrunk_only.empty()) return {worst, WorstStandOut{}};
  const WorstStandOut shrunk_only = StandOutThroughMotion(f.aligned, f.shrunk_only, f.data, 1);
  const nlohmann::json shrunk_report = nlohmann::json::parse(ReadTextFile(f.shrunk_only_report));
  std::printf(
      "  gap filled: %.1f%% of %d gap points placed, %.1f%% shrunk about SPEC 6.6's "
      "centres (stand-out %.1f mm)\n",
      100.0 * worst.all_gaps.Fraction(), worst.all_gaps.gap_points,
      100.0 * shrunk_only.all_gaps.Fraction(), shrunk_only.mm);
  for (int joint = 0; joint < kJointCount; ++joint) {
    if (worst.gap_fill[joint].gap_points == 0 && shrunk_only.gap_fill[joint].gap_points == 0)
      continue;
    std::printf("  %-15s gap filled %5.1f%% placed, %5.1f%% shrunk only (%d gap points)\n",
                std::string(kJoints[joint].name).c_str(), 100.0 * worst.gap_fill[joint].Fraction(),
                100.0 * shrunk_only.gap_fill[joint].Fraction(), worst.gap_fill[joint].gap_points);
  }
  for (std::size_t i = 0; i < j["patches"].size(); ++i) {
    const auto& p = j["patches"][i];
    const auto& q = shrunk_report["patches"][i];
    std::printf(
        "  %-40s axes %5.1f %5.1f %5.1f cm (%3.0f%% of SPEC 6.6), moved %4.1f cm; shrunk "
        "only: %5.1f %5.1f %5.1f cm (%3.0f%%)\n",
        p["name"].get<std::string>().c_str(), 100 * p["axes"][0].get<double>(),
        100 * p["axes"][1].get<double>(), 100 * p["axes"][2].get<double>(),
        100 * p["shrink"].get<double>(),
        100 * std::hypot(p["centre"][0].get<double>() - p["rule_centre"][0].get<double>(),
                         p["centre"][1].get<double>() - p["rule_centre"][1].get<double>(),
                         p["centre"][2].get<double>() - p["rule_centre"][2].get<double>()),
        100 * q["axes"][0].get<double>(), 100 * q["axes"][1].get<double>(),
        100 * q["axes"][2].get<double>(), 100 * q["shrink"].get<double>());
  }
  return {worst, shrunk_only};
}

// Smallest axis ratio (report "shrink") over the hip patches of a `patches` report.
double LeastHipShrink(const std::string& report) {
  const nlohmann::json j = nlohmann::json::parse(ReadTextFile(report));
  double least = 1.0;
  for (const auto& p : j["patches"]) {
    const std::string joint = p["joint"];
    if (joint.ends_with("hip")) least = std::min(least, p["shrink"].get<double>());
  }
  return least;
}

// Placed through the walk (PlaceThroughMotion), the patches fill the joints' gaps far better
// than when they are only shrunk about SPEC 6.6's centres. On MakeHuman through the PiG walk,
// before placement the hip ellipsoids were left at 7-8% of their size and filled 0% of the hip
// gaps (the body's own MeasureGapFill); measured here: placed, the hips keep 34% and 55% of
// their size and fill 22% and 39% of their gaps, all joints 48.5% of 103,603 gap points (32%
// shrunk only, with today's fit). Bars well below that:
constexpr double kLeastHipAxisRatio = 0.25;  // no hip patch axis shrinks below 25%
constexpr double kLeastHipGapFilled = 0.15;  // each hip's gap at least 15% filled
constexpr double kLeastGapFilled = 0.40;     // all joints' gap points at least 40% filled
void ExpectPlacedToFillTheGaps(const FittedToMotion& f, const WorstStandOut& placed,
                               const WorstStandOut& shrunk_only) {
  EXPECT_GE(LeastHipShrink(f.report), kLeastHipAxisRatio);
  for (int hip : {kRightHipJoint, kLeftHipJoint})
    EXPECT_GE(placed.gap_fill[hip].Fraction(), kLeastHipGapFilled) << kJoints[hip].name;
  EXPECT_GE(placed.all_gaps.Fraction(), kLeastGapFilled);
  EXPECT_GT(placed.all_gaps.Fraction(), shrunk_only.all_gaps.Fraction());
}

// The MakeHuman body (docs/real_body.md) aligned to the Plug-in Gait walk (the case of issue
// 13, whose hip ellipsoids stood out of the front of the thighs), every frame of it.
TEST(PatchesCommand, StayUnderTheSkinOfMakeHumanThroughThePlugInGaitWalk) {
  const std::string mesh = testing::SharedDataPath("makehuman/base.obj");
  const std::string skeleton = testing::SharedDataPath("makehuman/default.mhskel");
  const std::string c3d = testing::SharedDataPath("btk/PiG_Motion-FlatFoot-Full.c3d");
  MANNEQUIN_REQUIRE_SHARED_DATA(mesh);
  MANNEQUIN_REQUIRE_SHARED_DATA(c3d);
  const std::string root = testing::TempDir("cli_patches_skin_makehuman");
  const std::string body = root + "/mh";
  const auto r = RunCli({"segment", "--mesh", mesh, "--group", "body", "--units", "dm", "--up", "y",
                         "--front", "z", "--landmarks", skeleton, "--out", body});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const FittedToMotion f = FitToMotion(
      root, body,
      {"--from", "mocap", "--mocap", c3d, "--map", testing::MapPath("vicon_plugin_gait.yaml")});
  const auto [placed, shrunk_only] =
      ExpectUnderTheSkinAndFillingTheGaps(f, "MakeHuman, Plug-in Gait walk");
  ExpectPlacedToFillTheGaps(f, placed, shrunk_only);
  // Without the motion the patches are sized for the aligned posture: within the tolerance
  // there, but not through the walk.
  const auto posture = RunCli({"patches", "--mannequin", f.aligned, "--out", root + "/posture"});
  ASSERT_EQ(posture.exit_code, 0) << posture.err;
  const WorstStandOut at_posture = StandOutThroughMotion(f.aligned, root + "/posture", f.data, 1);
  EXPECT_LE(at_posture.first_step_mm, 1000.0 * (kSkinTolerance + kPoseSlack));
}

// The mannequin in `body` through the first 300 frames of the CMU walk (2.5 s, two strides),
// each of them, to keep the test's time bounded.
void ExpectUnderTheSkinThroughTheCmuWalk(const std::string& root, const std::string& body,
                                         const std::string& name) {
  const std::string bvh = testing::SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const FittedToMotion f = FitToMotion(root, body,
                                       {"--from", "mocap", "--mocap", bvh, "--map",
                                        testing::MapPath("cmu_bvh.yaml"), "--frames", "0:300"},
                                       /*shrunk_only=*/false);
  ExpectUnderTheSkinAndFillingTheGaps(f, name + ", CMU walk");
}

// The same body through the CMU walk (BVH).
TEST(PatchesCommand, StayUnderTheSkinOfMakeHumanThroughTheCmuWalk) {
  const std::string mesh = testing::SharedDataPath("makehuman/base.obj");
  const std::string skeleton = testing::SharedDataPath("makehuman/default.mhskel");
  const std::string bvh = testing::SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(mesh);
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  const std::string root = testing::TempDir("cli_patches_skin_makehuman_cmu");
  const std::string body = root + "/mh";
  const auto r = RunCli({"segment", "--mesh", mesh, "--group", "body", "--units", "dm", "--up", "y",
                         "--front", "z", "--landmarks", skeleton, "--out", body});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectUnderTheSkinThroughTheCmuWalk(root, body, "MakeHuman");
}

// Another shared body made a mannequin by `segment` alone (the glb, from its skin), through the
// same 300 CMU frames: the patches stay under its skin in every frame and fill part of the gaps
// there too.
TEST(PatchesCommand, StayUnderTheSkinOfTheRiggedGlbThroughTheCmuWalk) {
  const std::string glb = testing::SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(glb);
  const std::string root = testing::TempDir("cli_patches_skin_glb");
  const auto r = RunCli({"segment", "--mesh", glb, "--out", root + "/body"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectUnderTheSkinThroughTheCmuWalk(root, root + "/body", "glb");
}

// SMPL made a mannequin from its shape alone, through the same 300 CMU frames. Its hip edges are
// bent (front and back parts, SPEC 3) and its hip ellipsoids' long axes lie in their edges'
// planes: rays along them graze the caps, which the fit once read as the gap and allowed to
// stand 6.2 mm out of the pelvis.
TEST(PatchesCommand, StayUnderTheSkinOfSmplThroughTheCmuWalk) {
  const std::string obj = testing::SharedDataPath("bodies/smpl_man_tpose.obj");
  MANNEQUIN_REQUIRE_SHARED_DATA(obj);
  const std::string root = testing::TempDir("cli_patches_skin_smpl");
  const auto r =
      RunCli({"segment", "--mesh", obj, "--up", "y", "--front", "z", "--out", root + "/body"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ExpectUnderTheSkinThroughTheCmuWalk(root, root + "/body", "SMPL");
}

// Flags that need the motion are refused without it.
// A checker for patches made elsewhere (e.g. the 214k-quad body of bench/README.md, too large
// for a test): MANNEQUIN_CHECK_MANNEQUIN, MANNEQUIN_CHECK_PATCHES, MANNEQUIN_CHECK_DATA name the
// aligned mannequin, the patch folder and the data file; skipped without them.
TEST(PatchesCommand, DISABLED_StandOutOfGivenPatches) {
  const char* mannequin = std::getenv("MANNEQUIN_CHECK_MANNEQUIN");
  const char* patches = std::getenv("MANNEQUIN_CHECK_PATCHES");
  const char* data = std::getenv("MANNEQUIN_CHECK_DATA");
  if (mannequin == nullptr || patches == nullptr || data == nullptr) GTEST_SKIP();
  const WorstStandOut worst = StandOutThroughMotion(mannequin, patches, data, 1);
  std::printf("%s: %d steps; stand-out %.2f mm (%s)\n", patches, worst.steps, worst.mm,
              worst.where.c_str());
}

TEST(PatchesCommand, FramesWithoutDataExitTwo) {
  const std::string root = testing::TempDir("cli_patches_frames");
  const auto r = RunCli({"patches", "--mannequin", testing::FixturePath("mannequin"), "--out",
                         root + "/p", "--frames", "0:10"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--data"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace mannequin
