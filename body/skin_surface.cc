#include "body/skin_surface.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>
#include <utility>

namespace mannequin {
namespace {

using Eigen::Vector3d;
using Triangle = std::array<Vector3d, 3>;

// Closest point on triangle abc to p (Ericson 2005, section 5.1.5, Voronoi regions).
Vector3d ClosestPointOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b,
                                const Vector3d& c) {
  const Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// Signed solid angle of triangle abc seen from p (Van Oosterom and Strackee 1983):
// tan(omega / 2) = a.(b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|), a, b, c from p.
double SolidAngle(const Vector3d& p, const Triangle& t) {
  const Vector3d a = t[0] - p, b = t[1] - p, c = t[2] - p;
  const double la = a.norm(), lb = b.norm(), lc = c.norm();
  const double numerator = a.dot(b.cross(c));
  const double denominator = la * lb * lc + a.dot(b) * lc + a.dot(c) * lb + b.dot(c) * la;
  return 2.0 * std::atan2(numerator, denominator);
}

// Moller-Trumbore: where origin + t d = f0 + u e1 + v e2 with t in [0, t_max], if it does
// (e1 = f1 - f0, e2 = f2 - f0, given: SurfaceIndex keeps them per face, the same values).
inline __attribute__((always_inline)) bool CrossFace(const Vector3d& f0, const Vector3d& e1,
                                                     const Vector3d& e2, const Vector3d& origin,
                                                     const Vector3d& direction, double t_max,
                                                     int orientation, SurfaceCrossing& crossing) {
  const Vector3d h = direction.cross(e2);
  const double det = e1.dot(h);
  if (std::abs(det) < 1e-300) return false;  // parallel to the face
  const double inv = 1.0 / det;
  const Vector3d s = origin - f0;
  const double u = inv * s.dot(h);
  if (u < 0.0 || u > 1.0) return false;
  const Vector3d q = s.cross(e1);
  const double v = inv * direction.dot(q);
  if (v < 0.0 || u + v > 1.0) return false;
  const double t = inv * e2.dot(q);
  if (t < 0.0 || t > t_max) return false;
  // det = -d.(e1 x e2): negative when the ray runs along the face normal (outwards for
  // outward-wound faces).
  crossing = {t, (det > 0.0) == (orientation > 0)};
  return true;
}
inline __attribute__((always_inline)) bool CrossFace(const Triangle& f, const Vector3d& origin,
                                                     const Vector3d& direction, double t_max,
                                                     int orientation, SurfaceCrossing& crossing) {
  return CrossFace(f[0], f[1] - f[0], f[2] - f[0], origin, direction, t_max, orientation, crossing);
}

void SortByT(std::vector<SurfaceCrossing>& crossings) {
  std::sort(crossings.begin(), crossings.end(),
            [](const SurfaceCrossing& a, const SurfaceCrossing& b) { return a.t < b.t; });
}

}  // namespace

ClosedSkin CloseSkin(const Mesh& mesh) {
  ClosedSkin solid;
  std::set<std::pair<int, int>> directed;  // the skin's directed sides
  for (const Polygon& poly : mesh.polygons) {
    for (int k = 1; k + 1 < poly.size; ++k) {
      solid.skin.push_back(
          {mesh.nodes[poly.nodes[0]], mesh.nodes[poly.nodes[k]], mesh.nodes[poly.nodes[k + 1]]});
    }
    for (int k = 0; k < poly.size; ++k)
      directed.insert({poly.nodes[k], poly.nodes[(k + 1) % poly.size]});
  }
  solid.loops = FindEdgeLoops(mesh).loops;
  for (const EdgeLoop& loop : solid.loops) {
    const int n = static_cast<int>(loop.nodes.size());
    std::vector<Vector3d> points;
    for (int v : loop.nodes) points.push_back(mesh.nodes[v]);
    // A cap side runs against the skin's side on the same two nodes.
    const bool reverse = n > 1 && directed.count({loop.nodes[0], loop.nodes[1]}) > 0;
    for (int i = 0; i < n; ++i) {
      const Vector3d& u = points[i];
      const Vector3d& w = points[(i + 1) % n];
      solid.caps.push_back(reverse ? Triangle{loop.centroid, w, u} : Triangle{loop.centroid, u, w});
    }
    solid.loop_points.push_back(std::move(points));
  }
  // Signed volume (divergence theorem): sum of a.(b x c) / 6 over the closed surface.
  double volume = 0.0;
  for (const auto* faces : {&solid.skin, &solid.caps}) {
    for (const Triangle& t : *faces) {
      volume += t[0].dot(t[1].cross(t[2])) / 6.0;
      for (const Vector3d& q : t) solid.box.extend(q);
    }
  }
  solid.orientation = volume < 0.0 ? -1 : 1;
  for (const auto& t : solid.skin) solid.skin_mean += t[0] + t[1] + t[2];
  solid.skin_mean /= 3.0 * std::max<std::size_t>(1, solid.skin.size());
  return solid;
}

ClosedSkin NearPart(const ClosedSkin& solid, const Vector3d& centre, double radius) {
  ClosedSkin part;
  part.loops = solid.loops;
  part.loop_points = solid.loop_points;
  part.orientation = solid.orientation;
  part.skin_mean = solid.skin_mean;
  const double r2 = radius * radius;
  auto keep = [&](const std::vector<Triangle>& from, std::vector<Triangle>& to) {
    for (const Triangle& t : from) {
      if ((ClosestPointOnTriangle(centre, t[0], t[1], t[2]) - centre).squaredNorm() > r2) continue;
      to.push_back(t);
      for (const Vector3d& q : t) part.box.extend(q);
    }
  };
  keep(solid.skin, part.skin);
  keep(solid.caps, part.caps);
  return part;
}

ClosedSkin NearPart(const ClosedSkin& solid, const SurfaceIndex& index, const Vector3d& centre,
                    double radius) {
  ClosedSkin part;
  part.loops = solid.loops;
  part.loop_points = solid.loop_points;
  part.orientation = solid.orientation;
  part.skin_mean = solid.skin_mean;
  std::vector<int> faces;
  index.FacesWithin(centre, radius, faces);
  const int skin = static_cast<int>(solid.skin.size());
  for (int f : faces) {
    const Triangle& t = f < skin ? solid.skin[f] : solid.caps[f - skin];
    (f < skin ? part.skin : part.caps).push_back(t);
    for (const Vector3d& q : t) part.box.extend(q);
  }
  return part;
}

std::vector<SurfaceCrossing> RayCrossings(const ClosedSkin& solid, const Vector3d& origin,
                                          const Vector3d& direction, double t_max) {
  std::vector<SurfaceCrossing> crossings;
  auto visit = [&](const std::vector<Triangle>& faces) {
    for (const Triangle& f : faces) {
      SurfaceCrossing x;
      if (CrossFace(f, origin, direction, t_max, solid.orientation, x)) crossings.push_back(x);
    }
  };
  visit(solid.skin);
  visit(solid.caps);
  SortByT(crossings);
  return crossings;
}

double WindingNumber(const ClosedSkin& solid, const Vector3d& p) {
  double omega = 0.0;
  for (const Triangle& t : solid.skin) omega += SolidAngle(p, t);
  for (const Triangle& t : solid.caps) omega += SolidAngle(p, t);
  return std::abs(omega) / (4.0 * std::numbers::pi);
}

bool IsInside(const ClosedSkin& solid, const Vector3d& p) {
  if (!solid.box.contains(p)) return false;
  return WindingNumber(solid, p) > 0.5;
}

double DistanceToSurface(const ClosedSkin& solid, const Vector3d& p, bool with_caps) {
  double best = std::numeric_limits<double>::infinity();
  auto visit = [&](const std::vector<Triangle>& triangles) {
    for (const Triangle& t : triangles)
      best = std::min(best, (ClosestPointOnTriangle(p, t[0], t[1], t[2]) - p).squaredNorm());
  };
  visit(solid.skin);
  if (with_caps) visit(solid.caps);
  return std::sqrt(best);
}

namespace {
constexpr int kLeafFaces = 8;
// Without the winding expansions: the walks of bench/skin_kernels_bench.cc (segments near the
// torso, CPU) took 575-605 us at 8, 516-529 at 4, 485-487 at 2.
constexpr int kLeafFacesWithoutWinding = 2;
// Box padding, m: far above the rounding of a face's closest point or of a crossing's position
// (~1e-16 m), so a box never leaves out a face a query would find.
constexpr double kBoxPad = 1e-7;
}  // namespace

SurfaceIndex::SurfaceIndex(const ClosedSkin& solid, bool with_winding)
    : orientation_(solid.orientation),
      leaf_faces_(with_winding ? kLeafFaces : kLeafFacesWithoutWinding) {
  faces_ = solid.skin;
  faces_.insert(faces_.end(), solid.caps.begin(), solid.caps.end());
  index_.resize(faces_.size());
  for (std::size_t k = 0; k < index_.size(); ++k) index_[k] = static_cast<int>(k);
  if (!faces_.empty()) Build(0, static_cast<int>(faces_.size()));
  std::vector<Triangle> ordered;
  ordered.reserve(faces_.size());
  for (int k : index_) ordered.push_back(faces_[k]);
  faces_ = std::move(ordered);
  planes_.reserve(faces_.size());
  edges_.reserve(faces_.size());
  spheres_.reserve(faces_.size());
  for (const Triangle& t : faces_) {
    const Vector3d e1 = t[1] - t[0], e2 = t[2] - t[0];
    planes_.push_back({t[0], e1.cross(e2), e1.norm() * e2.norm()});
    edges_.push_back({e1, e2});
    const Vector3d centre = (t[0] + t[1] + t[2]) / 3.0;
    double radius = 0.0;
    for (const Vector3d& q : t) radius = std::max(radius, (q - centre).norm());
    spheres_.push_back({centre, radius});
  }
  if (with_winding) BuildDipoles();
}

// a = n . s and a + t_max n . d are the signed (unnormalised) distances of the segment's ends
// from the face's plane; CrossFace computes its t = -a / (n . d) in floating point, with an error
// in n . (origin + t d - f0) of a few ulps of |e1| |e2| (|s| + t_max |d|) (the cross and dot
// products of its inputs; when n . d is that small, |t| comes out far beyond t_max). Both ends
// beyond kMargin times that bound on one side: the plane, so the face, is not crossed in
// [0, t_max], and CrossFace would not find it either. kMargin leaves six orders of magnitude
// above the rounding (~1e-15); L1 norms bound the Euclidean ones.
inline __attribute__((always_inline)) bool SurfaceIndex::FacePlane::Misses(
    const Vector3d& origin, const Vector3d& direction, double t_max, double reach) const {
  constexpr double kMargin = 1e-9;
  const Vector3d s = origin - corner;
  const double a = normal.dot(s);
  const double a_end = a + t_max * normal.dot(direction);
  const double margin = kMargin * edge_scale * (s.cwiseAbs().sum() + reach);
  // The same comparisons as (a > margin && a_end > margin) || (a < -margin && a_end < -margin),
  // evaluated without branches (a face missed or not is a coin toss the predictor loses).
  return ((a > margin) & (a_end > margin)) | ((a < -margin) & (a_end < -margin));
}

// Children come after their parent (Build numbers a node before its children), so one pass from
// the last node up sees both children of a node before it.
void SurfaceIndex::BuildDipoles() {
  dipoles_.assign(nodes_.size(), {});
  for (int id = static_cast<int>(nodes_.size()) - 1; id >= 0; --id) {
    const Node& node = nodes_[id];
    Dipole& d = dipoles_[id];
    Vector3d weighted = Vector3d::Zero();  // sum of area * centroid
    if (node.left < 0) {
      for (int k = node.begin; k < node.end; ++k) {
        const Triangle& t = faces_[k];
        const Vector3d n = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]);
        const double a = n.norm();
        d.area_normal += n;
        d.area += a;
        weighted += a * (t[0] + t[1] + t[2]) / 3.0;
      }
    } else {
      for (int child : {node.left, node.right}) {
        const Dipole& c = dipoles_[child];
        d.area_normal += c.area_normal;
        d.area += c.area;
        weighted += c.area * c.centre;
      }
    }
    d.centre = d.area > 0.0 ? Vector3d(weighted / d.area) : Vector3d(node.box.center());
    // C about the node's own centre: a leaf from its faces, a parent from its children's C
    // moved from their centres (C' = C + (x_child - x) N_child^T).
    if (node.left < 0) {
      for (int k = node.begin; k < node.end; ++k) {
        const Triangle& t = faces_[k];
        const Vector3d n = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]);
        d.moment += ((t[0] + t[1] + t[2]) / 3.0 - d.centre) * n.transpose();
      }
    } else {
      for (int child : {node.left, node.right}) {
        const Dipole& c = dipoles_[child];
        d.moment += c.moment + (c.centre - d.centre) * c.area_normal.transpose();
      }
    }
    double r2 = 0.0;
    for (int k = node.begin; k < node.end; ++k) {
      for (const Vector3d& q : faces_[k]) r2 = std::max(r2, (q - d.centre).squaredNorm());
    }
    d.far2 = kFarRatio * kFarRatio * r2;
  }
}

double SurfaceIndex::WindingNumber(const Vector3d& p) const {
  if (nodes_.empty()) return 0.0;
  if (dipoles_.empty()) {  // built without them: every face exactly
    double omega = 0.0;
    for (const Triangle& t : faces_) omega += SolidAngle(p, t);
    return std::abs(omega) / (4.0 * std::numbers::pi);
  }
  double omega = 0.0;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int id = stack[--top];
    const Dipole& d = dipoles_[id];
    const Vector3d r = d.centre - p;
    const double r2 = r.squaredNorm();
    if (r2 > d.far2) {
      const double inverse3 = 1.0 / (r2 * std::sqrt(r2));
      omega +=
          inverse3 * (r.dot(d.area_normal) + d.moment.trace() - 3.0 * r.dot(d.moment * r) / r2);
      continue;
    }
    const Node& node = nodes_[id];
    if (node.left < 0) {
      for (int k = node.begin; k < node.end; ++k) omega += SolidAngle(p, faces_[k]);
      continue;
    }
    stack[top++] = node.left;
    stack[top++] = node.right;
  }
  return std::abs(omega) / (4.0 * std::numbers::pi);
}

bool SurfaceIndex::Inside(const Vector3d& p) const {
  if (nodes_.empty() || !nodes_[0].box.contains(p)) return false;
  return WindingNumber(p) > 0.5;
}

// Node over index_[begin, end): its faces' box; split at the median centroid along the box's
// longest side.
int SurfaceIndex::Build(int begin, int end) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({});
  Eigen::AlignedBox3d box;
  for (int k = begin; k < end; ++k) {
    for (const Vector3d& p : faces_[index_[k]]) box.extend(p);
  }
  box.min().array() -= kBoxPad;
  box.max().array() += kBoxPad;
  nodes_[id].box = box;
  nodes_[id].begin = begin;
  nodes_[id].end = end;
  if (end - begin <= leaf_faces_) return id;
  int axis = 0;
  box.sizes().maxCoeff(&axis);
  const int middle = begin + (end - begin) / 2;
  auto centroid = [&](int face) {
    const Triangle& t = faces_[face];
    return t[0][axis] + t[1][axis] + t[2][axis];
  };
  std::nth_element(index_.begin() + begin, index_.begin() + middle, index_.begin() + end,
                   [&](int a, int b) { return centroid(a) < centroid(b); });
  const int left = Build(begin, middle);
  const int right = Build(middle, end);
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

double SurfaceIndex::Distance(const Vector3d& p) const {
  return DistanceWithin(p, std::numeric_limits<double>::infinity());
}

double SurfaceIndex::DistanceWithin(const Vector3d& p, double within) const {
  // Squared distances: the best so far starts at within^2, and a face at most that far is
  // taken (<=), so the nearest face is found whenever it is within reach, with the same
  // arithmetic as the unbounded search (boxes farther than the best are skipped either way).
  const double infinity = std::numeric_limits<double>::infinity();
  double best = within == infinity ? infinity : within * within;
  bool found = false;
  if (nodes_.empty()) return infinity;
  // Each entry carries its box's squared distance, computed once when it is pushed.
  std::pair<int, double> stack[64];
  int top = 0;
  stack[top++] = {0, nodes_[0].box.squaredExteriorDistance(p)};
  while (top > 0) {
    const auto [id, box_distance] = stack[--top];
    if (box_distance > best) continue;
    const Node& node = nodes_[id];
    if (node.left < 0) {
      for (int k = node.begin; k < node.end; ++k) {
        const Triangle& t = faces_[k];
        const double d = (ClosestPointOnTriangle(p, t[0], t[1], t[2]) - p).squaredNorm();
        if (d <= best) {
          best = d;
          found = true;
        }
      }
      continue;
    }
    // The nearer child on top, so its faces tighten the bound first.
    const double dl = nodes_[node.left].box.squaredExteriorDistance(p);
    const double dr = nodes_[node.right].box.squaredExteriorDistance(p);
    if (dl < dr) {
      stack[top++] = {node.right, dr};
      stack[top++] = {node.left, dl};
    } else {
      stack[top++] = {node.left, dl};
      stack[top++] = {node.right, dr};
    }
  }
  return found ? std::sqrt(best) : infinity;
}

namespace {
// Relative margin of the sphere tests below: far above the rounding of a face's closest point or
// of a sphere's distance (~1e-16 relative), so a face they leave out is never the one that
// DistanceWithin would take.
constexpr double kSphereMargin = 1e-9;
}  // namespace

void SurfaceIndex::FacesWithin(const Vector3d& centre, double radius,
                               std::vector<int>& faces) const {
  faces.clear();
  if (nodes_.empty()) return;
  const double r2 = radius * radius;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    // The padded box holds its faces, so a face within the radius has its box within it too.
    if (node.box.squaredExteriorDistance(centre) > r2) continue;
    if (node.left >= 0) {
      stack[top++] = node.right;
      stack[top++] = node.left;
      continue;
    }
    for (int k = node.begin; k < node.end; ++k) {
      const Triangle& t = faces_[k];
      if ((ClosestPointOnTriangle(centre, t[0], t[1], t[2]) - centre).squaredNorm() <= r2)
        faces.push_back(index_[k]);
    }
  }
  std::sort(faces.begin(), faces.end());
}

void SurfaceIndex::FacesNear(const Eigen::AlignedBox3d& box, double within,
                             std::vector<int>& faces) const {
  faces.clear();
  if (nodes_.empty()) return;
  Eigen::AlignedBox3d grown = box;
  grown.min().array() -= within;
  grown.max().array() += within;
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!node.box.intersects(grown)) continue;
    if (node.left >= 0) {
      stack[top++] = node.right;
      stack[top++] = node.left;
      continue;
    }
    for (int k = node.begin; k < node.end; ++k) {
      const double reach = (within + spheres_[k].radius) * (1.0 + kSphereMargin) + 1e-12;
      if (box.squaredExteriorDistance(spheres_[k].centre) <= reach * reach) faces.push_back(k);
    }
  }
}

double SurfaceIndex::DistanceWithinFaces(const Vector3d& p, double within,
                                         const std::vector<int>& faces, int* nearest) const {
  const double infinity = std::numeric_limits<double>::infinity();
  double best = within == infinity ? infinity : within * within;
  double root = within;  // sqrt(best)
  bool found = false;
  int at = -1;
  auto visit = [&](int i) {
    const int k = faces[i];
    // No point of the face is nearer than its sphere: skipped only when that is clearly beyond
    // the best so far (so its closest point would not have been taken either).
    const double reach = spheres_[k].radius + root;
    if ((p - spheres_[k].centre).squaredNorm() > reach * reach * (1.0 + kSphereMargin)) return;
    const Triangle& t = faces_[k];
    const double d = (ClosestPointOnTriangle(p, t[0], t[1], t[2]) - p).squaredNorm();
    if (d <= best) {
      best = d;
      root = std::sqrt(d);
      found = true;
      at = i;
    }
  };
  // The hinted face first (the nearest of a nearby point): the bound it sets prunes the others.
  // The minimum over the faces, and so the answer, is the same in any order.
  // (The hinted face is not measured twice: its distance is in the minimum already.)
  const int count = static_cast<int>(faces.size());
  const int hinted = nearest != nullptr && *nearest >= 0 && *nearest < count ? *nearest : -1;
  if (hinted >= 0) visit(hinted);
  for (int i = 0; i < count; ++i) {
    if (i != hinted) visit(i);
  }
  if (nearest != nullptr && at >= 0) *nearest = at;
  return found ? std::sqrt(best) : infinity;
}

std::vector<SurfaceCrossing> SurfaceIndex::Crossings(const Vector3d& origin,
                                                     const Vector3d& direction,
                                                     double t_max) const {
  std::vector<SurfaceCrossing> crossings;
  Crossings(origin, direction, t_max, crossings);
  return crossings;
}

namespace {

// Slab test of the segment origin + [0, t_max] direction against the box [lo, hi], by the inverse
// direction (a rounding of the slab bounds only decides boxes the segment grazes, whose faces
// lie kBoxPad inside: no crossing is gained or lost).
inline __attribute__((always_inline)) bool SegmentReaches(const Vector3d& origin,
                                                          const Vector3d& direction,
                                                          const Vector3d& inverse, double t_max,
                                                          const Vector3d& lo, const Vector3d& hi) {
  double first = 0.0, last = t_max;
  for (int i = 0; i < 3; ++i) {
    if (direction[i] == 0.0) {
      if (origin[i] < lo[i] || origin[i] > hi[i]) return false;
      continue;
    }
    double a = (lo[i] - origin[i]) * inverse[i];
    double b = (hi[i] - origin[i]) * inverse[i];
    if (a > b) std::swap(a, b);
    first = std::max(first, a);
    last = std::min(last, b);
    if (first > last) return false;
  }
  return true;
}

// SegmentReaches for a segment whose inverse direction is finite on every axis (no axis
// parallel to the slabs): the same slab bounds (a, b are finite or infinite, never NaN, so
// min/max order them as the swap does), the same answer, without a branch per axis. `first`
// only grows and `last` only shrinks, so testing them once at the end decides as the early exits.
inline __attribute__((always_inline)) bool FiniteSegmentReaches(const Vector3d& origin,
                                                                const Vector3d& inverse,
                                                                double t_max, const Vector3d& lo,
                                                                const Vector3d& hi) {
  double first = 0.0, last = t_max;
  for (int i = 0; i < 3; ++i) {
    const double a = (lo[i] - origin[i]) * inverse[i];
    const double b = (hi[i] - origin[i]) * inverse[i];
    first = std::max(first, std::min(a, b));
    last = std::min(last, std::max(a, b));
  }
  return first <= last;
}

// Whether FiniteSegmentReaches applies to a segment with this inverse direction.
inline bool AllFinite(const Vector3d& inverse) {
  return std::isfinite(inverse[0]) && std::isfinite(inverse[1]) && std::isfinite(inverse[2]);
}

// Whether the segment reaches the box [lo, hi]: FiniteSegmentReaches where it applies (`finite`,
// AllFinite of the inverse direction, decided once per segment), else SegmentReaches.
inline __attribute__((always_inline)) bool BoxReached(const Vector3d& origin,
                                                      const Vector3d& direction,
                                                      const Vector3d& inverse, bool finite,
                                                      double t_max, const Vector3d& lo,
                                                      const Vector3d& hi) {
  return finite ? FiniteSegmentReaches(origin, inverse, t_max, lo, hi)
                : SegmentReaches(origin, direction, inverse, t_max, lo, hi);
}

// The crossings found (face index in the solid, crossing) in the order RayCrossings gives them:
// the faces' own order first, so that sorting by t treats ties as it does there.
void SortedCrossings(std::vector<std::pair<int, SurfaceCrossing>>& found,
                     std::vector<SurfaceCrossing>& crossings) {
  std::sort(found.begin(), found.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  crossings.clear();
  for (const auto& f : found) crossings.push_back(f.second);
  SortByT(crossings);
}

}  // namespace

void SurfaceIndex::Crossings(const Vector3d& origin, const Vector3d& direction, double t_max,
                             std::vector<SurfaceCrossing>& crossings) const {
  const Vector3d inverse = direction.cwiseInverse();
  const double reach = t_max * direction.cwiseAbs().sum();  // FacePlane::Misses' margin term
  const bool finite = AllFinite(inverse);
  thread_local std::vector<std::pair<int, SurfaceCrossing>> found;  // face index, crossing
  found.clear();
  if (!nodes_.empty()) {
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!BoxReached(origin, direction, inverse, finite, t_max, node.box.min(), node.box.max()))
        continue;
      if (node.left >= 0) {
        stack[top++] = node.left;
        stack[top++] = node.right;
        continue;
      }
      for (int k = node.begin; k < node.end; ++k) {
        if (planes_[k].Misses(origin, direction, t_max, reach)) continue;
        SurfaceCrossing x;
        if (CrossFace(planes_[k].corner, edges_[k].e1, edges_[k].e2, origin, direction, t_max,
                      orientation_, x))
          found.push_back({index_[k], x});
      }
    }
  }
  SortedCrossings(found, crossings);
}

void SurfaceIndex::FacesNearSegment(const Vector3d& origin, const Vector3d& direction, double t_max,
                                    double radius, std::vector<int>& faces) const {
  faces.clear();
  if (nodes_.empty()) return;
  const Vector3d inverse = direction.cwiseInverse();
  const Vector3d grow = Vector3d::Constant(radius);
  const bool finite = AllFinite(inverse);
  const double length2 = direction.squaredNorm();
  int stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    const Vector3d lo = node.box.min() - grow, hi = node.box.max() + grow;
    if (!BoxReached(origin, direction, inverse, finite, t_max, lo, hi)) continue;
    if (node.left >= 0) {
      stack[top++] = node.right;
      stack[top++] = node.left;
      continue;
    }
    for (int k = node.begin; k < node.end; ++k) {
      // The segment's point nearest the face's bounding sphere centre.
      const Vector3d& centre = spheres_[k].centre;
      const double t =
          length2 > 0.0 ? std::clamp((centre - origin).dot(direction) / length2, 0.0, t_max) : 0.0;
      const double reach = (radius + spheres_[k].radius) * (1.0 + kSphereMargin) + 1e-12;
      if ((origin + t * direction - centre).squaredNorm() <= reach * reach) faces.push_back(k);
    }
  }
}

void SurfaceIndex::CrossingsOfFaces(const Vector3d& origin, const Vector3d& direction, double t_max,
                                    const std::vector<int>& faces,
                                    std::vector<SurfaceCrossing>& crossings) const {
  const double reach = t_max * direction.cwiseAbs().sum();
  thread_local std::vector<std::pair<int, SurfaceCrossing>> found;
  found.clear();
  for (int k : faces) {
    if (planes_[k].Misses(origin, direction, t_max, reach)) continue;
    SurfaceCrossing x;
    if (CrossFace(planes_[k].corner, edges_[k].e1, edges_[k].e2, origin, direction, t_max,
                  orientation_, x))
      found.push_back({index_[k], x});
  }
  SortedCrossings(found, crossings);
}

int NearestLoop(const ClosedSkin& solid, const Vector3d& point) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(solid.loops.size()); ++i) {
    const double d = (solid.loops[i].centroid - point).norm();
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

}  // namespace mannequin
