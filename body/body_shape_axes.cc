#include "body/body_shape_axes.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <numeric>
#include <vector>

#include "core/error.h"

namespace mannequin {
namespace {

// Range of a polygon along `u`.
std::pair<double, double> Span(const Mesh& mesh, const Polygon& p, const Eigen::Vector3d& u) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int k = 0; k < p.size; ++k) {
    const double h = u.dot(mesh.nodes[p.nodes[k]]);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  return {lo, hi};
}

double Area(const Mesh& mesh, const Polygon& p) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  const Eigen::Vector3d& o = mesh.nodes[p.nodes[0]];
  for (int k = 1; k + 1 < p.size; ++k) {
    sum += (mesh.nodes[p.nodes[k]] - o).cross(mesh.nodes[p.nodes[k + 1]] - o);
  }
  return 0.5 * sum.norm();
}

int Root(std::vector<int>& parent, int v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

// Pieces of the surface between heights [from, to] along `u` (the polygons reaching into the
// band, joined through shared nodes) holding at least `min_share` of the band's area.
int CountPieces(const Mesh& mesh, const Eigen::Vector3d& u, double from, double to,
                double min_share) {
  std::vector<int> parent(mesh.nodes.size());
  std::iota(parent.begin(), parent.end(), 0);
  std::vector<std::pair<int, double>> in_band;  // (a node of the polygon, area)
  double total = 0.0;
  for (const Polygon& p : mesh.polygons) {
    const auto [lo, hi] = Span(mesh, p, u);
    if (hi < from || lo > to) continue;
    for (int k = 1; k < p.size; ++k) {
      parent[Root(parent, p.nodes[k])] = Root(parent, p.nodes[0]);
    }
    const double area = Area(mesh, p);
    in_band.emplace_back(p.nodes[0], area);
    total += area;
  }
  std::vector<double> area_of(mesh.nodes.size(), 0.0);
  for (const auto& [node, area] : in_band) area_of[Root(parent, node)] += area;
  int pieces = 0;
  for (std::size_t v = 0; v < area_of.size(); ++v) {
    if (total > 0.0 && area_of[v] >= min_share * total) ++pieces;
  }
  return pieces;
}

// Area-weighted centre of the polygons reaching into heights [from, to] along `u`.
Eigen::Vector3d BandCentre(const Mesh& mesh, const Eigen::Vector3d& u, double from, double to) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0.0;
  for (const Polygon& p : mesh.polygons) {
    const auto [lo, hi] = Span(mesh, p, u);
    if (hi < from || lo > to) continue;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int k = 0; k < p.size; ++k) centre += mesh.nodes[p.nodes[k]];
    const double area = Area(mesh, p);
    sum += area * centre / p.size;
    total += area;
  }
  return total > 0.0 ? Eigen::Vector3d(sum / total) : Eigen::Vector3d::Zero();
}

}  // namespace

void BodyShapeAxesOptions::Check() const {
  if (!(0.0 <= end_band_from && end_band_from < end_band_to && end_band_to < 0.5)) {
    throw Error("body shape axes: end bands must satisfy 0 <= from < to < 0.5");
  }
  if (!(min_piece_share > 0.0 && min_piece_share < 0.5)) {
    throw Error("body shape axes: min_piece_share must lie in (0, 0.5)");
  }
  if (!(0.0 < foot_band_to && foot_band_to < shin_band_from && shin_band_from < shin_band_to &&
        shin_band_to < 0.5)) {
    throw Error("body shape axes: expected 0 < foot band < shin band < 0.5");
  }
  if (!(min_foot_offset > 0.0)) throw Error("body shape axes: min_foot_offset must be > 0");
  if (!(0.5 < neck_band_from && neck_band_from < neck_band_to && neck_band_to <= head_band_from &&
        head_band_from < head_band_to && head_band_to <= 1.0)) {
    throw Error("body shape axes: expected 0.5 < neck band <= head band <= 1");
  }
  if (!(min_face_offset > 0.0)) throw Error("body shape axes: min_face_offset must be > 0");
}

std::optional<BodyShapeAxes> AxesFromBodyShape(const Mesh& mesh, std::string* why,
                                               const BodyShapeAxesOptions& options) {
  options.Check();
  if (mesh.nodes.empty() || mesh.polygons.empty()) {
    if (why) *why = "the mesh is empty";
    return std::nullopt;
  }
  Eigen::Vector3d lo = mesh.nodes[0], hi = mesh.nodes[0];
  for (const auto& p : mesh.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector3d extent = hi - lo;
  std::vector<BodyShapeAxes> found;
  for (int a = 0; a < 3; ++a) {
    if (!(extent[a] >= 0.5 * extent.maxCoeff()) || !(extent[a] > 0.0)) continue;
    const Eigen::Vector3d axis = Eigen::Vector3d::Unit(a);
    const double e = extent[a];
    const int low = CountPieces(mesh, axis, lo[a] + options.end_band_from * e,
                                lo[a] + options.end_band_to * e, options.min_piece_share);
    const int high = CountPieces(mesh, axis, hi[a] - options.end_band_to * e,
                                 hi[a] - options.end_band_from * e, options.min_piece_share);
    if (!((low == 2 && high == 1) || (low == 1 && high == 2))) continue;
    BodyShapeAxes axes;
    axes.up = low == 2 ? axis : Eigen::Vector3d(-axis);
    axes.height = e;
    found.push_back(axes);
  }
  // Turned at an angle to the axes, an A-pose body can look like its length along a horizontal
  // axis too (a hand at one end, the other hand beside a foot at the other): its stature
  // exceeds the span of its lowered arms, so the longest axis by a clear margin is its length
  // (a T-pose's span about equals the stature: a tie stays undecided).
  constexpr double kClearlyLonger = 1.15;
  std::sort(found.begin(), found.end(),
            [](const BodyShapeAxes& a, const BodyShapeAxes& b) { return a.height > b.height; });
  if (found.size() > 1 && found[0].height >= kClearlyLonger * found[1].height) found.resize(1);
  if (found.size() != 1) {
    if (why) {
      *why = found.empty() ? "no axis has two legs at one end and a head at the other"
                           : "more than one axis looks like the body's length";
    }
    return std::nullopt;
  }
  BodyShapeAxes axes = found[0];
  const Eigen::Vector3d& u = axes.up;
  double bottom = std::numeric_limits<double>::infinity();
  for (const auto& p : mesh.nodes) bottom = std::min(bottom, u.dot(p));
  const double h = axes.height;
  // The horizontal offset of band [a1, a2]'s centre from band [b1, b2]'s (fractions of h).
  auto offset = [&](double a1, double a2, double b1, double b2) {
    Eigen::Vector3d d = BandCentre(mesh, u, bottom + a1 * h, bottom + a2 * h) -
                        BandCentre(mesh, u, bottom + b1 * h, bottom + b2 * h);
    return Eigen::Vector3d(d - d.dot(u) * u);
  };
  const Eigen::Vector3d feet =
      offset(0.0, options.foot_band_to, options.shin_band_from, options.shin_band_to);
  const Eigen::Vector3d face = offset(options.head_band_from, options.head_band_to,
                                      options.neck_band_from, options.neck_band_to);
  axes.foot_offset = feet.norm();
  axes.face_offset = face.norm();
  if (axes.foot_offset >= options.min_foot_offset * h) axes.feet_front = feet.normalized();
  if (axes.face_offset >= options.min_face_offset * h) axes.face_front = face.normalized();
  if (axes.feet_front && axes.face_front) {
    if (axes.feet_front->dot(*axes.face_front) > 0.0) {
      axes.front = (*axes.feet_front + *axes.face_front).normalized();
    }
  } else {
    axes.front = axes.feet_front ? axes.feet_front : axes.face_front;
  }
  return axes;
}

}  // namespace mannequin
