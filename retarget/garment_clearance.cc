#include "retarget/garment_clearance.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "body/body_model.h"
#include "body/skin_surface.h"
#include "core/error.h"

namespace mannequin {
namespace {

// Points hashed into cubes of side `cell`: the points within a radius of a query, visiting only
// the cubes the ball reaches.
class PointGrid {
 public:
  PointGrid(const Eigen::Matrix3Xd& points, double cell) : points_(points), cell_(cell) {
    for (int i = 0; i < points.cols(); ++i) cells_[Key(Cell(points.col(i)))].push_back(i);
  }

  // Whether a point lies within `radius` of q.
  bool AnyWithin(const Eigen::Vector3d& q, double radius) const {
    return !VisitWithin(q, radius, [](int, double) { return false; });
  }

  // Calls visit(i, distance) for the points within `radius` of q, cube by cube, until it
  // returns false; false when it did.
  template <typename Visit>
  bool VisitWithin(const Eigen::Vector3d& q, double radius, Visit visit) const {
    const Eigen::Array3i lo = Cell(q.array() - radius), hi = Cell(q.array() + radius);
    for (int x = lo.x(); x <= hi.x(); ++x)
      for (int y = lo.y(); y <= hi.y(); ++y)
        for (int z = lo.z(); z <= hi.z(); ++z) {
          const auto it = cells_.find(Key({x, y, z}));
          if (it == cells_.end()) continue;
          for (int i : it->second) {
            const double d = (points_.col(i) - q).norm();
            if (d <= radius && !visit(i, d)) return false;
          }
        }
    return true;
  }

  // The nearest point to q (-1 for an empty grid), searching balls of doubling radius.
  int Nearest(const Eigen::Vector3d& q) const {
    if (points_.cols() == 0) return -1;
    for (double radius = cell_;; radius *= 2) {
      int best = -1;
      double best_d = std::numeric_limits<double>::infinity();
      VisitWithin(q, radius, [&](int i, double d) {
        if (d < best_d) best_d = d, best = i;
        return true;
      });
      if (best >= 0) return best;
    }
  }

 private:
  Eigen::Array3i Cell(const Eigen::Array3d& p) const { return (p / cell_).floor().cast<int>(); }
  static long long Key(const Eigen::Array3i& c) {
    return (static_cast<long long>(c.x() & 0x1FFFFF) << 42) |
           (static_cast<long long>(c.y() & 0x1FFFFF) << 21) | (c.z() & 0x1FFFFF);
  }
  const Eigen::Matrix3Xd& points_;
  double cell_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

// Area-weighted node normals of a mesh, made outward by the closed solid's orientation.
std::vector<Eigen::Vector3d> OutwardNodeNormals(const Mesh& mesh, int orientation) {
  std::vector<Eigen::Vector3d> normals(mesh.nodes.size(), Eigen::Vector3d::Zero());
  for (const Polygon& polygon : mesh.polygons) {
    for (int c = 1; c + 1 < polygon.size; ++c) {
      const Eigen::Vector3d& a = mesh.nodes[polygon.nodes[0]];
      const Eigen::Vector3d n =
          (mesh.nodes[polygon.nodes[c]] - a).cross(mesh.nodes[polygon.nodes[c + 1]] - a);
      for (int i : {0, c, c + 1}) normals[polygon.nodes[i]] += n;
    }
  }
  for (Eigen::Vector3d& n : normals) {
    const double length = n.norm();
    n = length > 0 ? Eigen::Vector3d(orientation * n / length) : Eigen::Vector3d::Zero();
  }
  return normals;
}

double BoxDistance(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& p) {
  return box.isEmpty() ? std::numeric_limits<double>::infinity()
                       : std::sqrt(box.squaredExteriorDistance(p));
}

}  // namespace

struct GarmentClearance::Part {
  ClosedSkin closed;       // capped
  SurfaceIndex inside;     // its index: inside-ness (SurfaceIndex::Inside)
  SurfaceIndex skin;       // the skin alone: distances
  Eigen::Matrix3Xd nodes;  // rest positions
  std::vector<Eigen::Vector3d> normals;
  std::unique_ptr<PointGrid> grid;  // over `nodes` (segments only)
};

// What one garment vertex is at one frame.
struct GarmentClearance::Vertex {
  int segment = -1;     // nearest segment
  int node = -1;        // its nearest node (with forces)
  double distance = 0;  // to that segment's skin, signed (negative inside the body)
  bool inside = false;
  Eigen::Vector3d rest;  // the vertex in that segment's rest coordinates
};

void ClearanceOptions::Check() const {
  if (!(std::isfinite(contact_distance) && contact_distance >= 0))
    throw Error(ErrorLocation{"", 0, "--contact-distance"}, "expected a length >= 0");
  if (!(std::isfinite(stiffness) && stiffness >= 0))
    throw Error(ErrorLocation{"", 0, "--stiffness"}, "expected a stiffness >= 0 (N/m)");
}

GarmentClearance::GarmentClearance(const RigidAnimator& animator,
                                   const std::vector<BodySegment>& parts,
                                   const ClearanceOptions& options)
    : animator_(animator), options_(options) {
  options_.Check();
  if (static_cast<int>(parts.size()) < kSegmentCount || animator.PartCount() != int(parts.size()))
    throw Error("clearance: expected the 15 segments (then patches) as the animator's parts");
  parts_.resize(parts.size());
  for (std::size_t p = 0; p < parts.size(); ++p) {
    Part& part = parts_[p];
    part.closed = CloseSkin(parts[p].mesh);
    part.inside = SurfaceIndex(part.closed);
    ClosedSkin skin_only = part.closed;
    skin_only.caps.clear();
    part.skin = SurfaceIndex(skin_only);
    if (static_cast<int>(p) >= kSegmentCount) continue;
    const auto& nodes = parts[p].mesh.nodes;
    part.nodes.resize(3, static_cast<Eigen::Index>(nodes.size()));
    for (std::size_t i = 0; i < nodes.size(); ++i) part.nodes.col(i) = nodes[i];
    part.normals = OutwardNodeNormals(parts[p].mesh, part.closed.orientation);
    part.grid = std::make_unique<PointGrid>(part.nodes, 0.01);
  }
}

GarmentClearance::~GarmentClearance() = default;

FrameClearance GarmentClearance::Measure(int k, const Eigen::Matrix3Xd& garment) const {
  const int part_count = static_cast<int>(parts_.size());
  std::vector<RigidTransform<double>> rest_from_world(part_count);
  for (int p = 0; p < part_count; ++p) rest_from_world[p] = animator_.WorldFromRest(p, k).Inverse();
  std::vector<Vertex> vertices(garment.cols());
  tbb::parallel_for(Eigen::Index{0}, garment.cols(), [&](Eigen::Index v) {
    Vertex& out = vertices[v];
    std::vector<std::pair<double, int>> order;
    std::vector<Eigen::Vector3d> rest(part_count);
    for (int p = 0; p < part_count; ++p) {
      rest[p] = rest_from_world[p] * Eigen::Vector3d(garment.col(v));
      if (p < kSegmentCount) order.emplace_back(BoxDistance(parts_[p].closed.box, rest[p]), p);
    }
    std::sort(order.begin(), order.end());
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [bound, p] : order) {
      if (bound >= best) break;  // the box is a lower bound of the distance to its faces
      const double d = parts_[p].skin.Distance(rest[p]);
      if (d < best) best = d, out.segment = p;
    }
    for (int p = 0; p < part_count && !out.inside; ++p)
      out.inside = parts_[p].inside.Inside(rest[p]);
    out.distance = out.inside ? -best : best;
    out.rest = rest[out.segment];
  });
  return Summarise(k, garment, vertices);
}

FrameClearance GarmentClearance::Summarise(int k, const Eigen::Matrix3Xd& garment,
                                           const std::vector<Vertex>& vertices) const {
  FrameClearance out;
  out.frame = animator_.DataStep(k);
  out.segments.resize(kSegmentCount);
  std::vector<double> sums(kSegmentCount, 0.0);
  for (const Vertex& v : vertices) {
    SegmentClearance& s = out.segments[v.segment];
    ++s.vertices;
    sums[v.segment] += v.distance;
    s.min = s.min ? std::min(*s.min, v.distance) : v.distance;
    if (!v.inside) continue;
    ++s.inside;
    ++out.inside;
    s.deepest = std::max(s.deepest, -v.distance);
    out.deepest = std::max(out.deepest, -v.distance);
  }
  // Contact: a skin node with a garment vertex within the contact distance.
  const PointGrid grid(garment, std::max(options_.contact_distance, 1e-3));
  for (int s = 0; s < kSegmentCount; ++s) {
    SegmentClearance& segment = out.segments[s];
    if (segment.vertices > 0) segment.mean = sums[s] / segment.vertices;
    const Eigen::Matrix3Xd& nodes = parts_[s].nodes;
    if (nodes.cols() == 0) continue;
    const RigidTransform<double> world_from_rest = animator_.WorldFromRest(s, k);
    int touching = 0;
    for (Eigen::Index i = 0; i < nodes.cols(); ++i)
      touching += grid.AnyWithin(world_from_rest * Eigen::Vector3d(nodes.col(i)),
                                 options_.contact_distance);
    segment.contact = double(touching) / nodes.cols();
  }
  if (options_.forces) out.forces = PenaltyForces(k, vertices);
  return out;
}

std::vector<NodalForce> GarmentClearance::PenaltyForces(int k,
                                                        const std::vector<Vertex>& vertices) const {
  std::vector<std::vector<Eigen::Vector3d>> sums(kSegmentCount);
  std::vector<std::vector<char>> loaded(kSegmentCount);
  for (const Vertex& v : vertices) {
    const double penetration = options_.contact_distance - v.distance;
    if (penetration <= 0) continue;
    const Part& part = parts_[v.segment];
    if (sums[v.segment].empty()) {
      sums[v.segment].assign(part.nodes.cols(), Eigen::Vector3d::Zero());
      loaded[v.segment].assign(part.nodes.cols(), 0);
    }
    const int node = part.grid->Nearest(v.rest);
    const Eigen::Vector3d normal =
        animator_.WorldFromRest(v.segment, k).rotation * part.normals[node];
    // The garment is pushed out along the skin normal; the body takes the opposite force.
    sums[v.segment][node] -= options_.stiffness * penetration * normal;
    loaded[v.segment][node] = 1;
  }
  std::vector<NodalForce> forces;
  for (int s = 0; s < kSegmentCount; ++s)
    for (std::size_t i = 0; i < sums[s].size(); ++i)
      if (loaded[s][i])
        forces.push_back({animator_.DataStep(k), s, static_cast<int>(i), sums[s][i]});
  return forces;
}

}  // namespace mannequin
