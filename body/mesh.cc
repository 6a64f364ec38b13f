#include "body/mesh.h"

#include <algorithm>

namespace mannequin {

void Mesh::NumberNodesSequentially() {
  node_numbers.resize(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) node_numbers[i] = static_cast<int>(i) + 1;
}

void Mesh::Append(const Mesh& other) {
  if (node_numbers.size() != nodes.size()) NumberNodesSequentially();
  const int index_offset = static_cast<int>(nodes.size());
  int number_offset = 0;
  for (int n : node_numbers) number_offset = std::max(number_offset, n);
  nodes.insert(nodes.end(), other.nodes.begin(), other.nodes.end());
  for (std::size_t i = 0; i < other.nodes.size(); ++i) {
    node_numbers.push_back(number_offset + other.NumberOf(static_cast<int>(i)));
  }
  for (Polygon p : other.polygons) {
    for (int k = 0; k < 4; ++k) p.nodes[k] += index_offset;
    p.number = 0;
    polygons.push_back(p);
  }
}

}  // namespace mannequin
