// The memory-bound node stream shared by the animator (positions) and node rates (velocities,
// accelerations): out_n = b + A x_n, one affine map per run of nodes, over 3 x N column-major
// coordinates, on TBB over blocks of nodes.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mannequin {

// Nodes per unit of parallel work: large enough that TBB's scheduling cost (~1 us) is small
// beside the work (~16k nodes x ~2 ns), small enough to balance 2-8 cores on a 115k-node scan.
constexpr int kAffineBlockNodes = 16384;

// A run of nodes [begin, end) of one part, all moved by map `map` (an index into the maps).
struct AffineBlock {
  int map = 0;
  int begin = 0;
  int end = 0;
};

// Appends the nodes [begin, end) under `map` to `blocks`, cut into kAffineBlockNodes runs.
void AppendAffineBlocks(int map, int begin, int end, std::vector<AffineBlock>& blocks);

// out_n = offset[m] + linear[m] x_n (x_n = in.col(n)) for every node n of every block, m its
// map; `out` is resized to in's size when it differs. Runs on the calling thread below two
// blocks' worth of nodes (the work is then a few us), on TBB over the blocks above.
void ApplyAffinePerBlock(const std::vector<AffineBlock>& blocks, const Eigen::Matrix3d* linear,
                         const Eigen::Vector3d* offset, const Eigen::Matrix3Xd& in,
                         Eigen::Matrix3Xd& out);

}  // namespace mannequin
