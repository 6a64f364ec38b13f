#include "body/edge_loops.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <tuple>
#include <utility>

namespace mannequin {
namespace {

// The index after k around a polygon of `size` nodes (no division in the hot loops).
inline int NextCorner(int k, int size) { return k + 1 == size ? 0 : k + 1; }

// Sides are bucketed by their smaller node (a counting sort), so finding all uses of a side
// costs O(bucket) and the whole pass is linear in the number of polygon sides.
struct SideTable {
  struct Use {
    int other;    // the larger node of the side
    int polygon;  // polygon index using it
  };
  std::vector<int> bucket_start;  // size nodes + 1
  std::vector<Use> uses;          // grouped by smaller node, then sorted by `other`

  SideTable(const Mesh& mesh) {
    const int n = static_cast<int>(mesh.nodes.size());
    bucket_start.assign(n + 1, 0);
    for (const Polygon& p : mesh.polygons) {
      for (int k = 0; k < p.size; ++k) {
        const int a = p.nodes[k], b = p.nodes[NextCorner(k, p.size)];
        ++bucket_start[std::min(a, b) + 1];
      }
    }
    std::partial_sum(bucket_start.begin(), bucket_start.end(), bucket_start.begin());
    uses.resize(bucket_start.back());
    // Filled through the bucket starts themselves (no second table of n ints to fault in):
    // each start advances past its bucket's uses, then all move back by one bucket.
    for (int pi = 0; pi < static_cast<int>(mesh.polygons.size()); ++pi) {
      const Polygon& p = mesh.polygons[pi];
      for (int k = 0; k < p.size; ++k) {
        const int a = p.nodes[k], b = p.nodes[NextCorner(k, p.size)];
        uses[bucket_start[std::min(a, b)]++] = Use{std::max(a, b), pi};
      }
    }
    for (int v = n; v > 0; --v) bucket_start[v] = bucket_start[v - 1];
    bucket_start[0] = 0;
    const auto before = [](const Use& x, const Use& y) {
      return x.other != y.other ? x.other < y.other : x.polygon < y.polygon;
    };
    for (int v = 0; v < n; ++v) {
      Use* const first = uses.data() + bucket_start[v];
      Use* const last = uses.data() + bucket_start[v + 1];
      if (last - first < 2) continue;  // nothing to order (and no pointer past an empty one)
      if (last - first > 16) {
        std::sort(first, last, before);
        continue;
      }
      // A node has a handful of sides: an insertion sort (the same order: `before` is total).
      for (Use* i = first + 1; i < last; ++i) {
        const Use u = *i;
        Use* j = i;
        for (; j > first && before(u, *(j - 1)); --j) *j = *(j - 1);
        *j = u;
      }
    }
  }

  // Range [first, last) of uses of side {a, b}.
  std::pair<int, int> Find(int a, int b) const {
    const int lo = std::min(a, b), hi = std::max(a, b);
    int first = bucket_start[lo];
    const int end = bucket_start[lo + 1];
    while (first < end && uses[first].other < hi) ++first;
    int last = first;
    while (last < end && uses[last].other == hi) ++last;
    return {first, last};
  }
};

// The node of polygon p next to `v` on the side other than the one shared with `u`.
int OtherNeighbour(const Polygon& p, int v, int u) {
  for (int k = 0; k < p.size; ++k) {
    if (p.nodes[k] != v) continue;
    const int prev = p.nodes[(k + p.size - 1) % p.size];
    const int next = p.nodes[(k + 1) % p.size];
    if (prev == u) return next;
    if (next == u) return prev;
  }
  return -1;
}

double PolygonAreaTwice(const Mesh& mesh, const Polygon& p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& o = mesh.nodes[p.nodes[0]];
  for (int k = 1; k + 1 < p.size; ++k) {
    sum += (mesh.nodes[p.nodes[k]] - o).cross(mesh.nodes[p.nodes[k + 1]] - o);
  }
  return sum.norm();
}

}  // namespace

void MeasureLoop(const Mesh& mesh, EdgeLoop& loop) {
  const int n = static_cast<int>(loop.nodes.size());
  loop.length = 0.0;
  loop.centroid.setZero();
  if (n < 2) return;
  std::vector<double> arc(n + 1, 0.0);  // arc length at each node from node 0
  Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& a = mesh.nodes[loop.nodes[i]];
    const Eigen::Vector3d& b = mesh.nodes[loop.nodes[(i + 1) % n]];
    const double l = (b - a).norm();
    weighted += l * 0.5 * (a + b);
    arc[i + 1] = arc[i] + l;
  }
  loop.length = arc[n];
  if (loop.length <= 0.0) {
    for (int v : loop.nodes) loop.centroid += mesh.nodes[v];
    loop.centroid /= n;
    return;
  }
  loop.centroid = weighted / loop.length;

  // Best-fit plane: smallest principal axis of the nodes' scatter about the centroid, each
  // node weighted by half its two sides so that uneven sampling does not tilt the plane.
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  Eigen::Vector3d area_vector = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const double w =
        0.5 * ((arc[i + 1] - arc[i]) + (i == 0 ? arc[n] - arc[n - 1] : arc[i] - arc[i - 1]));
    const Eigen::Vector3d d = mesh.nodes[loop.nodes[i]] - loop.centroid;
    scatter += w * d * d.transpose();
    area_vector += d.cross(mesh.nodes[loop.nodes[(i + 1) % n]] - loop.centroid);
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  if (normal.dot(area_vector) < 0.0) normal = -normal;
  loop.plane_normal = normal;
  double sq = 0.0;
  for (int v : loop.nodes) {
    const double dist = (mesh.nodes[v] - loop.centroid).dot(normal);
    sq += dist * dist;
  }
  loop.planarity_rms = std::sqrt(sq / n);

  // Opposite node of i: the node whose arc position is nearest arc[i] + L/2 (two pointers).
  double sum = 0.0;
  loop.widths.min = std::numeric_limits<double>::infinity();
  loop.widths.max = 0.0;
  int j = 0;
  for (int i = 0; i < n; ++i) {
    const double target = arc[i] + 0.5 * loop.length;
    auto arc_at = [&](int k) { return k < n ? arc[k] : arc[k - n] + loop.length; };
    if (j < i) j = i;
    while (j + 1 < i + n && std::abs(arc_at(j + 1) - target) <= std::abs(arc_at(j) - target)) ++j;
    const double width = (mesh.nodes[loop.nodes[j % n]] - mesh.nodes[loop.nodes[i]]).norm();
    sum += width;
    loop.widths.min = std::min(loop.widths.min, width);
    loop.widths.max = std::max(loop.widths.max, width);
  }
  loop.widths.mean = sum / n;
}

namespace {

// Degenerate polygons (twice the area below a tiny fraction of the squared longest side) and
// nodes no polygon uses.
void FindDegenerateParts(const Mesh& mesh, MeshDiagnostics& diag) {
  const int node_count = static_cast<int>(mesh.nodes.size());
  std::vector<char> referenced(node_count, 0);
  for (int pi = 0; pi < static_cast<int>(mesh.polygons.size()); ++pi) {
    const Polygon& p = mesh.polygons[pi];
    for (int k = 0; k < p.size; ++k) referenced[p.nodes[k]] = 1;
    double longest = 0.0;
    for (int k = 0; k < p.size; ++k) {
      longest = std::max(
          longest,
          (mesh.nodes[p.nodes[NextCorner(k, p.size)]] - mesh.nodes[p.nodes[k]]).squaredNorm());
    }
    if (PolygonAreaTwice(mesh, p) <= 1e-12 * longest || longest == 0.0) {
      diag.degenerate_polygons.push_back(pi);
    }
  }
  for (int v = 0; v < node_count; ++v) {
    if (!referenced[v]) diag.unreferenced_nodes.push_back(v);
  }
}

struct BoundarySide {
  int a, b, polygon;  // the polygon runs from a to b
};

// Unique sides: boundary (one use; returned in the direction their polygon runs along them,
// in polygon order so that a loop runs in the polygon's winding direction) and non-manifold
// (more than two uses; into `diag`).
std::vector<BoundarySide> FindBoundarySides(const Mesh& mesh, const SideTable& table,
                                            MeshDiagnostics& diag) {
  std::vector<BoundarySide> boundary;
  for (int v = 0; v < static_cast<int>(mesh.nodes.size()); ++v) {
    const int end = table.bucket_start[v + 1];
    for (int i = table.bucket_start[v]; i < end;) {
      int j = i;
      while (j < end && table.uses[j].other == table.uses[i].other) ++j;
      if (j - i == 1) {
        const int w = table.uses[i].other, pi = table.uses[i].polygon;
        const Polygon& p = mesh.polygons[pi];
        bool forward = false;
        for (int k = 0; k < p.size; ++k) {
          forward = forward || (p.nodes[k] == v && p.nodes[NextCorner(k, p.size)] == w);
        }
        boundary.push_back(forward ? BoundarySide{v, w, pi} : BoundarySide{w, v, pi});
      }
      if (j - i > 2) diag.non_manifold_sides.emplace_back(v, table.uses[i].other);
      i = j;
    }
  }
  std::sort(boundary.begin(), boundary.end(), [](const BoundarySide& x, const BoundarySide& y) {
    return x.polygon != y.polygon ? x.polygon < y.polygon : std::tie(x.a, x.b) < std::tie(y.a, y.b);
  });
  return boundary;
}

// Walks the boundary sides into loops and open chains.
class BoundaryWalk {
 public:
  BoundaryWalk(const Mesh& mesh, const SideTable& table, std::vector<BoundarySide> boundary)
      : mesh_(mesh),
        table_(table),
        boundary_(std::move(boundary)),
        used_(boundary_.size(), 0),
        position_(mesh.nodes.size(), -1) {
    // Boundary adjacency per node (CSR): side ids touching each node.
    const int node_count = static_cast<int>(mesh.nodes.size());
    adj_start_.assign(node_count + 1, 0);
    for (const auto& s : boundary_) {
      ++adj_start_[s.a + 1];
      ++adj_start_[s.b + 1];
    }
    std::partial_sum(adj_start_.begin(), adj_start_.end(), adj_start_.begin());
    adj_.resize(adj_start_.back());
    std::vector<int> fill(adj_start_.begin(), adj_start_.end() - 1);
    for (int s = 0; s < static_cast<int>(boundary_.size()); ++s) {
      adj_[fill[boundary_[s].a]++] = s;
      adj_[fill[boundary_[s].b]++] = s;
    }
  }

  // Open chains first, from their ends, so each is reported whole; then closed loops, each
  // started along its first polygon's winding direction; then the pinch nodes.
  void Run(EdgeLoopResult& result) {
    const int node_count = static_cast<int>(mesh_.nodes.size());
    for (int v = 0; v < node_count; ++v) {
      if (Degree(v) % 2 == 0) continue;
      for (int k = adj_start_[v]; k < adj_start_[v + 1]; ++k) {
        if (!used_[adj_[k]]) Walk(adj_[k], v, result);
      }
    }
    for (int s = 0; s < static_cast<int>(boundary_.size()); ++s) {
      if (!used_[s]) Walk(s, boundary_[s].a, result);
    }
    for (int v = 0; v < node_count; ++v) {
      if (Degree(v) > 2) result.diagnostics.pinch_nodes.push_back(v);
    }
  }

 private:
  int Degree(int v) const { return adj_start_[v + 1] - adj_start_[v]; }
  int OtherEnd(int s, int v) const { return boundary_[s].a == v ? boundary_[s].b : boundary_[s].a; }

  // The boundary side to leave `v` by after arriving along side `in_side`: at an ordinary
  // node the only other one; at a pinch node the one found by walking around `v` from the
  // incoming side's polygon through its neighbours across interior sides.
  int NextSide(int in_side, int v) const {
    if (Degree(v) == 2) {
      for (int k = adj_start_[v]; k < adj_start_[v + 1]; ++k) {
        if (adj_[k] != in_side && !used_[adj_[k]]) return adj_[k];
      }
      return -1;
    }
    int polygon = boundary_[in_side].polygon;
    int from = OtherEnd(in_side, v);
    for (std::size_t guard = 0; guard <= mesh_.polygons.size(); ++guard) {
      const int w = OtherNeighbour(mesh_.polygons[polygon], v, from);
      if (w < 0) break;
      const auto [first, last] = table_.Find(v, w);
      if (last - first == 1) {
        for (int k = adj_start_[v]; k < adj_start_[v + 1]; ++k) {
          const int s = adj_[k];
          if (!used_[s] && s != in_side && OtherEnd(s, v) == w) return s;
        }
        break;
      }
      if (last - first != 2) break;  // non-manifold: fall back below
      polygon = table_.uses[first].polygon == polygon ? table_.uses[first + 1].polygon
                                                      : table_.uses[first].polygon;
      from = w;
    }
    for (int k = adj_start_[v]; k < adj_start_[v + 1]; ++k) {
      if (!used_[adj_[k]]) return adj_[k];
    }
    return -1;
  }

  // Walks unused boundary sides from `start_node`. Whenever the walk comes back to a node
  // already on its path, the part since that node's earlier visit is a closed loop: it is cut
  // off, so every loop is simple (no node twice) even where loops touch at a pinch node. What
  // remains when no unused side continues the path is an open chain.
  void Walk(int start_side, int start_node, EdgeLoopResult& result) {
    std::vector<int> path{start_node};
    position_[start_node] = 0;
    int side = start_side;
    int v = start_node;
    while (side >= 0) {
      used_[side] = 1;
      v = OtherEnd(side, v);
      if (position_[v] >= 0) {
        const int from = position_[v];
        result.loops.emplace_back().nodes.assign(path.begin() + from, path.end());
        for (std::size_t k = from + 1; k < path.size(); ++k) position_[path[k]] = -1;
        path.resize(from + 1);
      } else {
        position_[v] = static_cast<int>(path.size());
        path.push_back(v);
      }
      side = NextSide(side, v);
    }
    for (int u : path) position_[u] = -1;
    if (path.size() > 1) result.diagnostics.open_chains.push_back(std::move(path));
  }

  const Mesh& mesh_;
  const SideTable& table_;
  const std::vector<BoundarySide> boundary_;
  std::vector<int> adj_start_, adj_;
  std::vector<char> used_;
  std::vector<int> position_;  // index of a node in the current path, or -1
};

}  // namespace

EdgeLoopResult FindEdgeLoops(const Mesh& mesh) {
  EdgeLoopResult result;
  const SideTable table(mesh);
  FindDegenerateParts(mesh, result.diagnostics);
  BoundaryWalk(mesh, table, FindBoundarySides(mesh, table, result.diagnostics)).Run(result);
  for (EdgeLoop& loop : result.loops) MeasureLoop(mesh, loop);
  return result;
}

}  // namespace mannequin
