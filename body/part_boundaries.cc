#include "body/part_boundaries.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <string>

#include "core/error.h"

namespace mannequin {
namespace {

int DominantSegment(const SegmentWeights& w) {
  return static_cast<int>(std::max_element(w.begin(), w.end()) - w.begin());
}

// The joint between segments a and b (either order), -1 when none.
int JointBetween(int a, int b) {
  for (int j = 0; j < kJointCount; ++j) {
    const auto p = SegmentIndex(kJoints[j].proximal_segment);
    const auto d = SegmentIndex(kJoints[j].distal_segment);
    if ((p == a && d == b) || (p == b && d == a)) return j;
  }
  return -1;
}

// Sums of one joint's ring while the polygons are walked.
struct RingSums {
  int crossings = 0;  // sides met, from each of their polygons
  double length = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of length x midpoint
  Eigen::Vector3d proximal = Eigen::Vector3d::Zero(), distal = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector3d> points;  // crossing points, for the ring's plane
};

}  // namespace

std::array<std::optional<PartBoundary>, kJointCount> PartBoundaries(
    const Mesh& mesh, const std::vector<SegmentWeights>& weights) {
  if (weights.size() != mesh.nodes.size()) {
    throw Error("part boundaries: expected one weight row per node (" +
                std::to_string(mesh.nodes.size()) + "), got " + std::to_string(weights.size()));
  }
  std::vector<int> part(weights.size());
  for (std::size_t i = 0; i < weights.size(); ++i) part[i] = DominantSegment(weights[i]);
  std::array<RingSums, kJointCount> sums;
  for (const Polygon& polygon : mesh.polygons) {
    // The crossing points of this polygon, per joint, in the order of its sides: consecutive
    // pairs are the ring's pieces across the polygon.
    std::array<std::vector<Eigen::Vector3d>, kJointCount> here;
    for (int k = 0; k < polygon.size; ++k) {
      int u = polygon.nodes[k], v = polygon.nodes[(k + 1) % polygon.size];
      const int j = part[u] == part[v] ? -1 : JointBetween(part[u], part[v]);
      if (j < 0) continue;
      const int proximal = *SegmentIndex(kJoints[j].proximal_segment);
      if (part[u] != proximal) std::swap(u, v);
      const int distal = part[v];
      // Proximal minus distal weight: positive at u, negative at v; zero at the crossing.
      const double du = weights[u][proximal] - weights[u][distal];
      const double dv = weights[v][proximal] - weights[v][distal];
      const double t = du / (du - dv);
      here[j].push_back(mesh.nodes[u] + t * (mesh.nodes[v] - mesh.nodes[u]));
      sums[j].proximal += mesh.nodes[u];
      sums[j].distal += mesh.nodes[v];
      sums[j].crossings += 1;
    }
    for (int j = 0; j < kJointCount; ++j) {
      for (std::size_t i = 0; i + 1 < here[j].size(); i += 2) {
        const double length = (here[j][i + 1] - here[j][i]).norm();
        sums[j].length += length;
        sums[j].moment += 0.5 * length * (here[j][i] + here[j][i + 1]);
      }
      sums[j].points.insert(sums[j].points.end(), here[j].begin(), here[j].end());
    }
  }
  std::array<std::optional<PartBoundary>, kJointCount> out;
  for (int j = 0; j < kJointCount; ++j) {
    const RingSums& s = sums[j];
    if (s.crossings == 0 || !(s.length > 0.0)) continue;
    PartBoundary b;
    b.crossings = (s.crossings + 1) / 2;  // a closed surface's side is met from two polygons
    b.ring_length = s.length;             // each piece of ring lies in one polygon
    b.centroid = s.moment / s.length;
    b.proximal_side = s.proximal / s.crossings;
    b.distal_side = s.distal / s.crossings;
    Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : s.points)
      scatter += (p - b.centroid) * (p - b.centroid).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
    b.normal = eig.eigenvectors().col(0);  // the smallest spread: across the ring
    if (b.normal.dot(b.distal_side - b.proximal_side) < 0.0) b.normal = -b.normal;
    out[j] = b;
  }
  return out;
}

std::vector<int> SegmentOfSkinJoints(const std::vector<int>& parent,
                                     const std::array<int, kJointCount>& skin_joint_of) {
  const int n = static_cast<int>(parent.size());
  std::vector<int> own(parent.size(), -1);  // the segment a skin joint at one of ours moves
  for (int j = 0; j < kJointCount; ++j) {
    if (skin_joint_of[j] >= 0 && skin_joint_of[j] < n) {
      own[skin_joint_of[j]] = *SegmentIndex(kJoints[j].distal_segment);
    }
  }
  const int root = *SegmentIndex(kJoints[kRightHipJoint].proximal_segment);  // the pelvis
  std::vector<int> out(parent.size(), root);
  for (int k = 0; k < n; ++k) {
    // Up to the nearest joint that is one of ours (a walk bounded by n: a cycle cannot hang).
    int up = k;
    for (int step = 0; step <= n && up >= 0 && up < n; ++step) {
      if (own[up] >= 0) {
        out[k] = own[up];
        break;
      }
      up = parent[up];
    }
  }
  return out;
}

}  // namespace mannequin
