// The BVH reader against a peer: Assimp's BVH importer on every BVH file of Debian's
// assimp-testmodels (/usr/share/assimp/models/BVH: two CMU trials and Boxing_Toes, whose
// header declares one frame fewer than it holds), and on the position-channel cases of
// fixtures/motion (non-root joints whose position channels repeat their OFFSET, a root OFFSET
// beside absolute positions: both read in place of the OFFSET). Both read the same frames at
// the same rate, and every joint and End Site lands at the same world position (every frame of
// the fixtures, 400 spread over each long trial and its last).
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <assimp/Importer.hpp>
#include <filesystem>
#include <map>

#include "io/mocap/bvh_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

const char* const kAssimpBvhFolder = "/usr/share/assimp/models/BVH";

// Assimp keeps a joint's key frames in aiNodeAnim and an End Site as a node "EndSite_<parent>"
// with its OFFSET as the node transform; world_from_node = world_from_parent * T(p) * R(q).
class AssimpPose {
 public:
  explicit AssimpPose(const aiScene& scene) : scene_(scene) {
    const aiAnimation& animation = *scene.mAnimations[0];
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
      channels_[animation.mChannels[c]->mNodeName.C_Str()] = animation.mChannels[c];
    }
  }

  // World positions of every node at frame f, by our label names (End Sites "<parent>_end").
  std::map<std::string, Eigen::Vector3d> At(unsigned f) const {
    std::map<std::string, Eigen::Vector3d> out;
    Visit(*scene_.mRootNode, Eigen::Isometry3d::Identity(), f, out);
    return out;
  }

 private:
  void Visit(const aiNode& node, const Eigen::Isometry3d& world_from_parent, unsigned f,
             std::map<std::string, Eigen::Vector3d>& out) const {
    Eigen::Isometry3d parent_from_node = Eigen::Isometry3d::Identity();
    const std::string name = node.mName.C_Str();
    const auto channel = channels_.find(name);
    if (channel != channels_.end()) {
      const aiNodeAnim& a = *channel->second;
      const aiVector3D& p = a.mPositionKeys[std::min(f, a.mNumPositionKeys - 1)].mValue;
      const aiQuaternion& q = a.mRotationKeys[std::min(f, a.mNumRotationKeys - 1)].mValue;
      parent_from_node.translate(Eigen::Vector3d(p.x, p.y, p.z));
      parent_from_node.rotate(Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized());
    } else {
      const aiMatrix4x4& m = node.mTransformation;
      parent_from_node.matrix() << m.a1, m.a2, m.a3, m.a4, m.b1, m.b2, m.b3, m.b4, m.c1, m.c2, m.c3,
          m.c4, 0, 0, 0, 1;
    }
    const Eigen::Isometry3d world_from_node = world_from_parent * parent_from_node;
    const std::string prefix = "EndSite_";
    const std::string label =
        name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) + "_end" : name;
    out[label] = world_from_node.translation();
    for (unsigned c = 0; c < node.mNumChildren; ++c) {
      Visit(*node.mChildren[c], world_from_node, f, out);
    }
  }

  const aiScene& scene_;
  std::map<std::string, const aiNodeAnim*> channels_;
};

TEST(BvhReaderPeer, AgreesWithAssimpOnEveryTestModel) {
  MANNEQUIN_REQUIRE_SHARED_DATA(std::string(kAssimpBvhFolder) + "/Boxing_Toes.bvh");
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(kAssimpBvhFolder)) {
    if (entry.path().extension() == ".bvh") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  ASSERT_GE(paths.size(), 3u);
  for (const char* fixture : {"mixamo_cm_joint_positions.bvh", "vrm_m_root_offset.bvh"}) {
    paths.push_back(std::string(MANNEQUIN_SOURCE_DIR) + "/fixtures/motion/" + fixture);
  }
  // Assimp stores keys as 32-bit floats (ai_real): its positions carry float rounding through
  // the chain, about 1e-7 of the figure's size per joint; ours are doubles.
  const double relative_tolerance = 1e-6;
  for (const std::string& path : paths) {
    SCOPED_TRACE(path);
    std::vector<std::string> warnings;
    const MocapRecording ours = ReadBvhFile(path, {}, &warnings);
    Assimp::Importer importer;
    const aiScene* scene = importer.ReadFile(path, 0);
    ASSERT_NE(scene, nullptr) << importer.GetErrorString();
    ASSERT_EQ(scene->mNumAnimations, 1u);
    const aiAnimation& animation = *scene->mAnimations[0];
    unsigned assimp_frames = 0;
    for (unsigned c = 0; c < animation.mNumChannels; ++c) {
      assimp_frames = std::max(assimp_frames, animation.mChannels[c]->mNumRotationKeys);
    }
    EXPECT_EQ(static_cast<unsigned>(ours.frame_count), assimp_frames);
    EXPECT_NEAR(ours.rate_hz, animation.mTicksPerSecond, 1e-6 * ours.rate_hz);

    const AssimpPose pose(*scene);
    double worst = 0.0;
    const int n = ours.frame_count;
    // Every frame of the fixtures, some 400 spread over each long trial (a unit test's time).
    std::vector<int> frames;
    for (int f = 0; f < n; f += std::max(1, n / 400)) frames.push_back(f);
    if (frames.back() != n - 1) frames.push_back(n - 1);
    for (int f : frames) {
      const auto theirs = pose.At(static_cast<unsigned>(f));
      EXPECT_EQ(theirs.size(), static_cast<std::size_t>(ours.LabelCount()));
      double extent = 0.0;
      for (int l = 0; l < ours.LabelCount(); ++l) extent = std::max(extent, ours.At(f, l).norm());
      for (int l = 0; l < ours.LabelCount(); ++l) {
        const auto it = theirs.find(ours.labels[l]);
        ASSERT_NE(it, theirs.end()) << "Assimp has no node for " << ours.labels[l];
        const double error = (ours.At(f, l) - it->second).norm() / extent;
        worst = std::max(worst, error);
        EXPECT_LT(error, relative_tolerance) << ours.labels[l] << " frame " << f;
      }
    }
    std::cout << std::filesystem::path(path).filename().string() << ": " << n << " frames at "
              << ours.rate_hz << " Hz, " << ours.LabelCount()
              << " joints and End Sites, worst relative position difference " << worst << ", "
              << warnings.size() << " warning(s)\n";
  }
}

}  // namespace
}  // namespace mannequin
