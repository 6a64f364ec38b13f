#include "body/patches.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <optional>
#include <sstream>
#include <thread>
#include <tuple>

#include "body/body_model.h"
#include "core/error.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;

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
  patch.sized_axes = axes;
  patch.rule_centre = centre;
  patch.segment.mesh = EllipsoidMesh(0.5 * axes, resolution);
  patch.segment.world_from_file.linear = world_from_patch;
  patch.segment.world_from_file.translation = centre;
  return patch;
}

// Unit vector of `v` with its component along unit `n` removed.
Vector3d InPlane(const Vector3d& v, const Vector3d& n) { return (v - v.dot(n) * n).normalized(); }

// A segment's joint edge nearest a patch centre: its plane, oriented out of the segment.
struct JointSide {
  Vector3d centroid = Vector3d::Zero();
  Vector3d out = Vector3d::UnitZ();  // unit normal pointing away from the segment's body
  const std::vector<Vector3d>* points = nullptr;
  bool Beyond(const Vector3d& p) const { return (p - centroid).dot(out) > 0.0; }
};

JointSide SideNear(const ClosedSkin& solid, const Vector3d& centre) {
  JointSide side;
  const int l = NearestLoop(solid, centre);
  if (l < 0) return side;  // a closed segment: nothing is beyond it
  const Vector3d& mean = solid.skin_mean;
  side.centroid = solid.loops[l].centroid;
  side.out = solid.loops[l].plane_normal.normalized();
  if ((side.centroid - mean).dot(side.out) < 0.0) side.out = -side.out;
  side.points = &solid.loop_points[l];
  return side;
}

// World nodes of an ellipsoid of `semi` axes placed at centre by rotation.
std::vector<Vector3d> PlacedNodes(const Vector3d& semi, const Eigen::Matrix3d& rotation,
                                  const Vector3d& centre, int resolution) {
  std::vector<Vector3d> nodes = EllipsoidMesh(semi, resolution).nodes;
  for (Vector3d& p : nodes) p = centre + rotation * p;
  return nodes;
}

// Threads for the loops below: hardware_concurrency(), at most 8.
int WorkerCount() {
  static const int count =
      static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1u, 8u));
  return count;
}

// The worker ForEachIndex runs the calling thread as, -1 outside every loop. One variable for
// every instantiation of ForEachIndex (a thread_local inside the template would be one per body
// type, so a loop nested in another loop's body would start threads of its own).
thread_local int worker_id = -1;

// Runs body(i, worker) for every i in [0, n) on up to WorkerCount() threads (body/ has no TBB,
// CONTRIBUTING.md floors), each taking the next index; worker in [0, WorkerCount()) names the
// thread (for per-thread scratch). A call from inside a worker runs serially on it, so nested
// loops do not multiply the threads. Every body(i) must only write its own results, which
// keeps the answers those of a serial loop.
template <typename Body>
void ForEachIndex(int n, const Body& body) {
  const int workers = std::min(n, WorkerCount());
  if (worker_id >= 0 || workers <= 1) {
    for (int i = 0; i < n; ++i) body(i, std::max(worker_id, 0));
    return;
  }
  std::atomic<int> next{0};
  auto work = [&](int worker) {
    worker_id = worker;
    for (int i = next++; i < n; i = next++) body(i, worker);
    worker_id = -1;
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (std::thread& t : threads) t.join();
}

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
  if (!(skin_tolerance > 0.0 && skin_tolerance < 1.0)) {
    throw Error("patches: skin_tolerance must be in (0, 1) m");
  }
}

Mesh EllipsoidMesh(const Vector3d& semi_axes, int resolution) {
  assert(resolution >= 4 && resolution % 2 == 0);
  const int n = resolution, bands = resolution / 2;
  Mesh mesh;
  auto at = [&](double theta, double phi) {
    return Vector3d(semi_axes.x() * std::sin(theta) * std::cos(phi),
                    semi_axes.y() * std::sin(theta) * std::sin(phi),
                    semi_axes.z() * std::cos(theta));
  };
  mesh.nodes.push_back(Vector3d(0, 0, semi_axes.z()));  // north pole
  for (int k = 1; k < bands; ++k) {
    for (int i = 0; i < n; ++i)
      mesh.nodes.push_back(at(std::numbers::pi * k / bands, 2.0 * std::numbers::pi * i / n));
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

StandOut MeasureStandOut(const std::vector<Vector3d>& patch_nodes, const Vector3d& patch_centre,
                         const ClosedSkin& a, const ClosedSkin& b) {
  return MeasureStandOut(patch_nodes, patch_centre, a, SurfaceIndex(a), b, SurfaceIndex(b));
}

StandOut MeasureStandOut(const std::vector<Vector3d>& patch_nodes, const Vector3d& patch_centre,
                         const ClosedSkin& a, const SurfaceIndex& index_a, const ClosedSkin& b,
                         const SurfaceIndex& index_b) {
  return MeasureStandOut(patch_nodes, patch_centre, a, index_a, RigidTransform<double>{}, b,
                         index_b, RigidTransform<double>{});
}

StandOut MeasureStandOut(const std::vector<Vector3d>& patch_nodes, const Vector3d& patch_centre,
                         const ClosedSkin& a, const SurfaceIndex& index_a,
                         const RigidTransform<double>& a_from_world, const ClosedSkin& b,
                         const SurfaceIndex& index_b, const RigidTransform<double>& b_from_world) {
  const Vector3d centre_a = a_from_world * patch_centre, centre_b = b_from_world * patch_centre;
  const JointSide side_a = SideNear(a, centre_a), side_b = SideNear(b, centre_b);
  double reach = 0.0;  // farthest joint-edge node from the centre
  for (const auto& [side, centre] : {std::pair{&side_a, centre_a}, std::pair{&side_b, centre_b}}) {
    if (side->points == nullptr) continue;
    for (const Vector3d& q : *side->points) reach = std::max(reach, (q - centre).norm());
  }
  StandOut result;
  for (int i = 0; i < static_cast<int>(patch_nodes.size()); ++i) {
    const Vector3d& p = patch_nodes[i];
    const Vector3d pa = a_from_world * p, pb = b_from_world * p;
    if (index_a.Inside(pa) || index_b.Inside(pb)) continue;
    const double excess = side_a.Beyond(pa) && side_b.Beyond(pb)
                              ? (p - patch_centre).norm() - reach
                              : std::min(index_a.Distance(pa), index_b.Distance(pb));
    if (excess > result.max) {
      result.max = excess;
      result.node = i;
    }
  }
  return result;
}

void FitUnderSkin(JointPatch& patch, const ClosedSkin& followed, const ClosedSkin& neighbour,
                  const Vector3d& rotation_centre, double tolerance, int resolution) {
  const Vector3d& c = patch.centre;
  const Vector3d& q = rotation_centre;
  const Eigen::Matrix3d& rotation = patch.segment.world_from_file.linear;
  const JointSide side = SideNear(followed, c);
  // The ball about q that stays inside the two segments however the neighbour turns about q.
  const double ball =
      std::min(DistanceToSurface(followed, q, false), DistanceToSurface(neighbour, q, false));
  const SurfaceIndex index(followed);
  auto excess = [&](const Vector3d& p) {
    if (!side.Beyond(p)) return index.Inside(p) ? 0.0 : index.Distance(p);
    return (p - q).norm() - ball;
  };
  constexpr int kMaxSteps = 200;
  constexpr double kSmallest = 1e-3;  // m, a semi-axis is not shrunk below this
  Vector3d semi = 0.5 * patch.axes;
  for (int step = 0; step < kMaxSteps; ++step) {
    const std::vector<Vector3d> nodes = PlacedNodes(semi, rotation, c, resolution);
    double worst = tolerance;
    Vector3d worst_in_patch = Vector3d::Zero();
    for (const Vector3d& p : nodes) {
      const double e = excess(p);
      if (e > worst) {
        worst = e;
        worst_in_patch = rotation.transpose() * (p - c);
      }
    }
    if (worst <= tolerance || semi.minCoeff() <= kSmallest) break;
    // Pull the worst node in by its excess: uniformly for a sphere, along the axis it lies
    // farthest along for an ellipsoid (at most halving, at least a 2% step).
    if (patch.shape == PatchShape::kSphere) {
      const double r = worst_in_patch.norm();
      semi *= std::clamp(1.0 - worst / r, 0.5, 0.98);
    } else {
      int k = 0;
      worst_in_patch.cwiseAbs().maxCoeff(&k);
      const double x = std::abs(worst_in_patch[k]);
      semi[k] *= std::clamp(1.0 - worst / x, 0.5, 0.98);
    }
    semi = semi.cwiseMax(kSmallest);
  }
  patch.axes = 2.0 * semi;
  patch.segment.mesh = EllipsoidMesh(semi, resolution);
}

namespace {

// A patch carrier prepared for one patch: the solids near the patch and, per frame of the
// motion, where the neighbour is relative to the followed segment.
class CarriedPatch {
 public:
  CarriedPatch(const PatchCarrier& carrier, const GroupMotion& motion, const Vector3d& centre,
               double patch_reach, double tolerance)
      : centre_(centre),
        tolerance_(tolerance),
        followed_whole_(carrier.followed_index),
        neighbour_whole_(carrier.neighbour_index),
        followed_grid_(carrier.followed_grid),
        neighbour_grid_(carrier.neighbour_grid) {
    constexpr double kMargin = 1e-3;  // m, so that faces just beyond a ray's end are kept
    for (auto [whole, solid, owned] :
         {std::tuple{&followed_whole_, carrier.followed, &followed_owned_},
          std::tuple{&neighbour_whole_, carrier.neighbour, &neighbour_owned_}}) {
      if (*whole != nullptr) continue;
      *owned = std::make_shared<const SurfaceIndex>(*solid);
      *whole = owned->get();
    }
    side_ = SideNear(*carrier.followed, centre);
    // The near parts are asked crossings and distances only (inside-ness: the whole solids).
    followed_ = SurfaceIndex(
        NearPart(*carrier.followed, *followed_whole_, centre, patch_reach + kMargin), false);
    centre_inside_ = followed_whole_->Inside(centre);
    centre_on_cap_ = (centre - side_.centroid).norm() < kOnCap;
    const double centre_distance = followed_.Distance(centre);
    followed_centre_distance_ = centre_distance;
    double own_reach = 0.0;  // MeasureStandOut's reach, the followed segment's part
    if (side_.points != nullptr) {
      for (const Vector3d& q : *side_.points) own_reach = std::max(own_reach, (q - centre).norm());
    }
    // Per frame (in parallel):
    // where the neighbour is, its joint edge, the gap ball and whether it holds the centre.
    frames_.resize(motion.world_from_rest.size());
    ForEachIndex(static_cast<int>(frames_.size()), [&](int k, int) {
      const auto& pose = motion.world_from_rest[k];
      Frame& f = frames_[k];
      f.neighbour_from_followed =
          pose[carrier.neighbour_group].Inverse() * pose[carrier.followed_group];
      const Vector3d c = f.neighbour_from_followed * centre;
      f.centre = c;
      f.side = SideNear(*carrier.neighbour, c);
      f.reach = own_reach;
      if (f.side.points != nullptr) {
        for (const Vector3d& q : *f.side.points) f.reach = std::max(f.reach, (q - c).norm());
      }
      f.centre_inside = neighbour_whole_->Inside(c);
    });
    double drift = 0.0;  // how far the centre moves in the neighbour's rest coordinates
    for (const Frame& f : frames_)
      drift = std::max(drift, (f.neighbour_from_followed * centre - centre).norm());
    neighbour_ = SurfaceIndex(
        NearPart(*carrier.neighbour, *neighbour_whole_, centre, patch_reach + drift + kMargin),
        false);
    ForEachIndex(static_cast<int>(frames_.size()), [&](int k, int) {
      Frame& f = frames_[k];
      f.centre_distance =
          std::min(centre_distance, neighbour_.Distance(f.neighbour_from_followed * centre));
    });
  }

  // The largest t in [0, 1] such that, in every frame, no point of centre + [0, t] * ray (rest
  // coordinates of the followed segment) stands out by more than the tolerance. `binding`: the
  // frame that bound the caller's previous ray (a hint, updated; the answer does not depend on
  // it), one per thread asking. With `only`, the frames listed there alone, and `start` the
  // bound already known from the others (the minimum over all frames is min(start, the listed
  // frames' minimum)).
  double Allowed(const Vector3d& ray, int& binding, const std::vector<int>* only = nullptr,
                 double start = 1.0) const {
    if (ray.norm() <= 0.0) return start;
    const std::vector<SurfaceCrossing> in_followed = followed_.Crossings(centre_, ray, 1.0);
    const bool starts_in_followed = centre_on_cap_
                                        ? GoesIn(*followed_whole_, centre_, ray, ray.dot(side_.out))
                                        : centre_inside_;
    // A ray inside the followed segment all along is inside in every frame (no walk binds it).
    if (starts_in_followed && in_followed.empty()) return start;
    // A ray that never goes beyond the followed segment's joint-edge plane never reaches the
    // gap: in every frame its excess is at most that against the followed segment alone (0
    // inside it, else the distance to it), so a ray that solid's walk allows whole is allowed
    // in every frame. One walk instead of one per frame (today's per-frame walks could allow
    // less: their anchors differ, not their soundness).
    const double s_f = (centre_ - side_.centroid).dot(side_.out);
    if (std::max(s_f, s_f + ray.dot(side_.out)) <= kBeyond &&
        AllowedByFollowed(ray, in_followed, starts_in_followed) >= 1.0)
      return start;
    // The frame that bound the last ray first (nearby directions are mostly bound by the same
    // frame), then the others in order, each walked only as far as the bound found so far: the
    // minimum over the frames is the same in any order, and a frame's walk up to t decides
    // whether it binds before t.
    double allowed = start;
    const int n = static_cast<int>(frames_.size());
    const int count = only != nullptr ? static_cast<int>(only->size()) : n;
    const int first = std::clamp(binding, 0, std::max(0, n - 1));
    const bool hint_walked =
        only == nullptr || std::binary_search(only->begin(), only->end(), first);
    ChunkFaces& chunks = ChunksOf(n);
    auto walk = [&](int k) {
      const std::vector<int>* near = NearFaces(chunks, k, ray, allowed);
      const double t =
          AllowedInFrame(frames_[k], ray, in_followed, starts_in_followed, allowed, near);
      if (t < allowed) {
        allowed = t;
        binding = k;
      }
    };
    if (hint_walked && count > 0 && allowed > 0.0) walk(first);
    for (int i = 0; i < count && allowed > 0.0; ++i) {
      const int k = only != nullptr ? (*only)[i] : i;
      if (!(hint_walked && k == first)) walk(k);
    }
    return std::max(allowed, 0.0);
  }

 private:
  // The frames in chunks of kChunkFrames consecutive ones: per chunk, the faces of the
  // neighbour's part that one ray can cross in any of its frames (SurfaceIndex::FacesNearSegment
  // about the ray in the chunk's first frame walked, the radius its largest deviation in the
  // others), so that each frame's crossings test those faces alone (CrossingsOfFaces, the same
  // crossings as SurfaceIndex::Crossings) instead of walking the index: consecutive frames move
  // a ray by millimetres, and the faces near it are a few dozen.
  static constexpr int kChunkFrames = 8;
  // A chunk whose ray moves farther than this (m) keeps the index walk: its faces would be many.
  static constexpr double kChunkReach = 0.01;
  struct ChunkFaces {
    std::vector<std::vector<int>> faces;  // per chunk
    std::vector<char> state;              // per chunk: 0 not built, 1 faces, 2 the index walk
  };
  // One per thread (Allowed is asked concurrently), reset for each ray.
  static ChunkFaces& ChunksOf(int frames) {
    thread_local ChunkFaces chunks;
    const int count = (frames + kChunkFrames - 1) / kChunkFrames;
    if (static_cast<int>(chunks.faces.size()) < count) chunks.faces.resize(count);
    chunks.state.assign(count, 0);
    return chunks;
  }
  // The faces frame k's walk up to t_end may cross (null: walk the index), built with the first
  // t_end asked in the chunk (later walks of one ray go no farther: the bound only falls).
  const std::vector<int>* NearFaces(ChunkFaces& chunks, int k, const Vector3d& ray,
                                    double t_end) const {
    const int chunk = k / kChunkFrames;
    if (chunks.state[chunk] == 0) {
      const Frame& reference = frames_[k];
      const Vector3d d = reference.neighbour_from_followed.rotation * ray;
      const Vector3d end = reference.centre + t_end * d;
      double radius = 0.0;  // |q_j(t) - q_k(t)| is convex in t: largest at an end
      const int last = std::min(static_cast<int>(frames_.size()), (chunk + 1) * kChunkFrames);
      for (int j = chunk * kChunkFrames; j < last; ++j) {
        const Frame& f = frames_[j];
        const Vector3d end_j = f.centre + t_end * (f.neighbour_from_followed.rotation * ray);
        radius = std::max({radius, (f.centre - reference.centre).norm(), (end_j - end).norm()});
      }
      chunks.state[chunk] = radius <= kChunkReach ? 1 : 2;
      if (chunks.state[chunk] == 1) {
        neighbour_.FacesNearSegment(reference.centre, d, t_end, radius, chunks.faces[chunk]);
      }
    }
    return chunks.state[chunk] == 1 ? &chunks.faces[chunk] : nullptr;
  }

  struct Frame {
    RigidTransform<double> neighbour_from_followed;  // rest coordinates to rest coordinates
    Vector3d centre = Vector3d::Zero();              // the patch centre there
    JointSide side;                // the neighbour's joint edge, its rest coordinates
    double reach = 0.0;            // the gap ball's radius about the centre
    bool centre_inside = false;    // the centre is inside the neighbour
    double centre_distance = 0.0;  // >= the centre's distance to the nearer surface
  };

  // One event of a frame's walk along a ray.
  struct Event {
    double t = 0.0;
    int solid = -1;  // 0 followed, 1 neighbour, -1 a plane or the end
    bool entering = false;
  };
  // The ray in one frame: in the neighbour's rest coordinates (c + t d), its signed distances
  // beyond the two joint-edge planes (s + t * rate), which solids it starts in and where it
  // meets the caps.
  struct FrameRay {
    Vector3d c, d;
    double length = 0.0;
    double s_f = 0.0, r_f = 0.0, s_n = 0.0, r_n = 0.0;
    bool inside[2] = {false, false};
    bool on_cap[2] = {false, false};
    bool grazing[2] = {false, false};  // on a cap and within its plane
  };
  // The bound anchored at the best point seen so far: E(t) <= d + (t - t_anchor) |ray|.
  struct Anchor {
    double t = 0.0, d = 0.0;
    void Move(double at, double distance, double length) {
      if (at - distance / length > t - d / length) {
        t = at;
        d = distance;
      }
    }
  };

  FrameRay RayInFrame(const Frame& f, const Vector3d& ray, bool starts_in_followed) const {
    const RigidTransform<double>& m = f.neighbour_from_followed;
    FrameRay r;
    r.c = m * centre_;
    r.d = m.rotation * ray;
    r.length = ray.norm();
    r.s_f = (centre_ - side_.centroid).dot(side_.out);
    r.r_f = ray.dot(side_.out);
    r.s_n = (r.c - f.side.centroid).dot(f.side.out);
    r.r_n = r.d.dot(f.side.out);
    // Which solids the ray starts in. A centre on a joint edge's cap (the edge centroid, the
    // cap's apex) is in the solid just when the ray goes into it; crossings at t ~ 0 are then
    // that same cap and are not counted again.
    r.inside[0] = starts_in_followed;
    r.inside[1] = f.centre_inside;
    r.on_cap[0] = centre_on_cap_;
    r.on_cap[1] = (r.c - f.side.centroid).norm() < kOnCap;
    if (r.on_cap[1]) r.inside[1] = GoesIn(*neighbour_whole_, r.c, r.d, r.r_n);
    r.grazing[0] = r.on_cap[0] && std::abs(r.r_f) <= kInPlane * r.length;
    r.grazing[1] = r.on_cap[1] && std::abs(r.r_n) <= kInPlane * r.length;
    return r;
  }

  // The walk's events up to t_end, sorted by t and closed by t_end: the crossings of either
  // solid and of the two joint-edge planes. Scratch storage, one per thread.
  const std::vector<Event>& EventsOf(const FrameRay& r,
                                     const std::vector<SurfaceCrossing>& in_followed, double t_end,
                                     const std::vector<int>* near) const {
    thread_local std::vector<Event> events;  // reused by every walk on this thread
    thread_local std::vector<SurfaceCrossing> in_neighbour;
    events.clear();
    for (const SurfaceCrossing& x : in_followed) {
      if (x.t <= t_end) events.push_back({x.t, 0, x.entering});
    }
    if (near != nullptr) {
      neighbour_.CrossingsOfFaces(r.c, r.d, t_end, *near, in_neighbour);
    } else {
      neighbour_.Crossings(r.c, r.d, t_end, in_neighbour);
    }
    for (const SurfaceCrossing& x : in_neighbour) events.push_back({x.t, 1, x.entering});
    for (const auto& [s0, rate] : {std::pair{r.s_f, r.r_f}, std::pair{r.s_n, r.r_n}}) {
      const double t = rate != 0.0 ? -s0 / rate : -1.0;
      if (t > 0.0 && t < t_end) events.push_back({t});
    }
    std::sort(events.begin(), events.end(),
              [](const Event& a, const Event& b) { return a.t < b.t; });
    events.push_back({t_end});
    return events;
  }

  // Where the bound reaches the tolerance in [from, to) outside both solids and the gap,
  // measures the distance there and anchors anew while it is well within it (a ray running
  // along the skin or a cap stays near it for long). Returns the first t where it is not, `to`
  // when the bound holds all the way.
  double WalkByDistance(const Vector3d& ray, const FrameRay& r, double from, double to,
                        Anchor& anchor) const {
    double limit = std::max(from, anchor.t + (tolerance_ - anchor.d) / r.length);
    while (limit < to) {
      const double distance =
          NearerWithin(centre_ + limit * ray, r.c + limit * r.d, kReanchor * tolerance_);
      if (distance > kReanchor * tolerance_) return limit;
      anchor.t = limit;
      anchor.d = distance;
      limit = anchor.t + (tolerance_ - anchor.d) / r.length;
    }
    return to;
  }

  // The walk of AllowedInFrame against the followed segment alone (no gap, no neighbour): the
  // largest t in [0, 1] up to which the ray stays inside it or within the tolerance of it.
  double AllowedByFollowed(const Vector3d& ray, const std::vector<SurfaceCrossing>& in_followed,
                           bool starts_in_followed) const {
    const double length = ray.norm();
    const bool grazing = centre_on_cap_ && std::abs(ray.dot(side_.out)) <= kInPlane * length;
    bool inside = starts_in_followed;
    Anchor anchor{0.0, followed_centre_distance_};
    double from = 0.0;
    auto distance = [&](double t, double within) {
      const Vector3d p = centre_ + t * ray;
      if (followed_grid_ == nullptr) return followed_.DistanceWithin(p, within);
      const double d = followed_grid_->Distance(p);
      return d <= within ? d : std::numeric_limits<double>::infinity();
    };
    for (std::size_t i = 0; i <= in_followed.size(); ++i) {
      const double t = i < in_followed.size() ? std::min(in_followed[i].t, 1.0) : 1.0;
      const double to = std::max(from, t);
      if (to > from && !inside) {
        double limit = std::max(from, anchor.t + (tolerance_ - anchor.d) / length);
        while (limit < to) {
          const double d = distance(limit, kReanchor * tolerance_);
          if (d > kReanchor * tolerance_) return limit;
          anchor = {limit, d};
          limit = anchor.t + (tolerance_ - anchor.d) / length;
        }
      }
      if (i < in_followed.size() && !(centre_on_cap_ && t < kOnCap / length)) {
        if (!grazing) inside = in_followed[i].entering;
        anchor.Move(t, 0.0, length);
      }
      from = to;
    }
    return 1.0;
  }

  // Walks the ray through the frame's events (crossings of either solid and of the two
  // joint-edge planes) keeping an upper bound E(t) of MeasureStandOut's excess: 0 inside either
  // solid; t |ray| - reach in the gap (beyond both planes); elsewhere the distance to the
  // nearer surface, at most d(t_a) + (t - t_a) |ray| for any earlier point t_a whose distance
  // d(t_a) is known (the triangle inequality): the centre, each crossing (0), each plane
  // crossing, and each point where the bound reached the tolerance but the distance measured
  // there was still well within it. Returns the first t < t_end where E(t) > tolerance, 1 when
  // there is none (the walk stops at t_end).
  double AllowedInFrame(const Frame& f, const Vector3d& ray,
                        const std::vector<SurfaceCrossing>& in_followed, bool starts_in_followed,
                        double t_end, const std::vector<int>* near) const {
    FrameRay r = RayInFrame(f, ray, starts_in_followed);
    Anchor anchor{0.0, f.centre_distance};
    double from = 0.0;
    for (const Event& e : EventsOf(r, in_followed, t_end, near)) {
      const double to = std::max(from, e.t);
      if (to > from && !r.inside[0] && !r.inside[1]) {
        const double mid = 0.5 * (from + to);
        // Strictly beyond both planes: a ray within a plane (from a cap's apex) is on it, and
        // its points are held to their distance to the surface as MeasureStandOut holds them.
        const bool gap = r.s_f + mid * r.r_f > kBeyond && r.s_n + mid * r.r_n > kBeyond;
        if (gap) {
          const double limit = (f.reach + tolerance_) / r.length;
          if (limit < to) return std::max(limit, from);
        } else if (const double limit = WalkByDistance(ray, r, from, to, anchor); limit < to) {
          return limit;
        }
      }
      if (e.solid >= 0 && !(r.on_cap[e.solid] && e.t < kOnCap / r.length)) {
        // A crossing is on the surface (an anchor at distance 0); a ray grazing a cap from its
        // apex meets the fan's triangles edge-on, so its crossings do not tell in from out.
        if (!r.grazing[e.solid]) r.inside[e.solid] = e.entering;
        anchor.Move(e.t, 0.0, r.length);
      } else if (e.solid < 0 && e.t < t_end) {
        // A joint-edge plane: where it is crossed inside its cap, the point is on the surface
        // (the cap and the plane coincide, so their events come in either order).
        // Only a distance below this can move the anchor (with a margin far above rounding).
        const double useful = ((e.t - anchor.t) * r.length + anchor.d) * (1.0 + 1e-9) + 1e-12;
        anchor.Move(e.t, NearerWithin(centre_ + e.t * ray, r.c + e.t * r.d, useful), r.length);
      }
      from = to;
    }
    return 1.0;
  }

  // min(distance of p_followed to the followed part, of p_neighbour to the neighbour's) when
  // it is at most `within`, +infinity otherwise (SurfaceIndex::DistanceWithin).
  // With the solids' grids, their interpolated distances instead (DistanceGrid::Distance).
  double NearerWithin(const Vector3d& p_followed, const Vector3d& p_neighbour,
                      double within) const {
    if (followed_grid_ != nullptr && neighbour_grid_ != nullptr) {
      const double d =
          std::min(followed_grid_->Distance(p_followed), neighbour_grid_->Distance(p_neighbour));
      return d <= within ? d : std::numeric_limits<double>::infinity();
    }
    const double to_followed = followed_.DistanceWithin(p_followed, within);
    return std::min(to_followed,
                    neighbour_.DistanceWithin(p_neighbour, std::min(within, to_followed)));
  }

  // Whether a ray from `start`, the apex of a joint edge's cap, goes into `whole`. The cap is a
  // fan over the edge loop, which need not be planar (a hip edge is bent where its front and
  // back parts meet), so the side of the loop's plane does not decide it: the solid is asked
  // at a small step along the ray. A ray within the plane (`rate` = ray . plane normal ~ 0)
  // grazes the cap: it counts as outside all along, so that its bound is walked by distances
  // (when it counted as inside, an edge-on crossing of the fan with no exit after it allowed
  // the whole ray: the SMPL hip ellipsoid's long axis lies in its edge's plane and stood 6 mm
  // out of the pelvis through the CMU walk).
  static bool GoesIn(const SurfaceIndex& whole, const Vector3d& start, const Vector3d& ray,
                     double rate) {
    const double length = ray.norm();
    if (std::abs(rate) <= kInPlane * length) return false;
    return whole.Inside(start + (kCapStep / length) * ray);
  }

  static constexpr double kOnCap = 1e-7;    // m, a centre this near a cap's apex is on it
  static constexpr double kCapStep = 1e-4;  // m, the step along a ray from a cap's apex
  static constexpr double kInPlane = 1e-3;  // a ray this close (radians) to the cap's plane
  static constexpr double kBeyond = 1e-6;   // m, how far beyond a plane a point is in the gap
  // A point outside both solids whose distance to them is at most this fraction of the
  // tolerance anchors the bound anew (each step then advances by >= (1 - it) * tolerance).
  static constexpr double kReanchor = 0.75;

  Vector3d centre_;
  double tolerance_ = 0.0;
  JointSide side_;                         // the followed segment's joint edge
  SurfaceIndex followed_, neighbour_;      // the faces near the patch
  bool centre_inside_ = false;             // the centre is inside the followed segment
  double followed_centre_distance_ = 0.0;  // the centre's distance to the followed part
  bool centre_on_cap_ = false;             // the centre is the apex of the followed segment's cap
  const SurfaceIndex* followed_whole_;     // the whole solids, for inside-ness
  const SurfaceIndex* neighbour_whole_;
  const DistanceGrid* followed_grid_;  // the whole solids' distance grids, when given
  const DistanceGrid* neighbour_grid_;
  std::shared_ptr<const SurfaceIndex> followed_owned_, neighbour_owned_;  // when not given
  std::vector<Frame> frames_;
};

// Extent from the centre of the ellipsoid of semi-axes `semi` along unit direction u (patch
// frame): 1 / sqrt(sum u_j^2 / semi_j^2).
double Extent(const Vector3d& semi, const Vector3d& u) {
  return 1.0 / std::sqrt(u.cwiseQuotient(semi).squaredNorm());
}

constexpr double kSmallestSemiAxis = 1e-3;  // m, a fit does not shrink a semi-axis below this

struct DirectionLimit {
  Vector3d u;          // unit, patch frame
  double limit = 0.0;  // m, how far from the centre the patch may reach along u
};

// The largest-volume semi-axes (s_j * sized_j, s_j in (0, 1], each >= smallest) whose extent
// along every u stays within its limit: sum_j u_j^2 / semi_j^2 >= 1 / limit^2, linear in
// 1 / semi_j^2. A grid over the first two scales; the third is then the largest that fits.
Vector3d LargestEllipsoidWithin(const std::vector<DirectionLimit>& limits, const Vector3d& sized,
                                double smallest) {
  constexpr int kSteps = 100;
  // Per limit, the terms that do not depend on the grid point (the same arithmetic as written
  // out per point: 1 / limit^2, u_j^2).
  struct Terms {
    double inverse_square, x2, y2, z2;
  };
  std::vector<Terms> terms;
  terms.reserve(limits.size());
  for (const DirectionLimit& l : limits) {
    terms.push_back(
        {1.0 / (l.limit * l.limit), l.u.x() * l.u.x(), l.u.y() * l.u.y(), l.u.z() * l.u.z()});
  }
  Vector3d best = Vector3d::Constant(smallest);
  double best_volume = -1.0;
  const int n = static_cast<int>(terms.size());
  int hot = 0;  // the limit that bound the last grid point, tried first (the minimum is the same)
  for (int i = 1; i <= kSteps; ++i) {
    const double a = std::max(smallest, sized.x() * i / kSteps);
    for (int k = 1; k <= kSteps; ++k) {
      const double b = std::max(smallest, sized.y() * k / kSteps);
      // c <= sized.z: a point that cannot beat the best even at that height is skipped.
      if (!(a * b * sized.z() > best_volume)) continue;
      // c = min(sized.z, min over the limits of sqrt(z2 / need)) = the sqrt of the smallest
      // ratio (sqrt is monotone and correctly rounded). Once the ratio is so small that the
      // point cannot beat the best (with a margin far above rounding), the rest is not needed.
      const double beat = best_volume / (a * b);
      const double hopeless = best_volume > 0.0 ? beat * beat * (1.0 - 1e-9) : -1.0;
      double c2 = std::numeric_limits<double>::infinity();
      bool feasible = true, complete = true;
      const int first = hot;
      for (int j = 0; j < n; ++j) {
        const int l = first + j < n ? first + j : first + j - n;
        const Terms& t = terms[l];
        const double need = t.inverse_square - t.x2 / (a * a) - t.y2 / (b * b);
        if (need <= 0.0) continue;
        if (t.z2 < 1e-12) {
          feasible = false;
          break;
        }
        const double ratio = t.z2 / need;
        if (ratio < c2) {
          c2 = ratio;
          hot = l;
        }
        if (c2 < hopeless) {
          complete = false;
          break;
        }
      }
      if (!complete) continue;
      const double c = std::min(sized.z(), std::sqrt(c2));
      // Along b, need only grows (y2 / b^2 shrinks), so c only falls and an infeasible limit
      // stays so: no larger b of this row can be taken.
      if (!feasible || c < smallest) break;
      if (a * b * c > best_volume) {
        best_volume = a * b * c;
        best = Vector3d(a, b, c);
      }
    }
  }
  return best;
}

// Every k-th frame of `motion` (the first kept), k the smallest giving at most `frames`.
GroupMotion Thinned(const GroupMotion& motion, int frames) {
  const std::size_t n = motion.world_from_rest.size();
  const std::size_t k = std::max<std::size_t>(1, (n + frames - 1) / std::max(1, frames));
  GroupMotion thinned;
  for (std::size_t i = 0; i < n; i += k)
    thinned.world_from_rest.push_back(motion.world_from_rest[i]);
  return thinned;
}

// The point the neighbour turns about relative to the followed segment through the motion: the
// least-squares fixed point of the relative motions m_k = neighbour_from_followed (a functional
// joint centre, cf. SCoRE, Ehrig et al. 2006, J Biomech 39:2798),
//   argmin_c sum_k |(R_k - I) c + t_k|^2 + lambda K |c - prior|^2,
// the prior holding c where the motion leaves it free (along a hinge's axis, or no motion).
// lambda = (2 deg)^2: rotations much smaller than that do not place the centre.
Vector3d FunctionalCentre(const PatchCarrier& carrier, const GroupMotion& motion,
                          const Vector3d& prior) {
  const double lambda = std::pow(2.0 * std::numbers::pi / 180.0, 2);
  const double k = static_cast<double>(motion.world_from_rest.size());
  Eigen::Matrix3d normal = lambda * k * Eigen::Matrix3d::Identity();
  Vector3d rhs = lambda * k * prior;
  for (const auto& pose : motion.world_from_rest) {
    const RigidTransform<double> m =
        pose[carrier.neighbour_group].Inverse() * pose[carrier.followed_group];
    const Eigen::Matrix3d a = m.rotation - Eigen::Matrix3d::Identity();
    normal += a.transpose() * a;
    rhs -= a.transpose() * m.translation;
  }
  return normal.ldlt().solve(rhs);
}

// Asked by a fit while its direction limits are found: whether to give up (the patch can no
// longer be worth fitting), with the first `found` of the limits known.
using GiveUp = std::function<bool(const std::vector<DirectionLimit>& limits, std::size_t found)>;

// FitUnderSkinThroughMotion, asking `give_up` (when given) after every kGiveUpBatch new
// directions; false, the patch untouched, when it gave up. The directions are found in the same
// order and each limit is the same whatever the batches (Allowed does not depend on them).
//
// With `by_binding_frames` (an ellipsoid; issue 27, the frames that matter): a patch's limits
// are set by the few frames where its joint is bent farthest towards each direction, and the
// rounds of an ellipsoid's fit walk directions near those of the round before. So the first
// directions (the sized patch's nodes) are walked through every frame, and the frames that bind
// any of them (per carrier) are kept; the directions of later rounds are walked through those
// frames alone (an upper bound of their limit over every frame), and the patch the rounds settle
// on is then checked against every frame along each of its nodes' directions (the frames not
// yet walked there, from the bound the kept ones gave): where a node's limit over every frame
// falls short, its binding frame is kept too and the rounds go on. The patch returned meets
// every frame's limit along each of its own nodes, as without it; the directions it passed on
// the way may have been held by the kept frames only, so it may be larger.
constexpr std::size_t kGiveUpBatch = 16;

// The direction limits of one FitThroughMotion: how far the patch may reach along unit u (patch
// frame) in every frame, for every carrier; each direction's ray is walked once. The new
// directions of a mesh are walked in parallel, then kept in node order (the first of two
// directions within 1e-12 stands for both).
class DirectionLimits {
 public:
  DirectionLimits(const JointPatch& patch, const std::vector<PatchCarrier>& carriers,
                  const GroupMotion& motion, double tolerance, int resolution,
                  const GiveUp* give_up, bool by_binding_frames)
      : sized_(0.5 * patch.axes),
        rotation_(patch.segment.world_from_file.linear),
        resolution_(resolution),
        frame_count_(static_cast<int>(motion.world_from_rest.size())),
        give_up_(give_up),
        by_binding_frames_(by_binding_frames),
        sphere_(patch.shape == PatchShape::kSphere),
        radius_bound_(sized_.x()) {
    for (const PatchCarrier& carrier : carriers)
      carried_.emplace_back(carrier, motion, patch.centre, sized_.maxCoeff(), tolerance);
    kept_.resize(carried_.size());
    hints_.assign(WorkerCount() * carried_.size(), 0);
  }

  const std::vector<DirectionLimit>& limits() const { return limits_; }
  bool gave_up() const { return gave_up_; }

  // Largest extent / limit over the nodes of the ellipsoid of semi-axes `semi` (0 once given
  // up); with `every_frame`, their limits walked through every frame first.
  double WorstRatio(const Vector3d& semi, bool every_frame) {
    const std::vector<Vector3d> nodes = EllipsoidMesh(semi, resolution_).nodes;
    std::vector<Vector3d> directions;
    for (const Vector3d& p : nodes) directions.push_back(p.normalized());
    Add(directions);
    if (gave_up_) return 0.0;
    std::vector<int> indices;
    for (const Vector3d& u : directions) indices.push_back(Known(u));
    if (every_frame && by_binding_frames_) OverEveryFrame(indices);
    double worst = 0.0;
    for (std::size_t i = 0; i < nodes.size(); ++i)
      worst = std::max(worst, nodes[i].norm() / limits_[indices[i]].limit);
    return worst;
  }

 private:
  // Per limit and carrier: the t found, the frame that bound it (-1: none), whether it holds
  // over every frame (else over `kept_`, which held the frames `through` when it was walked).
  struct Walked {
    std::vector<double> t;
    std::vector<int> binding;
    bool every_frame = true;
    std::vector<std::vector<int>> through;  // per carrier, when not every_frame
  };

  int Known(const Vector3d& u) const {
    for (std::size_t i = 0; i < limits_.size(); ++i) {
      if (limits_[i].u.dot(u) > 1.0 - 1e-12) return static_cast<int>(i);
    }
    return -1;
  }

  // The binding frames of limits [from, to) that hold over every frame join `kept_`.
  void KeepBindingFrames(std::size_t from, std::size_t to) {
    if (!by_binding_frames_) return;
    for (std::size_t c = 0; c < carried_.size(); ++c) {
      for (std::size_t i = from; i < to; ++i) {
        if (walked_[i].every_frame && walked_[i].binding[c] >= 0)
          kept_[c].push_back(walked_[i].binding[c]);
      }
      std::sort(kept_[c].begin(), kept_[c].end());
      kept_[c].erase(std::unique(kept_[c].begin(), kept_[c].end()), kept_[c].end());
    }
  }

  // The frames not in sorted `frames`.
  std::vector<int> RestOf(const std::vector<int>& frames) const {
    std::vector<int> rest;
    for (int k = 0, j = 0; k < frame_count_; ++k) {
      while (j < static_cast<int>(frames.size()) && frames[j] < k) ++j;
      if (j == static_cast<int>(frames.size()) || frames[j] != k) rest.push_back(k);
    }
    return rest;
  }

  // Walks limit i through `frames` per carrier (null: every frame) from the bounds in `walked_`
  // (1 when new). A sphere's radius is the smallest limit (at most sized), and a direction's
  // walk from a bound s returns min(s, its t): so each direction is walked only up to the
  // smallest limit found so far (`radius_bound_`), and a direction no frame binds below it takes
  // that limit itself. The smallest limit, hence the radius, is the same; only limits above it
  // are not measured.
  void Walk(std::size_t i, int worker, const std::vector<std::vector<int>>* frames) {
    DirectionLimit& l = limits_[i];
    Walked& w = walked_[i];
    const double extent = Extent(sized_, l.u);
    const double bound = sphere_ ? radius_bound_.load() : 1.0;
    const double cap = sphere_ ? std::min(1.0, bound / extent) : 1.0;
    double t = 1.0;
    for (std::size_t c = 0; c < carried_.size(); ++c) {
      int& hint = hints_[worker * carried_.size() + c];
      const double from = std::min(w.t[c], cap);
      const double tc = carried_[c].Allowed(rotation_ * (extent * l.u), hint,
                                            frames != nullptr ? &(*frames)[c] : nullptr, from);
      if (tc < from) w.binding[c] = hint;
      w.t[c] = tc;
      t = std::min(t, tc);
    }
    l.limit = cap < 1.0 && t >= cap ? bound : std::max(t * extent, 1e-9);
    if (!sphere_) return;
    for (double r = radius_bound_.load(); l.limit < r;) {
      if (radius_bound_.compare_exchange_weak(r, l.limit)) break;
    }
  }

  // The new ones of `directions`: through every frame until some frames are kept (only with
  // by_binding_frames), then through the kept frames alone; asking give_up_ every batch.
  void Add(const std::vector<Vector3d>& directions) {
    const std::size_t before = limits_.size();
    const bool every_frame = std::all_of(kept_.begin(), kept_.end(),
                                         [](const std::vector<int>& k) { return k.empty(); });
    for (const Vector3d& u : directions) {
      if (Known(u) >= 0) continue;
      limits_.push_back({u, 0.0});
      walked_.push_back({std::vector<double>(carried_.size(), 1.0),
                         std::vector<int>(carried_.size(), -1), every_frame,
                         every_frame ? std::vector<std::vector<int>>{} : kept_});
    }
    const std::size_t end = limits_.size();
    const std::size_t batch = give_up_ != nullptr ? kGiveUpBatch : std::max<std::size_t>(1, end);
    for (std::size_t from = before; from < end && !gave_up_; from += batch) {
      const std::size_t to = std::min(end, from + batch);
      ForEachIndex(static_cast<int>(to - from), [&](int i, int worker) {
        Walk(from + i, worker, every_frame ? nullptr : &kept_);
      });
      if (give_up_ != nullptr && (*give_up_)(limits_, to)) gave_up_ = true;
    }
    if (every_frame) KeepBindingFrames(before, end);
  }

  // The limits of `indices` not yet walked through every frame, walked through the frames they
  // were not.
  void OverEveryFrame(const std::vector<int>& indices) {
    std::vector<int> open;
    for (int i : indices) {
      if (!walked_[i].every_frame) open.push_back(i);
    }
    std::sort(open.begin(), open.end());
    open.erase(std::unique(open.begin(), open.end()), open.end());
    ForEachIndex(static_cast<int>(open.size()), [&](int j, int worker) {
      std::vector<std::vector<int>> rest;
      for (const std::vector<int>& frames : walked_[open[j]].through)
        rest.push_back(RestOf(frames));
      Walk(open[j], worker, &rest);
    });
    for (int i : open) {
      walked_[i].every_frame = true;
      walked_[i].through.clear();
      KeepBindingFrames(i, i + 1);
    }
  }

  const Vector3d sized_;
  const Eigen::Matrix3d rotation_;
  const int resolution_;
  const int frame_count_;
  const GiveUp* give_up_;
  const bool by_binding_frames_;
  const bool sphere_;
  std::vector<CarriedPatch> carried_;
  std::vector<DirectionLimit> limits_;
  std::vector<Walked> walked_;
  std::vector<std::vector<int>> kept_;  // per carrier, sorted frames
  std::vector<int> hints_;              // per thread and carrier
  std::atomic<double> radius_bound_;
  bool gave_up_ = false;
};

bool FitThroughMotion(JointPatch& patch, const std::vector<PatchCarrier>& carriers,
                      const GroupMotion& motion, double tolerance, int resolution,
                      const GiveUp* give_up, bool by_binding_frames = false) {
  constexpr int kMaxRounds = 8;
  const Vector3d sized = 0.5 * patch.axes;
  DirectionLimits limits(patch, carriers, motion, tolerance, resolution, give_up,
                         by_binding_frames);
  Vector3d semi = sized;
  for (int round = 0; round < kMaxRounds; ++round) {
    // Settled on the limits walked so far, then (with by_binding_frames) on every frame's.
    if (!(limits.WorstRatio(semi, false) > 1.0 + 1e-9) &&
        (!by_binding_frames || !(limits.WorstRatio(semi, true) > 1.0 + 1e-9)))
      break;
    if (patch.shape == PatchShape::kSphere) {
      double r = semi.x();
      for (const DirectionLimit& l : limits.limits()) r = std::min(r, l.limit);
      semi = Vector3d::Constant(std::max(r, kSmallestSemiAxis));
    } else {
      semi = LargestEllipsoidWithin(limits.limits(), sized, kSmallestSemiAxis);
    }
  }
  // Rounds that did not settle: shrink uniformly onto the limits of the nodes' directions.
  const double ratio = limits.WorstRatio(semi, true);
  if (limits.gave_up()) return false;
  if (ratio > 1.0 + 1e-9) semi = (semi / ratio).cwiseMax(kSmallestSemiAxis);
  patch.axes = 2.0 * semi;
  patch.segment.mesh = EllipsoidMesh(semi, resolution);
  return true;
}

}  // namespace

void FitUnderSkinThroughMotion(JointPatch& patch, const std::vector<PatchCarrier>& carriers,
                               const GroupMotion& motion, double tolerance, int resolution,
                               bool through_binding_frames) {
  FitThroughMotion(patch, carriers, motion, tolerance, resolution, nullptr,
                   through_binding_frames && patch.shape == PatchShape::kEllipsoid);
}

bool PlacedEllipsoid::Contains(const Vector3d& p) const {
  return (world_from_patch.transpose() * (p - centre)).cwiseQuotient(semi_axes).squaredNorm() <=
         1.0;
}

namespace {

// The gap points CountGapFill samples between rims a and b: fn(q) for each, in its order.
template <typename Fn>
void ForEachGapPoint(const PosedRim& a, const PosedRim& b, double open_gap, const Fn& fn) {
  const std::size_t n = std::min(a.nodes.size(), b.nodes.size());
  if (n == 0) return;
  Vector3d ca = Vector3d::Zero(), cb = Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    ca += a.nodes[i];
    cb += b.nodes[i];
  }
  ca /= static_cast<double>(n);
  cb /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    if ((a.nodes[i] - b.nodes[i]).norm() <= open_gap) continue;
    for (double r : {0.5, 0.75, 1.0}) {
      const Vector3d qa = ca + r * (a.nodes[i] - ca), qb = cb + r * (b.nodes[i] - cb);
      for (double s : {0.25, 0.5, 0.75}) {
        const Vector3d q = (1.0 - s) * qa + s * qb;
        if ((q - ca).dot(a.out) <= 0.0 || (q - cb).dot(b.out) <= 0.0) continue;
        fn(q);
      }
    }
  }
}

// Every frame of `motion` (each `stride`-th), its pose and the two rims of `joint` there
// (MeasureGapFill): fn(pose, a, b). Nothing when both segments ride with one group.
template <typename Fn>
void ForEachPosedRims(int joint, const JointEdge& edge, const Vector3d& proximal_out,
                      const GroupMotion& motion, int stride, const Fn& fn) {
  const int ga = GroupOfSegment(kJoints[joint].proximal_segment);
  const int gb = GroupOfSegment(kJoints[joint].distal_segment);
  if (ga == gb) return;  // both segments ride with one group: no gap opens
  for (std::size_t k = 0; k < motion.world_from_rest.size();
       k += static_cast<std::size_t>(std::max(1, stride))) {
    const auto& pose = motion.world_from_rest[k];
    PosedRim a, b;
    for (const Vector3d& p : edge.points) {
      a.nodes.push_back(pose[ga] * p);
      b.nodes.push_back(pose[gb] * p);
    }
    a.out = pose[ga].rotation * proximal_out;
    b.out = -(pose[gb].rotation * proximal_out);
    fn(pose, a, b);
  }
}

}  // namespace

GapFill CountGapFill(const PosedRim& a, const PosedRim& b,
                     const std::vector<PlacedEllipsoid>& patches, double open_gap) {
  GapFill fill;
  ForEachGapPoint(a, b, open_gap, [&](const Vector3d& q) {
    ++fill.gap_points;
    if (std::any_of(patches.begin(), patches.end(),
                    [&](const PlacedEllipsoid& e) { return e.Contains(q); }))
      ++fill.covered;
  });
  return fill;
}

GapFill MeasureGapFill(int joint, const JointEdge& edge, const Vector3d& proximal_out,
                       const std::vector<JointPatch>& patches, const GroupMotion& motion,
                       int stride) {
  GapFill fill;
  ForEachPosedRims(
      joint, edge, proximal_out, motion, stride,
      [&](const auto& pose, const PosedRim& a, const PosedRim& b) {
        std::vector<PlacedEllipsoid> placed;
        for (const JointPatch& patch : patches) {
          if (patch.joint != joint) continue;
          const RigidTransform<double>& m = pose[patch.group];
          placed.push_back({m * patch.centre, m.rotation * patch.segment.world_from_file.linear,
                            0.5 * patch.axes});
        }
        fill.Add(CountGapFill(a, b, placed, kOpenGap));
      });
  return fill;
}

namespace {

// `patch` once per carrier, each copy following that carrier's group (as the patch files do).
std::vector<JointPatch> CarriedCopies(const JointPatch& patch,
                                      const std::vector<PatchCarrier>& carriers) {
  std::vector<JointPatch> copies;
  for (const PatchCarrier& c : carriers) {
    copies.push_back(patch);
    copies.back().group = c.followed_group;
  }
  return copies;
}

// JointPatch::gap_fill of `patch` carried by `carriers` through every frame of `motion`.
double GapFillThroughMotion(const JointPatch& patch, const std::vector<PatchCarrier>& carriers,
                            const JointEdge& edge, const Vector3d& proximal_out,
                            const GroupMotion& motion) {
  const GapFill fill =
      MeasureGapFill(patch.joint, edge, proximal_out, CarriedCopies(patch, carriers), motion);
  return fill.gap_points > 0 ? fill.Fraction() : -1.0;
}

// How far from a sphere's centre each gap point of `motion` is (MeasureGapFill's gap points,
// each at the nearer of the sphere's copies, one per carrier, placed by the carrier's followed
// group), in ascending order: a sphere of radius r covers those up to r.
std::vector<double> GapPointReaches(int joint, const JointEdge& edge, const Vector3d& proximal_out,
                                    const std::vector<PatchCarrier>& carriers,
                                    const GroupMotion& motion, const Vector3d& centre) {
  std::vector<double> reaches;
  ForEachPosedRims(joint, edge, proximal_out, motion, 1,
                   [&](const auto& pose, const PosedRim& a, const PosedRim& b) {
                     ForEachGapPoint(a, b, kOpenGap, [&](const Vector3d& q) {
                       double reach = std::numeric_limits<double>::infinity();
                       for (const PatchCarrier& c : carriers) {
                         reach = std::min(reach,
                                          (pose[c.followed_group].Inverse() * q - centre).norm());
                       }
                       reaches.push_back(reach);
                     });
                   });
  std::sort(reaches.begin(), reaches.end());
  return reaches;
}

// The best candidate scored so far: its covered gap points, then its volume (the comparison of
// PlaceThroughMotion). Shared by the candidates' fits, which may run in parallel.
class BestCandidate {
 public:
  void Offer(int covered, double volume) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (covered > covered_ || (covered == covered_ && volume > volume_)) {
      covered_ = covered;
      volume_ = volume;
    }
  }
  // Whether a candidate covering at most `covered` points with a volume at most `volume` loses
  // to it (`volume` with a relative margin far above rounding).
  bool Beats(int covered, double volume) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return covered < covered_ || (covered == covered_ && volume * (1.0 + 1e-9) < volume_);
  }

 private:
  mutable std::mutex mutex_;
  int covered_ = -1;
  double volume_ = -1.0;
};

// Whether a sphere whose fit has found `limits` [0, found) so far, its radius at most `sized`
// at the start, can no longer beat `best`: its radius is at most the smallest limit (or
// kSmallestSemiAxis, below which it does not shrink), and a smaller sphere about the same centre
// covers no gap point more (`reaches`: GapPointReaches) and has the smaller volume.
bool SphereLoses(const std::vector<double>& reaches, double sized,
                 const std::vector<DirectionLimit>& limits, std::size_t found,
                 const BestCandidate& best) {
  double radius = sized;
  for (std::size_t i = 0; i < found; ++i) radius = std::min(radius, limits[i].limit);
  radius = std::max(radius, kSmallestSemiAxis);
  constexpr double kMargin = 1.0 + 1e-9;  // relative, far above rounding of the reaches
  const auto covered = std::upper_bound(reaches.begin(), reaches.end(), radius * kMargin);
  return best.Beats(static_cast<int>(covered - reaches.begin()), std::pow(2.0 * radius, 3));
}

// Fills of at most this many gap points differ by more than kFillTie (1 / count): the counts
// then order the candidates as their fills do.
constexpr std::size_t kMaxCountedGapPoints = 100000;

// Along the edge's normal, a hip ellipsoid in the hip edge's frame starts as long as the edge's
// minor width (fitting under the skin then decides).
constexpr double kHipEdgeNormalRatio = 1.0;
constexpr double kFillTie = 1e-6;  // gap fills this close are equal; the larger patch wins

}  // namespace

void PlaceThroughMotion(JointPatch& patch, const std::vector<PatchCarrier>& carriers,
                        const JointEdge& edge, const Vector3d& proximal_out,
                        const GroupMotion& motion, double tolerance, int resolution,
                        bool give_up_losing_spheres) {
  constexpr int kSearchFrames = 24;  // frames each candidate is fitted and scored on
  const Vector3d c0 = patch.rule_centre;
  const double radius = 0.5 * edge.loop.widths.mean;  // the edge's mean radius
  Vector3d to_centre = carriers.empty()
                           ? Vector3d::Zero()
                           : Vector3d(FunctionalCentre(carriers.front(), motion, c0) - c0);
  if (to_centre.norm() > 2.0 * radius) to_centre *= 2.0 * radius / to_centre.norm();
  const GroupMotion sample = Thinned(motion, kSearchFrames);
  auto at = [&](const Vector3d& centre) {
    JointPatch trial = patch;
    trial.centre = centre;
    trial.segment.world_from_file.translation = centre;
    // The rule's axes, grown by the move so the patch can still reach the rule's extent.
    trial.axes = patch.sized_axes + Vector3d::Constant(2.0 * (centre - c0).norm());
    return trial;
  };
  // The 12 candidates are fitted and scored in parallel, then compared in their order.
  struct Candidate {
    JointPatch trial;
    Vector3d cap;
    double fill = 0.0;
    bool gave_up = false;  // its fit was given up: it could not fill as much as another
  };
  std::vector<Candidate> candidates;
  for (double along : {0.0, 1.0 / 3.0, 2.0 / 3.0, 1.0}) {
    for (double normal : {-0.5, 0.0, 0.5}) {
      const Vector3d centre = c0 + along * to_centre + normal * radius * proximal_out;
      JointPatch trial = at(centre);
      const Vector3d cap = trial.axes;
      candidates.push_back({std::move(trial), cap});
    }
  }
  // A sphere's fit is given up once it can no longer cover as many of the sampled gap points as
  // a candidate scored before it (or as many with a larger volume; SphereLoses): it would lose
  // the comparison below, so the choice is the same. The candidates on the edge's plane
  // (normal 0), the likeliest to fill most, go first. (An ellipsoid's reach differs by direction;
  // what the limits found so far leave it can cover is most of the gap, so it is fitted whole.)
  BestCandidate best_so_far;
  constexpr std::array<int, 12> kOrder = {1, 4, 7, 10, 0, 2, 3, 5, 6, 8, 9, 11};
  ForEachIndex(static_cast<int>(candidates.size()), [&](int i, int) {
    Candidate& c = candidates[kOrder[i]];
    std::vector<double> own;
    if (give_up_losing_spheres && patch.shape == PatchShape::kSphere)
      own = GapPointReaches(patch.joint, edge, proximal_out, carriers, sample, c.trial.centre);
    if (own.size() > kMaxCountedGapPoints) own.clear();
    const double sized = 0.5 * c.trial.axes.x();
    const GiveUp give_up = [&](const std::vector<DirectionLimit>& limits, std::size_t found) {
      return SphereLoses(own, sized, limits, found, best_so_far);
    };
    if (!FitThroughMotion(c.trial, carriers, sample, tolerance, resolution,
                          own.empty() ? nullptr : &give_up)) {
      c.gave_up = true;
      return;
    }
    const GapFill fill =
        MeasureGapFill(c.trial.joint, edge, proximal_out, CarriedCopies(c.trial, carriers), sample);
    c.fill = fill.Fraction();
    best_so_far.Offer(fill.covered, c.trial.axes.prod());
  });
  JointPatch best = at(c0);
  double best_fill = -1.0, best_volume = -1.0;
  for (Candidate& c : candidates) {
    if (c.gave_up) continue;
    const double volume = c.trial.axes.prod();
    if (c.fill > best_fill + kFillTie || (c.fill > best_fill - kFillTie && volume > best_volume)) {
      best = c.trial;
      best.axes = c.cap;
      best_fill = c.fill;
      best_volume = volume;
    }
  }
  patch = best;
  FitUnderSkinThroughMotion(patch, carriers, motion, tolerance, resolution);
  patch.gap_fill = GapFillThroughMotion(patch, carriers, edge, proximal_out, motion);
}

std::array<JointEdge, kJointCount> FindJointEdges(
    const std::array<BodySegment, kSegmentCount>& segments) {
  std::array<Mesh, kSegmentCount> world;
  std::array<std::vector<EdgeLoop>, kSegmentCount> loops;
  ForEachIndex(kSegmentCount, [&](int s, int) {  // each segment on its own, in parallel
    world[s] = segments[s].WorldMesh();
    loops[s] = FindEdgeLoops(world[s]).loops;
  });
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

namespace {

// Body frame from the edges (columns frontal, lateral, vertical): vertical = pelvis_torso
// normal pointing towards the neck, lateral = right hip -> left hip centroid, orthogonalised.
Eigen::Matrix3d BodyAxesOfEdges(const std::array<JointEdge, kJointCount>& edges) {
  const int waist = kPelvisTorsoJoint;
  Vector3d vertical = edges[waist].loop.plane_normal.normalized();
  if (vertical.dot(edges[kNeckJoint].loop.centroid - edges[waist].loop.centroid) < 0.0)
    vertical = -vertical;
  const Vector3d lateral =
      InPlane(edges[kLeftHipJoint].loop.centroid - edges[kRightHipJoint].loop.centroid, vertical);
  const Vector3d frontal = lateral.cross(vertical);
  Eigen::Matrix3d world_from_body;
  world_from_body << frontal, lateral, vertical;
  return world_from_body;
}

// The pelvis' span along the body's vertical (the hip rule).
double PelvisVerticalSpan(const std::array<BodySegment, kSegmentCount>& segments,
                          const Vector3d& vertical) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Vector3d& p : segments[*SegmentIndex("pelvis")].WorldNodes()) {
    low = std::min(low, p.dot(vertical));
    high = std::max(high, p.dot(vertical));
  }
  return high - low;
}

// The ellipsoid of hip `joint`: circular transverse section of diameter = the edge's lateral
// span; vertical axis = ratio * pelvis vertical span; centre at the centroid's frontal and
// vertical position, laterally no further out than the middle of the span, then moved
// medially.
JointPatch HipPatch(const std::array<JointEdge, kJointCount>& edges, int joint,
                    const Eigen::Matrix3d& world_from_body, double pelvis_span,
                    const PatchOptions& options) {
  const Vector3d lateral = world_from_body.col(1);
  const Vector3d median_point =
      0.5 * (edges[kLeftHipJoint].loop.centroid + edges[kRightHipJoint].loop.centroid);
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const Vector3d& p : edges[joint].points) {
    low = std::min(low, (p - median_point).dot(lateral));
    high = std::max(high, (p - median_point).dot(lateral));
  }
  const double span = high - low;
  const Vector3d& c = edges[joint].loop.centroid;
  const double offset = (c - median_point).dot(lateral);  // signed, < 0 on the right
  const double side = offset < 0.0 ? -1.0 : 1.0;
  const double middle = 0.5 * (high + low);
  const double placed = side * (std::max(0.0, std::min(std::abs(offset), std::abs(middle)) -
                                                  options.hip_medial_shift * 0.5 * span));
  const Vector3d centre = c + (placed - offset) * lateral;
  const Vector3d axes(span, span, options.hip_vertical_ratio * pelvis_span);
  return MakePatch(PatchShape::kEllipsoid, centre, world_from_body, axes, options.resolution);
}

// At most this many blocks per segment's grid (8 bytes each until used: 34 MB; a 1 m box at the
// default 2 mm spacing has 0.25 M, at a 1 mm tolerance 30 M).
constexpr double kMaxGridBlocks = 1 << 22;

// The closed segments GeneratePatches keeps patches under, and, with a motion, their indices
// (the fits' inside tests) and distance grids (the walks' distances).
struct SegmentSolids {
  std::array<ClosedSkin, kSegmentCount> solids;
  std::array<SurfaceIndex, kSegmentCount> indices;
  std::array<std::unique_ptr<DistanceGrid>, kSegmentCount> grids;
};

void CloseSegments(const std::array<BodySegment, kSegmentCount>& segments,
                   const PatchOptions& options, bool with_motion, SegmentSolids& out) {
  if (!options.keep_under_skin) return;
  const double spacing = kPatchGridSpacingPerTolerance * options.skin_tolerance;
  const double reach = kPatchGridReachPerTolerance * options.skin_tolerance;
  // Each segment on its own (in parallel: nothing is shared).
  ForEachIndex(kSegmentCount, [&](int s, int) {
    out.solids[s] = CloseSkin(segments[s].WorldMesh());
    if (!with_motion) return;
    out.indices[s] = SurfaceIndex(out.solids[s]);
    // A tolerance so small that the grid's blocks alone would take too much memory: the walks
    // measure exactly (no grid).
    if (DistanceGrid::BlockCount(out.solids[s].box, spacing, reach) <= kMaxGridBlocks) {
      out.grids[s] =
          std::make_unique<DistanceGrid>(out.indices[s], out.solids[s].box, spacing, reach);
    }
  });
}

// GeneratePatches' steps over what they share: the segments, their edges and solids, the
// options, the joint centres and the motion.
class PatchBuilder {
 public:
  PatchBuilder(const std::array<BodySegment, kSegmentCount>& segments, const PatchOptions& options,
               const std::array<Vector3d, kJointCount>* joint_centres, const GroupMotion* motion)
      : segments_(segments),
        options_(options),
        joint_centres_(joint_centres),
        motion_(motion),
        edges_(FindJointEdges(segments)),
        world_from_body_(BodyAxesOfEdges(edges_)) {
    CloseSegments(segments, options, motion != nullptr, solids_);
  }

  // Every joint's patches, in kJoints order. The joints are fitted in parallel (each fit's own
  // loops then run on its thread): a joint's patches depend on nothing another joint computes,
  // so the answers are those of a serial loop. The costliest joints start first (the hips fit
  // two shapes, the ellipsoids and shoulders walk the longest rays), so that no big one is left
  // alone at the end.
  std::vector<JointPatch> Build() {
    const double pelvis_span = PelvisVerticalSpan(segments_, world_from_body_.col(2));
    std::array<int, kJointCount> order;
    for (int j = 0; j < kJointCount; ++j) order[j] = j;
    auto cost = [](int j) {
      if (j == kRightHipJoint || j == kLeftHipJoint) return 0;
      if (kJoints[j].patch == JointPatchShape::kEllipsoid) return 1;
      return kJoints[j].kind == JointKind::kBall ? 2 : 3;
    };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return cost(a) < cost(b); });
    std::array<std::vector<JointPatch>, kJointCount> per_joint;
    ForEachIndex(kJointCount, [&](int i, int) {
      const int j = order[i];
      per_joint[j] = JointPatches(j, pelvis_span);
    });
    std::vector<JointPatch> patches;
    for (std::vector<JointPatch>& of_joint : per_joint) {
      for (JointPatch& patch : of_joint) patches.push_back(std::move(patch));
    }
    return patches;
  }

 private:
  // The patches of joint j (none, one or a pair), as SPEC 6.6 shapes them.
  std::vector<JointPatch> JointPatches(int j, double pelvis_span) const {
    const Vector3d lateral = world_from_body_.col(1), vertical = world_from_body_.col(2);
    const bool round = kJoints[j].patch == JointPatchShape::kSphere;
    const bool optional_round = kJoints[j].patch == JointPatchShape::kOptionalSphere;
    std::vector<JointPatch> patches;
    if (round || (optional_round && options_.wrists_and_ankles)) {
      AddPair(SpherePatch(edges_[j], options_.resolution), j, patches);
    } else if (j == kPelvisTorsoJoint) {
      AddPair(EllipticEdgePatch(edges_[j], vertical, lateral, options_.pelvis_torso_vertical_ratio,
                                options_.resolution),
              j, patches);
    } else if (j == kRightHipJoint || j == kLeftHipJoint) {
      AddHip(j, pelvis_span, patches);
    }
    return patches;
  }

  static void Add(JointPatch patch, int joint, int group, bool with_group_suffix,
                  std::vector<JointPatch>& patches) {
    patch.joint = joint;
    patch.group = group;
    patch.name = "patch_" + std::string(kJoints[joint].name);
    if (with_group_suffix) patch.name += "_" + std::string(kGroups[group].name);
    patch.segment.title = ShapeTitle(patch.shape) + " " + std::string(kJoints[joint].name) +
                          " (follows " + std::string(kGroups[group].name) + ")";
    patch.segment.control_points = kGroups[group].control_points;
    patches.push_back(std::move(patch));
  }

  // With a motion: the carrier of joint's copy that follows its proximal (or distal) segment,
  // next to the joint's other segment.
  PatchCarrier Carrier(int joint, bool proximal_follows) const {
    const std::string_view a = kJoints[joint].proximal_segment, b = kJoints[joint].distal_segment;
    const std::string_view followed = proximal_follows ? a : b, other = proximal_follows ? b : a;
    const int f = *SegmentIndex(followed), n = *SegmentIndex(other);
    const bool indexed = motion_ != nullptr;
    return PatchCarrier{&solids_.solids[f],
                        &solids_.solids[n],
                        GroupOfSegment(followed),
                        GroupOfSegment(other),
                        indexed ? &solids_.indices[f] : nullptr,
                        indexed ? &solids_.indices[n] : nullptr,
                        solids_.grids[f].get(),
                        solids_.grids[n].get()};
  }

  // The proximal edge's normal pointing out of the proximal segment, towards the distal one.
  Vector3d ProximalOut(int joint) const {
    Vector3d n = edges_[joint].loop.plane_normal.normalized();
    auto mean = [&](std::string_view segment) {
      const std::vector<Vector3d> nodes = segments_[*SegmentIndex(segment)].WorldNodes();
      Vector3d sum = Vector3d::Zero();
      for (const Vector3d& p : nodes) sum += p;
      return Vector3d(sum / std::max<std::size_t>(1, nodes.size()));
    };
    const Vector3d a = mean(kJoints[joint].proximal_segment);
    return (mean(kJoints[joint].distal_segment) - a).dot(n) < 0.0 ? Vector3d(-n) : n;
  }

  void FitThroughMotion(JointPatch& patch, int joint,
                        const std::vector<PatchCarrier>& carriers) const {
    if (!options_.keep_under_skin) return;
    patch.joint = joint;
    if (options_.place_through_motion) {
      PlaceThroughMotion(patch, carriers, edges_[joint], ProximalOut(joint), *motion_,
                         options_.skin_tolerance, options_.resolution);
      return;
    }
    FitUnderSkinThroughMotion(patch, carriers, *motion_, options_.skin_tolerance,
                              options_.resolution);
    patch.gap_fill =
        GapFillThroughMotion(patch, carriers, edges_[joint], ProximalOut(joint), *motion_);
  }

  // Fits `patch` under the skin as the copy that follows segment `followed` at `joint` (the
  // neighbour is the joint's other segment).
  void Fit(JointPatch& patch, int joint, std::string_view followed) const {
    if (!options_.keep_under_skin) return;
    const bool proximal = kJoints[joint].proximal_segment == followed;
    if (motion_ != nullptr) {
      FitThroughMotion(patch, joint, {Carrier(joint, proximal)});
      return;
    }
    const int a = *SegmentIndex(kJoints[joint].proximal_segment);
    const int b = *SegmentIndex(kJoints[joint].distal_segment);
    const Vector3d centre = joint_centres_ != nullptr ? (*joint_centres_)[joint] : patch.centre;
    FitUnderSkin(patch, solids_.solids[proximal ? a : b], solids_.solids[proximal ? b : a], centre,
                 options_.skin_tolerance, options_.resolution);
  }

  // One copy per neighbouring group; a single patch when both segments ride with one group
  // (wrist: lower arm + hand; ankle: lower leg + foot). Each copy is fitted for the group it
  // follows, then both take the smaller size so the pair stays identical (SPEC 6.6).
  void AddPair(const JointPatch& patch, int joint, std::vector<JointPatch>& patches) const {
    const int g0 = GroupOfSegment(kJoints[joint].proximal_segment);
    const int g1 = GroupOfSegment(kJoints[joint].distal_segment);
    JointPatch first = patch, second = patch;
    if (motion_ != nullptr && g1 != g0) {  // one fit that holds for both copies
      FitThroughMotion(first, joint, {Carrier(joint, true), Carrier(joint, false)});
      const int group = second.group;
      second = first;
      second.group = group;
    } else {
      Fit(first, joint, kJoints[joint].proximal_segment);
    }
    if (motion_ == nullptr && g1 != g0) {
      Fit(second, joint, kJoints[joint].distal_segment);
      const Vector3d semi = 0.5 * first.axes.cwiseMin(second.axes);
      for (JointPatch* p : {&first, &second}) {
        p->axes = 2.0 * semi;
        p->segment.mesh = EllipsoidMesh(semi, options_.resolution);
      }
    }
    Add(first, joint, g0, g0 != g1, patches);
    if (g1 != g0) Add(second, joint, g1, true, patches);
  }

  void AddHip(int joint, double pelvis_span, std::vector<JointPatch>& patches) const {
    JointPatch patch = HipPatch(edges_, joint, world_from_body_, pelvis_span, options_);
    Fit(patch, joint, "pelvis");
    if (motion_ != nullptr && options_.keep_under_skin && options_.place_through_motion) {
      // Through a motion the hip edge's own frame competes with the body frame: on a body
      // whose hip edge runs obliquely from the crotch to the side of the hip the gap opens
      // along that edge's normal, which a tall body-frame ellipsoid cannot follow.
      JointPatch along_edge =
          EllipticEdgePatch(edges_[joint], ProximalOut(joint), world_from_body_.col(1),
                            kHipEdgeNormalRatio, options_.resolution);
      Fit(along_edge, joint, "pelvis");
      if (along_edge.gap_fill > patch.gap_fill + kFillTie ||
          (along_edge.gap_fill > patch.gap_fill - kFillTie &&
           along_edge.axes.prod() > patch.axes.prod()))
        patch = along_edge;
    }
    Add(patch, joint, GroupOfSegment("pelvis"), false, patches);
  }

  const std::array<BodySegment, kSegmentCount>& segments_;
  const PatchOptions& options_;
  const std::array<Vector3d, kJointCount>* joint_centres_;
  const GroupMotion* motion_;
  const std::array<JointEdge, kJointCount> edges_;
  const Eigen::Matrix3d world_from_body_;  // columns frontal, lateral, vertical
  SegmentSolids solids_;
};

}  // namespace

std::vector<JointPatch> GeneratePatches(const std::array<BodySegment, kSegmentCount>& segments,
                                        const PatchOptions& options,
                                        const std::array<Vector3d, kJointCount>* joint_centres,
                                        const GroupMotion* motion) {
  options.Check();
  return PatchBuilder(segments, options, joint_centres, motion).Build();
}

}  // namespace mannequin
