// Checks shared by the `mannequin segment` CLI tests: the JSON report and the closed joint
// edges shared node for node by the two segment files of each joint.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <string>

#include "body/edge_loops.h"
#include "body/segmentation.h"
#include "io/legacy/mannequin_directory.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin::testing {

// The share (0..1) of an arm's lowering about +x that a point at d from the shoulder takes
// (scan axes; lateral -1 the right arm, +1 the left): all of it along the arm (90-100 deg from
// -z about the shoulder), none across the median plane or at the chest, a smooth blend between,
// so that an A-pose made from a T-pose body keeps its armpit and shoulder closed.
inline double ArmLoweringWeight(const Eigen::Vector3d& d, double lateral) {
  const double phi = std::atan2(lateral * d.y(), -d.z()) * 180.0 / std::numbers::pi;
  auto smooth = [](double x) {
    x = std::clamp(x, 0.0, 1.0);
    return x * x * (3.0 - 2.0 * x);
  };
  if (phi <= 0.0 || phi >= 170.0) return 0.0;
  if (phi < 90.0) return smooth(phi / 90.0);
  if (phi <= 100.0) return 1.0;
  return 1.0 - smooth((phi - 100.0) / 70.0);
}

inline nlohmann::json ReadJson(const std::string& path) {
  return nlohmann::json::parse(ReadTextFile(path));
}

inline Eigen::Vector3d Vec(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}

// The loops of `mesh` whose centroid is `centroid` (files hold %16.8f coordinates: centroids
// agree to ~1e-8): how many there are, and their nodes' coordinates.
struct LoopsAtCentroid {
  int count = 0;
  std::set<std::array<double, 3>> nodes;
};
inline LoopsAtCentroid FindLoopsAtCentroid(const Mesh& mesh, const Eigen::Vector3d& centroid) {
  LoopsAtCentroid found;
  for (const EdgeLoop& loop : FindEdgeLoops(mesh).loops) {
    if ((loop.centroid - centroid).norm() > 1e-6) continue;
    ++found.count;
    for (int v : loop.nodes)
      found.nodes.insert({mesh.nodes[v].x(), mesh.nodes[v].y(), mesh.nodes[v].z()});
  }
  return found;
}

// Joint j's two loops at `centroid`: one in each of its segments (proximal, distal).
inline std::array<LoopsAtCentroid, 2> JointLoops(const MannequinSegments& segments, int j,
                                                 const Eigen::Vector3d& centroid) {
  return {FindLoopsAtCentroid(segments[*SegmentIndex(kJoints[j].proximal_segment)].WorldMesh(),
                              centroid),
          FindLoopsAtCentroid(segments[*SegmentIndex(kJoints[j].distal_segment)].WorldMesh(),
                              centroid)};
}

// Each joint edge: exactly one loop of each of its two segment files at the reported
// centroid, with the same node coordinates on both.
inline void ExpectSharedLoops(const std::string& dir, const nlohmann::json& report) {
  const MannequinSegments segments = ReadMannequinDirectory(dir);
  for (int j = 0; j < kJointCount; ++j) {
    const nlohmann::json& joint = report["joints"][j];
    ASSERT_EQ(joint["name"], std::string(kJoints[j].name));
    EXPECT_TRUE(joint["closed"].get<bool>()) << kJoints[j].name;
    const auto loops = JointLoops(segments, j, Vec(joint["centroid"]));
    EXPECT_EQ(loops[0].count, 1) << kJoints[j].name << " on " << kJoints[j].proximal_segment;
    EXPECT_EQ(loops[1].count, 1) << kJoints[j].name << " on " << kJoints[j].distal_segment;
    EXPECT_EQ(loops[0].nodes, loops[1].nodes) << kJoints[j].name;
    EXPECT_FALSE(loops[0].nodes.empty()) << kJoints[j].name;
  }
}

// The issue-13 end-to-end check of a segmented body in `dir`/out: align it to the first frame
// of the CMU walk, then animate it with the walk (every 8th frame) to the walk's end.
inline void ExpectAlignsAndWalksTheCmuWalk(const std::string& dir) {
  const std::string bvh = SharedDataPath("cmu/131_01.bvh");
  MANNEQUIN_REQUIRE_SHARED_DATA(bvh);
  auto r =
      RunCli({"align", "--mannequin", dir + "/out", "--targets", bvh, "--map",
              MapPath("cmu_bvh.yaml"), "--out", dir + "/aligned", "--report", dir + "/align.json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"control-points", "--from", "mocap", "--input", bvh, "--map", MapPath("cmu_bvh.yaml"),
              "--stride", "8", "--out", dir + "/walk.dat"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = RunCli({"animate", "--mannequin", dir + "/aligned", "--data", dir + "/walk.dat", "--out",
              dir + "/walk.glb"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // 994 frames at stride 8: frames 0, 8, ..., 992.
  EXPECT_NE(r.out.find("over 125 frames"), std::string::npos) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/walk.glb"));
}

}  // namespace mannequin::testing
