#include "body/segmentation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <numbers>
#include <numeric>
#include <queue>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "body/body_model.h"
#include "body/edge_loops.h"
#include "body/plane_cut.h"
#include "body/skin_surface.h"
#include "core/error.h"

namespace mannequin {
namespace {

// 0 below 0, 1 above 1, 3 x^2 - 2 x^3 between (continuous slope).
double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

// An arm's radius as a fraction of stature, when its sections cannot be measured (ANSUR II
// 2012: mean upper arm circumference 0.19 of stature, over 2 pi).
constexpr double kArmRadiusPerStature = 0.03;

// Cut options for measuring a section only: no node is snapped onto the plane.
PlaneCutOptions MeasureOnly() {
  PlaneCutOptions options;
  options.snap_tolerance = 0.0;
  return options;
}

// Inclinations (below horizontal, towards the median plane) of the hip's inclined plane tried
// after SPEC 3's 45 degrees, before planes across the limb, when its loop is implausible.
constexpr std::array<double, 3> kSteeperHipDeg = {55.0, 65.0, 75.0};

// Step of the shoulder plane's tilt search (SegmentOptions::shoulder_tilt_max_deg), degrees.
constexpr double kShoulderTiltStepDeg = 5.0;

std::string Format(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

// Polygons of a piece grouped by side, for flood fills: sorted (side key, polygon) pairs.
class SideIndex {
 public:
  SideIndex(const Mesh& mesh, const std::vector<int>& piece) {
    for (int pi : piece) {
      const Polygon& p = mesh.polygons[pi];
      for (int k = 0; k < p.size; ++k) {
        entries_.emplace_back(SideKey(p.nodes[k], p.nodes[(k + 1) % p.size]), pi);
      }
    }
    std::sort(entries_.begin(), entries_.end());
  }
  template <typename F>
  void ForEachPolygon(std::uint64_t key, F&& f) const {
    auto it = std::lower_bound(entries_.begin(), entries_.end(), std::make_pair(key, -1));
    for (; it != entries_.end() && it->first == key; ++it) f(it->second);
  }

 private:
  std::vector<std::pair<std::uint64_t, int>> entries_;
};

// Chains loop sides (node pairs) into cycles; `closed` when they form exactly one cycle
// through nodes of degree two.
struct Chain {
  std::vector<int> nodes;
  bool closed = false;
};
Chain ChainLoop(const std::vector<std::pair<int, int>>& sides) {
  Chain out;
  std::unordered_map<int, std::vector<int>> next;
  for (const auto& [a, b] : sides) {
    next[a].push_back(b);
    next[b].push_back(a);
  }
  bool degree_two = !sides.empty();
  for (const auto& [v, n] : next) degree_two &= n.size() == 2;
  if (!degree_two) {
    for (const auto& [v, n] : next) out.nodes.push_back(v);
    return out;
  }
  const int start = sides.front().first;
  int prev = -1, cur = start;
  do {
    out.nodes.push_back(cur);
    const auto& n = next[cur];
    const int nxt = n[0] != prev ? n[0] : n[1];
    prev = cur;
    cur = nxt;
  } while (cur != start && out.nodes.size() <= sides.size());
  out.closed = cur == start && out.nodes.size() == sides.size();
  return out;
}

class Segmenter {
 public:
  Segmenter(const Mesh& mesh, const JointLandmarks& landmarks, const SegmentOptions& options)
      : mesh_(mesh), landmarks_(landmarks), options_(options) {
    mesh_.NumberNodesSequentially();
    for (int j = 0; j < kJointCount; ++j) landmark_[j] = *landmarks.centres[j];
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const auto& p : mesh_.nodes) {
      low = std::min(low, p.z());
      high = std::max(high, p.z());
    }
    stature_ = high - low;
  }

  Segmentation Run() {
    result_.head_top = landmarks_.head_top;
    InspectInput();
    std::vector<int> body(mesh_.polygons.size());
    std::iota(body.begin(), body.end(), 0);

    for (int side = 0; side < 2; ++side) PoseArmToNeutral(side);
    for (int side = 0; side < 2; ++side) PoseLegToNeutral(side);
    std::array<std::vector<int>, kSideCount> arms;
    for (int side = 0; side < kSideCount; ++side) arms[side] = CutOff(kShoulderJoints[side], body);

    // Each cut takes a joint's distal segment off the piece, outermost joints first, so the
    // piece left over is the proximal segment.
    std::array<std::vector<int>, kSegmentCount> parts;
    auto put = [&](std::string_view segment, std::vector<int> polygons) {
      parts[*SegmentIndex(segment)] = std::move(polygons);
    };
    auto cut = [&](int joint, std::vector<int>& piece) {
      put(kJoints[joint].distal_segment, CutOff(joint, piece));
    };
    for (int side = 0; side < kSideCount; ++side) {
      cut(kWristJoints[side], arms[side]);
      cut(kElbowJoints[side], arms[side]);
      put(kJoints[kShoulderJoints[side]].distal_segment, std::move(arms[side]));
    }
    cut(kNeckJoint, body);
    for (int side = 0; side < kSideCount; ++side) cut(kAnkleJoints[side], body);
    for (int side = 0; side < kSideCount; ++side) cut(kKneeJoints[side], body);
    for (int side = 0; side < kSideCount; ++side) cut(kHipJoints[side], body);
    cut(kPelvisTorsoJoint, body);
    put(kJoints[kPelvisTorsoJoint].proximal_segment, std::move(body));

    MeasureLandmarkDepths();
    BuildSegments(parts);
    return std::move(result_);
  }

 private:
  void InspectInput() {
    const EdgeLoopResult loops = FindEdgeLoops(mesh_);
    const MeshDiagnostics& d = loops.diagnostics;
    if (!d.non_manifold_sides.empty()) {
      result_.warnings.push_back(
          std::to_string(d.non_manifold_sides.size()) +
          " non-manifold sides in the input (first at nodes " +
          std::to_string(mesh_.NumberOf(d.non_manifold_sides[0].first)) + "-" +
          std::to_string(mesh_.NumberOf(d.non_manifold_sides[0].second)) + ")");
    }
    if (!d.open_chains.empty()) {
      result_.warnings.push_back(std::to_string(d.open_chains.size()) +
                                 " boundary chains of the input do not close");
    }
    if (!d.pinch_nodes.empty()) {
      result_.warnings.push_back(std::to_string(d.pinch_nodes.size()) +
                                 " pinch nodes in the input (first node " +
                                 std::to_string(mesh_.NumberOf(d.pinch_nodes[0])) + ")");
    }
    if (!d.degenerate_polygons.empty()) {
      result_.warnings.push_back(std::to_string(d.degenerate_polygons.size()) +
                                 " degenerate polygons in the input");
    }
    if (!d.unreferenced_nodes.empty()) {
      result_.warnings.push_back(std::to_string(d.unreferenced_nodes.size()) +
                                 " unreferenced nodes in the input (dropped)");
    }
    std::unordered_set<std::uint64_t> directed;
    if (options_.cap_holes) {
      for (const Polygon& p : mesh_.polygons) {
        for (int k = 0; k < p.size; ++k) {
          directed.insert((static_cast<std::uint64_t>(p.nodes[k]) << 32) |
                          static_cast<std::uint32_t>(p.nodes[(k + 1) % p.size]));
        }
      }
    }
    for (const EdgeLoop& loop : loops.loops) {
      HoleReport hole;
      hole.centroid = loop.centroid;
      hole.length = loop.length;
      hole.nodes = static_cast<int>(loop.nodes.size());
      hole_first_node_.push_back(loop.nodes.empty() ? -1 : loop.nodes[0]);
      if (options_.cap_holes && loop.nodes.size() >= 3) {
        // Fan around the centroid, oriented against the polygons that use the boundary.
        const int a = loop.nodes[0], b = loop.nodes[1];
        const bool forward_used =
            directed.count((static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b));
        const int centre = static_cast<int>(mesh_.nodes.size());
        mesh_.nodes.push_back(loop.centroid);
        mesh_.node_numbers.push_back(mesh_.node_numbers.empty() ? centre + 1
                                                                : mesh_.node_numbers.back() + 1);
        const int n = static_cast<int>(loop.nodes.size());
        for (int k = 0; k < n; ++k) {
          const int u = loop.nodes[k], v = loop.nodes[(k + 1) % n];
          mesh_.polygons.push_back(forward_used ? Polygon::Triangle(v, u, centre)
                                                : Polygon::Triangle(u, v, centre));
        }
        hole.capped = true;
      }
      result_.holes.push_back(hole);
    }
  }

  // The upper arm's girth about its bone (shoulder -> elbow landmarks), from the
  // cross-sections perpendicular to the bone at kGirthStations of its length (the section
  // whose centroid is nearest the bone point there): `inner`, the largest distance of a
  // section point from the bone line on the medial side (towards the torso) in the coronal
  // plane; `radius`, the sections' mean equivalent radius (length / 2 pi).
  struct ArmGirth {
    double inner = 0.0;
    double radius = 0.0;
  };
  ArmGirth MeasureUpperArm(const Eigen::Vector3d& s, const Eigen::Vector3d& e,
                           const Eigen::Vector2d& medial, double lateral) {
    static constexpr std::array<double, 2> kGirthStations = {0.5, 0.7};
    std::vector<int> all(mesh_.polygons.size());
    std::iota(all.begin(), all.end(), 0);
    ArmGirth girth;
    int found = 0;
    for (const double f : kGirthStations) {
      const Eigen::Vector3d at = s + f * (e - s);
      const CutAnalysis a = AnalyseCut(
          mesh_, all, CutSurface::FromPlane(Plane{at, (e - s).normalized()}), MeasureOnly());
      int best = -1;
      for (int k = 0; k < static_cast<int>(a.sections.size()); ++k) {
        if (best < 0 || (a.sections[k].centroid - at).squaredNorm() <
                            (a.sections[best].centroid - at).squaredNorm()) {
          best = k;
        }
      }
      if (best < 0) continue;
      for (int q = 0; q < static_cast<int>(a.points.size()); ++q) {
        if (a.point_section[q] != best) continue;
        const Eigen::Vector3d d = a.points[q].position - s;
        girth.inner = std::max(girth.inner, medial.dot(Eigen::Vector2d(lateral * d.y(), d.z())));
      }
      girth.radius += a.sections[best].length / (2.0 * std::numbers::pi);
      ++found;
    }
    if (found == 0) return {kArmRadiusPerStature * stature_, kArmRadiusPerStature * stature_};
    girth.radius /= found;
    girth.inner = std::max(girth.inner, 0.5 * girth.radius);
    return girth;
  }

  // Brings arm `side` (0 right, 1 left) to the neutral posture before any cut: a rotation
  // about the frontal axis through the shoulder centre, by the angle that makes the coronal
  // (y-z) projection of shoulder -> wrist horizontal, weighted by where a node lies along the
  // limb so the mesh deforms continuously (no cut, no seam, same topology).
  //
  // In the coronal plane (lateral, up) about the shoulder centre s, the limb is the chain of
  // the bone s -> elbow and the ray elbow -> wrist -> beyond (the hand). A node at distance
  // t along the bone from s (its projection) and c medially of the chain (signed: > 0 towards
  // the torso, < 0 lateral or above) rotates by w * angle with
  //   w = along(t) * across(c),  along = smoothstep((t + r) / 2 r),
  //   across = 1 - smoothstep((c - c_in) / r)  beside the upper arm,
  //   across = smoothstep((d_other - d_forearm) / r)  beyond the elbow,
  // r the upper arm's radius and c_in its inner extent measured on its own mid cross-sections
  // (MeasureUpperArm), d_forearm and d_other the node's distances to the forearm ray and to the
  // nearest other bone (spine, legs: where a hanging hand may come near the thigh). So the
  // whole upper arm from the armpit out, forearm and hand turn rigidly (their lengths and
  // cross-sections stay as scanned), the torso below and medial of the armpit
  // (c > c_in + r) and the neck and the far side of the shoulder (t < -r) stay,
  // and the blend lies in two short ramps: across the armpit (stretched, as a raised arm
  // stretches it) and over the top of the shoulder (compressed). Why by position along the
  // limb rather than by the direction seen from s: in a steep A-pose the inner upper arm
  // seen from a high joint lies only 10-20 deg from straight down, where the torso side lies
  // too, so no angular ramp separates them and the upper arm is rotated only in part.
  void PoseArmToNeutral(int side) {
    const int shoulder = kShoulderJoints[side];
    const int elbow = kElbowJoints[side];
    const int wrist = kWristJoints[side];
    const Eigen::Vector3d s = landmark_[shoulder];
    const double lateral = LateralSign(side);
    const Eigen::Vector3d v = landmark_[wrist] - s;
    const double out = lateral * v.y(), down = -v.z();
    if (!options_.neutral_posture || !(std::hypot(out, down) > 0.0)) return;
    // Arm direction from straight down; the neutral arm is at 90 degrees.
    const double phi_arm = std::atan2(out, down);
    const double lift = std::numbers::pi / 2 - phi_arm;  // > 0 raises the arm
    // A T-pose arm (within 5 deg of horizontal) needs no rotation.
    if (std::abs(lift) <= 5.0 * std::numbers::pi / 180.0) return;
    if (!(phi_arm > 0.1 && phi_arm < std::numbers::pi / 2 + 1e-9)) {
      result_.warnings.push_back(std::string(kJoints[shoulder].name) +
                                 ": the arm points up or medially; posture left as is");
      return;
    }
    // A rotation about +x by alpha moves (y, z) by alpha counter-clockwise seen from +x; for
    // the right arm (lateral = -y) raising is negative alpha, for the left positive.
    const double angle = lateral * lift;
    result_.arm_rotation_rad[side] = angle;
    auto coronal = [&](const Eigen::Vector3d& p) {
      return Eigen::Vector2d(lateral * (p.y() - s.y()), p.z() - s.z());
    };
    const Eigen::Vector2d e2 = coronal(landmark_[elbow]), w2 = coronal(landmark_[wrist]);
    if (!(e2.norm() > 0.0) || !((w2 - e2).norm() > 0.0)) return;
    const Eigen::Vector2d bone = e2.normalized(), forearm = (w2 - e2).normalized();
    // Medial normals: the directions turned a quarter clockwise (a down-lateral bone gives a
    // medial-down normal).
    const Eigen::Vector2d bone_medial(bone.y(), -bone.x()),
        forearm_medial(forearm.y(), -forearm.x());
    const ArmGirth girth = MeasureUpperArm(s, landmark_[elbow], bone_medial, lateral);
    const double r = girth.radius, c_in = girth.inner, length = e2.norm();
    // The bones that are not this arm's, in the same coronal coordinates: the spine and the
    // legs (segments between their landmarks).
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> others = {
        {coronal(landmark_[kPelvisTorsoJoint]), coronal(landmark_[kNeckJoint])}};
    for (int leg = 0; leg < kSideCount; ++leg) {
      others.push_back({coronal(landmark_[kHipJoints[leg]]), coronal(landmark_[kKneeJoints[leg]])});
      others.push_back(
          {coronal(landmark_[kKneeJoints[leg]]), coronal(landmark_[kAnkleJoints[leg]])});
    }
    auto distance_to_others = [&](const Eigen::Vector2d& d) {
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [a, b] : others) {
        const double f = (b - a).squaredNorm() > 0.0
                             ? std::clamp((d - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0)
                             : 0.0;
        best = std::min(best, (d - a - f * (b - a)).norm());
      }
      return best;
    };
    auto weight = [&](const Eigen::Vector3d& p) {
      const Eigen::Vector2d d = coronal(p);
      const double t = d.dot(bone);
      const double along = Smoothstep((t + r) / (2.0 * r));
      if (along <= 0.0) return 0.0;
      // Nearest piece of the chain: the bone (projection clamped to it) or the forearm ray.
      const Eigen::Vector2d on_bone = std::clamp(t, 0.0, length) * bone;
      const Eigen::Vector2d on_forearm = e2 + std::max(0.0, (d - e2).dot(forearm)) * forearm;
      if ((d - on_bone).squaredNorm() <= (d - on_forearm).squaredNorm()) {
        // Beside the upper arm lies the torso: the node is the arm's up to its inner extent.
        const double c = (d - on_bone).dot(bone_medial);
        return along * (1.0 - Smoothstep((c - c_in) / r));
      }
      // Beyond the elbow (forearm, hand) only the pelvis and thighs may come near: the node is
      // the arm's unless it lies nearer the spine or a leg than the forearm.
      return along * Smoothstep((distance_to_others(d) - (d - on_forearm).norm()) / r);
    };
    for (auto& p : mesh_.nodes) {
      const double w = weight(p);
      if (w > 0.0) p = s + Eigen::AngleAxisd(w * angle, Eigen::Vector3d::UnitX()) * (p - s);
    }
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).matrix();
    for (int j : {elbow, wrist}) landmark_[j] = s + rotation * (landmark_[j] - s);
  }

  // Brings leg `side` (0 right, 1 left) to vertical in the coronal plane before any cut, when
  // it is further than leg_tolerance_deg from it (a spread A-pose stance): a rotation about
  // the frontal axis through the hip centre by the angle between the coronal projection of
  // hip -> ankle and straight down, blended so the mesh deforms without a cut. A node's
  // weight is w = a(phi) b(m): phi is the coronal angle of (p - hip) from straight down
  // (either way), a = 1 up to 60 deg falling (smoothstep) to 0 at 110 deg, so the pelvis above
  // the hip stays; m is the node's lateral distance from the median plane over the hip's,
  // b = smoothstep(2 m), so the other leg and the crotch (m <= 0) stay and the inner thigh
  // blends in. The thigh below the hip and everything further down move rigidly.
  void PoseLegToNeutral(int side) {
    const int hip = kHipJoints[side];
    const Eigen::Vector3d h = landmark_[hip];
    const double lateral = LateralSign(side);
    const Eigen::Vector3d v = landmark_[kAnkleJoints[side]] - h;
    const double out = lateral * v.y(), down = -v.z();
    if (!options_.neutral_posture || !(down > 0.0)) return;
    const double phi_leg = std::atan2(out, down);  // > 0: the ankle is lateral of the hip
    if (std::abs(phi_leg) * 180.0 / std::numbers::pi <= options_.leg_tolerance_deg) return;
    const double angle = -lateral * phi_leg;  // about +x: turns hip -> ankle to straight down
    result_.leg_rotation_rad[side] = angle;
    const double median = 0.5 * (landmark_[kRightHipJoint].y() + landmark_[kLeftHipJoint].y());
    const double hip_offset = lateral * (h.y() - median);
    if (!(hip_offset > 0.0)) return;
    const double full = 60.0 * std::numbers::pi / 180.0, none = 110.0 * std::numbers::pi / 180.0;
    const Eigen::Matrix3d rotation = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).matrix();
    for (auto& p : mesh_.nodes) {
      const Eigen::Vector3d d = p - h;
      const double phi = std::abs(std::atan2(d.y(), -d.z()));
      const double a = 1.0 - Smoothstep((phi - full) / (none - full));
      const double b = Smoothstep(2.0 * lateral * (p.y() - median) / hip_offset);
      const double w = a * b;
      if (w > 0.0) p = h + Eigen::AngleAxisd(w * angle, Eigen::Vector3d::UnitX()) * d;
    }
    for (const int k : {kKneeJoints[side], kAnkleJoints[side]}) {
      landmark_[k] = h + rotation * (landmark_[k] - h);
    }
  }

  Eigen::Vector3d DefaultNormal(int joint) const {
    const std::string_view name = kJoints[joint].name;
    const double lateral = LateralSign(SideOf(name));
    if (landmarks_.normals[joint]) return landmarks_.normals[joint]->normalized();
    switch (kJoints[joint].plane) {
      case EdgePlane::kSagittal: {
        const Eigen::Vector3d sagittal(0.0, lateral, 0.0);
        if (!options_.follow_limb || kJoints[joint].kind == JointKind::kBall) {
          return sagittal;
        }
        // Elbow: bisector of the upper arm and forearm directions; wrist: the forearm
        // direction; both projected into the transverse plane so the plane stays vertical. For
        // a straight neutral arm this is the sagittal normal; a bent elbow (MakeHuman's forearm
        // points forward) would otherwise be cut obliquely through the hand.
        const int side = SideOf(name);
        const Eigen::Vector3d shoulder = landmark_[kShoulderJoints[side]];
        const Eigen::Vector3d elbow = landmark_[kElbowJoints[side]];
        const Eigen::Vector3d wrist = landmark_[kWristJoints[side]];
        Eigen::Vector3d d = (wrist - elbow).normalized();
        if (kJoints[joint].kind == JointKind::kHinge) d += (elbow - shoulder).normalized();
        d.z() = 0.0;
        if (!(d.norm() > 1e-9) || d.dot(sagittal) <= 0.0) return sagittal;
        return d.normalized();
      }
      case EdgePlane::kTransverse:
        // Head and torso lie above their edges; feet and lower legs below.
        return (name == "neck" || name == "pelvis_torso") ? Eigen::Vector3d(0.0, 0.0, 1.0)
                                                          : Eigen::Vector3d(0.0, 0.0, -1.0);
      case EdgePlane::kHip:
        return Eigen::Vector3d(0.0, lateral, -1.0).normalized();
    }
    return Eigen::Vector3d::UnitZ();
  }

  CutSurface SurfaceOf(int joint, const Eigen::Vector3d& normal) const {
    const Eigen::Vector3d l = landmark_[joint];
    if (kJoints[joint].plane != EdgePlane::kHip) return CutSurface::FromPlane(Plane{l, normal});
    // Hip (SPEC 3): the inclined plane through the hip centre, closed by a transverse plane;
    // the upper leg is below both (the intersection of their distal half-spaces). By default
    // both pass through the hip centre, so they meet in a line parallel to x there: the loop's
    // medial half (towards the crotch) lies in the inclined plane, its lateral half in the
    // transverse plane, as in the fixture mannequin. `back_offsets` lowers the transverse part.
    const Eigen::Vector3d back_normal = landmarks_.back_normals[joint]
                                            ? landmarks_.back_normals[joint]->normalized()
                                            : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
    const double offset = landmarks_.back_offsets[joint].value_or(0.0);
    return CutSurface::FromTwoPlanes(Plane{l, normal},
                                     Plane{l - offset * Eigen::Vector3d::UnitZ(), back_normal});
  }

  double MaxPlaneDistance(const std::vector<int>& nodes, const Plane& plane) const {
    double m = 0.0;
    for (int v : nodes) m = std::max(m, std::abs(plane.SignedDistance(mesh_.nodes[v])));
    return m;
  }

  // Projects into the plane perpendicular to `normal` and counts crossings of a ray from the
  // landmark: odd means the cross-section encloses it.
  static bool Encloses(const CutAnalysis& analysis, const CutCrossSection& section,
                       const Eigen::Vector3d& landmark, const Eigen::Vector3d& normal) {
    const Eigen::Vector3d u = normal.unitOrthogonal();
    const Eigen::Vector3d w = normal.cross(u);
    const double lu = u.dot(landmark), lw = w.dot(landmark);
    int crossings = 0;
    for (const auto& [p, q] : section.sides) {
      const Eigen::Vector3d& a = analysis.points[p].position;
      const Eigen::Vector3d& b = analysis.points[q].position;
      const double au = u.dot(a) - lu, aw = w.dot(a) - lw;
      const double bu = u.dot(b) - lu, bw = w.dot(b) - lw;
      if ((aw > 0.0) == (bw > 0.0)) continue;
      const double cu = au + (bu - au) * (-aw) / (bw - aw);
      if (cu > 0.0) ++crossings;
    }
    return crossings % 2 == 1;
  }

  // A plane to try for a joint: through `point` with `normal` (the joint's own surface when
  // `own`, a single plane otherwise) and what it is, for the warning.
  struct Attempt {
    Eigen::Vector3d point;
    Eigen::Vector3d normal;
    bool own = false;
    std::string what;
  };

  // The joint's plane first (for a hip, then its inclined part steeper: kSteeperHipDeg); then
  // planes across the limb (normal along the limb's proximal ->
  // distal landmark direction) through the landmark and moved along the limb by 10, 20, 30%
  // of the segment's length (distally; proximally for wrists and ankles, whose distal side
  // is the hand or foot).
  std::vector<Attempt> AttemptsFor(int joint, const Eigen::Vector3d& own_normal) const {
    std::vector<Attempt> out{{landmark_[joint], own_normal, true, "its plane"}};
    const JointSpec& spec = kJoints[joint];
    if (spec.plane == EdgePlane::kHip && !landmarks_.normals[joint]) {
      // The hip's inclined plane made steeper (still closed by the transverse plane through
      // the hip centre): it meets the median plane further below the hip, under a crotch
      // that lies higher than the 45-degree plane allows (a coarse mesh bridges the crotch
      // lower down; thighs that touch).
      const double lateral = LateralSign(SideOf(spec.name));
      for (const double degrees : kSteeperHipDeg) {
        const double a = degrees * std::numbers::pi / 180.0;
        out.push_back({landmark_[joint], Eigen::Vector3d(0.0, lateral * std::sin(a), -std::cos(a)),
                       true,
                       "its plane inclined " + std::to_string(static_cast<int>(degrees)) +
                           " degrees (not 45)"});
      }
    }
    // The limb's direction: from the joint to the far end of its distal segment; before a
    // hand or foot, from the near end of its proximal segment; the spine's for the spine.
    Eigen::Vector3d from, to;
    double slide = 1.0;
    if (spec.kind == JointKind::kSpine) {
      from = landmark_[kPelvisTorsoJoint], to = landmark_[kNeckJoint];
    } else if (spec.kind == JointKind::kEnd) {
      from = landmark_[ProximalJointOfSegment(*SegmentIndex(spec.proximal_segment))];
      to = landmark_[joint], slide = -1.0;
    } else {
      from = landmark_[joint];
      to = landmark_[DistalJointOfSegment(*SegmentIndex(spec.distal_segment))];
    }
    const Eigen::Vector3d u = (to - from).normalized();
    if (!u.allFinite()) return out;
    const double length = (to - from).norm();
    out.push_back({landmark_[joint], u, false, "a plane across the limb"});
    for (double f : {0.1, 0.2, 0.3}) {
      out.push_back({landmark_[joint] + slide * f * length * u, u, false,
                     "a plane across the limb, moved " + std::to_string(int(f * 100 + 0.5)) +
                         "% of the segment " + (slide > 0 ? "distally" : "proximally")});
    }
    return out;
  }

  // Why the chosen section cannot be this joint's edge, or empty: a loop that does not close, one
  // longer than kMaxLoopLengthPerStature x stature, or one that encloses another landmark lying
  // within half the loop's equivalent radius (length / 2 pi) of its plane.
  std::string Implausible(int joint, const CutAnalysis& analysis, int chosen,
                          const Plane& plane) const {
    const CutCrossSection& section = analysis.sections[chosen];
    const double limit = kMaxLoopLengthPerStature[joint] * stature_;
    std::ostringstream why;
    why.precision(3);
    if (!ChainLoop(section.sides).closed) {
      why << "its loop does not close: it runs into a hole or the edge of an earlier cut";
      return why.str();
    }
    if (section.length > limit) {
      why << "its loop is " << section.length << " m long, more than " << limit
          << " m plausible for this joint";
      return why.str();
    }
    const double window = 0.5 * section.length / (2.0 * std::numbers::pi);
    for (int k = 0; k < kJointCount; ++k) {
      if (k == joint || std::abs(plane.SignedDistance(landmark_[k])) > window) continue;
      if (Encloses(analysis, section, landmark_[k], plane.normal)) {
        why << "its loop encloses the " << kJoints[k].name << " landmark";
        return why.str();
      }
    }
    return {};
  }

  // The shoulder's plane: through the landmark, its normal the lateral axis turned about the
  // frontal axis by the angle in [-shoulder_tilt_max_deg, +shoulder_tilt_max_deg] (steps of
  // kShoulderTiltStepDeg, mirrored left and right) whose cross-section around the landmark is
  // the shortest plausible loop: the narrowest passage between arm and trunk through the
  // joint, wherever the armpit lies below it. Why not the sagittal plane alone: where the
  // trunk's side wall lies under the joint (a steep A-pose posed to neutral stretches the
  // armpit there), the sagittal plane runs down that wall. For a limb like a cylinder the
  // sagittal plane is the shortest and is kept; ties keep the smaller tilt.
  Eigen::Vector3d ShoulderNormal(int joint, const std::vector<int>& piece) {
    const double lateral = LateralSign(SideOf(kJoints[joint].name));
    const Eigen::Vector3d sagittal(0.0, lateral, 0.0);
    const int steps = static_cast<int>(options_.shoulder_tilt_max_deg / kShoulderTiltStepDeg);
    Eigen::Vector3d best = sagittal;
    double shortest = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 2 * steps; ++k) {
      const int step = (k + 1) / 2 * (k % 2 == 1 ? 1 : -1);  // 0, +1, -1, +2, -2, ...
      const double tilt = step * kShoulderTiltStepDeg * std::numbers::pi / 180.0;
      const Eigen::Vector3d normal(0.0, lateral * std::cos(tilt), std::sin(tilt));
      const Plane plane{landmark_[joint], normal};
      const CutAnalysis analysis =
          AnalyseCut(mesh_, piece, CutSurface::FromPlane(plane), MeasureOnly());
      for (int c = 0; c < static_cast<int>(analysis.sections.size()); ++c) {
        const double length = analysis.sections[c].length;
        if (!(length < shortest - 1e-9) ||
            !Encloses(analysis, analysis.sections[c], landmark_[joint], normal) ||
            !Implausible(joint, analysis, c, plane).empty()) {
          continue;
        }
        shortest = length;
        best = normal;
      }
    }
    return best;
  }

  // The cut through `joint` that `CutOff` applies: its surface, its analysis on the piece and
  // the cross-section chosen (the one enclosing the landmark, else the nearest).
  struct ChosenCut {
    CutAnalysis analysis;
    CutSurface surface;
    int chosen = -1;        // the section cut along
    int attempt = 0;        // the attempt that gave it (0: the first)
    bool enclosed = false;  // whether it encloses the landmark
  };

  // The first plausible cut of the joint's attempts (its own surface, then tilted planes);
  // an Error naming every refusal when none is, a warning when it was not the first.
  ChosenCut ChooseCut(int joint, const std::vector<int>& piece) {
    const std::string where = std::string(kJoints[joint].name) + ": ";
    PlaneCutOptions cut_options;
    cut_options.snap_tolerance = options_.snap_tolerance;
    const bool shoulder = joint == kShoulderJoints[0] || joint == kShoulderJoints[1];
    const std::vector<Attempt> attempts =
        AttemptsFor(joint, shoulder && !landmarks_.normals[joint] ? ShoulderNormal(joint, piece)
                                                                  : DefaultNormal(joint));
    std::vector<std::string> refused;
    ChosenCut c;
    CutAnalysis& analysis = c.analysis;
    CutSurface& surface = c.surface;
    int& chosen = c.chosen;
    int& attempt = c.attempt;
    bool& enclosed = c.enclosed;
    for (; attempt < static_cast<int>(attempts.size()); ++attempt) {
      const Attempt& a = attempts[attempt];
      surface =
          a.own ? SurfaceOf(joint, a.normal) : CutSurface::FromPlane(Plane{a.point, a.normal});
      analysis = AnalyseCut(mesh_, piece, surface, cut_options);
      result_.snapped_nodes += analysis.snapped_nodes;
      if (analysis.sections.empty()) {
        refused.push_back(a.what + ": does not meet the mesh");
        continue;
      }
      chosen = -1;
      enclosed = false;
      double best = 0.0;
      for (int s = 0; s < static_cast<int>(analysis.sections.size()); ++s) {
        const auto& section = analysis.sections[s];
        const bool inside = Encloses(analysis, section, a.point, surface.front.normal);
        const double d = (section.centroid - a.point).norm();
        if (chosen < 0 || (inside && !enclosed) || (inside == enclosed && d < best)) {
          chosen = s;
          enclosed = inside;
          best = d;
        }
      }
      const std::string why = Implausible(joint, analysis, chosen, surface.front);
      if (why.empty()) break;
      refused.push_back(a.what + ": " + why);
      chosen = -1;
    }
    if (chosen < 0) {
      std::string message =
          where + "no plausible cut through the landmark " + Format(landmark_[joint]);
      for (const auto& r : refused) message += "; " + r;
      throw Error(message + " (is the landmark at the joint? see `mannequin landmarks`)");
    }
    if (attempt > 0) {
      std::string message = where + "cut with " + attempts[attempt].what + " (";
      for (std::size_t r = 0; r < refused.size(); ++r) message += (r ? "; " : "") + refused[r];
      result_.warnings.push_back(message + ")");
    }
    return c;
  }

  // The polygons of `piece` after the cut, split at the cut loop: returns the distal side
  // (flooded from the loop without crossing it) and leaves the rest in `piece`.
  std::vector<int> SplitAtLoop(const std::string& where, const CutAnalysis& analysis,
                               const AppliedCut& applied, std::vector<int>& piece) {
    std::vector<char> removed(mesh_.polygons.size(), 0);
    for (int r : applied.removed_polygons) removed[r] = 1;
    std::vector<int> cut_piece;
    cut_piece.reserve(piece.size() + applied.added_polygons.size());
    for (int pi : piece) {
      if (!removed[pi]) cut_piece.push_back(pi);
    }
    cut_piece.insert(cut_piece.end(), applied.added_polygons.begin(), applied.added_polygons.end());
    std::unordered_map<int, int8_t> added_side;
    for (std::size_t j = 0; j < applied.added_polygons.size(); ++j) {
      added_side[applied.added_polygons[j]] = applied.added_sides[j];
    }
    auto side_of = [&](int pi) {
      auto it = added_side.find(pi);
      return it != added_side.end() ? static_cast<int>(it->second)
                                    : PolygonSide(analysis, mesh_, mesh_.polygons[pi]);
    };

    // Flood the distal side from the loop without crossing it.
    std::unordered_set<std::uint64_t> barrier;
    for (const auto& [a, b] : applied.loop_sides) barrier.insert(SideKey(a, b));
    const SideIndex index(mesh_, cut_piece);
    std::vector<char> distal(mesh_.polygons.size(), 0);
    std::vector<int> stack, proximal_seeds;
    for (const auto& [a, b] : applied.loop_sides) {
      index.ForEachPolygon(SideKey(a, b), [&](int pi) {
        const int s = side_of(pi);
        if (s > 0 && !distal[pi]) {
          distal[pi] = 1;
          stack.push_back(pi);
        } else if (s < 0) {
          proximal_seeds.push_back(pi);
        }
      });
    }
    while (!stack.empty()) {
      const int pi = stack.back();
      stack.pop_back();
      const Polygon& p = mesh_.polygons[pi];
      for (int k = 0; k < p.size; ++k) {
        const std::uint64_t key = SideKey(p.nodes[k], p.nodes[(k + 1) % p.size]);
        if (barrier.count(key)) continue;
        index.ForEachPolygon(key, [&](int qi) {
          if (!distal[qi]) {
            distal[qi] = 1;
            stack.push_back(qi);
          }
        });
      }
    }
    for (int pi : proximal_seeds) {
      if (distal[pi]) {
        throw Error(where + "the cut loop does not separate the mesh (the mesh is open or " +
                    "non-manifold near the edge, or the landmark is off)");
      }
    }
    std::vector<int> out, rest;
    for (int pi : cut_piece) (distal[pi] ? out : rest).push_back(pi);
    if (out.empty() || rest.empty()) {
      throw Error(where + "the cut leaves an empty segment");
    }
    piece = std::move(rest);
    return out;
  }

  // What the cut of `joint` was, for the report, with a warning when its edge is not one
  // closed loop or encloses no landmark.
  void RecordCut(int joint, const ChosenCut& c, const AppliedCut& applied) {
    const std::string where = std::string(kJoints[joint].name) + ": ";
    const CutAnalysis& analysis = c.analysis;
    const CutSurface& surface = c.surface;
    const int chosen = c.chosen;
    const bool enclosed = c.enclosed;
    const Eigen::Vector3d landmark = landmark_[joint];
    JointCut& cut = result_.joints[joint];
    cut.name = std::string(kJoints[joint].name);
    cut.landmark = landmark;
    cut.normal = surface.front.normal;
    cut.centroid = analysis.sections[chosen].centroid;
    cut.distance = (cut.centroid - landmark).norm();
    cut.attempt = c.attempt;
    cut.length = analysis.sections[chosen].length;
    cut.enclosed = enclosed;
    const Chain chain = ChainLoop(applied.loop_sides);
    cut.closed = chain.closed;
    cut.loop_nodes = static_cast<int>(chain.nodes.size());
    double plane_distance = 0.0;
    for (int v : chain.nodes)
      plane_distance = std::max(plane_distance, std::abs(surface.Value(mesh_.nodes[v])));
    cut.max_plane_distance = plane_distance;
    for (int s = 0; s < static_cast<int>(analysis.sections.size()); ++s) {
      if (s == chosen) continue;
      cut.others.push_back({analysis.sections[s].centroid, analysis.sections[s].length});
    }
    if (!chain.closed) {
      result_.warnings.push_back(where +
                                 "the edge is not one simple closed loop (it meets a hole "
                                 "or pinches); " +
                                 (options_.cap_holes ? "move the landmark (holes are capped)"
                                                     : "try --cap-holes or move the landmark"));
    }
    if (!enclosed) {
      result_.warnings.push_back(where +
                                 "no cross-section encloses the landmark; used the nearest");
    }
  }

  // Cuts the distal segment of `joint` off `piece` (which keeps the rest) and returns it.
  std::vector<int> CutOff(int joint, std::vector<int>& piece) {
    const ChosenCut chosen = ChooseCut(joint, piece);
    const AppliedCut applied = ApplyCut(mesh_, chosen.analysis, {chosen.chosen});
    const std::string where = std::string(kJoints[joint].name) + ": ";
    std::vector<int> out = SplitAtLoop(where, chosen.analysis, applied, piece);
    RecordCut(joint, chosen, applied);
    return out;
  }

  // How deep each landmark lies under the skin. A joint edge's centroid lies at the middle of
  // the limb's cross-section, so a round joint's landmark that lies nearer the skin than the
  // centroid is off the limb's axis (a rig's joint placed under the top of the shoulder, say):
  // no loop around the limb can come near it, and the user is told so (the offset joints lie
  // off their centroids by design, SPEC 3).
  void MeasureLandmarkDepths() {
    const ClosedSkin skin = CloseSkin(mesh_);
    for (int j = 0; j < kJointCount; ++j) {
      JointCut& cut = result_.joints[j];
      cut.landmark_depth = DistanceToSurface(skin, cut.landmark, /*with_caps=*/false);
      if (!LandmarkOffLimbAxis(j, cut)) continue;
      char line[256];
      std::snprintf(line, sizeof line,
                    "%s: the landmark lies %.1f cm under the skin and %.1f cm from the edge "
                    "centroid, off the limb's axis (a rig's joint or a landmark placed near the "
                    "surface); the edge is cut around the limb",
                    cut.name.c_str(), 100.0 * cut.landmark_depth, 100.0 * cut.distance);
      result_.warnings.push_back(line);
    }
  }

  void BuildSegments(const std::array<std::vector<int>, kSegmentCount>& parts) {
    std::vector<int> segment_of_node(mesh_.nodes.size(), -1);
    for (int s = 0; s < kSegmentCount; ++s) {
      BodySegment& seg = result_.segments[s];
      seg.title = "mannequin segment: " + std::string(kSegmentNames[s]);
      seg.control_points = kGroups[GroupOfSegment(kSegmentNames[s])].control_points;
      std::vector<int> local(mesh_.nodes.size(), -1);
      for (int pi : parts[s]) {
        Polygon p = mesh_.polygons[pi];
        for (int k = 0; k < p.size; ++k) {
          int& l = local[p.nodes[k]];
          if (l < 0) {
            l = static_cast<int>(seg.mesh.nodes.size());
            seg.mesh.nodes.push_back(mesh_.nodes[p.nodes[k]]);
            if (segment_of_node[p.nodes[k]] < 0) segment_of_node[p.nodes[k]] = s;
          }
          p.nodes[k] = l;
        }
        if (p.size == 3) p.nodes[3] = p.nodes[2];
        p.number = static_cast<int>(seg.mesh.polygons.size()) + 1;
        seg.mesh.polygons.push_back(p);
      }
      seg.mesh.NumberNodesSequentially();
    }
    for (std::size_t h = 0; h < result_.holes.size(); ++h) {
      const int v = hole_first_node_[h];
      if (v >= 0 && segment_of_node[v] >= 0) {
        result_.holes[h].segment = std::string(kSegmentNames[segment_of_node[v]]);
      }
    }
  }

  Mesh mesh_;
  const JointLandmarks& landmarks_;
  const SegmentOptions& options_;
  std::array<Eigen::Vector3d, kJointCount> landmark_;
  std::vector<int> hole_first_node_;
  Segmentation result_;
  double stature_ = 0.0;
};

}  // namespace

void SegmentOptions::Check() const {
  if (!(shoulder_tilt_max_deg >= 0.0 && shoulder_tilt_max_deg <= 80.0)) {
    throw Error(ErrorLocation{"", 0, "shoulder_tilt_max_deg"}, "expected an angle in [0, 80] deg");
  }
  if (!(snap_tolerance >= 0.0) || !std::isfinite(snap_tolerance) || snap_tolerance > 1e-3) {
    throw Error(ErrorLocation{"", 0, "snap_tolerance"}, "expected a length in [0, 1e-3] m");
  }
}

Segmentation SegmentBody(const Mesh& mesh, const JointLandmarks& landmarks,
                         const SegmentOptions& options) {
  options.Check();
  if (mesh.polygons.empty()) throw Error("segment: the mesh has no polygons");
  for (int j = 0; j < kJointCount; ++j) {
    if (!landmarks.centres[j]) {
      throw Error("segment: landmark missing for joint '" + std::string(kJoints[j].name) + "'");
    }
    if (!landmarks.centres[j]->allFinite()) {
      throw Error("segment: landmark of joint '" + std::string(kJoints[j].name) +
                  "' is not finite");
    }
    for (const auto* n : {&landmarks.normals[j], &landmarks.back_normals[j]}) {
      if (*n && !((*n)->norm() > 1e-12 && (*n)->allFinite())) {
        throw Error("segment: plane normal of joint '" + std::string(kJoints[j].name) +
                    "' must be finite and non-zero");
      }
    }
  }
  for (const Polygon& p : mesh.polygons) {
    for (int k = 0; k < p.size; ++k) {
      if (p.nodes[k] < 0 || p.nodes[k] >= static_cast<int>(mesh.nodes.size())) {
        throw Error("segment: a polygon refers to a node that does not exist");
      }
    }
  }
  for (const auto& n : mesh.nodes) {
    if (!n.allFinite()) throw Error("segment: the mesh has a node that is not finite");
  }
  Segmenter segmenter(mesh, landmarks, options);
  return segmenter.Run();
}

Mesh WeldSegments(std::span<const BodySegment> segments) {
  Mesh body;
  std::map<std::array<double, 3>, int> index;
  for (const BodySegment& seg : segments) {
    std::vector<int> local(seg.mesh.nodes.size());
    for (std::size_t i = 0; i < seg.mesh.nodes.size(); ++i) {
      const Eigen::Vector3d& p = seg.mesh.nodes[i];
      auto [it, inserted] =
          index.try_emplace({p.x(), p.y(), p.z()}, static_cast<int>(body.nodes.size()));
      if (inserted) body.nodes.push_back(p);
      local[i] = it->second;
    }
    for (Polygon p : seg.mesh.polygons) {
      for (int& n : p.nodes) n = local[n];  // a triangle repeats its third node
      body.polygons.push_back(p);
    }
  }
  body.NumberNodesSequentially();
  return body;
}

}  // namespace mannequin
