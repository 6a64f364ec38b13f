#include "body/mesh_weld.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <unordered_map>

namespace mannequin {
namespace {

struct DisjointSets {
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int Find(int i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      parent[static_cast<std::size_t>(i)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      i = parent[static_cast<std::size_t>(i)];
    }
    return i;
  }
  // The smaller index stays the representative (the first node in file order).
  void Join(int a, int b) {
    a = Find(a);
    b = Find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
  std::vector<int> parent;
};

struct CellHash {
  std::size_t operator()(const std::array<long long, 3>& c) const {
    // Unsigned arithmetic: the products wrap instead of overflowing (spatial hash primes of
    // Teschner et al. 2003).
    const auto u = [](long long v) { return static_cast<std::uint64_t>(v); };
    return static_cast<std::size_t>(u(c[0]) * 73856093ULL ^ u(c[1]) * 19349663ULL ^
                                    u(c[2]) * 83492791ULL);
  }
};

// Keeps the polygons whose nodes map to distinct nodes and drops exact repeats; keeps the
// nodes they use in their original order, with their file numbers.
Mesh Compact(const Mesh& mesh, const std::vector<Polygon>& polygons,
             const std::vector<int>& node_of, int* dropped) {
  std::vector<Polygon> kept_polygons;
  std::set<std::array<int, 4>> seen;
  std::vector<char> used(mesh.nodes.size(), 0);
  for (const Polygon& p : polygons) {
    std::array<int, 4> corners{-1, -1, -1, -1};
    int size = 0;
    for (int k = 0; k < p.size; ++k) {
      const int n = node_of[static_cast<std::size_t>(p.nodes[static_cast<std::size_t>(k)])];
      if (std::find(corners.begin(), corners.begin() + size, n) == corners.begin() + size) {
        corners[static_cast<std::size_t>(size++)] = n;
      }
    }
    std::array<int, 4> key = corners;
    for (int k = size; k < 4; ++k)
      key[static_cast<std::size_t>(k)] = std::numeric_limits<int>::max();
    std::sort(key.begin(), key.end());
    if (size < 3 || !seen.insert(key).second) {
      ++*dropped;
      continue;
    }
    Polygon q = p;
    q.size = size;
    q.nodes = corners;
    if (size == 3) q.nodes[3] = q.nodes[2];
    for (int k = 0; k < size; ++k)
      used[static_cast<std::size_t>(corners[static_cast<std::size_t>(k)])] = 1;
    kept_polygons.push_back(q);
  }
  Mesh out;
  std::vector<int> new_index(mesh.nodes.size(), -1);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    if (!used[i]) continue;
    new_index[i] = static_cast<int>(out.nodes.size());
    out.nodes.push_back(mesh.nodes[i]);
    out.node_numbers.push_back(mesh.NumberOf(static_cast<int>(i)));
  }
  for (Polygon& q : kept_polygons) {
    for (int k = 0; k < q.size; ++k) {
      q.nodes[static_cast<std::size_t>(k)] =
          new_index[static_cast<std::size_t>(q.nodes[static_cast<std::size_t>(k)])];
    }
    if (q.size == 3) q.nodes[3] = q.nodes[2];
  }
  out.polygons = std::move(kept_polygons);
  return out;
}

double TriangleArea(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return 0.5 * (b - a).cross(c - a).norm();
}

}  // namespace

double BoundingBoxDiagonal(const Mesh& mesh) {
  if (mesh.nodes.empty()) return 0.0;
  Eigen::Vector3d lo = mesh.nodes[0], hi = mesh.nodes[0];
  for (const auto& p : mesh.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return (hi - lo).norm();
}

WeldResult WeldCoincidentNodes(const Mesh& mesh, double tolerance) {
  const std::size_t n = mesh.nodes.size();
  DisjointSets sets(n);
  if (tolerance > 0.0) {
    // Cells of the tolerance's size: any two nodes within it lie in neighbouring cells.
    std::unordered_map<std::array<long long, 3>, std::vector<int>, CellHash> cells;
    // A cell index clamped to what a long long holds (far-off or non-finite nodes of a broken
    // file share the outermost cells instead of overflowing the cast).
    auto index_of = [&](double v) {
      double q = std::floor(v / tolerance);
      if (!(q > -4e18)) q = -4e18;
      if (!(q < 4e18)) q = 4e18;
      return static_cast<long long>(q);
    };
    auto cell_of = [&](const Eigen::Vector3d& p) {
      return std::array<long long, 3>{index_of(p.x()), index_of(p.y()), index_of(p.z())};
    };
    for (std::size_t i = 0; i < n; ++i) {
      const auto c = cell_of(mesh.nodes[i]);
      for (long long dx = -1; dx <= 1; ++dx) {
        for (long long dy = -1; dy <= 1; ++dy) {
          for (long long dz = -1; dz <= 1; ++dz) {
            auto it = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
            if (it == cells.end()) continue;
            for (int j : it->second) {
              if ((mesh.nodes[static_cast<std::size_t>(j)] - mesh.nodes[i]).norm() <= tolerance) {
                sets.Join(static_cast<int>(i), j);
              }
            }
          }
        }
      }
      cells[c].push_back(static_cast<int>(i));
    }
  }
  std::vector<int> node_of(n);
  WeldResult result;
  for (std::size_t i = 0; i < n; ++i) {
    node_of[i] = sets.Find(static_cast<int>(i));
    if (node_of[i] != static_cast<int>(i)) ++result.merged_nodes;
  }
  result.mesh = Compact(mesh, mesh.polygons, node_of, &result.dropped_polygons);
  return result;
}

std::vector<MeshPart> SplitConnectedParts(const Mesh& mesh) {
  DisjointSets sets(mesh.nodes.size());
  for (const Polygon& p : mesh.polygons) {
    for (int k = 1; k < p.size; ++k) sets.Join(p.nodes[0], p.nodes[static_cast<std::size_t>(k)]);
  }
  std::map<int, std::size_t> part_of_root;
  std::vector<std::vector<Polygon>> sources;
  std::vector<int> identity(mesh.nodes.size());
  std::iota(identity.begin(), identity.end(), 0);
  for (const Polygon& p : mesh.polygons) {
    const int root = sets.Find(p.nodes[0]);
    auto [it, added] = part_of_root.emplace(root, sources.size());
    if (added) sources.emplace_back();
    sources[it->second].push_back(p);
  }
  std::vector<MeshPart> parts;
  for (const std::vector<Polygon>& source : sources) {
    MeshPart part;
    int dropped = 0;
    part.mesh = Compact(mesh, source, identity, &dropped);
    std::map<std::pair<int, int>, int> edge_uses;
    for (const Polygon& p : part.mesh.polygons) {
      for (int k = 0; k < p.size; ++k) {
        const int a = p.nodes[static_cast<std::size_t>(k)];
        const int b = p.nodes[static_cast<std::size_t>((k + 1) % p.size)];
        ++edge_uses[{std::min(a, b), std::max(a, b)}];
      }
      const auto& v = part.mesh.nodes;
      part.area += TriangleArea(v[static_cast<std::size_t>(p.nodes[0])],
                                v[static_cast<std::size_t>(p.nodes[1])],
                                v[static_cast<std::size_t>(p.nodes[2])]);
      if (p.size == 4) {
        part.area += TriangleArea(v[static_cast<std::size_t>(p.nodes[0])],
                                  v[static_cast<std::size_t>(p.nodes[2])],
                                  v[static_cast<std::size_t>(p.nodes[3])]);
      }
    }
    for (const auto& [edge, uses] : edge_uses) {
      if (uses != 1) continue;
      ++part.boundary_edges;
      part.boundary_length += (part.mesh.nodes[static_cast<std::size_t>(edge.first)] -
                               part.mesh.nodes[static_cast<std::size_t>(edge.second)])
                                  .norm();
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : part.mesh.nodes) sum += p;
    part.centre = sum / static_cast<double>(std::max<std::size_t>(1, part.mesh.nodes.size()));
    part.size = BoundingBoxDiagonal(part.mesh);
    parts.push_back(std::move(part));
  }
  std::stable_sort(parts.begin(), parts.end(),
                   [](const MeshPart& a, const MeshPart& b) { return a.area > b.area; });
  return parts;
}

}  // namespace mannequin
