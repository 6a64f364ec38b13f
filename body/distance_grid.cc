#include "body/distance_grid.h"

#include <array>
#include <cmath>
#include <limits>

namespace mannequin {

using Eigen::Vector3d;

double DistanceGrid::BlockCount(const Eigen::AlignedBox3d& box, double spacing,
                                double max_distance) {
  const Vector3d size = (box.isEmpty() ? Vector3d::Zero() : Vector3d(box.sizes())) +
                        Vector3d::Constant(2.0 * max_distance);
  double count = 1.0;
  for (int i = 0; i < 3; ++i) count *= std::ceil(std::ceil(size[i] / spacing) / kCells);
  return count;
}

DistanceGrid::DistanceGrid(const SurfaceIndex& index, const Eigen::AlignedBox3d& box,
                           double spacing, double max_distance)
    : index_(index), spacing_(spacing), max_distance_(max_distance) {
  Eigen::AlignedBox3d grown = box;
  if (grown.isEmpty()) grown = Eigen::AlignedBox3d(Vector3d::Zero(), Vector3d::Zero());
  origin_ = grown.min() - Vector3d::Constant(max_distance);
  const Vector3d size = grown.sizes() + Vector3d::Constant(2.0 * max_distance);
  for (int i = 0; i < 3; ++i) {
    cells_[i] = std::max(1, static_cast<int>(std::ceil(size[i] / spacing)));
    blocks_[i] = (cells_[i] + kCells - 1) / kCells;
  }
  const std::size_t count = static_cast<std::size_t>(blocks_.x()) * blocks_.y() * blocks_.z();
  block_ = std::make_unique<std::atomic<Nodes>[]>(count);
  for (std::size_t b = 0; b < count; ++b) block_[b].store(nullptr, std::memory_order_relaxed);
}

// Node values are a function of the node alone (its position from its global indices), so the
// grid's answers do not depend on which thread measured a node or when (two threads measuring
// the same node store the same value).
DistanceGrid::Nodes DistanceGrid::Block(int bx, int by, int bz) const {
  std::atomic<Nodes>& slot =
      block_[(static_cast<std::size_t>(bx) * blocks_.y() + by) * blocks_.z() + bz];
  Nodes ready = slot.load(std::memory_order_acquire);
  if (ready != nullptr) return ready;
  // A block whose centre is farther than max_distance + its half-diagonal has every node beyond
  // max_distance (the distance is 1-Lipschitz): one query for all of them.
  const Vector3d centre =
      origin_ + spacing_ * (Vector3d(bx, by, bz) * kCells + Vector3d::Constant(0.5 * kCells));
  const double half_diagonal = 0.5 * std::sqrt(3.0) * kCells * spacing_;
  std::unique_ptr<BlockNodes> made;
  if (index_.DistanceWithin(centre, max_distance_ + half_diagonal) ==
      std::numeric_limits<double>::infinity()) {
    ready = FarBlock();
  } else {
    made = std::make_unique<BlockNodes>();
    for (auto& v : made->values) v.store(kUnmeasured, std::memory_order_relaxed);
    // The nodes span centre +- kCells / 2 spacings on each axis.
    const Vector3d half = Vector3d::Constant(0.5 * kCells * spacing_);
    index_.FacesNear(Eigen::AlignedBox3d(centre - half, centre + half), max_distance_, made->faces);
  }
  std::lock_guard<std::mutex> lock(owned_mutex_);
  Nodes first = slot.load(std::memory_order_acquire);
  if (first != nullptr) return first;  // another thread made it first
  if (made != nullptr) {
    owned_.push_back(std::move(made));
    ready = owned_.back().get();
  }
  slot.store(ready, std::memory_order_release);
  return ready;
}

DistanceGrid::Nodes DistanceGrid::FarBlock() {
  static BlockNodes far;  // never written after this
  static const bool filled = [] {
    for (auto& v : far.values) v.store(std::numeric_limits<float>::infinity());
    return true;
  }();
  (void)filled;
  return &far;
}

// A node measured on first use: min(exact distance, +infinity beyond max_distance).
float DistanceGrid::NodeValue(Nodes block, int bx, int by, int bz, int i, int j, int k) const {
  std::atomic<float>& slot = block->values[(i * kNodes + j) * kNodes + k];
  const float known = slot.load(std::memory_order_relaxed);
  if (!std::isnan(known)) return known;
  const Vector3d node =
      origin_ + spacing_ * Vector3d(bx * kCells + i, by * kCells + j, bz * kCells + k);
  // The nearest face of the last node measured on this thread, when in this block: nodes are
  // asked a cell at a time, so it is mostly the nearest of a node one spacing away.
  thread_local Nodes hint_block = nullptr;
  thread_local int hint = -1;
  if (hint_block != block) hint = -1;
  hint_block = block;
  const double d = index_.DistanceWithinFaces(node, max_distance_, block->faces, &hint);
  const float value =
      d <= max_distance_ ? static_cast<float>(d) : std::numeric_limits<float>::infinity();
  slot.store(value, std::memory_order_relaxed);
  return value;
}

double DistanceGrid::Distance(const Vector3d& p) const {
  const double infinity = std::numeric_limits<double>::infinity();
  const Vector3d q = (p - origin_) / spacing_;
  int cell[3];
  double frac[3];
  for (int a = 0; a < 3; ++a) {
    if (!(q[a] >= 0.0 && q[a] < cells_[a])) return infinity;  // off the grid (or NaN)
    cell[a] = static_cast<int>(q[a]);
    frac[a] = q[a] - cell[a];
  }
  const int bx = cell[0] / kCells, by = cell[1] / kCells, bz = cell[2] / kCells;
  // The block as made (Block's first load, without its call), else made now.
  Nodes v = block_[(static_cast<std::size_t>(bx) * blocks_.y() + by) * blocks_.z() + bz].load(
      std::memory_order_acquire);
  if (v == nullptr) v = Block(bx, by, bz);
  const int i = cell[0] % kCells, j = cell[1] % kCells, k = cell[2] % kCells;
  // The cell's 8 nodes as stored (relaxed loads); those not measured yet (NaN) through NodeValue.
  // Most lookups fall in cells already measured: one pass over 8 floats, no call.
  constexpr int kDi = kNodes * kNodes, kDj = kNodes;
  const int base = (i * kNodes + j) * kNodes + k;
  constexpr int kOffset[8] = {0, 1, kDj, kDj + 1, kDi, kDi + 1, kDi + kDj, kDi + kDj + 1};
  double c[8];
  bool measured = true;
  for (int n = 0; n < 8; ++n) {
    const float value = v->values[base + kOffset[n]].load(std::memory_order_relaxed);
    measured &= !std::isnan(value);
    c[n] = value;
  }
  if (!measured) {
    for (int n = 0; n < 8; ++n) {
      if (std::isnan(c[n]))
        c[n] = NodeValue(v, bx, by, bz, i + (n >> 2), j + ((n >> 1) & 1), k + (n & 1));
    }
  }
  const double c000 = c[0], c001 = c[1], c010 = c[2], c011 = c[3];
  const double c100 = c[4], c101 = c[5], c110 = c[6], c111 = c[7];
  // An infinite node (beyond max_distance) makes the sum infinite or NaN: either way not within.
  const double x = frac[0], y = frac[1], z = frac[2];
  const double c00 = c000 + z * (c001 - c000), c01 = c010 + z * (c011 - c010);
  const double c10 = c100 + z * (c101 - c100), c11 = c110 + z * (c111 - c110);
  const double c0 = c00 + y * (c01 - c00), c1 = c10 + y * (c11 - c10);
  const double d = c0 + x * (c1 - c0);
  return d < infinity ? d : infinity;
}

}  // namespace mannequin
