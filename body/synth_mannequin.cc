#include "body/synth_mannequin.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <map>
#include <numbers>
#include <optional>
#include <string>
#include <unordered_map>

#include "body/body_model.h"
#include "body/edge_loops.h"
#include "core/error.h"

namespace mannequin {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;
// ---- Proportions (metres, scan axes; see the team's proportions sheet) ----
constexpr double kShoulderY = 0.174903, kElbowY = 0.461847, kWristY = 0.688985;
constexpr double kArmZ = 1.430;
constexpr double kHipY = 0.090, kHipZ = 0.890, kKneeZ = 0.480, kAnkleZ = 0.080;
constexpr double kNeckZ = 1.500, kWaistZ = 1.045, kSpineBaseZ = 0.90427;
constexpr double kTrunkFrontal =
    0.030;  // neck / pelvis_torso section centres in front of the spine

// Cross-section sizes of the round edges (radii) and the elliptic ones (half-axes).
constexpr double kShoulderR = 0.050, kElbowR = 0.038, kWristR = 0.027;
constexpr double kThighR = 0.075, kKneeR = 0.055, kAnkleR = 0.034;
constexpr double kNeckA = 0.050, kNeckB = 0.055;                   // frontal, lateral
constexpr double kWaistA = 0.100, kWaistB = 0.145, kWaistP = 2.5;  // superellipse
constexpr double kTorsoSplitZ = 1.33;    // below: trunk rows; above: the shoulder tile rows
constexpr double kPelvisBottomZ = 0.92;  // lowest ring of the pelvis side wall
constexpr double kCrotchZ = 0.81;        // seam between the two leg holes, at its lowest
constexpr double kHandLength = 0.19, kFootLength = 0.26;

// Rounded to the 1e-8 grid of the legacy node format (%16.8f), so files equal memory.
double Quantize(double v) { return std::round(v * 1e8) / 1e8; }
Vector3d Quantize(const Vector3d& p) { return {Quantize(p.x()), Quantize(p.y()), Quantize(p.z())}; }
// A point on a symmetric loop: centre + offset, each rounded, so that mirror-image nodes are
// exact mirror images and the loop centroid equals the centre to rounding of the sum.
Vector3d OnLoop(const Vector3d& centre, const Vector3d& offset) {
  return Quantize(Vector3d(centre + Quantize(offset)));
}

// Point of the unit superellipse |x|^p + |y|^p = 1 in the direction (x, y).
Vector2d SuperellipseDirection(double x, double y, double p) {
  const double n = std::pow(std::pow(std::abs(x), p) + std::pow(std::abs(y), p), 1.0 / p);
  return {x / n, y / n};
}

// Value at t of a curve through (t_k, v_k), smoothstep between stations, clamped outside.
double Profile(const std::vector<std::pair<double, double>>& stations, double t) {
  if (t <= stations.front().first) return stations.front().second;
  for (std::size_t k = 1; k < stations.size(); ++k) {
    if (t <= stations[k].first) {
      const double s = (t - stations[k - 1].first) / (stations[k].first - stations[k - 1].first);
      const double w = s * s * (3.0 - 2.0 * s);
      return stations[k - 1].second + w * (stations[k].second - stations[k - 1].second);
    }
  }
  return stations.back().second;
}

// Loop node angle: node i of an n-node loop sits at pi/4 + 2 pi i / n in the loop's (u, v)
// axes, so nodes 0, n/4, n/2, 3n/4 meet the corners of a square hole tile (see BoxLattice).
double LoopAngle(int i, int n) { return std::numbers::pi / 4.0 + 2.0 * std::numbers::pi * i / n; }

// Ellipse loop in the plane spanned by unit axes u, v through `centre`, half-axes ru, rv.
std::vector<Vector3d> EllipseLoop(const Vector3d& centre, const Vector3d& u, const Vector3d& v,
                                  double ru, double rv, int n) {
  std::vector<Vector3d> loop(n);
  for (int i = 0; i < n; ++i) {
    const double a = LoopAngle(i, n);
    loop[i] = OnLoop(centre, ru * std::cos(a) * u + rv * std::sin(a) * v);
  }
  return loop;
}

int AddNode(Mesh& mesh, const Vector3d& p) {
  mesh.nodes.push_back(p);
  return static_cast<int>(mesh.nodes.size()) - 1;
}
std::vector<int> AddRing(Mesh& mesh, const std::vector<Vector3d>& ring) {
  std::vector<int> ids;
  ids.reserve(ring.size());
  for (const auto& p : ring) ids.push_back(AddNode(mesh, p));
  return ids;
}
// Quads joining two rings of equal size node for node (winding fixed later by OrientOutward).
void AddBand(Mesh& mesh, const std::vector<int>& a, const std::vector<int>& b) {
  assert(a.size() == b.size());
  const int n = static_cast<int>(a.size());
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    mesh.polygons.push_back(Polygon::Quad(a[i], a[j], b[j], b[i]));
  }
}
void AddFan(Mesh& mesh, const std::vector<int>& ring, int pole) {
  const int n = static_cast<int>(ring.size());
  for (int i = 0; i < n; ++i) {
    mesh.polygons.push_back(Polygon::Triangle(ring[i], ring[(i + 1) % n], pole));
  }
}

int Intervals(double length, double spacing, int minimum = 2) {
  return std::max(minimum, static_cast<int>(std::ceil(length / spacing - 1e-9)));
}

// ---- Box lattice: a quad grid on the surface of a box of mx * my * mz cells, mapped to a
// shape by a position function. A face can be open (its rim becomes a boundary loop), and a
// square tile of a face can be replaced by a hole: an annulus of quad rings from the tile's
// perimeter to a given edge loop. Face (u, v) axes: +-Z faces (i, j), +-Y faces (i, l),
// +-X faces (j, l); the hole loop's node i sits at LoopAngle(i) in those world directions.
enum class BoxFace { kMinusX, kPlusX, kMinusY, kPlusY, kMinusZ, kPlusZ };

struct HoleTile {
  BoxFace face;
  int u0 = 0, v0 = 0, size = 1;  // cells [u0, u0 + size) x [v0, v0 + size) of the face
  std::vector<Vector3d> loop;    // 4 * size nodes
};

struct BoxLattice {
  int mx = 1, my = 1, mz = 1;
  std::optional<BoxFace> open_face;  // at most one open face
  std::vector<HoleTile> holes;
  std::function<Vector3d(int i, int j, int l)> position;  // lattice point -> shape point
};

struct FaceFrame {
  int u_size, v_size;
  std::function<std::array<int, 3>(int u, int v)> lattice;
};

FaceFrame FrameOf(const BoxLattice& box, BoxFace f) {
  const int mx = box.mx, my = box.my, mz = box.mz;
  switch (f) {
    case BoxFace::kMinusZ:
      return {mx, my, [](int u, int v) { return std::array<int, 3>{u, v, 0}; }};
    case BoxFace::kPlusZ:
      return {mx, my, [mz](int u, int v) { return std::array<int, 3>{u, v, mz}; }};
    case BoxFace::kMinusY:
      return {mx, mz, [](int u, int v) { return std::array<int, 3>{u, 0, v}; }};
    case BoxFace::kPlusY:
      return {mx, mz, [my](int u, int v) { return std::array<int, 3>{u, my, v}; }};
    case BoxFace::kMinusX:
      return {my, mz, [](int u, int v) { return std::array<int, 3>{0, u, v}; }};
    case BoxFace::kPlusX:
      return {my, mz, [mx](int u, int v) { return std::array<int, 3>{mx, u, v}; }};
  }
  return {0, 0, nullptr};
}

void AddBoxLattice(const BoxLattice& box, int annulus_rings, Mesh& mesh) {
  std::map<std::array<int, 3>, int> index;
  auto node = [&](const std::array<int, 3>& ijl) {
    auto it = index.find(ijl);
    if (it != index.end()) return it->second;
    const int id = AddNode(mesh, Quantize(box.position(ijl[0], ijl[1], ijl[2])));
    index.emplace(ijl, id);
    return id;
  };
  constexpr std::array<BoxFace, 6> kFaces = {BoxFace::kMinusX, BoxFace::kPlusX,  BoxFace::kMinusY,
                                             BoxFace::kPlusY,  BoxFace::kMinusZ, BoxFace::kPlusZ};
  for (BoxFace f : kFaces) {
    if (box.open_face == f) continue;
    const FaceFrame frame = FrameOf(box, f);
    for (int u = 0; u < frame.u_size; ++u) {
      for (int v = 0; v < frame.v_size; ++v) {
        bool in_hole = false;
        for (const HoleTile& h : box.holes) {
          in_hole |=
              h.face == f && u >= h.u0 && u < h.u0 + h.size && v >= h.v0 && v < h.v0 + h.size;
        }
        if (in_hole) continue;
        mesh.polygons.push_back(
            Polygon::Quad(node(frame.lattice(u, v)), node(frame.lattice(u + 1, v)),
                          node(frame.lattice(u + 1, v + 1)), node(frame.lattice(u, v + 1))));
      }
    }
  }
  for (const HoleTile& h : box.holes) {
    const FaceFrame frame = FrameOf(box, h.face);
    const int s = h.size;
    assert(static_cast<int>(h.loop.size()) == 4 * s);
    // Tile perimeter counter-clockwise in (u, v), starting at the (+u, +v) corner.
    std::vector<int> outer;
    for (int u = h.u0 + s; u > h.u0; --u) outer.push_back(node(frame.lattice(u, h.v0 + s)));
    for (int v = h.v0 + s; v > h.v0; --v) outer.push_back(node(frame.lattice(h.u0, v)));
    for (int u = h.u0; u < h.u0 + s; ++u) outer.push_back(node(frame.lattice(u, h.v0)));
    for (int v = h.v0; v < h.v0 + s; ++v) outer.push_back(node(frame.lattice(h.u0 + s, v)));
    std::vector<int> previous = AddRing(mesh, h.loop);
    for (int r = 1; r < annulus_rings; ++r) {
      const double t = static_cast<double>(r) / annulus_rings;
      std::vector<Vector3d> ring(4 * s);
      for (int i = 0; i < 4 * s; ++i) {
        ring[i] = Quantize(Vector3d((1.0 - t) * h.loop[i] + t * mesh.nodes[outer[i]]));
      }
      std::vector<int> ids = AddRing(mesh, ring);
      AddBand(mesh, previous, ids);
      previous = std::move(ids);
    }
    AddBand(mesh, previous, outer);
  }
}

// ---- Shared cross-sections ----

// Waist (pelvis_torso edge): superellipse around (0.030, 0, 1.045), sampled at the rim of a
// k x 2k lattice rectangle; the same function places the rim nodes of torso and pelvis.
Vector3d WaistPoint(int i, int j, int k) {
  const double qx = static_cast<double>(2 * i - k) / k;
  const double qy = static_cast<double>(j - k) / k;
  const Vector2d d = SuperellipseDirection(qx, qy, kWaistP);
  return OnLoop(Vector3d(kTrunkFrontal, 0.0, kWaistZ),
                Vector3d(kWaistA * d.x(), kWaistB * d.y(), 0));
}

// Trunk cross-section point: superellipse of half-axes (a, b), exponent p, centre x0 at height
// z, in the direction of lattice (qx, qy), scaled by max(|qx|, |qy|) so that interior points of
// a horizontal face fill the section (a flat superelliptic disc).
Vector3d TrunkPoint(double qx, double qy, double a, double b, double p, double x0, double z) {
  const double m = std::max(std::abs(qx), std::abs(qy));
  if (m == 0.0) return {x0, 0.0, z};
  const Vector2d d = SuperellipseDirection(qx, qy, p);
  return {x0 + a * m * d.x(), b * m * d.y(), z};
}

}  // namespace

void SynthOptions::Check() const {
  if (loop_nodes < 8 || loop_nodes % 8 != 0) {
    throw Error("synth: loop_nodes must be a multiple of 8 and at least 8, got " +
                std::to_string(loop_nodes));
  }
  if (loop_nodes > 4096) throw Error("synth: loop_nodes must be at most 4096");
  if (!(ring_spacing >= 0.002 && ring_spacing <= 0.2)) {
    throw Error("synth: ring_spacing must be in [0.002, 0.2] m");
  }
  if (annulus_rings < 1 || annulus_rings > 64) {
    throw Error("synth: annulus_rings must be in [1, 64]");
  }
}

std::array<Vector3d, kJointCount> SyntheticJointCentres() {
  std::array<Vector3d, kJointCount> c{};
  c[kNeckJoint] = {0, 0, kNeckZ};
  c[kPelvisTorsoJoint] = {0, 0, kWaistZ};
  for (int side = 0; side < kSideCount; ++side) {
    const double y = LateralSign(side);
    c[kShoulderJoints[side]] = {0, y * kShoulderY, kArmZ};
    c[kElbowJoints[side]] = {0, y * kElbowY, kArmZ};
    c[kWristJoints[side]] = {0, y * kWristY, kArmZ};
    c[kHipJoints[side]] = {0, y * kHipY, kHipZ};
    c[kKneeJoints[side]] = {0, y * kHipY, kKneeZ};
    c[kAnkleJoints[side]] = {0, y * kHipY, kAnkleZ};
  }
  return c;
}

Vector3d SyntheticSpineBase() { return {0, 0, kSpineBaseZ}; }

double CappedSignedVolume(const Mesh& mesh) {
  auto tet = [](const Vector3d& a, const Vector3d& b, const Vector3d& c) {
    return a.dot(b.cross(c)) / 6.0;
  };
  double volume = 0.0;
  for (const Polygon& p : mesh.polygons) {
    for (int k = 1; k + 1 < p.size; ++k) {
      volume += tet(mesh.nodes[p.nodes[0]], mesh.nodes[p.nodes[k]], mesh.nodes[p.nodes[k + 1]]);
    }
  }
  // Each boundary side a->b (as its polygon runs) is closed by the cap triangle (c, b, a).
  std::unordered_map<long long, int> uses;
  const long long n = static_cast<long long>(mesh.nodes.size());
  for (const Polygon& p : mesh.polygons) {
    for (int k = 0; k < p.size; ++k) {
      const int a = p.nodes[k], b = p.nodes[(k + 1) % p.size];
      ++uses[std::min(a, b) * n + std::max(a, b)];
    }
  }
  const EdgeLoopResult loops = FindEdgeLoops(mesh);
  std::vector<int> loop_of(mesh.nodes.size(), -1);
  for (int l = 0; l < static_cast<int>(loops.loops.size()); ++l) {
    for (int v : loops.loops[l].nodes) loop_of[v] = l;
  }
  for (const Polygon& p : mesh.polygons) {
    for (int k = 0; k < p.size; ++k) {
      const int a = p.nodes[k], b = p.nodes[(k + 1) % p.size];
      if (uses[std::min(a, b) * n + std::max(a, b)] != 1 || loop_of[a] < 0) continue;
      volume += tet(loops.loops[loop_of[a]].centroid, mesh.nodes[b], mesh.nodes[a]);
    }
  }
  return volume;
}

void OrientOutward(Mesh& mesh) {
  const int count = static_cast<int>(mesh.polygons.size());
  const long long n = static_cast<long long>(mesh.nodes.size());
  // Side -> polygons using it with the direction they run it in (+1 low->high, -1 high->low).
  std::unordered_map<long long, std::vector<std::pair<int, int>>> sides;
  auto for_sides = [&](int pi, const std::function<void(int, int)>& f) {
    const Polygon& p = mesh.polygons[pi];
    for (int k = 0; k < p.size; ++k) f(p.nodes[k], p.nodes[(k + 1) % p.size]);
  };
  for (int pi = 0; pi < count; ++pi) {
    for_sides(pi, [&](int a, int b) {
      sides[std::min(a, b) * n + std::max(a, b)].emplace_back(pi, a < b ? 1 : -1);
    });
  }
  auto flip = [&](int pi) {
    Polygon& p = mesh.polygons[pi];
    std::reverse(p.nodes.begin(), p.nodes.begin() + p.size);
    if (p.size == 3) p.nodes[3] = p.nodes[2];
  };
  std::vector<char> done(count, 0);
  std::vector<int> queue;
  for (int seed = 0; seed < count; ++seed) {
    if (done[seed]) continue;
    done[seed] = 1;
    queue.assign(1, seed);
    while (!queue.empty()) {
      const int pi = queue.back();
      queue.pop_back();
      for_sides(pi, [&](int a, int b) {
        const int dir = a < b ? 1 : -1;
        for (const auto& [other, other_dir] : sides[std::min(a, b) * n + std::max(a, b)]) {
          if (other == pi || done[other]) continue;
          // Neighbours run a shared side in opposite directions when consistently wound
          // (`other` is not flipped yet, so its stored direction is current).
          if (other_dir == dir) flip(other);
          done[other] = 1;
          queue.push_back(other);
        }
      });
    }
  }
  if (CappedSignedVolume(mesh) < 0.0) {
    for (int pi = 0; pi < count; ++pi) flip(pi);
  }
}

namespace {

const Vector3d kEx = Vector3d::UnitX(), kEy = Vector3d::UnitY(), kEz = Vector3d::UnitZ();

// Builds the 15 meshes in steps: the edge loops first (computed once, so that both
// neighbours of a joint take these very positions), then each segment around its loops.
struct SynthBuilder {
  int n;           // nodes per limb edge loop
  int k;           // lattice cells per hole tile side (even)
  double spacing;  // target ring spacing (m)
  int annulus_rings;
  std::array<std::vector<Vector3d>, kJointCount> loops;
  std::array<Mesh, kSegmentCount> meshes;

  explicit SynthBuilder(const SynthOptions& options)
      : n(options.loop_nodes),
        k(options.loop_nodes / 4),
        spacing(options.ring_spacing),
        annulus_rings(options.annulus_rings) {}

  Mesh& MeshOf(int segment) { return meshes[segment]; }
  Mesh& MeshOf(std::string_view name) { return meshes[*SegmentIndex(name)]; }
  const std::vector<Vector3d>& LoopOf(int joint) const { return loops[joint]; }

  void AddEdgeLoops();
  void AddHipLoop(int side);
  void AddTorso();
  void AddPelvis();
  void AddHead();
  void AddArmTube(int segment, int from_joint, int to_joint, double y0, double y1,
                  const std::vector<std::pair<double, double>>& radius, int side);
  void AddHand(int side);
  void AddUpperLeg(int side);
  void AddLowerLeg(int side);
  void AddFoot(int side);
};

void SynthBuilder::AddEdgeLoops() {
  loops[kNeckJoint] = EllipseLoop(Vector3d(kTrunkFrontal, 0, kNeckZ), kEx, kEy, kNeckA, kNeckB, n);
  // Waist: rim of the k x 2k trunk rectangle, counter-clockwise seen from above.
  std::vector<Vector3d> waist;
  for (int j = 0; j < 2 * k; ++j) waist.push_back(WaistPoint(k, j, k));
  for (int i = k; i > 0; --i) waist.push_back(WaistPoint(i, 2 * k, k));
  for (int j = 2 * k; j > 0; --j) waist.push_back(WaistPoint(0, j, k));
  for (int i = 0; i < k; ++i) waist.push_back(WaistPoint(i, 0, k));
  loops[kPelvisTorsoJoint] = waist;
  for (int side = 0; side < kSideCount; ++side) {
    const double y = LateralSign(side);
    loops[kShoulderJoints[side]] =
        EllipseLoop(Vector3d(0, y * kShoulderY, kArmZ), kEx, kEz, kShoulderR, kShoulderR, n);
    loops[kElbowJoints[side]] =
        EllipseLoop(Vector3d(0, y * kElbowY, kArmZ), kEx, kEz, kElbowR, kElbowR, n);
    loops[kWristJoints[side]] =
        EllipseLoop(Vector3d(0, y * kWristY, kArmZ), kEx, kEz, kWristR, kWristR, n);
    loops[kKneeJoints[side]] =
        EllipseLoop(Vector3d(0, y * kHipY, kKneeZ), kEx, kEy, kKneeR, kKneeR, n);
    loops[kAnkleJoints[side]] =
        EllipseLoop(Vector3d(0, y * kHipY, kAnkleZ), kEx, kEy, kAnkleR, kAnkleR, n);
    AddHipLoop(side);
  }
}

// Hip: on the thigh cylinder; medial half in the tilted plane z = 0.80 + sign * y (normal
// (0, sign, -1) up to sign, through the hip centre), lateral half transverse at z = 0.89.
void SynthBuilder::AddHipLoop(int side) {
  const double sign = LateralSign(side);
  std::vector<Vector3d> hip(n);
  for (int i = 0; i < n; ++i) {
    const double a = LoopAngle(i, n);
    const double x = Quantize(kThighR * std::cos(a));
    const double y = Quantize(sign * kHipY + Quantize(kThighR * std::sin(a)));
    const double tilted = Quantize(kHipZ - kHipY + sign * y);
    hip[i] = Vector3d(x, y, std::min(kHipZ, tilted));
  }
  loops[kHipJoints[side]] = hip;
}

// Torso: box lattice k x 2k x mz, waist open, neck hole on top, shoulder holes at the sides.
// Rows 0..mz-k span the trunk up to kTorsoSplitZ, the top k rows the shoulder tile.
void SynthBuilder::AddTorso() {
  const int trunk_rows = Intervals(kTorsoSplitZ - kWaistZ, spacing);
  const int mz = trunk_rows + k;
  const int cells = k;
  auto row_z = [=](int l) {
    if (l <= trunk_rows) return kWaistZ + (kTorsoSplitZ - kWaistZ) * l / trunk_rows;
    return kTorsoSplitZ + (kNeckZ - kTorsoSplitZ) * (l - trunk_rows) / cells;
  };
  BoxLattice box;
  box.mx = k;
  box.my = 2 * k;
  box.mz = mz;
  box.open_face = BoxFace::kMinusZ;
  box.holes.push_back({BoxFace::kPlusZ, 0, k / 2, k, LoopOf(kNeckJoint)});
  box.holes.push_back({BoxFace::kMinusY, 0, mz - k, k, LoopOf(kRightShoulderJoint)});
  box.holes.push_back({BoxFace::kPlusY, 0, mz - k, k, LoopOf(kLeftShoulderJoint)});
  box.position = [=](int i, int j, int l) -> Vector3d {
    if (l == 0) return WaistPoint(i, j, cells);
    const double z = row_z(l);
    const double a = Profile({{kWaistZ, kWaistA}, {1.20, 0.110}, {1.33, 0.115}, {1.50, 0.095}}, z);
    const double b = Profile({{kWaistZ, kWaistB}, {1.20, 0.150}, {1.33, 0.170}, {1.50, 0.165}}, z);
    const double p = Profile({{kWaistZ, kWaistP}, {1.33, 3.0}, {1.50, 4.0}}, z);
    return TrunkPoint(static_cast<double>(2 * i - cells) / cells,
                      static_cast<double>(j - cells) / cells, a, b, p, kTrunkFrontal, z);
  };
  AddBoxLattice(box, annulus_rings, MeshOf("torso"));
}

// Pelvis: box lattice k x 2k x mz, waist open on top, the two hip holes below with the crotch
// seam between them.
void SynthBuilder::AddPelvis() {
  const int mz = Intervals(kWaistZ - kPelvisBottomZ, spacing);
  const int cells = k;
  BoxLattice box;
  box.mx = k;
  box.my = 2 * k;
  box.mz = mz;
  box.open_face = BoxFace::kPlusZ;
  box.holes.push_back({BoxFace::kMinusZ, 0, 0, k, LoopOf(kRightHipJoint)});
  box.holes.push_back({BoxFace::kMinusZ, 0, k, k, LoopOf(kLeftHipJoint)});
  box.position = [=](int i, int j, int l) -> Vector3d {
    if (l == mz) return WaistPoint(i, j, cells);
    const double h = static_cast<double>(l) / mz;  // 0 at the bottom rim, 1 at the waist
    const double qx = static_cast<double>(2 * i - cells) / cells;
    const double qy = static_cast<double>(j - cells) / cells;
    const double a = Profile({{0.0, 0.105}, {1.0, kWaistA}}, h);
    const double b = Profile({{0.0, 0.170}, {0.5, 0.166}, {1.0, kWaistB}}, h);
    const double p = Profile({{0.0, 4.0}, {1.0, kWaistP}}, h);
    const double x0 = Profile({{0.0, 0.010}, {1.0, kTrunkFrontal}}, h);
    double z = kPelvisBottomZ + (kWaistZ - kPelvisBottomZ) * h;
    if (l == 0 && j == cells && i > 0 && i < cells) {  // crotch seam, lowest in the middle
      z = kCrotchZ + (kPelvisBottomZ - kCrotchZ) * std::pow(std::abs(qx), 3.0);
      return {x0 + 0.09 * qx, 0.0, z};
    }
    return TrunkPoint(qx, qy, a, b, p, x0, z);
  };
  AddBoxLattice(box, annulus_rings, MeshOf("pelvis"));
}

// Head: neck tube up into an ellipsoid, closed at the crown (z = 1.75).
void SynthBuilder::AddHead() {
  Mesh& mesh = MeshOf("head");
  const Vector3d centre(0.035, 0.0, 1.635);
  const Vector3d axes(0.100, 0.080, 0.115);  // crown at 1.635 + 0.115 = 1.750
  std::vector<int> ring = AddRing(mesh, LoopOf(kNeckJoint));
  std::vector<Vector3d> neck_top =
      EllipseLoop(Vector3d(kTrunkFrontal, 0, 1.525), kEx, kEy, kNeckA, kNeckB, n);
  std::vector<int> next = AddRing(mesh, neck_top);
  AddBand(mesh, ring, next);
  ring = next;
  const double psi0 = -std::acos(0.65), psi1 = std::numbers::pi / 2.0;
  const int steps = Intervals((psi1 - psi0) * 0.105, spacing, 4);
  for (int s = 0; s < steps; ++s) {  // the last latitude before the crown is s = steps - 1
    const double psi = psi0 + (psi1 - psi0) * s / steps;
    std::vector<Vector3d> r(n);
    for (int i = 0; i < n; ++i) {
      const double a = LoopAngle(i, n);
      r[i] = Quantize(Vector3d(centre + Vector3d(axes.x() * std::cos(psi) * std::cos(a),
                                                 axes.y() * std::cos(psi) * std::sin(a),
                                                 axes.z() * std::sin(psi))));
    }
    next = AddRing(mesh, r);
    AddBand(mesh, ring, next);
    ring = next;
  }
  AddFan(mesh, ring, AddNode(mesh, Quantize(Vector3d(centre + Vector3d(0, 0, axes.z())))));
}

// Upper and lower arm: circular tubes along y in sagittal sections.
void SynthBuilder::AddArmTube(int segment, int from_joint, int to_joint, double y0, double y1,
                              const std::vector<std::pair<double, double>>& radius, int side) {
  const double sign = LateralSign(side);
  Mesh& mesh = MeshOf(segment);
  std::vector<int> ring = AddRing(mesh, LoopOf(from_joint));
  const int steps = Intervals(y1 - y0, spacing);
  for (int s = 1; s < steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const double r = Profile(radius, t);
    std::vector<Vector3d> rr =
        EllipseLoop(Vector3d(0, sign * (y0 + (y1 - y0) * t), kArmZ), kEx, kEz, r, r, n);
    std::vector<int> next = AddRing(mesh, rr);
    AddBand(mesh, ring, next);
    ring = next;
  }
  std::vector<int> last = AddRing(mesh, LoopOf(to_joint));
  AddBand(mesh, ring, last);
}

// Hand: flattens from the round wrist to a palm (palm down), rounded at the tip.
void SynthBuilder::AddHand(int side) {
  const double sign = LateralSign(side);
  Mesh& mesh = MeshOf(SidedSegment("hand", side));
  std::vector<int> ring = AddRing(mesh, LoopOf(kWristJoints[side]));
  const int steps = Intervals(kHandLength, spacing * 0.8, 5);
  const double s1 = 0.11;  // start of the rounded tip
  for (int s = 1; s < steps; ++s) {
    const double d = kHandLength * s / steps;
    double a = Profile({{0.0, kWristR}, {0.05, 0.044}, {s1, 0.046}}, d);
    double c = Profile({{0.0, kWristR}, {0.05, 0.017}, {s1, 0.015}}, d);
    const double p = Profile({{0.0, 2.0}, {0.05, 3.5}}, d);
    if (d > s1) {
      const double u = (d - s1) / (kHandLength - s1);
      a *= std::sqrt(1.0 - u * u);
      c *= std::sqrt(1.0 - u * u);
    }
    std::vector<Vector3d> rr(n);
    for (int i = 0; i < n; ++i) {
      const double ang = LoopAngle(i, n);
      const Vector2d dir = SuperellipseDirection(std::cos(ang), std::sin(ang), p);
      rr[i] = Quantize(Vector3d(a * dir.x(), sign * (kWristY + d), kArmZ + c * dir.y()));
    }
    std::vector<int> next = AddRing(mesh, rr);
    AddBand(mesh, ring, next);
    ring = next;
  }
  AddFan(mesh, ring, AddNode(mesh, Quantize(Vector3d(0, sign * (kWristY + kHandLength), kArmZ))));
}

// Upper leg: a vertical circular tube around y = sign * 0.09 from the hip loop to the knee.
void SynthBuilder::AddUpperLeg(int side) {
  const double sign = LateralSign(side);
  Mesh& mesh = MeshOf(SidedSegment("upper_leg", side));
  const std::vector<Vector3d>& hip = LoopOf(kHipJoints[side]);
  std::vector<int> ring = AddRing(mesh, hip);
  const int steps = Intervals(kHipZ - kKneeZ, spacing);
  for (int s = 1; s < steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const double r = Profile({{0.0, kThighR}, {0.45, 0.068}, {1.0, kKneeR}}, t);
    std::vector<Vector3d> rr(n);
    for (int i = 0; i < n; ++i) {
      const double a = LoopAngle(i, n);
      rr[i] = Quantize(Vector3d(r * std::cos(a), sign * kHipY + r * std::sin(a),
                                (1.0 - t) * hip[i].z() + t * kKneeZ));
    }
    std::vector<int> next = AddRing(mesh, rr);
    AddBand(mesh, ring, next);
    ring = next;
  }
  AddBand(mesh, ring, AddRing(mesh, LoopOf(kKneeJoints[side])));
}

// Lower leg: knee to ankle, the calf bulging backwards.
void SynthBuilder::AddLowerLeg(int side) {
  const double sign = LateralSign(side);
  Mesh& mesh = MeshOf(SidedSegment("lower_leg", side));
  std::vector<int> ring = AddRing(mesh, LoopOf(kKneeJoints[side]));
  const int steps = Intervals(kKneeZ - kAnkleZ, spacing);
  for (int s = 1; s < steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const double r = Profile({{0.0, kKneeR}, {0.3, 0.058}, {0.75, 0.041}, {1.0, kAnkleR}}, t);
    const double calf = -0.012 * std::sin(std::numbers::pi * t);
    std::vector<Vector3d> rr = EllipseLoop(
        Vector3d(calf, sign * kHipY, kKneeZ + (kAnkleZ - kKneeZ) * t), kEx, kEy, r, r, n);
    std::vector<int> next = AddRing(mesh, rr);
    AddBand(mesh, ring, next);
    ring = next;
  }
  AddBand(mesh, ring, AddRing(mesh, LoopOf(kAnkleJoints[side])));
}

// Foot: rounded box (sole at z = 0, heel behind the ankle, toes forward) with the ankle hole
// in the back half of its top face.
void SynthBuilder::AddFoot(int side) {
  BoxLattice box;
  box.mx = 2 * k;
  box.my = k;
  box.mz = std::max(2, k / 2);
  box.holes.push_back({BoxFace::kPlusZ, 0, 0, k, LoopOf(kAnkleJoints[side])});
  const Vector3d centre(-0.06 + kFootLength / 2, LateralSign(side) * kHipY, kAnkleZ / 2);
  const Vector3d half(kFootLength / 2, 0.050, kAnkleZ / 2);
  const int mx = box.mx, my = box.my, mz = box.mz;
  box.position = [=](int i, int j, int l) -> Vector3d {
    const Vector3d q(static_cast<double>(2 * i - mx) / mx, static_cast<double>(2 * j - my) / my,
                     static_cast<double>(2 * l - mz) / mz);
    const double p = 5.0;
    const double norm = std::pow(
        std::pow(std::abs(q.x()), p) + std::pow(std::abs(q.y()), p) + std::pow(std::abs(q.z()), p),
        1.0 / p);
    return centre + half.cwiseProduct(q / norm);
  };
  AddBoxLattice(box, annulus_rings, MeshOf(SidedSegment("foot", side)));
}

// Segments: orientation, numbering, control points.
void FinishSegments(std::array<Mesh, kSegmentCount>& meshes, SyntheticMannequin& out) {
  for (int s = 0; s < kSegmentCount; ++s) {
    BodySegment& seg = out.segments[s];
    seg.title = "SYNTHETIC MANNEQUIN " + std::string(kSegmentNames[s]);
    seg.mesh = std::move(meshes[s]);
    OrientOutward(seg.mesh);
    seg.mesh.NumberNodesSequentially();
    seg.control_points = kGroups[GroupOfSegment(kSegmentNames[s])].control_points;
  }
}

// Joints: true centres, edge centroids (designed values; hips measured).
void FillJoints(const std::array<std::vector<Vector3d>, kJointCount>& loops,
                SyntheticMannequin& out) {
  out.joints.spine_base = SyntheticSpineBase();
  out.joints.joint_centres = SyntheticJointCentres();
  for (int j = 0; j < kJointCount; ++j) {
    out.edge_loops[j] = loops[j];
    Vector3d centroid = out.joints.joint_centres[j];
    if (j == kNeckJoint || j == kPelvisTorsoJoint) {
      centroid.x() += kTrunkFrontal;
    } else if (kJoints[j].plane == EdgePlane::kHip) {
      Mesh ring;
      ring.nodes = loops[j];
      EdgeLoop loop;
      for (int i = 0; i < static_cast<int>(loops[j].size()); ++i) loop.nodes.push_back(i);
      MeasureLoop(ring, loop);
      // Rounded to 1e-12 m so that the sidecar shows clean mirror-image numbers (the sums
      // differ in their last bits between the sides, and x is 0 by front/back symmetry).
      for (int c = 0; c < 3; ++c) centroid[c] = std::round(loop.centroid[c] * 1e12) / 1e12 + 0.0;
    }
    out.joints.edge_centroids[j] = centroid;
  }
  out.joints.neutral_control_points = NeutralControlPoints(out.joints.joint_centres);
}

}  // namespace

SyntheticMannequin GenerateSyntheticMannequin(const SynthOptions& options) {
  options.Check();
  SynthBuilder build(options);
  build.AddEdgeLoops();
  build.AddTorso();
  build.AddPelvis();
  build.AddHead();
  for (int side = 0; side < kSideCount; ++side) {
    build.AddArmTube(SidedSegment("upper_arm", side), kShoulderJoints[side], kElbowJoints[side],
                     kShoulderY, kElbowY, {{0.0, kShoulderR}, {0.35, 0.047}, {1.0, kElbowR}}, side);
    build.AddArmTube(SidedSegment("lower_arm", side), kElbowJoints[side], kWristJoints[side],
                     kElbowY, kWristY, {{0.0, kElbowR}, {0.25, 0.042}, {1.0, kWristR}}, side);
    build.AddHand(side);
    build.AddUpperLeg(side);
    build.AddLowerLeg(side);
    build.AddFoot(side);
  }
  SyntheticMannequin out;
  FinishSegments(build.meshes, out);
  FillJoints(build.loops, out);
  return out;
}

}  // namespace mannequin
