#include "retarget/affine_blocks.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

namespace mannequin {

void AppendAffineBlocks(int map, int begin, int end, std::vector<AffineBlock>& blocks) {
  for (int b = begin; b < end; b += kAffineBlockNodes)
    blocks.push_back({map, b, std::min(end, b + kAffineBlockNodes)});
}

void ApplyAffinePerBlock(const std::vector<AffineBlock>& blocks, const Eigen::Matrix3d* linear,
                         const Eigen::Vector3d* offset, const Eigen::Matrix3Xd& in,
                         Eigen::Matrix3Xd& out) {
  if (out.cols() != in.cols()) out.resize(3, in.cols());
  const double* x = in.data();
  double* o = out.data();
  // Written out so the compiler keeps A and b in registers and streams the 3 x N arrays.
  auto run = [&](const AffineBlock& block) {
    const Eigen::Matrix3d& a = linear[block.map];
    const Eigen::Vector3d& b = offset[block.map];
    const double a00 = a(0, 0), a01 = a(0, 1), a02 = a(0, 2);
    const double a10 = a(1, 0), a11 = a(1, 1), a12 = a(1, 2);
    const double a20 = a(2, 0), a21 = a(2, 1), a22 = a(2, 2);
    const double bx = b.x(), by = b.y(), bz = b.z();
    for (int i = block.begin; i < block.end; ++i) {
      const double u = x[3 * i], v = x[3 * i + 1], w = x[3 * i + 2];
      o[3 * i] = bx + a00 * u + a01 * v + a02 * w;
      o[3 * i + 1] = by + a10 * u + a11 * v + a12 * w;
      o[3 * i + 2] = bz + a20 * u + a21 * v + a22 * w;
    }
  };
  if (in.cols() < 2 * kAffineBlockNodes) {
    for (const AffineBlock& block : blocks) run(block);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, blocks.size(), 1),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      for (std::size_t b = range.begin(); b != range.end(); ++b) run(blocks[b]);
                    });
}

}  // namespace mannequin
