// The animated .glb read back with tinygltf: one mesh per part under its own node, keyframes
// per used step, and node pose (translation, rotation) applied to the stored mesh reproduces
// the animator's node positions.
#include "io/mesh/gltf.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>

#include "body/body_model.h"
#include "core/error.h"
#include "io/mesh/animation_export.h"
#include "tests/io/mesh/animated_fixture.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;
using testing::MakeAnimated;

// glTF stores float32: ~6e-8 relative on coordinates and quaternions of order 1, times lever
// arms under 1 m, is well under 1e-6 m; 1e-5 m leaves margin and is invisible in any viewer.
constexpr double kFloatTolerance = 1e-5;

std::vector<float> ReadFloats(const tinygltf::Model& model, int accessor_index, int width) {
  const tinygltf::Accessor& accessor = model.accessors.at(accessor_index);
  EXPECT_EQ(accessor.componentType, TINYGLTF_COMPONENT_TYPE_FLOAT);
  const tinygltf::BufferView& view = model.bufferViews.at(accessor.bufferView);
  const auto& buffer = model.buffers.at(view.buffer).data;
  std::vector<float> values(accessor.count * width);
  std::memcpy(values.data(), buffer.data() + view.byteOffset + accessor.byteOffset,
              values.size() * sizeof(float));
  return values;
}

tinygltf::Model LoadGlb(const std::string& path) {
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  const bool ok = loader.LoadBinaryFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  EXPECT_TRUE(err.empty()) << err;
  return model;
}

TEST(AnimatedGlb, NodePosesReproduceTheAnimatedNodes) {
  const auto a = MakeAnimated(12);
  const std::string dir = testing::TempDir("glb");
  const AnimationExportSummary summary = WriteAnimation(dir, *a->animator, a->parts);
  ASSERT_EQ(summary.files.size(), 1u);
  EXPECT_EQ(summary.files[0], dir + "/mannequin.glb");
  const tinygltf::Model model = LoadGlb(summary.files[0]);

  ASSERT_EQ(model.nodes.size(), static_cast<std::size_t>(kSegmentCount));
  ASSERT_EQ(model.meshes.size(), static_cast<std::size_t>(kSegmentCount));
  ASSERT_EQ(model.animations.size(), 1u);
  ASSERT_EQ(model.scenes.size(), 1u);
  EXPECT_EQ(model.scenes[0].nodes.size(), static_cast<std::size_t>(kSegmentCount));
  const tinygltf::Animation& animation = model.animations[0];
  EXPECT_EQ(animation.channels.size(), 2u * kSegmentCount);

  Eigen::Matrix3Xd expected;
  double worst = 0;
  for (int k = 0; k < a->animator->StepCount(); ++k) {
    a->animator->Pose(k, expected);
    for (const tinygltf::AnimationChannel& channel : animation.channels) {
      if (channel.target_path != "rotation") continue;
      const int n = channel.target_node;
      const tinygltf::Node& node = model.nodes.at(n);
      const int part = n;  // nodes are written in part order
      EXPECT_EQ(node.name, a->animator->PartName(part));
      // The translation channel of the same node.
      const tinygltf::AnimationChannel* translation_channel = nullptr;
      for (const auto& c : animation.channels)
        if (c.target_node == n && c.target_path == "translation") translation_channel = &c;
      ASSERT_NE(translation_channel, nullptr);
      const auto& rotation_sampler = animation.samplers.at(channel.sampler);
      const auto& translation_sampler = animation.samplers.at(translation_channel->sampler);
      EXPECT_EQ(rotation_sampler.interpolation, "LINEAR");
      const std::vector<float> times = ReadFloats(model, rotation_sampler.input, 1);
      ASSERT_EQ(times.size(), static_cast<std::size_t>(a->animator->StepCount()));
      EXPECT_NEAR(times[k], k / 100.0, 1e-6);  // default 100 fps
      const std::vector<float> q = ReadFloats(model, rotation_sampler.output, 4);
      const std::vector<float> t = ReadFloats(model, translation_sampler.output, 3);
      const Eigen::Quaterniond rotation(q[4 * k + 3], q[4 * k], q[4 * k + 1], q[4 * k + 2]);
      const Vector3d translation(t[3 * k], t[3 * k + 1], t[3 * k + 2]);

      const tinygltf::Primitive& primitive = model.meshes.at(node.mesh).primitives.at(0);
      const std::vector<float> positions =
          ReadFloats(model, primitive.attributes.at("POSITION"), 3);
      ASSERT_EQ(positions.size(), 3u * a->animator->PartNodeCount(part));
      for (int i = 0; i < a->animator->PartNodeCount(part); ++i) {
        const Vector3d local(positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]);
        const Vector3d world = rotation.normalized() * local + translation;
        worst =
            std::max(worst, (world - expected.col(a->animator->PartNodeBegin(part) + i)).norm());
      }
    }
  }
  EXPECT_LT(worst, kFloatTolerance);
}

TEST(AnimatedGlb, StaticPoseIsTheFirstStepAndFpsSetsTheTimes) {
  const auto a = MakeAnimated(5);
  const std::string path = testing::TempDir("glb_fps") + "/walk.glb";
  AnimationExportOptions options;
  options.fps = 25;
  WriteAnimation(path, *a->animator, a->parts, options);
  const tinygltf::Model model = LoadGlb(path);
  const auto& sampler = model.animations.at(0).samplers.at(0);
  const std::vector<float> times = ReadFloats(model, sampler.input, 1);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_NEAR(times[4], 4 / 25.0, 1e-6);
  // The node's own transform equals its first keyframe (viewers without animation see step 0).
  const tinygltf::Node& torso = model.nodes.at(*SegmentIndex("torso"));
  const ThreePointFrame& frame = a->animator->Frame(*SegmentIndex("torso"), 0);
  ASSERT_EQ(torso.translation.size(), 3u);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(torso.translation[c], frame.origin[c], 1e-6);
  // Triangles: quads split in two, every index within the mesh.
  const auto& primitive = model.meshes.at(torso.mesh).primitives.at(0);
  const auto& indices = model.accessors.at(primitive.indices);
  std::size_t expected_indices = 0;
  for (const Polygon& p : a->parts[*SegmentIndex("torso")].mesh.polygons)
    expected_indices += p.size == 4 ? 6 : 3;
  EXPECT_EQ(indices.count, expected_indices);
}

TEST(AnimatedGlb, BadInputsAreErrors) {
  GltfExportOptions options;
  options.fps = 0;
  EXPECT_THROW(options.Check(), Error);
  EXPECT_THROW(FormatAnimatedGlb({}, {}), Error);
  Mesh mesh;
  mesh.nodes = {Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()};
  mesh.polygons = {Polygon::Triangle(0, 1, 2)};
  GltfAnimatedNode a{"a", &mesh, {}, {Eigen::Quaterniond::Identity()}, {Vector3d::Zero()}};
  GltfAnimatedNode b{"b", &mesh, {}, {}, {}};
  EXPECT_THROW(FormatAnimatedGlb({a, b}, {}), Error);
  EXPECT_NO_THROW(FormatAnimatedGlb({a}, {}));
}

}  // namespace
}  // namespace mannequin
