// The forward model of a tree of rigid groups that each turn about a pivot and stretch along
// their own axes: the body's 10 animated groups (SPEC 6.5; body/body_model.h gives the tree as
// kGroupParents), posed by align, laid out as the skinned glTF's joints. Templated on the
// scalar so that Ceres autodiff runs through it; the rotation is the caller's (a quaternion
// block for Ceres, a matrix elsewhere), so this floor needs Eigen only.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

namespace mannequin {

// A tree over N groups: each group's parent (-1 for the root) and an order that meets every
// parent before its children.
template <std::size_t N>
struct GroupTree {
  std::array<int, N> parent{};
  std::array<int, N> order{};  // parents first

  // Edges from group g to the root (0 for the root).
  constexpr int Depth(int g) const {
    int depth = 0;
    for (int h = parent[g]; h >= 0; h = parent[h]) ++depth;
    return depth;
  }
};

// The tree of a parent table, ordered by depth (ties in index order). The table must be a tree
// (one root, no cycle); a constexpr use fails to compile otherwise.
template <std::size_t N>
constexpr GroupTree<N> MakeGroupTree(const std::array<int, N>& parent) {
  constexpr int kCount = static_cast<int>(N);
  GroupTree<N> tree;
  tree.parent = parent;
  int n = 0;
  for (int depth = 0; n < kCount && depth < kCount; ++depth) {
    for (int g = 0; g < kCount; ++g) {
      if (tree.Depth(g) == depth) tree.order[n++] = g;
    }
  }
  return tree;
}

// World rotation of every group from the rotations relative to their parents:
// W_root = R_root, W_g = W_parent(g) R_g.
template <std::size_t N>
std::array<Eigen::Matrix3d, N> GroupWorldRotations(const GroupTree<N>& tree,
                                                   const std::array<Eigen::Matrix3d, N>& relative) {
  std::array<Eigen::Matrix3d, N> world;
  for (const int g : tree.order) {
    world[g] =
        tree.parent[g] < 0 ? relative[g] : Eigen::Matrix3d(world[tree.parent[g]] * relative[g]);
  }
  return world;
}

template <typename T>
using GroupVec3 = Eigen::Matrix<T, 3, 1>;

// A group's per-axis scaling S d = d + sum_k (s_k - 1) e_k (e_k . d), with e_k the columns
// of `axes` (orthonormal) and s_k = scale[k].
template <typename T>
GroupVec3<T> StretchAlong(const Eigen::Matrix3d& axes, const T* scale, const GroupVec3<T>& d) {
  GroupVec3<T> out = d;
  for (int k = 0; k < 3; ++k) {
    const GroupVec3<T> e = axes.col(k).cast<T>();
    out += (scale[k] - T(1)) * e * e.dot(d);
  }
  return out;
}

// World position of a point of `group`. A group's scale stretches only its own points, not
// its descendants' (a longer upper arm moves the forearm, it does not lengthen it): with
// anchor a = x and arm u (0 for a point of the group itself), for g from the group up to the
// root
//   u <- R_g (S_g (a - pivot_g) + u),  a <- pivot_g,
// and x_world = t + u (t places the root's pivot). `posture` gives, per group, Pivot(g) (in
// the rest frame), Stretch(g, d) = S_g d, Rotate(g, d) = R_g d, and Translation() = t.
template <typename T, std::size_t N, typename Posture>
GroupVec3<T> PointInWorld(const GroupTree<N>& tree, const Posture& posture, int group,
                          GroupVec3<T> anchor, GroupVec3<T> arm = GroupVec3<T>::Zero()) {
  for (int g = group; g != -1; g = tree.parent[g]) {
    const GroupVec3<T> pivot = posture.Pivot(g);
    GroupVec3<T> d = posture.Stretch(g, GroupVec3<T>(anchor - pivot));
    d += arm;
    arm = posture.Rotate(g, d);
    anchor = pivot;
  }
  return posture.Translation() + arm;
}

// A posture held as plain values (double): rotation matrices relative to the parent, scale
// axes and factors, pivots and the root's translation. What PointInWorld needs for tools and
// tests that do not solve for the posture.
template <std::size_t N>
struct GroupTreePosture {
  std::array<Eigen::Matrix3d, N> rotation;    // R_g, relative to the parent
  std::array<Eigen::Matrix3d, N> scale_axes;  // columns e_gk
  std::array<Eigen::Vector3d, N> scale;       // s_gk
  std::array<Eigen::Vector3d, N> pivot;       // in the rest frame
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  Eigen::Vector3d Pivot(int g) const { return pivot[g]; }
  Eigen::Vector3d Stretch(int g, const Eigen::Vector3d& d) const {
    return StretchAlong(scale_axes[g], scale[g].data(), d);
  }
  Eigen::Vector3d Rotate(int g, const Eigen::Vector3d& d) const { return rotation[g] * d; }
  Eigen::Vector3d Translation() const { return translation; }
};

}  // namespace mannequin
