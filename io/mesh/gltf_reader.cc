#include "io/mesh/gltf_reader.h"

#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/error.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

// Reads elements of one accessor after checking that every byte it names lies in its buffer
// view and buffer (a malformed file must not read past them).
class AccessorReader {
 public:
  AccessorReader(const tinygltf::Model& model, int index, const ErrorLocation& where)
      : where_(where) {
    if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
      Fail("refers to no accessor (" + std::to_string(index) + ")");
    }
    const tinygltf::Accessor& a = model.accessors[index];
    if (a.sparse.isSparse) Fail("sparse accessors are not supported");
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size())) {
      Fail("accessor has no valid buffer view");
    }
    const tinygltf::BufferView& view = model.bufferViews[a.bufferView];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
      Fail("buffer view has no valid buffer");
    }
    const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
    const int component_size = tinygltf::GetComponentSizeInBytes(a.componentType);
    components_ = tinygltf::GetNumComponentsInType(a.type);
    if (component_size <= 0 || components_ <= 0) Fail("unknown component or element type");
    type_ = a.componentType;
    component_size_ = static_cast<std::size_t>(component_size);
    const std::size_t element = component_size_ * static_cast<std::size_t>(components_);
    stride_ = view.byteStride != 0 ? view.byteStride : element;
    count_ = a.count;
    const std::size_t view_end = view.byteOffset + view.byteLength;
    const std::size_t start = view.byteOffset + a.byteOffset;
    if (stride_ < element || view_end > data.size() || view_end < view.byteOffset ||
        start < view.byteOffset) {
      Fail("buffer view runs past its buffer");
    }
    if (count_ > 0 && (count_ - 1 > (view_end - start) / stride_ ||
                       start + (count_ - 1) * stride_ + element > view_end)) {
      Fail("accessor runs past its buffer view");
    }
    base_ = data.data() + start;
  }

  std::size_t count() const { return count_; }
  int components() const { return components_; }
  int component_type() const { return type_; }

  // Component c of element i as a double (integers as stored, not normalised).
  double Get(std::size_t i, int c) const {
    const unsigned char* p = base_ + i * stride_ + static_cast<std::size_t>(c) * component_size_;
    switch (type_) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT:
        return Load<float>(p);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
        return Load<std::uint32_t>(p);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
        return Load<std::uint16_t>(p);
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return Load<std::uint8_t>(p);
      case TINYGLTF_COMPONENT_TYPE_SHORT:
        return Load<std::int16_t>(p);
      case TINYGLTF_COMPONENT_TYPE_BYTE:
        return Load<std::int8_t>(p);
      default:
        Fail("unsupported component type");
    }
  }

  [[noreturn]] void Fail(const std::string& what) const { throw Error(where_, what); }

 private:
  template <typename T>
  static double Load(const unsigned char* p) {
    T v;
    std::memcpy(&v, p, sizeof(T));
    return static_cast<double>(v);
  }

  ErrorLocation where_;
  const unsigned char* base_ = nullptr;
  std::size_t stride_ = 0, count_ = 0, component_size_ = 0;
  int components_ = 0, type_ = 0;
};

// parent_from_node of a glTF node: its matrix (column-major) or T * R * S.
Eigen::Matrix4d LocalTransform(const tinygltf::Node& node) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[static_cast<std::size_t>(c * 4 + r)];
    }
    return m;
  }
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  if (node.translation.size() == 3) {
    t.translate(Eigen::Vector3d(node.translation[0], node.translation[1], node.translation[2]));
  }
  if (node.rotation.size() == 4) {
    Eigen::Quaterniond q(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
    if (q.norm() > 1e-12) t.rotate(q.normalized());
  }
  if (node.scale.size() == 3) t.scale(Eigen::Vector3d(node.scale[0], node.scale[1], node.scale[2]));
  return t.matrix();
}

// world_from_node of every node reachable from the scene's roots (parents first); a node seen
// twice (a cycle or a shared child, both invalid glTF) is an error.
std::map<int, Eigen::Matrix4d> WorldTransforms(const tinygltf::Model& model,
                                               const std::vector<int>& roots,
                                               const std::string& name) {
  std::map<int, Eigen::Matrix4d> world;
  std::vector<std::pair<int, Eigen::Matrix4d>> stack;
  for (int r : roots) stack.emplace_back(r, Eigen::Matrix4d::Identity());
  while (!stack.empty()) {
    auto [n, parent] = stack.back();
    stack.pop_back();
    if (n < 0 || n >= static_cast<int>(model.nodes.size())) {
      throw Error(ErrorLocation{name, 0, "nodes"}, "refers to no node (" + std::to_string(n) + ")");
    }
    if (world.count(n)) {
      throw Error(ErrorLocation{name, 0, "nodes"},
                  "node " + std::to_string(n) + " is reached twice (the node graph is no tree)");
    }
    const Eigen::Matrix4d w = parent * LocalTransform(model.nodes[n]);
    if (!w.allFinite()) {
      throw Error(ErrorLocation{name, 0, "nodes[" + std::to_string(n) + "]"},
                  "transform is not finite");
    }
    world[n] = w;
    for (int c : model.nodes[n].children) stack.emplace_back(c, w);
  }
  return world;
}

std::string NodeName(const tinygltf::Model& model, int n) {
  const std::string& s = model.nodes[static_cast<std::size_t>(n)].name;
  return s.empty() ? "node" + std::to_string(n) : s;
}

// The bind-pose joints of `skin_index` from its inverse bind matrices.
std::vector<SkinJoint> ReadSkin(const tinygltf::Model& model, int skin_index,
                                const std::string& name) {
  const tinygltf::Skin& skin = model.skins[static_cast<std::size_t>(skin_index)];
  const std::string field = "skins[" + std::to_string(skin_index) + "]";
  const ErrorLocation ibm_where{name, 0, field + ".inverseBindMatrices"};
  if (skin.inverseBindMatrices < 0) throw Error(ibm_where, "the skin has no inverse bind matrices");
  const AccessorReader ibm(model, skin.inverseBindMatrices, ibm_where);
  if (ibm.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT || ibm.components() != 16) {
    ibm.Fail("expected a MAT4 FLOAT accessor");
  }
  if (ibm.count() != skin.joints.size()) {
    throw Error(ErrorLocation{name, 0, field}, "expected one inverse bind matrix per joint (" +
                                                   std::to_string(skin.joints.size()) + "), got " +
                                                   std::to_string(ibm.count()));
  }
  std::map<int, int> joint_of_node;
  for (std::size_t i = 0; i < skin.joints.size(); ++i) {
    const int node = skin.joints[i];
    if (node < 0 || node >= static_cast<int>(model.nodes.size())) {
      throw Error(ErrorLocation{name, 0, field + ".joints"}, "joint refers to no node");
    }
    joint_of_node[node] = static_cast<int>(i);
  }
  std::map<int, int> parent_of_node;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    for (int c : model.nodes[n].children) parent_of_node[c] = static_cast<int>(n);
  }
  std::vector<SkinJoint> joints;
  for (std::size_t i = 0; i < skin.joints.size(); ++i) {
    Eigen::Matrix4d m;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m(r, c) = ibm.Get(i, c * 4 + r);
    }
    const Eigen::FullPivLU<Eigen::Matrix4d> lu(m);
    if (!m.allFinite() || !lu.isInvertible()) {
      throw Error(ibm_where,
                  "matrix of joint '" + NodeName(model, skin.joints[i]) + "' is singular");
    }
    SkinJoint joint;
    joint.name = NodeName(model, skin.joints[i]);
    // world_from_joint = inverse(IBM); its translation is the joint centre.
    joint.p_in_mesh = lu.inverse().block<3, 1>(0, 3);
    // Nearest ancestor that is a joint of this skin (bounded walk: a cycle cannot hang).
    int up = skin.joints[i];
    for (std::size_t step = 0; step < model.nodes.size(); ++step) {
      auto p = parent_of_node.find(up);
      if (p == parent_of_node.end()) break;
      up = p->second;
      if (auto j = joint_of_node.find(up); j != joint_of_node.end()) {
        joint.parent = j->second;
        break;
      }
    }
    joints.push_back(joint);
  }
  return joints;
}

// Appends the triangles of one primitive, positions transformed by `world_from_mesh`.
void AppendPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& primitive,
                     const Eigen::Matrix4d& world_from_mesh, const ErrorLocation& where,
                     Mesh& mesh) {
  auto position = primitive.attributes.find("POSITION");
  if (position == primitive.attributes.end()) throw Error(where, "primitive has no POSITION");
  ErrorLocation w = where;
  w.field += ".POSITION";
  const AccessorReader positions(model, position->second, w);
  if (positions.component_type() != TINYGLTF_COMPONENT_TYPE_FLOAT || positions.components() != 3) {
    positions.Fail("expected a VEC3 FLOAT accessor");
  }
  const int first = static_cast<int>(mesh.nodes.size());
  if (positions.count() > static_cast<std::size_t>(std::numeric_limits<int>::max() - first)) {
    positions.Fail("too many vertices");
  }
  for (std::size_t i = 0; i < positions.count(); ++i) {
    const Eigen::Vector4d p(positions.Get(i, 0), positions.Get(i, 1), positions.Get(i, 2), 1.0);
    const Eigen::Vector3d q = (world_from_mesh * p).head<3>();
    if (!q.allFinite()) positions.Fail("vertex " + std::to_string(i) + " is not finite");
    mesh.nodes.push_back(q);
  }
  std::vector<int> index;
  if (primitive.indices >= 0) {
    w.field = where.field + ".indices";
    const AccessorReader indices(model, primitive.indices, w);
    const int t = indices.component_type();
    if (indices.components() != 1 || (t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                      t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                      t != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
      indices.Fail("expected unsigned integer SCALAR indices");
    }
    for (std::size_t i = 0; i < indices.count(); ++i) {
      const double v = indices.Get(i, 0);
      if (v >= static_cast<double>(positions.count())) {
        indices.Fail("index " + std::to_string(static_cast<long long>(v)) +
                     " is outside the primitive's " + std::to_string(positions.count()) +
                     " vertices");
      }
      index.push_back(static_cast<int>(v));
    }
  } else {
    for (std::size_t i = 0; i < positions.count(); ++i) index.push_back(static_cast<int>(i));
  }
  auto add = [&](int a, int b, int c) {
    if (a == b || b == c || a == c) return;  // degenerate (strips use them as joins)
    mesh.polygons.push_back(Polygon::Triangle(first + a, first + b, first + c));
  };
  const std::size_t n = index.size();
  if (primitive.mode == TINYGLTF_MODE_TRIANGLES || primitive.mode == -1) {
    for (std::size_t i = 0; i + 2 < n; i += 3) add(index[i], index[i + 1], index[i + 2]);
  } else if (primitive.mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    // glTF 2.0, 3.7.2.1: triangle i is (i, i+1, i+2) for even i, (i+1, i, i+2) for odd i.
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (i % 2 == 0) add(index[i], index[i + 1], index[i + 2]);
      if (i % 2 == 1) add(index[i + 1], index[i], index[i + 2]);
    }
  } else if (primitive.mode == TINYGLTF_MODE_TRIANGLE_FAN) {
    for (std::size_t i = 1; i + 1 < n; ++i) add(index[i], index[i + 1], index[0]);
  }
}

// `part`: read only the nodes of that name (or whose mesh has it); "" reads every node.
LoadedMesh Convert(const tinygltf::Model& model, const std::string& name,
                   const std::string& warnings, const std::string& part) {
  std::vector<int> roots;
  const int scene = model.defaultScene >= 0 ? model.defaultScene : 0;
  if (scene < static_cast<int>(model.scenes.size())) {
    roots = model.scenes[static_cast<std::size_t>(scene)].nodes;
  } else {
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> child(model.nodes.size(), false);
    for (const auto& n : model.nodes) {
      for (int c : n.children) {
        if (c >= 0 && c < static_cast<int>(child.size())) child[static_cast<std::size_t>(c)] = true;
      }
    }
    for (std::size_t n = 0; n < child.size(); ++n) {
      if (!child[n]) roots.push_back(static_cast<int>(n));
    }
  }
  const std::map<int, Eigen::Matrix4d> world = WorldTransforms(model, roots, name);
  LoadedMesh out;
  int skin_index = -1, skipped = 0;
  std::string part_names;  // the mesh nodes' names, for a --part that matches none
  for (const auto& [n, world_from_node] : world) {
    const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(n)];
    if (node.mesh < 0) continue;
    if (node.mesh >= static_cast<int>(model.meshes.size())) {
      throw Error(ErrorLocation{name, 0, "nodes[" + std::to_string(n) + "].mesh"},
                  "refers to no mesh");
    }
    const std::string& mesh_name = model.meshes[static_cast<std::size_t>(node.mesh)].name;
    if (!part.empty() && node.name != part && mesh_name != part) {
      part_names += (part_names.empty() ? "'" : ", '") + node.name + "'";
      continue;
    }
    if (node.skin >= static_cast<int>(model.skins.size())) {
      throw Error(ErrorLocation{name, 0, "nodes[" + std::to_string(n) + "].skin"},
                  "refers to no skin");
    }
    if (node.skin >= 0 && skin_index < 0) skin_index = node.skin;
    // Skinned: stored positions are the bind pose (header); others: placed by their node.
    const Eigen::Matrix4d world_from_mesh =
        node.skin >= 0 ? Eigen::Matrix4d::Identity() : world_from_node;
    const tinygltf::Mesh& m = model.meshes[static_cast<std::size_t>(node.mesh)];
    for (std::size_t p = 0; p < m.primitives.size(); ++p) {
      const int mode = m.primitives[p].mode;
      if (mode != -1 && mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
          mode != TINYGLTF_MODE_TRIANGLE_FAN) {
        ++skipped;
        continue;
      }
      const ErrorLocation where{
          name, 0,
          "meshes[" + std::to_string(node.mesh) + "].primitives[" + std::to_string(p) + "]"};
      AppendPrimitive(model, m.primitives[p], world_from_mesh, where, out.mesh);
    }
  }
  if (!part.empty() && out.mesh.polygons.empty()) {
    throw Error(ErrorLocation{name, 0, "part"},
                "no mesh node named '" + part + "'; the mesh nodes are " +
                    (part_names.empty() ? std::string("none") : part_names));
  }
  if (skin_index < 0 && !model.skins.empty()) skin_index = 0;
  if (skin_index >= 0) out.skin = ReadSkin(model, skin_index, name);
  out.mesh.NumberNodesSequentially();
  out.frame = DeclaredFrame{"m", "y", "z", "glTF 2.0 (metres, +Y up, +Z front)"};
  if (skipped > 0) {
    out.notes.push_back(name + ": " + std::to_string(skipped) +
                        " point or line primitives were skipped");
  }
  if (!out.skin.empty()) {
    out.notes.push_back(name + ": bind pose of a skin of " + std::to_string(out.skin.size()) +
                        " joints (inverse bind matrices)");
  }
  if (!warnings.empty()) out.notes.push_back(name + ": glTF: " + warnings);
  return out;
}

// Images are not needed for geometry: accept them unread (also keeps fuzzing off stb_image).
bool SkipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int,
               const unsigned char*, int, void*) {
  return true;
}

// tinygltf's own ReadWholeFile sizes its buffer from seekg/tellg, which a directory answers
// with 2^63 - 1: a buffer uri naming a folder then asked for that much memory (found by
// fuzz_mesh_scene). External buffers are read only from regular files, sized by the file system.
// Any existing path, so that ReadRegularFile can say what a folder is.
bool PathExists(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::exists(path, ec);
}

bool ReadRegularFile(std::vector<unsigned char>* out, std::string* err, const std::string& path,
                     void*) {
  std::error_code ec;
  const bool regular = std::filesystem::is_regular_file(path, ec);
  const std::uintmax_t size = regular ? std::filesystem::file_size(path, ec) : 0;
  std::ifstream in(path, std::ios::binary);
  if (!regular || ec || !in) {
    if (err != nullptr) *err += "'" + path + "' is not a readable regular file\n";
    return false;
  }
  out->resize(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) {
    if (err != nullptr) *err += "cannot read '" + path + "'\n";
    return false;
  }
  return true;
}

}  // namespace

LoadedMesh ParseGltfMesh(const std::string& name, const std::string& bytes, bool binary,
                         const std::string& base_dir, const std::string& part) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(&SkipImage, nullptr);
  loader.SetFsCallbacks(tinygltf::FsCallbacks{&PathExists, &tinygltf::ExpandFilePath,
                                              &ReadRegularFile, &tinygltf::WriteWholeFile,
                                              nullptr});
  tinygltf::Model model;
  std::string err, warn;
  const bool ok =
      binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                           reinterpret_cast<const unsigned char*>(bytes.data()),
                                           static_cast<unsigned int>(bytes.size()), base_dir)
             : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(),
                                          static_cast<unsigned int>(bytes.size()), base_dir);
  if (!ok) throw Error(ErrorLocation{name, 0, ""}, "cannot read glTF: " + err);
  return Convert(model, name, warn, part);
}

LoadedMesh ReadGltfMesh(const std::string& path, const std::string& part) {
  const std::filesystem::path p(path);
  std::string ext = p.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ParseGltfMesh(path, ReadTextFile(path), ext != ".gltf", p.parent_path().string(), part);
}

}  // namespace mannequin
