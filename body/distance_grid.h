// Distances to a rigid solid's surface, sampled once on a regular grid in the solid's own
// coordinates and read back by trilinear interpolation: the re-anchoring walks of the patch fit
// (body/patches.cc) ask the distance of a segment's surface at ~10^6 points per patch, most of
// them near points asked in another frame or for another ray, and the segment never changes
// shape. Built lazily: a block of nodes is measured exactly (SurfaceIndex::DistanceWithin) the
// first time a query falls in it, so only the band the walks visit is ever measured.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <atomic>
#include <limits>
#include <memory>
#include <mutex>
#include <vector>

#include "body/skin_surface.h"

namespace mannequin {

class DistanceGrid {
 public:
  // Nodes every `spacing` m over `index`'s faces' box grown by `max_distance` (> spacing): beyond
  // that every distance exceeds max_distance. `index` must outlive the grid.
  DistanceGrid(const SurfaceIndex& index, const Eigen::AlignedBox3d& box, double spacing,
               double max_distance);
  // How many blocks (of 8^3 cells, one pointer each until used) such a grid has: a caller keeps
  // the grid's fixed cost bounded (a tiny spacing over a large box needs billions).
  static double BlockCount(const Eigen::AlignedBox3d& box, double spacing, double max_distance);
  DistanceGrid(const DistanceGrid&) = delete;
  DistanceGrid& operator=(const DistanceGrid&) = delete;

  // The trilinear interpolation of the exact distances at the 8 nodes of p's cell; +infinity
  // when any of them is farther than max_distance or p lies off the grid (then the distance
  // exceeds max_distance - sqrt(3) spacing). Safe to call from several threads.
  // The error against SurfaceIndex::Distance: 0 at the nodes; where the distance is smooth
  // (away from the surface and from its medial axis) about spacing^2 / (8 R), R the distance
  // field's radius of curvature; within spacing / 2 above it next to the surface (the kink of
  // |x| at the surface is interpolated over); at most sqrt(3) / 2 spacing below it anywhere
  // (1-Lipschitz node values). kInterpolationError bounds what the tests measure.
  double Distance(const Eigen::Vector3d& p) const;
  double spacing() const { return spacing_; }
  double max_distance() const { return max_distance_; }
  // |Distance - SurfaceIndex::Distance| / spacing at points more than one spacing off the
  // surface, on the test solids (tests/body/distance_grid_test.cc).
  static constexpr double kInterpolationError = 0.15;

 private:
  static constexpr int kCells = 8;           // cells per block side
  static constexpr int kNodes = kCells + 1;  // nodes per block side (shared faces repeated)
  static constexpr int kBlockSize = kNodes * kNodes * kNodes;
  // A block's nodes and the faces their distances are measured on: those that come within
  // max_distance of the block (SurfaceIndex::FacesNear), gathered once, so that each node's
  // measure visits a short list instead of the whole index (the same answers).
  struct BlockNodes {
    mutable std::atomic<float> values[kBlockSize];  // kUnmeasured until first asked
    std::vector<int> faces;
  };
  using Nodes = const BlockNodes*;
  Nodes Block(int bx, int by, int bz) const;  // made on first use
  static Nodes FarBlock();                    // every node beyond max_distance
  float NodeValue(Nodes block, int bx, int by, int bz, int i, int j, int k) const;
  static constexpr float kUnmeasured = std::numeric_limits<float>::quiet_NaN();

  const SurfaceIndex& index_;
  Eigen::Vector3d origin_;
  double spacing_, max_distance_;
  Eigen::Vector3i cells_;   // cells along x, y, z
  Eigen::Vector3i blocks_;  // blocks along x, y, z
  // Per block, null until first used; its nodes kUnmeasured until first used.
  std::unique_ptr<std::atomic<Nodes>[]> block_;
  mutable std::mutex owned_mutex_;
  mutable std::vector<std::unique_ptr<BlockNodes>> owned_;  // the blocks made
};

}  // namespace mannequin
