#include "body/patches.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "core/error.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

int JointIndex(std::string_view name) {
  for (int j = 0; j < kJointCount; ++j) {
    if (kJoints[j].name == name) return j;
  }
  return -1;
}

std::string ShapeTitle(PatchShape shape) {
  return shape == PatchShape::kSphere ? "SPHERICAL PATCH" : "ELLIPSOIDAL PATCH";
}

// The patch as a segment: mesh in the patch frame, R = world_from_patch, t = centre.
JointPatch MakePatch(PatchShape shape, const Vector3d& centre,
                     const Eigen::Matrix3d& world_from_patch, const Vector3d& axes,
                     int resolution) {
  JointPatch patch;
  patch.shape = shape;
  patch.centre = centre;
  patch.axes = axes;
  patch.segment.mesh = EllipsoidMesh(0.5 * axes, resolution);
  patch.segment.world_from_file_rotation = world_from_patch;
  patch.segment.world_from_file_translation = centre;
  return patch;
}

// Unit vector of `v` with its component along unit `n` removed.
Vector3d InPlane(const Vector3d& v, const Vector3d& n) { return (v - v.dot(n) * n).normalized(); }

}  // namespace

void PatchOptions::Check() const {
  if (resolution < 4 || resolution % 2 != 0 || resolution > 1024) {
    throw Error("patches: resolution must be an even number in [4, 1024], got " +
                std::to_string(resolution));
  }
  if (!(pelvis_torso_vertical_ratio >= 0.5 && pelvis_torso_vertical_ratio <= 1.0)) {
    throw Error("patches: pelvis_torso_vertical_ratio must be in [0.5, 1] (SPEC 6.6)");
  }
  if (!(hip_vertical_ratio >= 1.5 && hip_vertical_ratio <= 2.0)) {
    throw Error("patches: hip_vertical_ratio must be in [1.5, 2] (SPEC 6.6)");
  }
  if (!(hip_medial_shift >= 0.0 && hip_medial_shift <= 1.0)) {
    throw Error("patches: hip_medial_shift must be in [0, 1]");
  }
}

Mesh EllipsoidMesh(const Vector3d& semi_axes, int resolution) {
  assert(resolution >= 4 && resolution % 2 == 0);
  const int n = resolution, bands = resolution / 2;
  constexpr double kPi = std::numbers::pi;
  Mesh mesh;
  auto at = [&](double theta, double phi) {
    return Vector3d(semi_axes.x() * std::sin(theta) * std::cos(phi),
                    semi_axes.y() * std::sin(theta) * std::sin(phi),
                    semi_axes.z() * std::cos(theta));
  };
  mesh.nodes.push_back(Vector3d(0, 0, semi_axes.z()));  // north pole
  for (int k = 1; k < bands; ++k) {
    for (int i = 0; i < n; ++i) mesh.nodes.push_back(at(kPi * k / bands, 2.0 * kPi * i / n));
  }
  mesh.nodes.push_back(Vector3d(0, 0, -semi_axes.z()));  // south pole
  const int south = static_cast<int>(mesh.nodes.size()) - 1;
  auto ring = [&](int k, int i) { return 1 + (k - 1) * n + (i % n); };
  // Winding: north -> south then east gives the outward normal (down x east = out).
  for (int i = 0; i < n; ++i)
    mesh.polygons.push_back(Polygon::Triangle(0, ring(1, i), ring(1, i + 1)));
  for (int k = 1; k + 1 < bands; ++k) {
    for (int i = 0; i < n; ++i) {
      mesh.polygons.push_back(
          Polygon::Quad(ring(k, i), ring(k + 1, i), ring(k + 1, i + 1), ring(k, i + 1)));
    }
  }
  for (int i = 0; i < n; ++i) {
    mesh.polygons.push_back(Polygon::Triangle(ring(bands - 1, i), south, ring(bands - 1, i + 1)));
  }
  for (std::size_t e = 0; e < mesh.polygons.size(); ++e)
    mesh.polygons[e].number = static_cast<int>(e) + 1;
  mesh.NumberNodesSequentially();
  return mesh;
}

std::array<JointEdge, kJointCount> FindJointEdges(
    const std::array<BodySegment, kSegmentCount>& segments) {
  std::array<Mesh, kSegmentCount> world;
  std::array<std::vector<EdgeLoop>, kSegmentCount> loops;
  for (int s = 0; s < kSegmentCount; ++s) {
    world[s] = segments[s].WorldMesh();
    loops[s] = FindEdgeLoops(world[s]).loops;
  }
  std::array<JointEdge, kJointCount> edges;
  for (int j = 0; j < kJointCount; ++j) {
    const int a = *SegmentIndex(kJoints[j].proximal_segment);
    const int b = *SegmentIndex(kJoints[j].distal_segment);
    double best = std::numeric_limits<double>::infinity();
    const EdgeLoop* found = nullptr;
    for (const EdgeLoop& la : loops[a]) {
      for (const EdgeLoop& lb : loops[b]) {
        const double d = (la.centroid - lb.centroid).norm();
        if (d < best) {
          best = d;
          found = &la;
        }
      }
    }
    if (found == nullptr) {
      std::ostringstream msg;
      msg << "patches: joint '" << kJoints[j].name << "' has no edge ('"
          << kJoints[j].proximal_segment << "' has " << loops[a].size() << " boundary loops, '"
          << kJoints[j].distal_segment << "' has " << loops[b].size() << ")";
      throw Error(msg.str());
    }
    edges[j].loop = *found;
    for (int v : found->nodes) edges[j].points.push_back(world[a].nodes[v]);
  }
  return edges;
}

// Sphere diameter = mean distance between opposite nodes of the edge (SPEC 6.6).
JointPatch SpherePatch(const JointEdge& edge, int resolution) {
  const double d = edge.loop.widths.mean;
  return MakePatch(PatchShape::kSphere, edge.loop.centroid, Eigen::Matrix3d::Identity(),
                   Vector3d::Constant(d), resolution);
}

// Ellipsoid axes = max and min opposite-node distances in the edge's plane, the third along the
// normal = vertical_ratio * min (SPEC 6.6, pelvis_torso rule).
JointPatch EllipticEdgePatch(const JointEdge& edge, const Vector3d& normal, const Vector3d& lateral,
                             double vertical_ratio, int resolution) {
  const Vector3d& c = edge.loop.centroid;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Vector3d& p : edge.points) {
    const Vector3d q = p - c - (p - c).dot(normal) * normal;
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  Vector3d widest = InPlane(eigen.eigenvectors().col(2), normal);
  if (widest.dot(lateral) < 0.0) widest = -widest;
  const Vector3d across = widest.cross(normal);  // frontal when widest is lateral, normal up
  Eigen::Matrix3d world_from_patch;
  world_from_patch << across, widest, normal;
  const LoopWidths& w = edge.loop.widths;
  return MakePatch(PatchShape::kEllipsoid, c, world_from_patch,
                   Vector3d(w.min, w.max, vertical_ratio * w.min), resolution);
}

std::vector<JointPatch> GeneratePatches(const std::array<BodySegment, kSegmentCount>& segments,
                                        const PatchOptions& options) {
  options.Check();
  const std::array<JointEdge, kJointCount> edges = FindJointEdges(segments);
  const int waist = JointIndex("pelvis_torso");
  const int neck = JointIndex("neck");
  const int right_hip = JointIndex("right_hip"), left_hip = JointIndex("left_hip");
  // Body frame from the edges: vertical = pelvis_torso normal pointing towards the neck,
  // lateral = right hip -> left hip centroid, orthogonalised.
  Vector3d vertical = edges[waist].loop.plane_normal.normalized();
  if (vertical.dot(edges[neck].loop.centroid - edges[waist].loop.centroid) < 0.0)
    vertical = -vertical;
  const Vector3d lateral =
      InPlane(edges[left_hip].loop.centroid - edges[right_hip].loop.centroid, vertical);
  const Vector3d frontal = lateral.cross(vertical);
  Eigen::Matrix3d world_from_body;
  world_from_body << frontal, lateral, vertical;

  std::vector<JointPatch> patches;
  auto add = [&](JointPatch patch, int joint, int group, bool with_group_suffix) {
    patch.joint = joint;
    patch.group = group;
    patch.name = "patch_" + std::string(kJoints[joint].name);
    if (with_group_suffix) patch.name += "_" + std::string(kGroups[group].name);
    patch.segment.title = ShapeTitle(patch.shape) + " " + std::string(kJoints[joint].name) +
                          " (follows " + std::string(kGroups[group].name) + ")";
    patch.segment.control_points = kGroups[group].control_points;
    patches.push_back(std::move(patch));
  };
  // One copy per neighbouring group; a single patch when both segments ride with one group
  // (wrist: lower arm + hand; ankle: lower leg + foot).
  auto add_pair = [&](const JointPatch& patch, int joint) {
    const int g0 = GroupOfSegment(kJoints[joint].proximal_segment);
    const int g1 = GroupOfSegment(kJoints[joint].distal_segment);
    add(patch, joint, g0, g0 != g1);
    if (g1 != g0) add(patch, joint, g1, true);
  };

  // Pelvis vertical span (hip rule), along the body's vertical.
  double pelvis_low = std::numeric_limits<double>::infinity(), pelvis_high = -pelvis_low;
  for (const Vector3d& p : segments[*SegmentIndex("pelvis")].WorldMesh().nodes) {
    pelvis_low = std::min(pelvis_low, p.dot(vertical));
    pelvis_high = std::max(pelvis_high, p.dot(vertical));
  }
  const Vector3d median_point =
      0.5 * (edges[left_hip].loop.centroid + edges[right_hip].loop.centroid);

  for (int j = 0; j < kJointCount; ++j) {
    const std::string_view name = kJoints[j].name;
    const bool round =
        name.ends_with("shoulder") || name.ends_with("elbow") || name.ends_with("knee");
    const bool optional_round = name.ends_with("wrist") || name.ends_with("ankle");
    if (round || (optional_round && options.wrists_and_ankles)) {
      add_pair(SpherePatch(edges[j], options.resolution), j);
    } else if (j == waist) {
      add_pair(EllipticEdgePatch(edges[j], vertical, lateral, options.pelvis_torso_vertical_ratio,
                                 options.resolution),
               j);
    } else if (j == right_hip || j == left_hip) {
      // Circular transverse section of diameter = the edge's lateral span; vertical axis =
      // ratio * pelvis vertical span; centre at the centroid's frontal and vertical position,
      // laterally no further out than the middle of the span, then moved medially.
      double low = std::numeric_limits<double>::infinity(), high = -low;
      for (const Vector3d& p : edges[j].points) {
        low = std::min(low, (p - median_point).dot(lateral));
        high = std::max(high, (p - median_point).dot(lateral));
      }
      const double span = high - low;
      const Vector3d& c = edges[j].loop.centroid;
      const double offset = (c - median_point).dot(lateral);  // signed, < 0 on the right
      const double side = offset < 0.0 ? -1.0 : 1.0;
      const double middle = 0.5 * (high + low);
      const double placed = side * (std::max(0.0, std::min(std::abs(offset), std::abs(middle)) -
                                                      options.hip_medial_shift * 0.5 * span));
      const Vector3d centre = c + (placed - offset) * lateral;
      const Vector3d axes(span, span, options.hip_vertical_ratio * (pelvis_high - pelvis_low));
      JointPatch patch =
          MakePatch(PatchShape::kEllipsoid, centre, world_from_body, axes, options.resolution);
      add(patch, j, GroupOfSegment("pelvis"), false);
    }
  }
  return patches;
}

}  // namespace mannequin
