// A skinned glTF body's own part boundaries (body/part_boundaries.h) as test truth: the mesh and
// skin as `segment` reads them (ReadGltfMesh), the skin weights (JOINTS_0, WEIGHTS_0 of the one
// skinned primitive) read here through tinygltf, summed by the segment each joint moves under
// the built-in rig map that fits the skin (data/maps/rigs/*.yaml, ChooseRigMap: for
// male_base_mesh.glb rigify_metarig.yaml, upper_arm.L.head = left_shoulder, so upper_arm.L and
// its children but forearm.L move left_upper_arm; SegmentOfSkinJoints).
#pragma once

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "body/part_boundaries.h"
#include "io/landmarks/rig_maps.h"
#include "io/mesh/gltf_reader.h"

namespace mannequin::testing {

// Component c of element i of accessor `index` (FLOAT, or UNSIGNED_BYTE/SHORT, normalised
// when the accessor says so), bounds checked by the test's ASSERTs.
inline double AccessorValue(const tinygltf::Model& model, int index, std::size_t i, int c) {
  const tinygltf::Accessor& a = model.accessors.at(static_cast<std::size_t>(index));
  const tinygltf::BufferView& view = model.bufferViews.at(static_cast<std::size_t>(a.bufferView));
  const std::vector<unsigned char>& data =
      model.buffers.at(static_cast<std::size_t>(view.buffer)).data;
  const int size = tinygltf::GetComponentSizeInBytes(a.componentType);
  const std::size_t element =
      static_cast<std::size_t>(size * tinygltf::GetNumComponentsInType(a.type));
  const std::size_t stride = view.byteStride != 0 ? view.byteStride : element;
  const std::size_t at =
      view.byteOffset + a.byteOffset + i * stride + static_cast<std::size_t>(c * size);
  if (at + static_cast<std::size_t>(size) > data.size()) throw std::out_of_range("accessor");
  const unsigned char* p = data.data() + at;
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: {
      float v;
      std::memcpy(&v, p, sizeof v);
      return v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, sizeof v);
      return a.normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return a.normalized ? *p / 255.0 : *p;
    default:
      throw std::runtime_error("unexpected component type");
  }
}

// Per node of the mesh ReadGltfMesh gives for `glb` (one skinned primitive), the weight of each
// segment; `mesh` is that mesh, in the file's frame and units.
inline std::vector<SegmentWeights> GlbSegmentWeights(const std::string& glb, Mesh& mesh) {
  const LoadedMesh loaded = ReadGltfMesh(glb);
  mesh = loaded.mesh;
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  if (!loader.LoadBinaryFromFile(&model, &err, &warn, glb)) throw std::runtime_error(err);
  const tinygltf::Primitive& primitive = model.meshes.at(0).primitives.at(0);
  const int joints = primitive.attributes.at("JOINTS_0");
  const int weights = primitive.attributes.at("WEIGHTS_0");
  if (model.accessors.at(static_cast<std::size_t>(joints)).count != mesh.nodes.size()) {
    throw std::runtime_error("expected one skinned primitive");
  }
  const ChosenRig rig = ChooseRigMap(loaded.skin, glb);
  std::array<int, kJointCount> skin_joint_of{};
  for (int j = 0; j < kJointCount; ++j) {
    skin_joint_of[j] = FindSkinJoint(loaded.skin, rig.map.joints[static_cast<std::size_t>(j)]);
  }
  std::vector<int> parent;
  for (const SkinJoint& s : loaded.skin) parent.push_back(s.parent);
  const std::vector<int> segment_of = SegmentOfSkinJoints(parent, skin_joint_of);
  std::vector<SegmentWeights> out(mesh.nodes.size(), SegmentWeights{});
  for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
    for (int c = 0; c < 4; ++c) {
      const int joint = static_cast<int>(AccessorValue(model, joints, i, c));
      out[i][static_cast<std::size_t>(segment_of.at(static_cast<std::size_t>(joint)))] +=
          AccessorValue(model, weights, i, c);
    }
  }
  return out;
}

}  // namespace mannequin::testing
