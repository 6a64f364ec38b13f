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

}  // namespace

void GltfExportOptions::Check() const {
  if (!(std::isfinite(fps) && fps > 0))
    throw Error(ErrorLocation{"", 0, "fps"}, "must be a finite number above 0");
}

std::string FormatAnimatedGlb(const std::vector<GltfAnimatedNode>& nodes,
                              const GltfExportOptions& options) {
  options.Check();
  if (nodes.empty()) throw Error("glTF export: no meshes to write");
  const std::size_t keyframes = nodes.front().rotations.size();
  for (const auto& node : nodes) {
    assert(node.mesh != nullptr);
    if (node.rotations.size() != keyframes || node.translations.size() != keyframes ||
        keyframes == 0) {
      throw Error("glTF export: node " + node.name +
                  " has a different number of keyframes than the others");
    }
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "mannequin";
  model.buffers.resize(1);
  tinygltf::Scene scene;
  scene.name = "mannequin";

  // Keyframe times, shared by every sampler.
  std::vector<float> times(keyframes);
  for (std::size_t k = 0; k < keyframes; ++k) times[k] = static_cast<float>(k / options.fps);
  const int time_accessor =
      AddFloatAccessor(model, times, 1, TINYGLTF_TYPE_SCALAR, 0, /*with_bounds=*/true);
  tinygltf::Animation animation;
  animation.name = options.animation_name;

  for (const auto& node_in : nodes) {
    const Mesh& mesh = *node_in.mesh;
    std::vector<float> positions;
    positions.reserve(mesh.nodes.size() * 3);
    for (const auto& p : mesh.nodes) {
      for (int c = 0; c < 3; ++c) positions.push_back(static_cast<float>(p[c]));
    }
    std::vector<std::uint32_t> indices;
    indices.reserve(mesh.polygons.size() * 6);
    for (const auto& polygon : mesh.polygons) {
      const auto& n = polygon.nodes;
      indices.insert(indices.end(),
                     {std::uint32_t(n[0]), std::uint32_t(n[1]), std::uint32_t(n[2])});
      if (polygon.size == 4)
        indices.insert(indices.end(),
                       {std::uint32_t(n[0]), std::uint32_t(n[2]), std::uint32_t(n[3])});
    }

    tinygltf::Material material;
    material.name = node_in.name;
    material.pbrMetallicRoughness.baseColorFactor.assign(node_in.base_colour.begin(),
                                                         node_in.base_colour.end());
    material.pbrMetallicRoughness.metallicFactor = 0.0;
    material.pbrMetallicRoughness.roughnessFactor = 0.8;
    material.doubleSided = true;  // segments are open at their edges: show the inside too
    model.materials.push_back(material);

    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = static_cast<int>(model.materials.size()) - 1;
    if (!positions.empty()) {
      primitive.attributes["POSITION"] = AddFloatAccessor(model, positions, 3, TINYGLTF_TYPE_VEC3,
                                                          kArrayBuffer, /*with_bounds=*/true);
    }
    if (!indices.empty()) {
      const int view = AddView(model, indices.data(), indices.size() * sizeof(std::uint32_t),
                               kElementArrayBuffer);
      primitive.indices = AddAccessor(model, view, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT,
                                      indices.size(), TINYGLTF_TYPE_SCALAR);
    }
    tinygltf::Mesh gltf_mesh;
    gltf_mesh.name = node_in.name;
    if (!positions.empty()) gltf_mesh.primitives.push_back(primitive);

    // Keyframes: quaternions (x, y, z, w) with continuous sign, translations.
    std::vector<float> rotations, translations;
    rotations.reserve(keyframes * 4);
    translations.reserve(keyframes * 3);
    Eigen::Quaterniond previous = Eigen::Quaterniond::Identity();
    for (std::size_t k = 0; k < keyframes; ++k) {
      Eigen::Quaterniond q = node_in.rotations[k].normalized();
      if (k > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();
      previous = q;
      rotations.insert(rotations.end(), {float(q.x()), float(q.y()), float(q.z()), float(q.w())});
      const Eigen::Vector3d& t = node_in.translations[k];
      translations.insert(translations.end(), {float(t.x()), float(t.y()), float(t.z())});
    }

    tinygltf::Node node;
    node.name = node_in.name;
    if (!gltf_mesh.primitives.empty()) {
      model.meshes.push_back(gltf_mesh);
      node.mesh = static_cast<int>(model.meshes.size()) - 1;
    }
    node.rotation.assign(rotations.begin(), rotations.begin() + 4);
    node.translation.assign(translations.begin(), translations.begin() + 3);
    model.nodes.push_back(node);
    const int node_index = static_cast<int>(model.nodes.size()) - 1;
    scene.nodes.push_back(node_index);

    const int rotation_accessor =
        AddFloatAccessor(model, rotations, 4, TINYGLTF_TYPE_VEC4, 0, /*with_bounds=*/false);
    const int translation_accessor =
        AddFloatAccessor(model, translations, 3, TINYGLTF_TYPE_VEC3, 0, /*with_bounds=*/false);
    for (const auto& [accessor, path] : {std::pair{rotation_accessor, "rotation"},
                                         std::pair{translation_accessor, "translation"}}) {
      tinygltf::AnimationSampler sampler;
      sampler.input = time_accessor;
      sampler.output = accessor;
      sampler.interpolation = "LINEAR";
      animation.samplers.push_back(sampler);
      tinygltf::AnimationChannel channel;
      channel.sampler = static_cast<int>(animation.samplers.size()) - 1;
      channel.target_node = node_index;
      channel.target_path = path;
      animation.channels.push_back(channel);
    }
  }
  model.animations.push_back(animation);
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/false, /*writeBinary=*/true))
    throw Error("glTF export: the writer failed");
  return out.str();
}

void WriteAnimatedGlb(const std::string& path, const std::vector<GltfAnimatedNode>& nodes,
                      const GltfExportOptions& options) {
  const std::string bytes = FormatAnimatedGlb(nodes, options);
  WriteStringAtomically(path, bytes);
}

}  // namespace mannequin
