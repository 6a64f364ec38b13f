// An animated .glb read back with tinygltf and posed at a keyframe, as a viewer poses it:
// node transforms (TRS and animation channels through the hierarchy) and, for a skinned mesh,
// joint world * inverse bind * bind position. For tests that check what viewers show.
#pragma once

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

namespace mannequin::testing {

template <typename T>
inline std::vector<T> Read(const tinygltf::Model& model, int accessor_index, int width) {
  const tinygltf::Accessor& accessor = model.accessors.at(accessor_index);
  const tinygltf::BufferView& view = model.bufferViews.at(accessor.bufferView);
  const auto& buffer = model.buffers.at(view.buffer).data;
  std::vector<T> values(accessor.count * width);
  std::memcpy(values.data(), buffer.data() + view.byteOffset + accessor.byteOffset,
              values.size() * sizeof(T));
  return values;
}
inline std::vector<float> ReadFloats(const tinygltf::Model& model, int accessor, int width) {
  EXPECT_EQ(model.accessors.at(accessor).componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  return Read<float>(model, accessor, width);
}

inline tinygltf::Model LoadGlb(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(err.empty()) << err;
  return model;
}

// A node's local transform at keyframe k: its animation channels, else its static TRS.
inline Eigen::Affine3d LocalAt(const tinygltf::Model& model, int node, int k) {
  const tinygltf::Node& n = model.nodes.at(node);
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  if (n.rotation.size() == 4)
    q = Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);
  if (n.translation.size() == 3)
    t = Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]);
  for (const auto& channel : model.animations.at(0).channels) {
    if (channel.target_node != node) continue;
    const auto& sampler = model.animations[0].samplers.at(channel.sampler);
    if (channel.target_path == "rotation") {
      const auto v = ReadFloats(model, sampler.output, 4);
      q = Eigen::Quaterniond(v[4 * k + 3], v[4 * k], v[4 * k + 1], v[4 * k + 2]);
    } else if (channel.target_path == "translation") {
      const auto v = ReadFloats(model, sampler.output, 3);
      t = Eigen::Vector3d(v[3 * k], v[3 * k + 1], v[3 * k + 2]);
    }
  }
  Eigen::Affine3d a = Eigen::Affine3d::Identity();
  a.linear() = q.normalized().toRotationMatrix();
  a.translation() = t;
  return a;
}

// world_from_node at keyframe k through the node hierarchy.
inline Eigen::Affine3d WorldAt(const tinygltf::Model& model, int node, int k) {
  for (std::size_t p = 0; p < model.nodes.size(); ++p) {
    for (int child : model.nodes[p].children)
      if (child == node) return WorldAt(model, static_cast<int>(p), k) * LocalAt(model, node, k);
  }
  return LocalAt(model, node, k);
}

// Every vertex of the scene at keyframe k in glTF world coordinates, primitive by primitive
// (node-per-part: node transform; skinned: joint world * inverse bind * bind position).
// `names` (optional): only the nodes so named (node-per-part: the parts).
inline std::vector<std::vector<Eigen::Vector3d>> PosedVertices(
    const tinygltf::Model& model, int k, const std::vector<std::string>& names = {}) {
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (std::size_t n = 0; n < model.nodes.size(); ++n) {
    const tinygltf::Node& node = model.nodes[n];
    if (node.mesh < 0) continue;
    if (!names.empty() && std::find(names.begin(), names.end(), node.name) == names.end()) continue;
    for (const auto& primitive : model.meshes.at(node.mesh).primitives) {
      const auto positions = ReadFloats(model, primitive.attributes.at("POSITION"), 3);
      std::vector<Eigen::Vector3d> posed(positions.size() / 3);
      for (std::size_t i = 0; i < posed.size(); ++i) {
        const Eigen::Vector3d p(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        if (node.skin < 0) {
          posed[i] = WorldAt(model, static_cast<int>(n), k) * p;
          continue;
        }
        const tinygltf::Skin& skin = model.skins.at(node.skin);
        const auto joints = Read<std::uint16_t>(model, primitive.attributes.at("JOINTS_0"), 4);
        const auto weights = ReadFloats(model, primitive.attributes.at("WEIGHTS_0"), 4);
        const auto inverse_bind = ReadFloats(model, skin.inverseBindMatrices, 16);
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (int c = 0; c < 4; ++c) {
          const float w = weights[4 * i + c];
          if (w == 0) continue;
          const int j = joints[4 * i + c];
          Eigen::Matrix4d m =
              Eigen::Map<const Eigen::Matrix4f>(&inverse_bind[16 * j]).cast<double>();
          const Eigen::Affine3d ibm(m);
          sum += w * (WorldAt(model, skin.joints.at(j), k) * (ibm * p));
        }
        posed[i] = sum;
      }
      out.push_back(std::move(posed));
    }
  }
  return out;
}

// The lowest glTF y over every keyframe of the nodes named (all when empty): the figure's lowest
// point in a viewer, or with {"right_foot", "left_foot"} its lowest sole (node-per-part).
inline double LowestYOverClip(const tinygltf::Model& model,
                              const std::vector<std::string>& names = {}) {
  double lowest = 1e300;
  const int keyframes =
      static_cast<int>(model.accessors.at(model.animations.at(0).samplers.at(0).input).count);
  for (int k = 0; k < keyframes; ++k)
    for (const auto& primitive : PosedVertices(model, k, names))
      for (const Eigen::Vector3d& p : primitive) lowest = std::min(lowest, p.y());
  return lowest;
}

}  // namespace mannequin::testing
