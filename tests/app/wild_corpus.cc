#include "tests/app/wild_corpus.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <numbers>
#include <queue>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>

#include "body/edge_loops.h"
#include "body/mesh_weld.h"
#include "body/patches.h"
#include "body/segmentation.h"
#include "body/synth_mannequin.h"
#include "calib/scan_joints.h"
#include "core/units.h"
#include "io/legacy/mannequin_directory.h"
#include "io/mesh/gltf.h"
#include "io/mesh/gltf_reader.h"
#include "io/mesh/obj.h"
#include "io/mesh/ply.h"
#include "io/text_reader.h"
#include "tests/app/segment_checks.h"
#include "tests/io/mesh/stl_writer.h"
#include "tests/io/mesh/threemf_writer.h"
#include "tests/support/test_support.h"

namespace mannequin::testing {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// ---------------------------------------------------------------------------------------------
// Small geometry helpers (scan axes: x front, y left, z up).

struct Extent {
  Vector3d lo = Vector3d::Constant(std::numeric_limits<double>::infinity());
  Vector3d hi = -lo;
  double Height() const { return hi.z() - lo.z(); }
};

Extent ExtentOf(const Mesh& mesh) {
  Extent e;
  for (const auto& p : mesh.nodes) {
    e.lo = e.lo.cwiseMin(p);
    e.hi = e.hi.cwiseMax(p);
  }
  return e;
}

double Smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

Mesh Welded(const Mesh& mesh) {
  Mesh out = WeldCoincidentNodes(mesh, 1e-5 * BoundingBoxDiagonal(mesh)).mesh;
  out.node_numbers.clear();
  out.NumberNodesSequentially();
  return out;
}

Mesh Transformed(Mesh mesh, const Matrix3d& m, double scale = 1.0) {
  for (auto& p : mesh.nodes) p = scale * (m * p);
  return mesh;
}

// Only the polygons `keep` accepts, with only the nodes they use.
template <typename Keep>
Mesh Filtered(const Mesh& mesh, Keep keep) {
  Mesh out;
  std::vector<int> index(mesh.nodes.size(), -1);
  for (const Polygon& p : mesh.polygons) {
    if (!keep(p)) continue;
    Polygon q = p;
    for (int k = 0; k < p.size; ++k) {
      int& i = index[p.nodes[k]];
      if (i < 0) {
        i = static_cast<int>(out.nodes.size());
        out.nodes.push_back(mesh.nodes[p.nodes[k]]);
      }
      q.nodes[k] = i;
    }
    if (q.size == 3) q.nodes[3] = q.nodes[2];
    out.polygons.push_back(q);
  }
  out.NumberNodesSequentially();
  return out;
}

Vector3d Centroid(const Mesh& mesh, const Polygon& p) {
  Vector3d c = Vector3d::Zero();
  for (int k = 0; k < p.size; ++k) c += mesh.nodes[p.nodes[k]];
  return c / p.size;
}

// ---------------------------------------------------------------------------------------------
// Sources.

// File axes (x left, y up, z front) -> scan axes.
Matrix3d ScanFromLeftUpFront() {
  Matrix3d m;
  m << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return m;
}

// The glb's own axes (+Y up, faces +X, its left -Z) -> scan axes.
Matrix3d ScanFromGlbAxes() {
  Matrix3d m;
  m << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  return m;
}

// An accessor's values as doubles, `width` per element (floats, unsigned integers, normalised
// as glTF 3.11 says).
std::vector<double> AccessorValues(const tinygltf::Model& model, int accessor_index, int width) {
  const tinygltf::Accessor& a = model.accessors[accessor_index];
  const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
  const unsigned char* base =
      model.buffers[view.buffer].data.data() + view.byteOffset + a.byteOffset;
  const int component = tinygltf::GetComponentSizeInBytes(a.componentType);
  const std::size_t stride = view.byteStride ? view.byteStride : component * width;
  std::vector<double> out;
  for (std::size_t i = 0; i < a.count; ++i) {
    for (int k = 0; k < width; ++k) {
      const unsigned char* q = base + i * stride + k * component;
      double v = 0.0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT:
          v = *reinterpret_cast<const float*>(q);
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
          v = *q / (a.normalized ? 255.0 : 1.0);
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
          v = *reinterpret_cast<const std::uint16_t*>(q) / (a.normalized ? 65535.0 : 1.0);
          break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
          v = *reinterpret_cast<const std::uint32_t*>(q);
          break;
        default:
          break;
      }
      out.push_back(v);
    }
  }
  return out;
}

// The glb's skinned bind pose, optionally with both upper arms raised by `raise_deg` about the
// front axis through their shoulder joints, blended by the skin's own weights (linear blend
// skinning): positions in the glb's axes, one mesh for every triangle primitive.
Mesh GlbSkinnedPose(const std::string& path, double raise_deg) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&model, &err, &warn, path)) return {};
  if (model.skins.empty()) return {};
  const tinygltf::Skin& skin = model.skins[0];
  const std::vector<double> ibm = AccessorValues(model, skin.inverseBindMatrices, 16);
  const int joint_count = static_cast<int>(skin.joints.size());
  // Each joint's head in the bind pose, and the rotation of the arms' subtrees.
  std::vector<Vector3d> head(joint_count);
  std::map<int, int> joint_of_node;
  for (int j = 0; j < joint_count; ++j) {
    Eigen::Matrix4d m;
    for (int k = 0; k < 16; ++k) m(k % 4, k / 4) = ibm[16 * j + k];
    head[j] = m.inverse().block<3, 1>(0, 3);
    joint_of_node[skin.joints[j]] = j;
  }
  std::vector<Eigen::Affine3d> moved(joint_count, Eigen::Affine3d::Identity());
  for (int j = 0; j < joint_count; ++j) {
    const std::string& name = model.nodes[skin.joints[j]].name;
    if (name != "upper_arm.L" && name != "upper_arm.R") continue;
    // The sign of the rotation that lifts the arm's first child.
    const std::vector<int>& children = model.nodes[skin.joints[j]].children;
    if (children.empty() || !joint_of_node.count(children[0])) continue;
    const Vector3d arm = head[joint_of_node[children[0]]] - head[j];
    const double angle = raise_deg * std::numbers::pi / 180.0;
    const Eigen::AngleAxisd up(angle, Vector3d::UnitX()), down(-angle, Vector3d::UnitX());
    const Eigen::AngleAxisd& lift = (up * arm).y() > (down * arm).y() ? up : down;
    const Eigen::Affine3d about =
        Eigen::Translation3d(head[j]) * lift * Eigen::Translation3d(-head[j]);
    std::vector<int> stack = {skin.joints[j]};
    while (!stack.empty()) {
      const int node = stack.back();
      stack.pop_back();
      if (joint_of_node.count(node)) moved[joint_of_node[node]] = about;
      for (int c : model.nodes[node].children) stack.push_back(c);
    }
  }
  Mesh out;
  for (const tinygltf::Mesh& mesh : model.meshes) {
    for (const tinygltf::Primitive& prim : mesh.primitives) {
      if (prim.mode != TINYGLTF_MODE_TRIANGLES || prim.indices < 0) continue;
      const std::vector<double> pos = AccessorValues(model, prim.attributes.at("POSITION"), 3);
      const bool skinned = prim.attributes.count("JOINTS_0") && prim.attributes.count("WEIGHTS_0");
      std::vector<double> joints, weights;
      if (skinned) {
        joints = AccessorValues(model, prim.attributes.at("JOINTS_0"), 4);
        weights = AccessorValues(model, prim.attributes.at("WEIGHTS_0"), 4);
      }
      const int first = static_cast<int>(out.nodes.size());
      for (std::size_t i = 0; i < pos.size() / 3; ++i) {
        const Vector3d p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
        Vector3d q = p;
        if (skinned) {
          q = Vector3d::Zero();
          double total = 0.0;
          for (int k = 0; k < 4; ++k) {
            const double w = weights[4 * i + k];
            q += w * (moved[static_cast<int>(joints[4 * i + k])] * p);
            total += w;
          }
          q = total > 0.0 ? Vector3d(q / total) : p;
        }
        out.nodes.push_back(q);
      }
      const std::vector<double> idx = AccessorValues(model, prim.indices, 1);
      for (std::size_t t = 0; t + 2 < idx.size(); t += 3) {
        out.polygons.push_back(Polygon::Triangle(first + static_cast<int>(idx[t]),
                                                 first + static_cast<int>(idx[t + 1]),
                                                 first + static_cast<int>(idx[t + 2])));
      }
    }
  }
  out.NumberNodesSequentially();
  return out;
}

Mesh LoadSource(WildSource source) {
  switch (source) {
    case WildSource::kSynthetic:
      return WeldSegments(GenerateSyntheticMannequin().segments);
    case WildSource::kSmpl: {
      const std::string path = SharedDataPath("bodies/smpl_man_tpose.obj");
      if (!std::filesystem::exists(path)) return {};
      return Welded(Transformed(ReadObjFile(path), ScanFromLeftUpFront()));
    }
    case WildSource::kMakeHuman: {
      const std::string path = SharedDataPath("makehuman/base.obj");
      if (!std::filesystem::exists(path)) return {};
      return Welded(Transformed(ReadObjFile(path, "body"), ScanFromLeftUpFront(), 0.1));
    }
    case WildSource::kGlb: {
      const std::string path = SharedDataPath("bodies/male_base_mesh.glb");
      if (!std::filesystem::exists(path)) return {};
      return Welded(Transformed(ReadGltfMesh(path).mesh, ScanFromGlbAxes()));
    }
  }
  return {};
}

const char* SourceName(WildSource s) {
  switch (s) {
    case WildSource::kSynthetic:
      return "synth";
    case WildSource::kSmpl:
      return "smpl";
    case WildSource::kMakeHuman:
      return "makehuman";
    case WildSource::kGlb:
      return "glb";
  }
  return "?";
}

const char* TopologyName(WildTopology t) {
  switch (t) {
    case WildTopology::kAsIs:
      return "";
    case WildTopology::kTriangulated:
      return "triangulated";
    case WildTopology::kUnweldedSeams:
      return "seams";
    case WildTopology::kDecimated:
      return "decimated";
    case WildTopology::kClustered:
      return "clustered";
    case WildTopology::kSubdivided:
      return "subdivided";
    case WildTopology::kWithPieces:
      return "pieces";
    case WildTopology::kSplitSkin:
      return "split";
    case WildTopology::kHairCards:
      return "hair";
    case WildTopology::kDirty:
      return "dirty";
  }
  return "?";
}

const char* FormatExtension(WildFormat f) {
  switch (f) {
    case WildFormat::kObj:
      return "obj";
    case WildFormat::kPly:
      return "ply";
    case WildFormat::kGlb:
      return "glb";
    case WildFormat::kDae:
      return "dae";
    case WildFormat::kStl:
      return "stl";
    case WildFormat::kStlAscii:
      return "ascii.stl";
    case WildFormat::k3mf:
      return "3mf";
  }
  return "?";
}

// ---------------------------------------------------------------------------------------------
// Topology.

Mesh Triangulated(const Mesh& mesh) {
  Mesh out = mesh;
  out.polygons.clear();
  for (const Polygon& p : mesh.polygons) {
    if (p.size == 3) {
      out.polygons.push_back(p);
      continue;
    }
    out.polygons.push_back(Polygon::Triangle(p.nodes[0], p.nodes[1], p.nodes[2]));
    out.polygons.push_back(Polygon::Triangle(p.nodes[0], p.nodes[2], p.nodes[3]));
  }
  return out;
}

// UV islands as an exporter cuts them: the two lateral halves and four height bands; each
// face's corners are that island's own copy of the node, so every island border is a seam of
// coincident, unconnected nodes.
Mesh UnweldedSeams(const Mesh& mesh) {
  const Extent e = ExtentOf(mesh);
  const double centre_y = 0.5 * (e.lo.y() + e.hi.y());
  Mesh out;
  std::map<std::pair<int, int>, int> copy;
  for (const Polygon& p : mesh.polygons) {
    const Vector3d c = Centroid(mesh, p);
    const int band = std::clamp(static_cast<int>(4.0 * (c.z() - e.lo.z()) / e.Height()), 0, 3);
    const int island = (c.y() > centre_y ? 1 : 0) + 2 * band;
    Polygon q = p;
    for (int k = 0; k < p.size; ++k) {
      auto [it, added] = copy.try_emplace({p.nodes[k], island}, static_cast<int>(out.nodes.size()));
      if (added) out.nodes.push_back(mesh.nodes[p.nodes[k]]);
      q.nodes[k] = it->second;
    }
    if (q.size == 3) q.nodes[3] = q.nodes[2];
    out.polygons.push_back(q);
  }
  out.NumberNodesSequentially();
  return out;
}

// Vertex clustering on a grid of cell `cell`: each cell's nodes become their mean; polygons
// that collapse are dropped, quads with two corners merged become triangles, repeats go.
Mesh Clustered(const Mesh& mesh, double cell) {
  const Extent e = ExtentOf(mesh);
  std::map<std::array<int, 3>, int> cell_index;
  std::vector<int> node_cell(mesh.nodes.size());
  std::vector<Vector3d> sum;
  std::vector<int> count;
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    const Vector3d g = (mesh.nodes[i] - e.lo) / cell;
    const std::array<int, 3> key = {static_cast<int>(g.x()), static_cast<int>(g.y()),
                                    static_cast<int>(g.z())};
    auto [it, added] = cell_index.try_emplace(key, static_cast<int>(sum.size()));
    if (added) {
      sum.push_back(Vector3d::Zero());
      count.push_back(0);
    }
    node_cell[i] = it->second;
    sum[it->second] += mesh.nodes[i];
    ++count[it->second];
  }
  Mesh out;
  for (std::size_t c = 0; c < sum.size(); ++c) out.nodes.push_back(sum[c] / count[c]);
  std::set<std::vector<int>> seen;
  for (const Polygon& p : mesh.polygons) {
    std::vector<int> corners;
    for (int k = 0; k < p.size; ++k) {
      const int c = node_cell[p.nodes[k]];
      if (std::find(corners.begin(), corners.end(), c) == corners.end()) corners.push_back(c);
    }
    if (corners.size() < 3) continue;
    std::vector<int> key = corners;
    std::sort(key.begin(), key.end());
    if (!seen.insert(key).second) continue;
    out.polygons.push_back(corners.size() == 3
                               ? Polygon::Triangle(corners[0], corners[1], corners[2])
                               : Polygon::Quad(corners[0], corners[1], corners[2], corners[3]));
  }
  return Filtered(out, [](const Polygon&) { return true; });
}

// A vertex-clustered figure of 1000-2000 faces (MeshLab's clustering decimation): the cell
// found by bisection (faces fall as it grows). Clustering pinches thin places into
// non-manifold sides.
Mesh ClusterDecimated(const Mesh& mesh) {
  constexpr std::size_t kMin = 1000, kMax = 2000;
  if (mesh.polygons.size() <= kMax) return Clustered(mesh, 0.01);
  double lo = 1e-3, hi = 0.2;  // m
  Mesh best;
  for (int i = 0; i < 20; ++i) {
    const double cell = std::sqrt(lo * hi);
    best = Clustered(mesh, cell);
    if (best.polygons.size() > kMax) {
      lo = cell;
    } else if (best.polygons.size() < kMin) {
      hi = cell;
    } else {
      break;
    }
  }
  return best;
}

// A low-poly figure of about 1500 triangles as a decimating exporter makes it: the shortest
// side collapsed to its middle, again and again, keeping the surface manifold (the two nodes'
// common neighbours are the two opposite corners of the side) and no triangle flipped; nodes
// on an open boundary stay.
Mesh Decimated(const Mesh& mesh) {
  constexpr std::size_t kTarget = 1500;
  const Mesh tri = Triangulated(mesh);
  std::vector<Vector3d> pos = tri.nodes;
  std::vector<std::array<int, 3>> faces;
  for (const Polygon& p : tri.polygons) faces.push_back({p.nodes[0], p.nodes[1], p.nodes[2]});
  std::vector<bool> alive(faces.size(), true);
  std::vector<std::set<int>> node_faces(pos.size());
  for (std::size_t f = 0; f < faces.size(); ++f) {
    for (int v : faces[f]) node_faces[v].insert(static_cast<int>(f));
  }
  std::unordered_map<std::uint64_t, int> side_uses;
  for (const auto& f : faces) {
    for (int k = 0; k < 3; ++k) ++side_uses[SideKey(f[k], f[(k + 1) % 3])];
  }
  std::vector<bool> fixed(pos.size(), false);
  for (const auto& [key, uses] : side_uses) {
    if (uses != 2) fixed[key >> 32] = fixed[key & 0xffffffffu] = true;
  }
  auto neighbours = [&](int v) {
    std::set<int> out;
    for (int f : node_faces[v]) {
      for (int u : faces[f]) {
        if (u != v) out.insert(u);
      }
    }
    return out;
  };
  using Item = std::tuple<double, int, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
  for (const auto& [key, uses] : side_uses) {
    const int a = static_cast<int>(key >> 32), b = static_cast<int>(key & 0xffffffffu);
    queue.emplace((pos[a] - pos[b]).norm(), a, b);
  }
  std::size_t count = faces.size();
  while (count > kTarget && !queue.empty()) {
    const auto [length, a, b] = queue.top();
    queue.pop();
    if (fixed[a] || fixed[b] || node_faces[a].empty() || node_faces[b].empty()) continue;
    if (std::abs((pos[a] - pos[b]).norm() - length) > 1e-12) continue;  // moved since
    std::vector<int> shared;
    for (int f : node_faces[a]) {
      if (node_faces[b].count(f)) shared.push_back(f);
    }
    if (shared.size() != 2) continue;
    const std::set<int> na = neighbours(a), nb = neighbours(b);
    int common = 0;
    for (int u : na) common += nb.count(u);
    if (common != 2) continue;  // the link condition
    const Vector3d middle = 0.5 * (pos[a] + pos[b]);
    bool flips = false;
    for (int v : {a, b}) {
      for (int f : node_faces[v]) {
        if (f == shared[0] || f == shared[1]) continue;
        std::array<Vector3d, 3> before, after;
        for (int k = 0; k < 3; ++k) {
          before[k] = pos[faces[f][k]];
          after[k] = faces[f][k] == a || faces[f][k] == b ? middle : before[k];
        }
        const Vector3d n0 = (before[1] - before[0]).cross(before[2] - before[0]);
        const Vector3d n1 = (after[1] - after[0]).cross(after[2] - after[0]);
        flips = flips || n0.dot(n1) <= 0.2 * n0.norm() * n1.norm();
      }
    }
    if (flips) continue;
    for (int f : shared) {
      alive[f] = false;
      for (int v : faces[f]) node_faces[v].erase(f);
      --count;
    }
    for (int f : node_faces[b]) {
      for (int& v : faces[f]) v = v == b ? a : v;
      node_faces[a].insert(f);
    }
    node_faces[b].clear();
    pos[a] = middle;
    for (int u : neighbours(a)) queue.emplace((pos[a] - pos[u]).norm(), a, u);
  }
  Mesh out;
  out.nodes = pos;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (alive[f]) out.polygons.push_back(Polygon::Triangle(faces[f][0], faces[f][1], faces[f][2]));
  }
  return Filtered(out, [](const Polygon&) { return true; });
}

// One linear subdivision: a node at each side's middle (and each quad's centre).
Mesh Subdivided(const Mesh& mesh) {
  Mesh out = mesh;
  out.polygons.clear();
  std::unordered_map<std::uint64_t, int> middle;
  auto mid = [&](int a, int b) {
    auto [it, added] = middle.try_emplace(SideKey(a, b), static_cast<int>(out.nodes.size()));
    if (added) out.nodes.push_back(0.5 * (mesh.nodes[a] + mesh.nodes[b]));
    return it->second;
  };
  for (const Polygon& p : mesh.polygons) {
    const auto& n = p.nodes;
    if (p.size == 3) {
      const int ab = mid(n[0], n[1]), bc = mid(n[1], n[2]), ca = mid(n[2], n[0]);
      out.polygons.push_back(Polygon::Triangle(n[0], ab, ca));
      out.polygons.push_back(Polygon::Triangle(ab, n[1], bc));
      out.polygons.push_back(Polygon::Triangle(ca, bc, n[2]));
      out.polygons.push_back(Polygon::Triangle(ab, bc, ca));
      continue;
    }
    const int ab = mid(n[0], n[1]), bc = mid(n[1], n[2]), cd = mid(n[2], n[3]),
              da = mid(n[3], n[0]);
    const int e = static_cast<int>(out.nodes.size());
    out.nodes.push_back(Centroid(mesh, p));
    out.polygons.push_back(Polygon::Quad(n[0], ab, e, da));
    out.polygons.push_back(Polygon::Quad(ab, n[1], bc, e));
    out.polygons.push_back(Polygon::Quad(e, bc, n[2], cd));
    out.polygons.push_back(Polygon::Quad(da, e, cd, n[3]));
  }
  out.node_numbers.clear();
  out.NumberNodesSequentially();
  return out;
}

struct NamedMesh {
  std::string name;
  Mesh mesh;
};

Mesh Moved(Mesh mesh, const Vector3d& by) {
  for (auto& p : mesh.nodes) p += by;
  return mesh;
}

// Eyes in front of the head, teeth inside the mouth, a nail beyond each hand's furthest node:
// closed pieces that are not the skin (proportions of the stature H).
std::vector<NamedMesh> WithPieces(const Mesh& skin) {
  const Extent e = ExtentOf(skin);
  const double h = e.Height();
  const double eye_z = e.hi.z() - 0.065 * h;
  double front = -std::numeric_limits<double>::infinity();
  const double centre_y = 0.5 * (e.lo.y() + e.hi.y());
  for (const auto& p : skin.nodes) {
    if (std::abs(p.z() - eye_z) < 0.02 * h && std::abs(p.y() - centre_y) < 0.04 * h)
      front = std::max(front, p.x());
  }
  std::vector<NamedMesh> out = {{"skin", skin}};
  const double r = 0.007 * h;
  Mesh eyes = Moved(EllipsoidMesh(Vector3d::Constant(r), 8),
                    Vector3d(front - 0.6 * r, centre_y + 0.018 * h, eye_z));
  eyes.Append(Moved(EllipsoidMesh(Vector3d::Constant(r), 8),
                    Vector3d(front - 0.6 * r, centre_y - 0.018 * h, eye_z)));
  out.push_back({"eyes", eyes});
  out.push_back({"teeth", Moved(EllipsoidMesh(Vector3d(0.008, 0.014, 0.005) * h, 8),
                                Vector3d(front - 0.02 * h, centre_y, eye_z - 0.04 * h))});
  Mesh nails;
  for (double side : {-1.0, 1.0}) {
    const auto tip = std::max_element(
        skin.nodes.begin(), skin.nodes.end(),
        [&](const Vector3d& a, const Vector3d& b) { return side * a.y() < side * b.y(); });
    nails.Append(Moved(EllipsoidMesh(Vector3d(0.004, 0.002, 0.004) * h, 6),
                       *tip + Vector3d(0, side * 0.002 * h, 0)));
  }
  out.push_back({"nails", nails});
  return out;
}

// The skin as two parts meeting at a seam around the neck, each with its own copy of the
// seam's nodes (a head exported as its own object).
std::vector<NamedMesh> SplitSkin(const Mesh& skin) {
  const Extent e = ExtentOf(skin);
  const double neck = e.lo.z() + 0.84 * e.Height();
  auto above = [&](const Polygon& p) { return Centroid(skin, p).z() > neck; };
  return {{"body", Filtered(skin, [&](const Polygon& p) { return !above(p); })},
          {"head", Filtered(skin, above)}};
}

// Hair cards: 60 open quads 4 % of the stature long hanging from the crown and the back of the
// head, through the skin.
Mesh HairCards(const Mesh& skin) {
  const Extent e = ExtentOf(skin);
  const double h = e.Height();
  const Vector3d crown(0.5 * (e.lo.x() + e.hi.x()), 0.5 * (e.lo.y() + e.hi.y()), e.hi.z());
  Mesh out;
  for (int i = 0; i < 60; ++i) {
    const double a = 2.0 * std::numbers::pi * i / 60.0;
    const Vector3d root = crown + 0.05 * h * Vector3d(0.8 * std::cos(a), std::sin(a), -0.3);
    const Vector3d across = 0.01 * h * Vector3d(-std::sin(a), std::cos(a), 0.0);
    const Vector3d down(0.0, 0.0, -0.04 * h);
    const int n = static_cast<int>(out.nodes.size());
    out.nodes.insert(out.nodes.end(), {root, root + across, root + across + down, root + down});
    out.polygons.push_back(Polygon::Quad(n, n + 1, n + 2, n + 3));
  }
  out.NumberNodesSequentially();
  return out;
}

// A scan's flaws: every 50th face repeated, every 37th wound the other way, and a degenerate
// triangle (two corners the same node) after every 61st.
Mesh Dirty(const Mesh& mesh) {
  Mesh out = mesh;
  out.polygons.clear();
  for (std::size_t i = 0; i < mesh.polygons.size(); ++i) {
    Polygon p = mesh.polygons[i];
    if (i % 37 == 0) std::reverse(p.nodes.begin(), p.nodes.begin() + p.size);
    if (p.size == 3) p.nodes[3] = p.nodes[2];
    out.polygons.push_back(p);
    if (i % 50 == 0) out.polygons.push_back(p);
    if (i % 61 == 0) out.polygons.push_back(Polygon::Triangle(p.nodes[0], p.nodes[1], p.nodes[1]));
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Pose.

// Rotates the nodes `select` accepts by weight(p) * angle about `axis` through `centre`.
template <typename Select, typename Weight>
void Bend(Mesh& mesh, const Vector3d& centre, const Vector3d& axis, double angle_deg, Select select,
          Weight weight) {
  for (auto& p : mesh.nodes) {
    if (!select(p)) continue;
    const double w = weight(p);
    if (w <= 0.0) continue;
    p = centre + Eigen::AngleAxisd(w * angle_deg * std::numbers::pi / 180.0, axis) * (p - centre);
  }
}

// Knees flexed 10 deg (the shank back) about the leg's middle at 0.285 of the stature (Winter's
// knee height), elbows 12 deg (the forearm forward) at 0.42 of the way from the armpit to the
// fingertip, each blended over a band of 4 % of the stature: found from the shape alone.
Mesh Flexed(Mesh mesh) {
  const Extent e = ExtentOf(mesh);
  const double h = e.Height();
  const double centre_y = 0.5 * (e.lo.y() + e.hi.y());
  for (double side : {-1.0, 1.0}) {
    auto leg = [&](const Vector3d& p) {
      return side * (p.y() - centre_y) > 0.0 && p.z() < e.lo.z() + 0.42 * h;
    };
    const double knee_z = e.lo.z() + 0.285 * h;
    Vector3d knee = Vector3d::Zero();
    int n = 0;
    for (const auto& p : mesh.nodes) {
      if (leg(p) && std::abs(p.z() - knee_z) < 0.01 * h) knee += p, ++n;
    }
    if (n == 0) continue;
    knee /= n;
    Bend(mesh, knee, Vector3d::UnitY(), 10.0, leg,
         [&](const Vector3d& p) { return Smoothstep((knee.z() - p.z()) / (0.04 * h) + 0.5); });
    // The arm: nodes beyond the shoulders, above the hips.
    auto arm = [&](const Vector3d& p) {
      return side * (p.y() - centre_y) > 0.16 * h && p.z() > e.lo.z() + 0.45 * h;
    };
    Vector3d armpit = Vector3d::Zero(), tip = Vector3d::Zero();
    double furthest = -1.0;
    n = 0;
    for (const auto& p : mesh.nodes) {
      if (!arm(p)) continue;
      const double lateral = side * (p.y() - centre_y);
      if (lateral < 0.18 * h) armpit += p, ++n;
      if (lateral > furthest) furthest = lateral, tip = p;
    }
    if (n == 0) continue;
    armpit /= n;
    const Vector3d along = (tip - armpit).normalized();
    const Vector3d elbow_guess = armpit + 0.42 * (tip - armpit);
    Vector3d elbow = Vector3d::Zero();
    n = 0;
    for (const auto& p : mesh.nodes) {
      if (arm(p) && std::abs((p - elbow_guess).dot(along)) < 0.01 * h) elbow += p, ++n;
    }
    if (n == 0) continue;
    elbow /= n;
    const Vector3d axis = along.cross(Vector3d::UnitX()).normalized();
    Bend(mesh, elbow, axis, 12.0, arm,
         [&](const Vector3d& p) { return Smoothstep((p - elbow).dot(along) / (0.04 * h) + 0.5); });
  }
  return mesh;
}

// ---------------------------------------------------------------------------------------------
// Frames and writers.

Vector3d AxisVector(const std::string& name) {
  Vector3d v = Vector3d::Zero();
  v[name.back() - 'x'] = name.front() == '-' ? -1.0 : 1.0;
  return v;
}

// file_from_scan: the body's front, left and up onto the named file axes (a reflection when
// mirrored: the body's left at the file's right).
Matrix3d FileFromScan(const WildFrame& frame) {
  const Vector3d front = AxisVector(frame.front), up = AxisVector(frame.up);
  Matrix3d m;
  m.col(0) = front;
  m.col(1) = (frame.mirrored ? -1.0 : 1.0) * up.cross(front);
  m.col(2) = up;
  return m;
}

// File units per metre; "game": the body 5.1 units tall.
double UnitsPerMetre(const std::string& units, double stature) {
  if (units == "game") return 5.1 / stature;
  return 1.0 / MetresPerLengthUnit(units).value();
}

std::string Number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string FormatObjParts(const std::vector<NamedMesh>& parts) {
  std::string out = "# made by tests/app/wild_corpus.cc\n";
  int offset = 1;
  for (const NamedMesh& part : parts) {
    out += "o " + part.name + "\ng " + part.name + "\n";
    for (const auto& p : part.mesh.nodes)
      out += "v " + Number(p.x()) + " " + Number(p.y()) + " " + Number(p.z()) + "\n";
    for (const Polygon& poly : part.mesh.polygons) {
      out += "f";
      for (int k = 0; k < poly.size; ++k) out += " " + std::to_string(poly.nodes[k] + offset);
      out += "\n";
    }
    offset += static_cast<int>(part.mesh.nodes.size());
  }
  return out;
}

// Collada 1.4.1: one geometry and node per part, polylists, the unit and up axis declared
// (Collada has no negative up axis: -y is written as Y_UP, the body then upside down).
std::string FormatDae(const std::vector<NamedMesh>& parts, double metres_per_unit,
                      const std::string& up) {
  const char axis = up.back();
  const std::string up_axis = axis == 'x' ? "X_UP" : axis == 'y' ? "Y_UP" : "Z_UP";
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    << "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
    << "<asset><unit name=\"unit\" meter=\"" << Number(metres_per_unit) << "\"/><up_axis>"
    << up_axis << "</up_axis></asset>\n<library_geometries>\n";
  for (const NamedMesh& part : parts) {
    const std::string& n = part.name;
    s << "<geometry id=\"" << n << "-mesh\" name=\"" << n << "\"><mesh>\n<source id=\"" << n
      << "-pos\"><float_array id=\"" << n << "-pos-array\" count=\"" << 3 * part.mesh.nodes.size()
      << "\">";
    for (const auto& p : part.mesh.nodes)
      s << Number(p.x()) << " " << Number(p.y()) << " " << Number(p.z()) << " ";
    s << "</float_array><technique_common><accessor source=\"#" << n << "-pos-array\" count=\""
      << part.mesh.nodes.size()
      << "\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" "
         "type=\"float\"/><param name=\"Z\" type=\"float\"/></accessor></technique_common>"
         "</source>\n<vertices id=\""
      << n << "-vtx\"><input semantic=\"POSITION\" source=\"#" << n << "-pos\"/></vertices>\n"
      << "<polylist count=\"" << part.mesh.polygons.size()
      << "\"><input semantic=\"VERTEX\" source=\"#" << n << "-vtx\" offset=\"0\"/><vcount>";
    for (const Polygon& p : part.mesh.polygons) s << p.size << " ";
    s << "</vcount><p>";
    for (const Polygon& p : part.mesh.polygons) {
      for (int k = 0; k < p.size; ++k) s << p.nodes[k] << " ";
    }
    s << "</p></polylist>\n</mesh></geometry>\n";
  }
  s << "</library_geometries>\n<library_visual_scenes><visual_scene id=\"scene\" "
       "name=\"scene\">\n";
  for (const NamedMesh& part : parts) {
    s << "<node id=\"" << part.name << "\" name=\"" << part.name
      << "\" type=\"NODE\"><instance_geometry url=\"#" << part.name << "-mesh\"/></node>\n";
  }
  s << "</visual_scene></library_visual_scenes>\n<scene><instance_visual_scene "
       "url=\"#scene\"/></scene>\n</COLLADA>\n";
  return s.str();
}

void WriteParts(const std::string& path, WildFormat format, const std::vector<NamedMesh>& parts,
                double metres_per_unit, const std::string& up) {
  switch (format) {
    case WildFormat::kObj:
      WriteText(path, FormatObjParts(parts));
      return;
    case WildFormat::kPly: {
      Mesh all;
      for (const NamedMesh& part : parts) all.Append(part.mesh);
      WritePlyFile(path, all);
      return;
    }
    case WildFormat::kDae:
      WriteText(path, FormatDae(parts, metres_per_unit, up));
      return;
    case WildFormat::kStl:
    case WildFormat::kStlAscii: {
      Mesh all;
      for (const NamedMesh& part : parts) all.Append(part.mesh);
      WriteBytes(path, format == WildFormat::kStl ? FormatBinaryStl(all) : FormatAsciiStl(all));
      return;
    }
    case WildFormat::k3mf: {
      // The unit a 3MF states is not read (Assimp 5.2 passes none on): "millimeter", the
      // default, stands for any; a variant in other units is as a file mislabelled.
      Mesh all;
      for (const NamedMesh& part : parts) all.Append(part.mesh);
      WriteBytes(path, Format3mf(all));
      return;
    }
    case WildFormat::kGlb: {
      // The writer turns scan axes into glTF's (y, z, x): hand it the file's coordinates
      // turned back, so the file holds them as they are.
      std::vector<Mesh> meshes;
      for (const NamedMesh& part : parts)
        meshes.push_back(Transformed(part.mesh, GltfFromScan().transpose()));
      GltfAnimation glb;
      glb.joints.push_back(
          {"root", -1, {Eigen::Quaterniond::Identity()}, {Eigen::Vector3d::Zero()}});
      for (std::size_t i = 0; i < parts.size(); ++i)
        glb.parts.push_back({parts[i].name, &meshes[i], 0});
      glb.times_s = {0.0};
      WriteAnimatedGlb(path, glb);
      return;
    }
  }
}

std::string FrameName(const WildFrame& f) {
  std::string s = f.units + ".up" + f.up + ".front" + f.front;
  if (f.mirrored) s += ".mirrored";
  if (f.yaw_deg != 0.0) s += ".yaw" + Number(f.yaw_deg);
  if (!f.offset.isZero()) s += ".offset";
  return s;
}

}  // namespace

std::string WildVariant::Name() const {
  std::string s = std::string(SourceName(source)) + "." + FrameName(frame);
  if (topology != WildTopology::kAsIs) s += std::string(".") + TopologyName(topology);
  if (pose == WildPose::kFlexed) s += ".flexed";
  if (pose == WildPose::kTPose) s += ".tpose";
  if (refusal == WildRefusal::kOpenShell) s += ".open_shell";
  if (refusal == WildRefusal::kDress) s += ".dress";
  return s + "." + FormatExtension(format);
}

bool WildVariant::ExpectRefusal() const {
  return refusal != WildRefusal::kNone || frame.units == "game";
}

const Mesh& WildSourceBody(WildSource source) {
  static std::map<WildSource, Mesh> cache;
  auto it = cache.find(source);
  if (it == cache.end()) it = cache.emplace(source, LoadSource(source)).first;
  return it->second;
}

bool WildSourceAvailable(WildSource source) { return !WildSourceBody(source).nodes.empty(); }

std::string WriteWildVariant(const WildVariant& v, const std::string& dir) {
  Mesh body = WildSourceBody(v.source);
  if (v.pose == WildPose::kTPose && v.source == WildSource::kGlb) {
    body = Welded(Transformed(GlbSkinnedPose(SharedDataPath("bodies/male_base_mesh.glb"), 40.0),
                              ScanFromGlbAxes()));
  }
  if (v.pose == WildPose::kFlexed) body = Flexed(body);
  const Extent e = ExtentOf(body);
  std::vector<NamedMesh> parts;
  switch (v.refusal) {
    case WildRefusal::kOpenShell: {
      const double middle = 0.5 * (e.lo.x() + e.hi.x());  // the back half alone
      body = Filtered(body, [&](const Polygon& p) { return Centroid(body, p).x() < middle; });
      break;
    }
    case WildRefusal::kDress: {
      // A statue in a dress: one closed blob the body's size, no two legs.
      const double h = e.Height();
      body = Moved(
          EllipsoidMesh(Vector3d(0.11 * h, 0.17 * h, 0.5 * h), 32),
          Vector3d(0.5 * (e.lo.x() + e.hi.x()), 0.5 * (e.lo.y() + e.hi.y()), e.lo.z() + 0.5 * h));
      break;
    }
    case WildRefusal::kNone:
      break;
  }
  switch (v.topology) {
    case WildTopology::kAsIs:
      parts = {{"body", body}};
      break;
    case WildTopology::kTriangulated:
      parts = {{"body", Triangulated(body)}};
      break;
    case WildTopology::kUnweldedSeams:
      parts = {{"body", UnweldedSeams(body)}};
      break;
    case WildTopology::kDecimated:
      parts = {{"body", Decimated(body)}};
      break;
    case WildTopology::kClustered:
      parts = {{"body", ClusterDecimated(body)}};
      break;
    case WildTopology::kSubdivided:
      parts = {{"body", Subdivided(body)}};
      break;
    case WildTopology::kWithPieces:
      parts = WithPieces(body);
      break;
    case WildTopology::kSplitSkin:
      parts = SplitSkin(body);
      break;
    case WildTopology::kHairCards:
      parts = {{"body", body}, {"hair", HairCards(body)}};
      break;
    case WildTopology::kDirty:
      parts = {{"body", Dirty(body)}};
      break;
  }
  const double units_per_metre = UnitsPerMetre(v.frame.units, e.Height());
  const Matrix3d file_from_scan =
      FileFromScan(v.frame) *
      Eigen::AngleAxisd(v.frame.yaw_deg * std::numbers::pi / 180.0, Vector3d::UnitZ())
          .toRotationMatrix();
  for (NamedMesh& part : parts) {
    part.mesh = Transformed(Moved(part.mesh, v.frame.offset), file_from_scan, units_per_metre);
  }
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/" + v.Name();
  // Game units are a unit nobody states: Collada's <unit> then says metres.
  WriteParts(path, v.format, parts, v.frame.units == "game" ? 1.0 : 1.0 / units_per_metre,
             v.frame.up);
  return path;
}

namespace {

// Each joint edge: exactly one loop of each of its two segment files at the same centroid,
// node for node (what ExpectSharedLoops asserts, as a verdict).
bool LoopsShared(const MannequinSegments& segments, const ScanJoints& scan) {
  for (int j = 0; j < kJointCount; ++j) {
    const auto loops = JointLoops(segments, j, scan.centroid[j]);
    if (loops[0].count != 1 || loops[1].count != 1) return false;
    if (loops[0].nodes != loops[1].nodes || loops[0].nodes.empty()) return false;
  }
  return true;
}

void Judge(const std::string& out, WildOutcome& o) {
  MannequinSegments segments;
  ScanJoints scan;
  try {
    segments = ReadMannequinDirectory(out);
    scan = FindScanJoints(segments);
  } catch (const std::exception& e) {
    o.problems.push_back(std::string("align's check refuses the output: ") + e.what());
    return;
  }
  o.loaded = true;
  o.stature = scan.stature;
  if (scan.stature < 1.4 || scan.stature > 2.1) {
    o.problems.push_back("stature " + Number(scan.stature) + " m outside 1.4-2.1");
  }
  o.feet_forward = true;
  for (int side = 0; side < kSideCount; ++side) {
    const Mesh foot = segments[kFootSegments[side]].WorldMesh();
    Vector3d mean = Vector3d::Zero();
    for (const Vector3d& p : foot.nodes) mean += p;
    mean /= static_cast<double>(foot.nodes.size());
    o.feet_forward &= mean.x() > scan.centroid[kAnkleJoints[side]].x();
  }
  if (!o.feet_forward) o.problems.push_back("a foot does not point +x");
  // Left of the body's middle (the mean of its joints: a scan may lie far from the origin).
  double middle = 0.0;
  for (const auto& c : scan.centroid) middle += c.y() / kJointCount;
  o.left_at_plus_y = true;
  for (int j = 0; j < kJointCount; ++j) {
    const std::string name(kJoints[j].name);
    if (name.starts_with("left_")) o.left_at_plus_y &= scan.centroid[j].y() > middle;
    if (name.starts_with("right_")) o.left_at_plus_y &= scan.centroid[j].y() < middle;
  }
  if (!o.left_at_plus_y) o.problems.push_back("left joints not all at +y");
  o.loops_shared = LoopsShared(segments, scan);
  if (!o.loops_shared) o.problems.push_back("a joint edge is not one loop shared by two segments");
}

}  // namespace

WildOutcome RunWildVariant(const WildVariant& v, const std::string& dir, bool align,
                           bool round_trip) {
  WildOutcome o;
  const std::string path = WriteWildVariant(v, dir);
  const std::string out = dir + "/" + v.Name() + ".out";
  std::filesystem::remove_all(out);
  const auto start = std::chrono::steady_clock::now();
  const CliResult r = RunCli({"segment", "--mesh", path, "--out", out});
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.exit_code = r.exit_code;
  o.err = r.err;
  o.stderr_lines = static_cast<int>(std::count(r.err.begin(), r.err.end(), '\n'));
  if (v.ExpectRefusal()) {
    o.first_line = r.err.substr(0, r.err.find('\n'));
    if (r.exit_code != 2)
      o.problems.push_back("not refused (exit " + std::to_string(r.exit_code) + ")");
    if (r.exit_code == 2 && o.stderr_lines != 1)
      o.problems.push_back("refusal in " + std::to_string(o.stderr_lines) + " lines");
    if (o.seconds >= 1.0) o.problems.push_back("refusal took " + Number(o.seconds) + " s");
    if (std::filesystem::exists(out)) o.problems.push_back("a refusal wrote " + out);
    return o;
  }
  if (r.exit_code != 0) {
    // The last line of a refusal is the Error; the first says what went before.
    std::string err = r.err;
    while (!err.empty() && err.back() == '\n') err.pop_back();
    o.first_line = err.substr(err.rfind('\n') == std::string::npos ? 0 : err.rfind('\n') + 1);
    o.problems.push_back("segment exit " + std::to_string(r.exit_code) + ": " + o.first_line);
    return o;
  }
  Judge(out, o);
  if (align && o.loaded) {
    const std::string bvh = SharedDataPath("cmu/131_01.bvh");
    const CliResult a =
        RunCli({"align", "--mannequin", out, "--targets", bvh, "--map", "cmu", "--frame", "0",
                "--out", out + ".aligned", "--report", out + ".align.json"});
    if (a.exit_code != 0) {
      o.problems.push_back("align exit " + std::to_string(a.exit_code) + ": " + a.err);
    } else {
      o.rms_m = nlohmann::json::parse(ReadTextFile(out + ".align.json"))["rms"].get<double>();
      if (*o.rms_m > 0.005) o.problems.push_back("align RMS " + Number(*o.rms_m) + " m > 5 mm");
    }
  }
  if (round_trip && o.loaded) {
    // landmarks -> (an edit) -> segment --landmarks: the file segment reads back gives a
    // mannequin as usable, of the same stature.
    const std::string yaml = out + ".landmarks.yaml", again = out + ".again";
    const CliResult l = RunCli({"landmarks", "--mesh", path, "--out", yaml});
    const CliResult s =
        l.exit_code == 0 ? RunCli({"segment", "--mesh", path, "--landmarks", yaml, "--out", again})
                         : l;
    WildOutcome second;
    if (s.exit_code == 0) Judge(again, second);
    if (s.exit_code != 0) {
      second.problems.push_back("exit " + std::to_string(s.exit_code) + ": " + s.err);
    } else if (std::abs(second.stature - o.stature) > 1e-3) {
      second.problems.push_back("stature " + Number(second.stature) + " m, not " +
                                Number(o.stature));
    }
    for (const auto& p : second.problems) o.problems.push_back("round trip: " + p);
  }
  if (!o.problems.empty()) o.first_line = o.problems.front();
  return o;
}

namespace {

constexpr WildSource kSources[] = {WildSource::kSynthetic, WildSource::kSmpl,
                                   WildSource::kMakeHuman, WildSource::kGlb};
constexpr WildFormat kFormats[] = {WildFormat::kObj, WildFormat::kPly, WildFormat::kGlb,
                                   WildFormat::kDae, WildFormat::kStl, WildFormat::kStlAscii,
                                   WildFormat::k3mf};

// The frames a real file is in, each one change from the base (metres, +Y up, +Z front).
std::vector<WildFrame> Frames() {
  std::vector<WildFrame> out;
  for (const char* units : {"m", "cm", "mm", "in", "game"}) out.push_back({units, "y", "z"});
  for (auto [up, front] :
       {std::pair{"z", "x"}, std::pair{"z", "-y"}, std::pair{"z", "y"}, std::pair{"y", "-z"},
        std::pair{"y", "x"}, std::pair{"y", "-x"}, std::pair{"-y", "z"}, std::pair{"z", "-x"}})
    out.push_back({"m", up, front});
  out.push_back({"m", "y", "z", true});
  out.push_back({"cm", "z", "-y", true});
  out.push_back({"m", "y", "z", false, 20.0});
  out.push_back({"m", "z", "x", false, -30.0});
  out.push_back({"mm", "z", "x", false, 0.0, Vector3d(2.5, -4.0, 0.8)});
  return out;
}

}  // namespace

std::vector<WildVariant> WildCrossProduct() {
  std::vector<WildVariant> out;
  for (WildSource source : kSources) {
    for (WildFormat format : kFormats) {
      for (const WildFrame& frame : Frames()) out.push_back({source, frame, {}, {}, format});
      for (WildTopology t :
           {WildTopology::kTriangulated, WildTopology::kUnweldedSeams, WildTopology::kDecimated,
            WildTopology::kClustered, WildTopology::kSubdivided, WildTopology::kWithPieces,
            WildTopology::kSplitSkin, WildTopology::kHairCards, WildTopology::kDirty})
        out.push_back({source, {}, t, {}, format});
      out.push_back({source, {}, {}, WildPose::kFlexed, format});
      if (source == WildSource::kGlb) out.push_back({source, {}, {}, WildPose::kTPose, format});
      out.push_back({source, {}, {}, {}, format, WildRefusal::kOpenShell});
      out.push_back({source, {}, {}, {}, format, WildRefusal::kDress});
    }
    // Changes together (a frame, a topology, a pose, a format each), as files combine them.
    const std::vector<WildFrame> frames = Frames();
    constexpr WildTopology kTopologies[] = {
        WildTopology::kAsIs,      WildTopology::kTriangulated, WildTopology::kUnweldedSeams,
        WildTopology::kDecimated, WildTopology::kSubdivided,   WildTopology::kWithPieces,
        WildTopology::kSplitSkin};
    const int s = static_cast<int>(source);
    for (int i = 0; i < 12; ++i) {
      const WildPose pose = i % 3 == 0                   ? WildPose::kAsIs
                            : i % 3 == 1                 ? WildPose::kFlexed
                            : source == WildSource::kGlb ? WildPose::kTPose
                                                         : WildPose::kFlexed;
      out.push_back({source, frames[(7 * i + 3 * s) % frames.size()],
                     kTopologies[(5 * i + s) % std::size(kTopologies)], pose,
                     kFormats[(i + s) % std::size(kFormats)]});
    }
  }
  return out;
}

std::vector<WildVariant> WildSample() {
  using F = WildFrame;
  return {
      {WildSource::kSynthetic,
       F{"in", "z", "-y"},
       WildTopology::kUnweldedSeams,
       {},
       WildFormat::kGlb},
      {WildSource::kSynthetic,
       F{"mm", "y", "-x", true},
       WildTopology::kWithPieces,
       {},
       WildFormat::kObj},
      {WildSource::kGlb, F{"cm", "y", "-z"}, {}, WildPose::kTPose, WildFormat::kObj},
      {WildSource::kGlb, F{"m", "z", "x"}, WildTopology::kSplitSkin, WildPose::kFlexed,
       WildFormat::kDae},
      {WildSource::kSmpl, F{"m", "z", "y"}, WildTopology::kDecimated, {}, WildFormat::kPly},
      {WildSource::kMakeHuman, F{"cm", "-y", "z"}, WildTopology::kDecimated, {}, WildFormat::kObj},
      {WildSource::kSmpl, F{}, {}, {}, WildFormat::kObj, WildRefusal::kOpenShell},
      {WildSource::kSynthetic, F{"cm", "z", "x"}, WildTopology::kDirty, {}, WildFormat::kPly},
      {WildSource::kGlb, F{"game", "z", "x"}, {}, {}, WildFormat::kPly},
  };
}

}  // namespace mannequin::testing
