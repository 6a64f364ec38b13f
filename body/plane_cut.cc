#include "body/plane_cut.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <unordered_set>

#include "core/error.h"

namespace mannequin {
namespace {

struct UnionFind {
  std::vector<int> parent;
  int Add() {
    parent.push_back(static_cast<int>(parent.size()));
    return parent.back();
  }
  int Find(int x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  }
  void Join(int a, int b) { parent[Find(a)] = Find(b); }
};

// Builds the analysis; one instance per AnalyseCut call.
class CutBuilder {
 public:
  CutBuilder(Mesh& mesh, const CutSurface& surface, CutAnalysis& out)
      : mesh_(mesh), surface_(surface), out_(out) {}

  int ZeroPoint(int node) {
    auto [it, inserted] = zero_points_.try_emplace(node, static_cast<int>(out_.points.size()));
    if (inserted) {
      CutAnalysis::CutPoint p;
      p.node = node;
      p.position = mesh_.nodes[node];
      out_.points.push_back(p);
      uf_.Add();
    }
    return it->second;
  }

  int CrossingPoint(int a, int b) {
    auto [it, inserted] =
        crossings_.try_emplace(SideKey(a, b), static_cast<int>(out_.points.size()));
    if (inserted) {
      CutAnalysis::CutPoint p;
      // Computed from the distal node towards the proximal one, so both polygons sharing the
      // side get the bit-identical point regardless of their orientation.
      const int from = out_.node_side[a] > 0 ? a : b;
      const int to = from == a ? b : a;
      p.a = from;
      p.b = to;
      p.position = surface_.Crossing(mesh_.nodes[from], mesh_.nodes[to]);
      out_.points.push_back(p);
      uf_.Add();
    }
    return it->second;
  }

  void AddLoopSide(int p, int q) {
    if (p == q) return;
    if (!loop_side_keys_.insert(SideKey(p, q)).second) return;
    loop_sides_.emplace_back(p, q);
    uf_.Join(p, q);
  }

  // Splits a polygon given by `corners` (3 or 4 nodes) whose nodes lie on both sides. Returns
  // false when the surface meets its boundary in other than two points (a saddle quad or a
  // degenerate touch); the caller then splits it into triangles, which always succeed.
  bool SplitSimple(const std::vector<int>& corners, std::vector<CutAnalysis::Piece>& pieces,
                   std::vector<std::pair<int, int>>& chords) {
    const int k = static_cast<int>(corners.size());
    std::vector<int> code;
    std::vector<int8_t> sign;
    std::vector<int> point;  // cut point id per item, -1 if none
    for (int i = 0; i < k; ++i) {
      const int v = corners[i], w = corners[(i + 1) % k];
      const int8_t sv = out_.node_side[v], sw = out_.node_side[w];
      code.push_back(v);
      sign.push_back(sv);
      point.push_back(sv == 0 ? -2 : -1);  // resolved below for zero nodes
      if (sv * sw == -1) {
        code.push_back(-1);
        sign.push_back(0);
        point.push_back(-3);  // crossing, resolved below
        crossing_ends_.emplace_back(v, w);
      }
    }
    int zeros = 0;
    for (int8_t s : sign) zeros += s == 0;
    if (zeros != 2) {
      crossing_ends_.clear();
      return false;
    }
    std::size_t next_crossing = 0;
    for (std::size_t i = 0; i < code.size(); ++i) {
      if (point[i] == -2) {
        point[i] = ZeroPoint(code[i]);
      } else if (point[i] == -3) {
        const auto [v, w] = crossing_ends_[next_crossing++];
        point[i] = CrossingPoint(v, w);
        code[i] = -1 - point[i];
      }
    }
    crossing_ends_.clear();
    for (int8_t side : {int8_t{1}, int8_t{-1}}) {
      CutAnalysis::Piece piece;
      piece.side = side;
      for (std::size_t i = 0; i < code.size(); ++i) {
        if (sign[i] == 0 || sign[i] == side) piece.corners.push_back(code[i]);
      }
      pieces.push_back(std::move(piece));
    }
    int first = -1, second = -1;
    for (std::size_t i = 0; i < code.size(); ++i) {
      if (sign[i] != 0) continue;
      (first < 0 ? first : second) = point[i];
    }
    chords.emplace_back(first, second);
    return true;
  }

  void RecordPlaneSides(const std::vector<int>& corners, int8_t side) {
    // Mesh sides with both nodes on the surface separate two polygons; if those are on
    // opposite sides the mesh side is part of the cut loop.
    const int k = static_cast<int>(corners.size());
    for (int i = 0; i < k; ++i) {
      const int v = corners[i], w = corners[(i + 1) % k];
      if (v < 0 || w < 0) continue;
      if (out_.node_side[v] != 0 || out_.node_side[w] != 0) continue;
      plane_side_mask_[SideKey(v, w)] |= side > 0 ? 1 : 2;
    }
  }

  void Finish() {
    for (const auto& [key, mask] : plane_side_mask_) {
      if (mask != 3) continue;
      const int v = static_cast<int>(key >> 32), w = static_cast<int>(key & 0xffffffffu);
      AddLoopSide(ZeroPoint(v), ZeroPoint(w));
    }
    // Group loop sides into cross-sections by connected cut points.
    const int n = static_cast<int>(out_.points.size());
    out_.point_section.assign(n, -1);
    std::unordered_map<int, int> section_of_root;
    for (const auto& [p, q] : loop_sides_) {
      const int root = uf_.Find(p);
      auto [it, inserted] =
          section_of_root.try_emplace(root, static_cast<int>(out_.sections.size()));
      if (inserted) out_.sections.emplace_back();
      CutCrossSection& s = out_.sections[it->second];
      s.sides.emplace_back(p, q);
      const Eigen::Vector3d& a = out_.points[p].position;
      const Eigen::Vector3d& b = out_.points[q].position;
      const double length = (b - a).norm();
      s.length += length;
      s.centroid += length * 0.5 * (a + b);
    }
    for (int i = 0; i < n; ++i) {
      auto it = section_of_root.find(uf_.Find(i));
      if (it != section_of_root.end()) {
        out_.point_section[i] = it->second;
        ++out_.sections[it->second].point_count;
      }
    }
    for (CutCrossSection& s : out_.sections) {
      if (s.length > 0.0) {
        s.centroid /= s.length;
      } else if (!s.sides.empty()) {
        s.centroid = out_.points[s.sides[0].first].position;
      }
    }
  }

 private:
  Mesh& mesh_;
  const CutSurface& surface_;
  CutAnalysis& out_;
  UnionFind uf_;
  std::unordered_map<int, int> zero_points_;
  std::unordered_map<std::uint64_t, int> crossings_;
  std::unordered_set<std::uint64_t> loop_side_keys_;
  std::vector<std::pair<int, int>> loop_sides_;
  std::unordered_map<std::uint64_t, int> plane_side_mask_;
  std::vector<std::pair<int, int>> crossing_ends_;
};

// Fan-triangulates a pentagon from the corner opposite its cut chord (the chord joins the two
// consecutive on-surface corners), which gives better-shaped triangles than an arbitrary fan.
void AppendPiecePolygons(const std::vector<int>& nodes, const std::vector<bool>& on_surface,
                         int material, std::vector<Polygon>& out) {
  const int k = static_cast<int>(nodes.size());
  if (k == 3) {
    out.push_back(Polygon::Triangle(nodes[0], nodes[1], nodes[2]));
  } else if (k == 4) {
    out.push_back(Polygon::Quad(nodes[0], nodes[1], nodes[2], nodes[3]));
  } else {
    int apex = 0;
    for (int j = 0; j < k; ++j) {
      if (on_surface[j] && on_surface[(j + 1) % k]) {
        apex = (j + 1 + (k - 1) / 2) % k;
        break;
      }
    }
    for (int i = 1; i + 1 < k; ++i) {
      out.push_back(
          Polygon::Triangle(nodes[apex], nodes[(apex + i) % k], nodes[(apex + i + 1) % k]));
    }
  }
  (void)material;
}

// Side of a polygon whose nodes all lie on the surface (see PolygonSide).
int8_t InSurfaceSide(const Mesh& mesh, const Polygon& polygon, const CutSurface& surface) {
  // Newell's normal (area-weighted, robust for non-planar quads) and the polygon's centre.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero(), centre = Eigen::Vector3d::Zero();
  for (int k = 0; k < polygon.size; ++k) {
    const Eigen::Vector3d& a = mesh.nodes[polygon.nodes[k]];
    const Eigen::Vector3d& b = mesh.nodes[polygon.nodes[(k + 1) % polygon.size]];
    normal += a.cross(b);
    centre += a / polygon.size;
  }
  return normal.dot(surface.ActivePlane(centre).normal) > 0.0 ? -1 : 1;
}

}  // namespace

CutSurface CutSurface::FromPlane(const Plane& plane) {
  CutSurface s;
  s.front = plane;
  return s;
}

CutSurface CutSurface::FromTwoPlanes(const Plane& front, const Plane& back) {
  CutSurface s;
  s.front = front;
  s.back = back;
  s.piecewise = true;
  return s;
}

const Plane& CutSurface::ActivePlane(const Eigen::Vector3d& p) const {
  return !piecewise || front.SignedDistance(p) <= back.SignedDistance(p) ? front : back;
}

Eigen::Vector3d CutSurface::Crossing(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  // Walk from the distal end so that the result is independent of the argument order.
  if (!(Value(a) > 0.0) && Value(b) > 0.0) return Crossing(b, a);
  const Eigen::Vector3d d = b - a;
  // Along a + t d each plane's signed distance is linear, f_i(t) = f_i(0) + t (f_i(1) - f_i(0)),
  // and the surface value is their minimum, so it first reaches zero at the smallest root t_i
  // of a plane whose distance turns negative: t_i = f_i(0) / (f_i(0) - f_i(1)).
  double t = 1.0;
  const Plane* planes[2] = {&front, &back};
  for (int i = 0; i < (piecewise ? 2 : 1); ++i) {
    const double f0 = planes[i]->SignedDistance(a), f1 = planes[i]->SignedDistance(b);
    if (f1 < 0.0 && f0 > f1) t = std::min(t, std::clamp(f0 / (f0 - f1), 0.0, 1.0));
  }
  return a + t * d;
}

void PlaneCutOptions::Check() const {
  if (!(snap_tolerance >= 0.0) || !std::isfinite(snap_tolerance)) {
    throw Error(ErrorLocation{"", 0, "snap_tolerance"}, "expected a finite value >= 0");
  }
}

CutAnalysis AnalyseCut(Mesh& mesh, const std::vector<int>& piece, const CutSurface& surface,
                       const PlaneCutOptions& options) {
  options.Check();
  CutAnalysis out;
  out.surface = surface;
  out.node_side.assign(mesh.nodes.size(), 2);
  for (int pi : piece) {
    const Polygon& poly = mesh.polygons[pi];
    for (int k = 0; k < poly.size; ++k) {
      const int v = poly.nodes[k];
      if (out.node_side[v] != 2) continue;
      Eigen::Vector3d& p = mesh.nodes[v];
      const Plane& plane = surface.ActivePlane(p);
      const double value = plane.SignedDistance(p);
      if (std::abs(value) <= options.snap_tolerance) {
        if (value != 0.0) {
          p -= value * plane.normal;
          ++out.snapped_nodes;
        }
        out.node_side[v] = 0;
      } else {
        out.node_side[v] = value > 0.0 ? 1 : -1;
      }
    }
  }

  CutBuilder builder(mesh, surface, out);
  std::vector<int> corners;
  for (int pi : piece) {
    const Polygon& poly = mesh.polygons[pi];
    corners.assign(poly.nodes.begin(), poly.nodes.begin() + poly.size);
    bool pos = false, neg = false;
    for (int v : corners) {
      pos |= out.node_side[v] > 0;
      neg |= out.node_side[v] < 0;
    }
    if (!(pos && neg)) {
      builder.RecordPlaneSides(corners, pos ? 1 : (neg ? -1 : InSurfaceSide(mesh, poly, surface)));
      continue;
    }
    CutAnalysis::SplitPolygon split;
    split.polygon = pi;
    std::vector<std::pair<int, int>> chords;
    if (!builder.SplitSimple(corners, split.pieces, chords)) {
      assert(corners.size() == 4);
      const std::vector<int> triangles[2] = {{corners[0], corners[1], corners[2]},
                                             {corners[0], corners[2], corners[3]}};
      for (const auto& tri : triangles) {
        bool tp = false, tn = false;
        for (int v : tri) {
          tp |= out.node_side[v] > 0;
          tn |= out.node_side[v] < 0;
        }
        if (tp && tn) {
          const bool ok = builder.SplitSimple(tri, split.pieces, chords);
          assert(ok);
          (void)ok;
        } else {
          split.pieces.push_back({tri, static_cast<int8_t>(tp ? 1 : (tn ? -1 : 1))});
        }
      }
    }
    for (const auto& piece_polygon : split.pieces) {
      builder.RecordPlaneSides(piece_polygon.corners, piece_polygon.side);
    }
    for (const auto& [p, q] : chords) builder.AddLoopSide(p, q);
    split.section = chords.empty() ? -1 : chords.front().first;  // a point id for now
    out.split.push_back(std::move(split));
  }
  builder.Finish();
  for (auto& split : out.split) {
    if (split.section >= 0) split.section = out.point_section[split.section];
  }
  return out;
}

AppliedCut ApplyCut(Mesh& mesh, const CutAnalysis& analysis, const std::vector<int>& sections) {
  AppliedCut out;
  std::vector<bool> chosen(analysis.sections.size(), false);
  for (int s : sections) {
    assert(s >= 0 && s < static_cast<int>(chosen.size()));
    chosen[s] = true;
  }
  int next_number = 0;
  if (!mesh.node_numbers.empty()) {
    next_number = *std::max_element(mesh.node_numbers.begin(), mesh.node_numbers.end());
  }
  std::vector<int> point_node(analysis.points.size(), -1);
  auto node_of_point = [&](int id) {
    if (point_node[id] >= 0) return point_node[id];
    const auto& point = analysis.points[id];
    if (point.node >= 0) {
      point_node[id] = point.node;
    } else {
      point_node[id] = static_cast<int>(mesh.nodes.size());
      mesh.nodes.push_back(point.position);
      if (!mesh.node_numbers.empty()) mesh.node_numbers.push_back(++next_number);
      ++out.added_nodes;
    }
    return point_node[id];
  };

  std::vector<Polygon> pieces;
  std::vector<int> nodes;
  std::vector<bool> on_surface;
  for (const auto& split : analysis.split) {
    if (split.section < 0 || !chosen[split.section]) continue;
    out.removed_polygons.push_back(split.polygon);
    const Polygon original = mesh.polygons[split.polygon];
    for (const auto& piece : split.pieces) {
      nodes.clear();
      on_surface.clear();
      for (int c : piece.corners) {
        nodes.push_back(c >= 0 ? c : node_of_point(-1 - c));
        on_surface.push_back(c < 0 || analysis.node_side[c] == 0);
      }
      pieces.clear();
      AppendPiecePolygons(nodes, on_surface, original.material, pieces);
      for (Polygon& p : pieces) {
        p.material = original.material;
        p.number = 0;
        out.added_polygons.push_back(static_cast<int>(mesh.polygons.size()));
        out.added_sides.push_back(piece.side);
        mesh.polygons.push_back(p);
      }
    }
  }
  for (int s : sections) {
    for (const auto& [p, q] : analysis.sections[s].sides) {
      out.loop_sides.emplace_back(node_of_point(p), node_of_point(q));
    }
  }
  return out;
}

int PolygonSide(const CutAnalysis& analysis, const Mesh& mesh, const Polygon& polygon) {
  bool pos = false, neg = false;
  for (int k = 0; k < polygon.size; ++k) {
    const int v = polygon.nodes[k];
    const int s = v < static_cast<int>(analysis.node_side.size()) ? analysis.node_side[v] : 0;
    pos |= s == 1;
    neg |= s == -1;
  }
  return pos ? 1 : (neg ? -1 : InSurfaceSide(mesh, polygon, analysis.surface));
}

MeshCut CutMesh(const Mesh& mesh, const CutSurface& surface, const PlaneCutOptions& options) {
  MeshCut out;
  out.mesh = mesh;
  std::vector<int> piece(mesh.polygons.size());
  std::iota(piece.begin(), piece.end(), 0);
  const CutAnalysis analysis = AnalyseCut(out.mesh, piece, surface, options);
  std::vector<int> all(analysis.sections.size());
  std::iota(all.begin(), all.end(), 0);
  const AppliedCut applied = ApplyCut(out.mesh, analysis, all);
  out.new_nodes = applied.added_nodes;
  out.sections = static_cast<int>(analysis.sections.size());
  out.loop_sides = applied.loop_sides;
  std::vector<bool> removed(out.mesh.polygons.size(), false);
  for (int r : applied.removed_polygons) removed[r] = true;
  std::vector<Polygon> polygons;
  std::vector<int8_t> sides;
  const int original_count = static_cast<int>(mesh.polygons.size());
  for (int i = 0; i < original_count; ++i) {
    if (removed[i]) continue;
    polygons.push_back(out.mesh.polygons[i]);
    sides.push_back(static_cast<int8_t>(PolygonSide(analysis, out.mesh, out.mesh.polygons[i])));
  }
  for (std::size_t j = 0; j < applied.added_polygons.size(); ++j) {
    polygons.push_back(out.mesh.polygons[applied.added_polygons[j]]);
    sides.push_back(applied.added_sides[j]);
  }
  out.mesh.polygons = std::move(polygons);
  out.polygon_sides = std::move(sides);
  return out;
}

}  // namespace mannequin
