#include "io/mesh/gltf.h"

#include <tiny_gltf.h>

#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "io/atomic_file.h"

namespace mannequin {
namespace {

constexpr int kArrayBuffer = 34962;         // GL ARRAY_BUFFER
constexpr int kElementArrayBuffer = 34963;  // GL ELEMENT_ARRAY_BUFFER

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// Appends raw bytes to the one buffer (4-byte aligned, as every accessor here is 4-byte
// typed) and returns the index of a new buffer view over them.
int AddView(tinygltf::Model& model, const void* data, std::size_t bytes, int target) {
  auto& buffer = model.buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  if (target != 0) view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int AddAccessor(tinygltf::Model& model, int view, int component, std::size_t count, int type,
                std::vector<double> min = {}, std::vector<double> max = {}) {
  tinygltf::Accessor accessor;
  accessor.bufferView = view;
  accessor.byteOffset = 0;
  accessor.componentType = component;
  accessor.count = count;
  accessor.type = type;
  accessor.minValues = std::move(min);
  accessor.maxValues = std::move(max);
  model.accessors.push_back(accessor);
  return static_cast<int>(model.accessors.size()) - 1;
}

int AddFloatAccessor(tinygltf::Model& model, const std::vector<float>& values, int width, int type,
                     int target, bool with_bounds) {
  const int view = AddView(model, values.data(), values.size() * sizeof(float), target);
  std::vector<double> min, max;
  if (with_bounds) {
    min.assign(width, std::numeric_limits<double>::infinity());
    max.assign(width, -std::numeric_limits<double>::infinity());
    for (std::size_t i = 0; i < values.size(); ++i) {
      min[i % width] = std::min<double>(min[i % width], values[i]);
      max[i % width] = std::max<double>(max[i % width], values[i]);
    }
  }
  return AddAccessor(model, view, TINYGLTF_COMPONENT_TYPE_FLOAT, values.size() / width, type,
                     std::move(min), std::move(max));
}

void Append(std::vector<float>& out, const Vector3d& v) {
  out.insert(out.end(), {float(v.x()), float(v.y()), float(v.z())});
}

// A rigid pose world_from_x in glTF axes.
struct Pose {
  Quaterniond rotation = Quaterniond::Identity();
  Vector3d translation = Vector3d::Zero();
  Pose Inverse() const {
    const Quaterniond inverse = rotation.conjugate();
    return {inverse, -(inverse * translation)};
  }
  Pose operator*(const Pose& other) const {
    return {rotation * other.rotation, rotation * other.translation + translation};
  }
  Vector3d operator*(const Vector3d& p) const { return rotation * p + translation; }
};

// Triangles (quads split along their first diagonal) as indices into the mesh's nodes.
std::vector<std::uint32_t> TriangleIndices(const Mesh& mesh) {
  std::vector<std::uint32_t> indices;
  indices.reserve(mesh.polygons.size() * 6);
  for (const auto& polygon : mesh.polygons) {
    const auto& n = polygon.nodes;
    indices.insert(indices.end(), {std::uint32_t(n[0]), std::uint32_t(n[1]), std::uint32_t(n[2])});
    if (polygon.size == 4)
      indices.insert(indices.end(),
                     {std::uint32_t(n[0]), std::uint32_t(n[2]), std::uint32_t(n[3])});
  }
  return indices;
}

// Vertex normals: n_v = normalize(sum over adjacent triangles of (b - a) x (c - a)), the
// area-weighted mean, in the mesh's winding. A node no triangle uses gets +z (glTF needs unit
// normals on every vertex; it is never drawn).
std::vector<Vector3d> VertexNormals(const Mesh& mesh, const std::vector<std::uint32_t>& indices) {
  std::vector<Vector3d> normals(mesh.nodes.size(), Vector3d::Zero());
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const Vector3d& a = mesh.nodes[indices[t]];
    const Vector3d& b = mesh.nodes[indices[t + 1]];
    const Vector3d& c = mesh.nodes[indices[t + 2]];
    const Vector3d n = (b - a).cross(c - a);
    for (int i = 0; i < 3; ++i) normals[indices[t + i]] += n;
  }
  for (Vector3d& n : normals) {
    const double length = n.norm();
    n = length > 1e-300 ? Vector3d(n / length) : Vector3d::UnitZ();
  }
  return normals;
}

void Validate(const GltfAnimation& animation) {
  if (animation.parts.empty()) throw Error("glTF export: no meshes to write");
  const std::size_t keyframes = animation.times_s.size();
  if (keyframes == 0) throw Error("glTF export: no keyframes");
  for (std::size_t k = 0; k < keyframes; ++k) {
    if (!std::isfinite(animation.times_s[k]) ||
        (k > 0 && animation.times_s[k] <= animation.times_s[k - 1]))
      throw Error("glTF export: keyframe times must be finite and increasing (keyframe " +
                  std::to_string(k) + ")");
  }
  for (std::size_t j = 0; j < animation.joints.size(); ++j) {
    const GltfJoint& joint = animation.joints[j];
    if (joint.rotations.size() != keyframes || joint.translations.size() != keyframes)
      throw Error("glTF export: joint " + joint.name + " has " +
                  std::to_string(joint.rotations.size()) + " keyframes, the clip " +
                  std::to_string(keyframes));
    if (joint.parent < -1 || joint.parent >= static_cast<int>(j))
      throw Error("glTF export: joint " + joint.name + " has a parent that does not precede it");
  }
  for (const GltfPart& part : animation.parts) {
    assert(part.mesh != nullptr);
    if (part.joint < 0 || part.joint >= static_cast<int>(animation.joints.size()))
      throw Error("glTF export: part " + part.name + " names no joint of the clip");
  }
}

int AddMaterial(tinygltf::Model& model, const GltfPart& part) {
  tinygltf::Material material;
  material.name = part.name;
  material.pbrMetallicRoughness.baseColorFactor.assign(part.base_colour.begin(),
                                                       part.base_colour.end());
  material.pbrMetallicRoughness.metallicFactor = 0.0;
  material.pbrMetallicRoughness.roughnessFactor = 0.8;
  material.doubleSided = true;  // segments are open at their edges: show the inside too
  model.materials.push_back(material);
  return static_cast<int>(model.materials.size()) - 1;
}

// A triangle primitive of `mesh` with its nodes and normals moved by `pose` (identity for
// the per-part layout, the bind pose for the skinned one). No primitive for an empty mesh.
bool AddPrimitive(tinygltf::Model& model, const Mesh& mesh, const Pose& pose, int material,
                  tinygltf::Primitive& primitive) {
  const std::vector<std::uint32_t> indices = TriangleIndices(mesh);
  if (mesh.nodes.empty() || indices.empty()) return false;
  const std::vector<Vector3d> normals = VertexNormals(mesh, indices);
  std::vector<float> positions, normal_values;
  positions.reserve(mesh.nodes.size() * 3);
  normal_values.reserve(mesh.nodes.size() * 3);
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    Append(positions, pose * mesh.nodes[i]);
    Append(normal_values, pose.rotation * normals[i]);
  }
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  primitive.material = material;
  primitive.attributes["POSITION"] =
      AddFloatAccessor(model, positions, 3, TINYGLTF_TYPE_VEC3, kArrayBuffer, true);
  primitive.attributes["NORMAL"] =
      AddFloatAccessor(model, normal_values, 3, TINYGLTF_TYPE_VEC3, kArrayBuffer, false);
  const int view =
      AddView(model, indices.data(), indices.size() * sizeof(std::uint32_t), kElementArrayBuffer);
  primitive.indices = AddAccessor(model, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, indices.size(),
                                  TINYGLTF_TYPE_SCALAR);
  return true;
}

// Rotation and translation channels of `node` along `poses` (one per keyframe); the node's
// static transform is the first keyframe.
void AddTrack(tinygltf::Model& model, tinygltf::Animation& animation, int time_accessor, int node,
              const std::vector<Pose>& poses) {
  std::vector<float> rotations, translations;
  rotations.reserve(poses.size() * 4);
  translations.reserve(poses.size() * 3);
  Quaterniond previous = Quaterniond::Identity();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    Quaterniond q = poses[k].rotation.normalized();
    if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();
    previous = q;
    rotations.insert(rotations.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
    Append(translations, poses[k].translation);
  }
  tinygltf::Node& target = model.nodes[node];
  target.rotation.assign(rotations.begin(), rotations.begin() + 4);
  target.translation.assign(translations.begin(), translations.begin() + 3);
  const int rotation_accessor =
      AddFloatAccessor(model, rotations, 4, TINYGLTF_TYPE_VEC4, 0, /*with_bounds=*/false);
  const int translation_accessor =
      AddFloatAccessor(model, translations, 3, TINYGLTF_TYPE_VEC3, 0, /*with_bounds=*/false);
  for (const auto& [accessor, path] :
       {std::pair{rotation_accessor, "rotation"}, std::pair{translation_accessor, "translation"}}) {
    tinygltf::AnimationSampler sampler;
    sampler.input = time_accessor;
    sampler.output = accessor;
    sampler.interpolation = "LINEAR";
    animation.samplers.push_back(sampler);
    tinygltf::AnimationChannel channel;
    channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
    channel.target_node = node;
    channel.target_path = path;
    animation.channels.push_back(channel);
  }
}

int AddNode(tinygltf::Model& model, const std::string& name) {
  tinygltf::Node node;
  node.name = name;
  model.nodes.push_back(node);
  return static_cast<int>(model.nodes.size()) - 1;
}

void AddNodePerPart(tinygltf::Model& model, tinygltf::Scene& scene, tinygltf::Animation& clip,
                    int time_accessor, const GltfAnimation& animation,
                    const std::vector<std::vector<Pose>>& world_from_joint) {
  for (const GltfPart& part : animation.parts) {
    const int node = AddNode(model, part.name);
    tinygltf::Primitive primitive;
    if (AddPrimitive(model, *part.mesh, Pose{}, AddMaterial(model, part), primitive)) {
      tinygltf::Mesh mesh;
      mesh.name = part.name;
      mesh.primitives.push_back(primitive);
      model.meshes.push_back(mesh);
      model.nodes[node].mesh = static_cast<int>(model.meshes.size()) - 1;
    }
    scene.nodes.push_back(node);
    AddTrack(model, clip, time_accessor, node, world_from_joint[part.joint]);
  }
}

void AddSkinned(tinygltf::Model& model, tinygltf::Scene& scene, tinygltf::Animation& clip,
                int time_accessor, const GltfAnimation& animation,
                const std::vector<std::vector<Pose>>& world_from_joint) {
  // Skeleton: one root holding the root joints, so that every joint has a common root.
  const int armature = AddNode(model, "armature");
  scene.nodes.push_back(armature);
  tinygltf::Skin skin;
  skin.name = "mannequin";
  skin.skeleton = armature;
  std::vector<float> inverse_bind;
  const std::size_t keyframes = animation.times_s.size();
  for (std::size_t j = 0; j < animation.joints.size(); ++j) {
    const GltfJoint& joint = animation.joints[j];
    const int node = AddNode(model, joint.name);
    const int parent_node = joint.parent < 0 ? armature : skin.joints[joint.parent];
    model.nodes[parent_node].children.push_back(node);
    skin.joints.push_back(node);
    // Local keyframes: parent_from_joint = world_from_parent^-1 * world_from_joint.
    std::vector<Pose> local(keyframes);
    for (std::size_t k = 0; k < keyframes; ++k) {
      local[k] = joint.parent < 0
                     ? world_from_joint[j][k]
                     : world_from_joint[joint.parent][k].Inverse() * world_from_joint[j][k];
    }
    AddTrack(model, clip, time_accessor, node, local);
    // Inverse bind matrix: joint_from_world at the first keyframe, 4x4 column-major.
    const Pose bind = world_from_joint[j][0].Inverse();
    Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
    m.topLeftCorner<3, 3>() = bind.rotation.toRotationMatrix().cast<float>();
    m.topRightCorner<3, 1>() = bind.translation.cast<float>();
    inverse_bind.insert(inverse_bind.end(), m.data(), m.data() + 16);
  }
  skin.inverseBindMatrices =
      AddFloatAccessor(model, inverse_bind, 16, TINYGLTF_TYPE_MAT4, 0, /*with_bounds=*/false);
  model.skins.push_back(skin);

  // One mesh, one primitive per part in the bind pose (the first keyframe), each vertex
  // weighted 1 to its part's joint.
  tinygltf::Mesh mesh;
  mesh.name = "mannequin";
  for (const GltfPart& part : animation.parts) {
    tinygltf::Primitive primitive;
    if (!AddPrimitive(model, *part.mesh, world_from_joint[part.joint][0], AddMaterial(model, part),
                      primitive))
      continue;
    const std::size_t n = part.mesh->nodes.size();
    std::vector<std::uint16_t> joints(n * 4, 0);
    std::vector<float> weights(n * 4, 0.0f);
    for (std::size_t i = 0; i < n; ++i) {
      joints[4 * i] = static_cast<std::uint16_t>(part.joint);
      weights[4 * i] = 1.0f;
    }
    const int view =
        AddView(model, joints.data(), joints.size() * sizeof(std::uint16_t), kArrayBuffer);
    primitive.attributes["JOINTS_0"] =
        AddAccessor(model, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT, n, TINYGLTF_TYPE_VEC4);
    primitive.attributes["WEIGHTS_0"] =
        AddFloatAccessor(model, weights, 4, TINYGLTF_TYPE_VEC4, kArrayBuffer, false);
    mesh.primitives.push_back(primitive);
  }
  if (mesh.primitives.empty()) throw Error("glTF export: every mesh is empty");
  model.meshes.push_back(mesh);
  const int node = AddNode(model, "mannequin");
  model.nodes[node].mesh = static_cast<int>(model.meshes.size()) - 1;
  model.nodes[node].skin = 0;
  scene.nodes.push_back(node);
}

tinygltf::Value MotionExtrasValue(const GltfMotionExtras& motion) {
  using Object = tinygltf::Value::Object;
  Object floor;
  floor["shift_m"] = tinygltf::Value(motion.floor_shift_m);
  floor["from"] = tinygltf::Value(motion.floor_from);
  Object extras;
  extras["units"] = tinygltf::Value(std::string("m"));
  extras["rate_hz"] = tinygltf::Value(motion.rate_hz);
  extras["first_frame"] = tinygltf::Value(motion.first_frame);
  extras["last_frame"] = tinygltf::Value(motion.last_frame);
  extras["frame_count"] = tinygltf::Value(motion.last_frame - motion.first_frame + 1);
  extras["stride"] = tinygltf::Value(motion.stride);
  extras["floor"] = tinygltf::Value(floor);
  Object root;
  root["mannequin"] = tinygltf::Value(extras);
  return tinygltf::Value(root);
}

}  // namespace

Matrix3d GltfFromScan() {
  Matrix3d m;
  m << 0, 1, 0,  // X_glTF = y_scan (the figure's left)
      0, 0, 1,   // Y_glTF = z_scan (up)
      1, 0, 0;   // Z_glTF = x_scan (the direction the figure faces)
  return m;
}

std::string FormatAnimatedGlb(const GltfAnimation& animation, const GltfExportOptions& options) {
  Validate(animation);
  const std::size_t keyframes = animation.times_s.size();

  // Every joint pose in glTF axes: world'(k) = A world(k), A = gltf_from_scan (applied once).
  const Matrix3d a = GltfFromScan();
  const Quaterniond qa(a);
  std::vector<std::vector<Pose>> world_from_joint(animation.joints.size());
  for (std::size_t j = 0; j < animation.joints.size(); ++j) {
    world_from_joint[j].resize(keyframes);
    for (std::size_t k = 0; k < keyframes; ++k) {
      world_from_joint[j][k] = {qa * animation.joints[j].rotations[k].normalized(),
                                a * animation.joints[j].translations[k]};
    }
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "mannequin";
  model.buffers.resize(1);
  tinygltf::Scene scene;
  scene.name = "mannequin";
  std::vector<float> times(keyframes);
  for (std::size_t k = 0; k < keyframes; ++k) times[k] = static_cast<float>(animation.times_s[k]);
  const int time_accessor =
      AddFloatAccessor(model, times, 1, TINYGLTF_TYPE_SCALAR, 0, /*with_bounds=*/true);
  tinygltf::Animation clip;
  clip.name = options.animation_name;

  if (options.layout == GltfLayout::kSkinned) {
    AddSkinned(model, scene, clip, time_accessor, animation, world_from_joint);
  } else {
    AddNodePerPart(model, scene, clip, time_accessor, animation, world_from_joint);
  }
  model.animations.push_back(clip);
  if (options.motion.rate_hz > 0) scene.extras = MotionExtrasValue(options.motion);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
    throw Error("glTF export: the writer failed");
  return out.str();
}

void WriteAnimatedGlb(const std::string& path, const GltfAnimation& animation,
                      const GltfExportOptions& options) {
  const std::string bytes = FormatAnimatedGlb(animation, options);
  WriteStringAtomically(path, bytes);
}

}  // namespace mannequin
