// The animated .glb read back with tinygltf, in both layouts: +Y up (SPEC 7.1's fixed
// rotation of scan axes), normals on every primitive, keyframe times from the rate, and the
// nodes' (or the skin's) poses applied to the stored meshes reproduce the animator's node
// positions. The Khronos validator checks both layouts where npm installed it.
#include "io/mesh/gltf.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <cstring>

#include "body/body_model.h"
#include "core/error.h"
#include "io/mesh/animation_export.h"
#include "tests/io/mesh/animated_fixture.h"
#include "tests/support/glb_poses.h"
#include "tests/support/gltf_validator.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using Eigen::Vector3d;
using testing::MakeAnimated;

// glTF stores float32: ~6e-8 relative on coordinates and quaternions of order 1, times lever
// arms under 1 m (composed twice through the skeleton), is well under 1e-6 m; 1e-5 m leaves
// margin and is invisible in any viewer.
constexpr double kFloatTolerance = 1e-5;

using testing::LoadGlb;
using testing::PosedVertices;
using testing::ReadFloats;

class AnimatedGlbLayouts : public ::testing::TestWithParam<GltfLayout> {};

TEST_P(AnimatedGlbLayouts, PosesReproduceTheAnimatedNodesInGltfAxes) {
  const auto a = MakeAnimated(6);
  const std::string path = testing::TempDir("glb") + "/walk.glb";
  AnimationExportOptions options;
  options.gltf_layout = GetParam();
  WriteAnimation(path, AnimatorFrames(*a->animator), a->parts, options);
  const tinygltf::Model model = LoadGlb(path);
  ASSERT_EQ(model.animations.size(), 1u);
  const Eigen::Matrix3d gltf_from_scan = GltfFromScan();
  Eigen::Matrix3Xd expected;
  double worst = 0;
  for (int k = 0; k < a->animator->StepCount(); ++k) {
    a->animator->Pose(k, expected);
    const auto posed = PosedVertices(model, k);
    ASSERT_EQ(posed.size(), static_cast<std::size_t>(kSegmentCount));  // parts in order
    for (int part = 0; part < kSegmentCount; ++part) {
      ASSERT_EQ(posed[part].size(), static_cast<std::size_t>(a->animator->PartNodeCount(part)));
      for (int i = 0; i < a->animator->PartNodeCount(part); ++i) {
        const Vector3d want = gltf_from_scan * expected.col(a->animator->PartNodeBegin(part) + i);
        worst = std::max(worst, (posed[part][i] - want).norm());
      }
    }
  }
  EXPECT_LT(worst, kFloatTolerance);
}

TEST_P(AnimatedGlbLayouts, EveryPrimitiveHasUnitNormalsAndIsYUp) {
  const auto a = MakeAnimated(3);
  const std::string path = testing::TempDir("glb_normals") + "/walk.glb";
  AnimationExportOptions options;
  options.gltf_layout = GetParam();
  WriteAnimation(path, AnimatorFrames(*a->animator), a->parts, options);
  const tinygltf::Model model = LoadGlb(path);
  int primitives = 0;
  for (const auto& mesh : model.meshes) {
    for (const auto& primitive : mesh.primitives) {
      ++primitives;
      ASSERT_TRUE(primitive.attributes.count("NORMAL")) << mesh.name;
      const auto normals = ReadFloats(model, primitive.attributes.at("NORMAL"), 3);
      EXPECT_EQ(model.accessors.at(primitive.attributes.at("NORMAL")).count,
                model.accessors.at(primitive.attributes.at("POSITION")).count);
      for (std::size_t i = 0; i < normals.size(); i += 3)
        EXPECT_NEAR(Vector3d(normals[i], normals[i + 1], normals[i + 2]).norm(), 1.0, 1e-5);
    }
  }
  EXPECT_EQ(primitives, kSegmentCount);
  // Step 0 is the neutral posture: the body's height is along glTF Y, its front along +Z,
  // its left along +X; the extents are those of scan z, x and y.
  Eigen::Matrix3Xd scan;
  a->animator->Pose(0, scan);
  Vector3d lo = Vector3d::Constant(1e9), hi = -lo;
  for (const auto& posed : PosedVertices(model, 0)) {
    for (const Vector3d& p : posed) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const Vector3d scan_lo = scan.rowwise().minCoeff(), scan_hi = scan.rowwise().maxCoeff();
  EXPECT_NEAR(lo.y(), scan_lo.z(), kFloatTolerance);  // feet where the scan's are:
  EXPECT_NEAR(lo.y(), 0.0, 0.01);   // the synthetic body stands on z = 0, now y = 0
  EXPECT_GT(hi.y() - lo.y(), 1.5);  // its height runs along Y
  EXPECT_NEAR(hi.y(), scan_hi.z(), kFloatTolerance);  // head
  EXPECT_NEAR(hi.z(), scan_hi.x(), kFloatTolerance);  // front
  EXPECT_NEAR(hi.x(), scan_hi.y(), kFloatTolerance);  // left hand
}

TEST_P(AnimatedGlbLayouts, PassesTheKhronosValidator) {
  const auto a = MakeAnimated(4);
  const std::string path = testing::TempDir("glb_validator") + "/walk.glb";
  AnimationExportOptions options;
  options.gltf_layout = GetParam();
  WriteAnimation(path, AnimatorFrames(*a->animator), a->parts, options);
  const testing::GltfValidation validation = testing::ValidateGltf(path);
  if (!validation.available) {
    // The C++ tests above assert the same properties (normals, axes, poses).
    GTEST_SKIP() << "npm gltf-validator not installed (scripts/setup.sh installs it)";
  }
  EXPECT_EQ(validation.exit_code, 0) << validation.output;
}

INSTANTIATE_TEST_SUITE_P(Layouts, AnimatedGlbLayouts,
                         ::testing::Values(GltfLayout::kNodePerPart, GltfLayout::kSkinned),
                         [](const auto& info) {
                           return info.param == GltfLayout::kSkinned ? "Skinned" : "NodePerPart";
                         });

TEST(AnimatedGlb, SkinnedSkeletonFollowsTheBodyHierarchy) {
  const auto a = MakeAnimated(2);
  const std::string path = testing::TempDir("glb_skin") + "/walk.glb";
  AnimationExportOptions options;
  options.gltf_layout = GltfLayout::kSkinned;
  WriteAnimation(path, AnimatorFrames(*a->animator), a->parts, options);
  const tinygltf::Model model = LoadGlb(path);
  ASSERT_EQ(model.skins.size(), 1u);
  EXPECT_EQ(model.skins[0].joints.size(), static_cast<std::size_t>(kGroupCount));
  auto parent_of = [&model](const std::string& name) -> std::string {
    for (const auto& node : model.nodes)
      for (int child : node.children)
        if (model.nodes.at(child).name == name) return node.name;
    return "";
  };
  EXPECT_EQ(parent_of("pelvis"), "armature");
  EXPECT_EQ(parent_of("torso"), "pelvis");
  EXPECT_EQ(parent_of("left_upper_arm"), "torso");
  EXPECT_EQ(parent_of("left_lower_arm"), "left_upper_arm");
  EXPECT_EQ(parent_of("right_lower_leg"), "right_upper_leg");
  EXPECT_EQ(parent_of("right_upper_leg"), "pelvis");
}

TEST(AnimatedGlb, TimesFollowTheRateAndTheDataFrames) {
  const auto a = MakeAnimated(5);
  const std::string path = testing::TempDir("glb_fps") + "/walk.glb";
  AnimationExportOptions options;
  options.rate_hz = 25;
  WriteAnimation(path, AnimatorFrames(*a->animator), a->parts, options);
  const tinygltf::Model model = LoadGlb(path);
  const auto& sampler = model.animations.at(0).samplers.at(0);
  const std::vector<float> times = ReadFloats(model, sampler.input, 1);
  ASSERT_EQ(times.size(), 5u);
  EXPECT_NEAR(times[4], 4 / 25.0, 1e-6);
  // Triangles: quads split in two, every index within the mesh.
  const tinygltf::Node& torso = model.nodes.at(*SegmentIndex("torso"));
  const auto& primitive = model.meshes.at(torso.mesh).primitives.at(0);
  std::size_t expected_indices = 0;
  for (const Polygon& p : a->parts[*SegmentIndex("torso")].mesh.polygons)
    expected_indices += p.size == 4 ? 6 : 3;
  EXPECT_EQ(model.accessors.at(primitive.indices).count, expected_indices);

  // With a stride the keyframes keep the capture's timing: frames 0, 2, 4 at 0, 2/25, 4/25 s.
  std::vector<AnimatedPart> animated;
  for (int i = 0; i < kSegmentCount; ++i)
    animated.push_back({std::string(kSegmentNames[i]), a->parts[i].control_points, a->world[i]});
  AnimationOptions stride;
  stride.stride = 2;
  const RigidAnimator every_other(animated, a->data, stride);
  WriteAnimation(path, AnimatorFrames(every_other), a->parts, options);
  const tinygltf::Model strided = LoadGlb(path);
  const std::vector<float> strided_times =
      ReadFloats(strided, strided.animations.at(0).samplers.at(0).input, 1);
  ASSERT_EQ(strided_times.size(), 3u);
  EXPECT_NEAR(strided_times[2], 4 / 25.0, 1e-6);
}

TEST(AnimatedGlb, BadInputsAreErrors) {
  AnimationExportOptions options;
  options.rate_hz = 0;
  EXPECT_THROW(options.Check(), Error);
  EXPECT_THROW(FormatAnimatedGlb(GltfAnimation{}), Error);
  Mesh mesh;
  mesh.nodes = {Vector3d::Zero(), Vector3d::UnitX(), Vector3d::UnitY()};
  mesh.polygons = {Polygon::Triangle(0, 1, 2)};
  GltfAnimation clip;
  clip.times_s = {0.0};
  clip.joints = {GltfJoint{"a", -1, {Eigen::Quaterniond::Identity()}, {Vector3d::Zero()}}};
  clip.parts = {GltfPart{"a", &mesh, 0}};
  EXPECT_NO_THROW(FormatAnimatedGlb(clip));
  GltfAnimation two_times = clip;
  two_times.times_s = {0.0, 0.01};  // one keyframe per joint only
  EXPECT_THROW(FormatAnimatedGlb(two_times), Error);
  GltfAnimation bad_joint = clip;
  bad_joint.parts[0].joint = 1;
  EXPECT_THROW(FormatAnimatedGlb(bad_joint), Error);
  GltfAnimation bad_parent = clip;
  bad_parent.joints[0].parent = 0;  // its own parent
  EXPECT_THROW(FormatAnimatedGlb(bad_parent), Error);
  GltfAnimation backwards = clip;
  backwards.times_s = {0.1};
  backwards.joints[0].rotations.push_back(Eigen::Quaterniond::Identity());
  backwards.joints[0].translations.push_back(Vector3d::Zero());
  backwards.times_s = {0.1, 0.05};
  EXPECT_THROW(FormatAnimatedGlb(backwards), Error);
}

TEST(AnimatedGlb, GltfFromScanIsTheSpecRotation) {
  const Eigen::Matrix3d m = GltfFromScan();
  EXPECT_NEAR(m.determinant(), 1.0, 1e-12);
  EXPECT_EQ(m * Vector3d(0, 0, 1), Vector3d(0, 1, 0));  // up is +Y
  EXPECT_EQ(m * Vector3d(1, 0, 0), Vector3d(0, 0, 1));  // the figure faces +Z
  EXPECT_EQ(m * Vector3d(0, 1, 0), Vector3d(1, 0, 0));  // its left is +X
}

}  // namespace
}  // namespace mannequin
