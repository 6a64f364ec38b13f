// A polygon mesh as the legacy formats and the scan pipeline see it: nodes with their file
// numbers, polygons of 3 or 4 nodes (indices into `nodes`), and the element number and
// material the legacy format carries per polygon.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace mannequin {

struct Polygon {
  std::array<int, 4> nodes{};  // 0-based indices into Mesh::nodes; only the first `size` count
  int size = 0;                // 3 (triangle) or 4 (quad)
  int number = 0;              // element number from the file (1-based), 0 when none
  int material = 1;            // material number of the legacy format

  static Polygon Triangle(int a, int b, int c) { return Polygon{{a, b, c, c}, 3}; }
  static Polygon Quad(int a, int b, int c, int d) { return Polygon{{a, b, c, d}, 4}; }
};

// An undirected polygon side (node indices a, b in either order) as one 64-bit key, for the
// side maps of boundary finding, cutting and repair (SPEC 6.1: a side is an undirected pair).
inline std::uint64_t SideKey(int a, int b) {
  const auto lo = static_cast<std::uint32_t>(a < b ? a : b);
  const auto hi = static_cast<std::uint32_t>(a < b ? b : a);
  return (static_cast<std::uint64_t>(lo) << 32) | hi;
}

struct Mesh {
  std::vector<Eigen::Vector3d> nodes;  // positions, in the frame the producer states
  std::vector<int> node_numbers;       // 1-based file number of each node (same size as nodes)
  std::vector<Polygon> polygons;

  std::size_t NodeCount() const { return nodes.size(); }
  // Number shown to users for node index i (the file's own numbering).
  int NumberOf(int index) const { return node_numbers.empty() ? index + 1 : node_numbers[index]; }
  // Fills node_numbers with 1..n when the producer had none.
  void NumberNodesSequentially();
  // Appends `other`, renumbering its nodes after this mesh's largest node number.
  void Append(const Mesh& other);
};

}  // namespace mannequin
