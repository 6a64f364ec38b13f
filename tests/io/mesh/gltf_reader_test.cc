// glTF meshes in: synthetic files with known geometry (node transforms, strips, skins whose
// node pose differs from the bind pose), the real rigged body compared with Assimp's reading
// of the same file (peer), and malformed files (exit-2 errors, never a crash).
#include "io/mesh/gltf_reader.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <assimp/Importer.hpp>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "io/mesh/assimp_plugin.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::SharedDataPath;
using ::mannequin::testing::TempDir;

// Positions are stored as float32: 1e-6 m on coordinates of order 1 m.
constexpr double kFloatTolerance = 1e-6;

using ::mannequin::testing::ExpectErrorContaining;

int AddBytes(tinygltf::Model& model, const void* data, std::size_t size) {
  if (model.buffers.empty()) model.buffers.emplace_back();
  auto& buffer = model.buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = size;
  const auto* bytes = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), bytes, bytes + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size()) - 1;
}

int AddAccessor(tinygltf::Model& model, const void* data, std::size_t size, int component, int type,
                std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = AddBytes(model, data, size);
  a.componentType = component;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size()) - 1;
}

// A unit square (two triangles, 4 vertices) under a node translated by (0, 0, 2) and turned
// 90 degrees about z; optionally skinned to one joint whose node pose is far from its bind
// pose (the joint bound at (1, 2, 3), its node at (50, 0, 0)).
tinygltf::Model Square(bool skinned, int mode = TINYGLTF_MODE_TRIANGLES) {
  tinygltf::Model model;
  const float positions[] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  const std::uint16_t triangles[] = {0, 1, 2, 0, 2, 3};
  const std::uint16_t strip[] = {0, 1, 3, 2};
  tinygltf::Primitive primitive;
  primitive.mode = mode;
  primitive.attributes["POSITION"] = AddAccessor(
      model, positions, sizeof(positions), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, 4);
  if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    primitive.indices =
        AddAccessor(model, strip, sizeof(strip), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                    TINYGLTF_TYPE_SCALAR, 4);
  } else {
    primitive.indices =
        AddAccessor(model, triangles, sizeof(triangles), TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                    TINYGLTF_TYPE_SCALAR, 6);
  }
  model.meshes.emplace_back();
  model.meshes[0].primitives.push_back(primitive);
  tinygltf::Node mesh_node;
  mesh_node.name = "square";
  mesh_node.mesh = 0;
  mesh_node.translation = {0, 0, 2};
  mesh_node.rotation = {0, 0, std::sqrt(0.5), std::sqrt(0.5)};
  model.nodes.push_back(mesh_node);
  model.scenes.emplace_back();
  model.scenes[0].nodes.push_back(0);
  if (skinned) {
    tinygltf::Node joint;
    joint.name = "hips";
    joint.translation = {50, 0, 0};
    model.nodes.push_back(joint);
    model.scenes[0].nodes.push_back(1);
    const float ibm[] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1, -2, -3, 1};
    tinygltf::Skin skin;
    skin.joints = {1};
    skin.inverseBindMatrices =
        AddAccessor(model, ibm, sizeof(ibm), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_MAT4, 1);
    model.skins.push_back(skin);
    model.nodes[0].skin = 0;
  }
  return model;
}

std::string Glb(tinygltf::Model model) {
  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  writer.WriteGltfSceneToStream(&model, out, false, true);
  return out.str();
}

TEST(GltfReader, UnskinnedNodesArePlacedByTheirWorldTransform) {
  const LoadedMesh m = ParseGltfMesh("square.glb", Glb(Square(false)), true);
  ASSERT_EQ(m.mesh.nodes.size(), 4u);
  ASSERT_EQ(m.mesh.polygons.size(), 2u);
  // (1, 0, 0) turned 90 degrees about z is (0, 1, 0), then lifted by 2.
  EXPECT_LE((m.mesh.nodes[1] - Eigen::Vector3d(0, 1, 2)).norm(), kFloatTolerance);
  EXPECT_LE((m.mesh.nodes[2] - Eigen::Vector3d(-1, 1, 2)).norm(), kFloatTolerance);
  EXPECT_TRUE(m.skin.empty());
  EXPECT_EQ(m.frame.up, "y");
  EXPECT_EQ(m.frame.front, "z");
  EXPECT_EQ(m.frame.units, "m");
}

TEST(GltfReader, SkinnedMeshIsReadInItsBindPoseNotTheNodePose) {
  const LoadedMesh m = ParseGltfMesh("skinned.glb", Glb(Square(true)), true);
  ASSERT_EQ(m.mesh.nodes.size(), 4u);
  // Bind pose: stored positions, neither the mesh node's transform nor the joint's pose.
  EXPECT_LE((m.mesh.nodes[2] - Eigen::Vector3d(1, 1, 0)).norm(), kFloatTolerance);
  ASSERT_EQ(m.skin.size(), 1u);
  EXPECT_EQ(m.skin[0].name, "hips");
  EXPECT_EQ(m.skin[0].parent, -1);
  EXPECT_LE((m.skin[0].p_in_mesh - Eigen::Vector3d(1, 2, 3)).norm(), kFloatTolerance);
}

TEST(GltfReader, TriangleStripsBecomeTriangles) {
  const LoadedMesh m =
      ParseGltfMesh("strip.glb", Glb(Square(false, TINYGLTF_MODE_TRIANGLE_STRIP)), true);
  ASSERT_EQ(m.mesh.polygons.size(), 2u);
  // Both triangles keep the square's winding (normal +z before the node's turn).
  for (const Polygon& p : m.mesh.polygons) {
    const Eigen::Vector3d n = (m.mesh.nodes[p.nodes[1]] - m.mesh.nodes[p.nodes[0]])
                                  .cross(m.mesh.nodes[p.nodes[2]] - m.mesh.nodes[p.nodes[0]]);
    EXPECT_GT(n.z(), 0.0);
  }
}

TEST(GltfReader, MalformedFilesAreErrors) {
  ExpectErrorContaining([] { ParseGltfMesh("junk.glb", "not a glb", true); }, "cannot read glTF");
  ExpectErrorContaining([] { ParseGltfMesh("junk.gltf", "{\"asset\": ", false); },
                        "cannot read glTF");
  const std::string good = Glb(Square(true));
  ExpectErrorContaining([&] { ParseGltfMesh("cut.glb", good.substr(0, good.size() / 2), true); },
                        "cut.glb");
  {
    tinygltf::Model m = Square(false);
    m.accessors[0].count = 1000;  // positions past the buffer
    ExpectErrorContaining([&] { ParseGltfMesh("long.glb", Glb(m), true); }, "runs past");
  }
  {
    tinygltf::Model m = Square(false);
    const std::uint16_t bad[] = {0, 1, 9, 0, 2, 3};
    std::memcpy(m.buffers[0].data.data() + m.bufferViews[1].byteOffset, bad, sizeof(bad));
    ExpectErrorContaining([&] { ParseGltfMesh("index.glb", Glb(m), true); }, "index 9");
  }
  {
    tinygltf::Model m = Square(false);
    m.meshes[0].primitives[0].attributes["POSITION"] = 1;  // the indices: SCALAR, not VEC3
    ExpectErrorContaining([&] { ParseGltfMesh("pos.glb", Glb(m), true); }, "VEC3 FLOAT");
  }
  {
    tinygltf::Model m = Square(false);
    m.nodes[0].children.push_back(0);  // a cycle
    ExpectErrorContaining([&] { ParseGltfMesh("cycle.glb", Glb(m), true); }, "reached twice");
  }
  {
    tinygltf::Model m = Square(true);
    std::memset(m.buffers[0].data.data() + m.bufferViews[2].byteOffset, 0, 64);
    ExpectErrorContaining([&] { ParseGltfMesh("singular.glb", Glb(m), true); }, "singular");
  }
  {
    tinygltf::Model m = Square(true);
    m.skins[0].inverseBindMatrices = -1;
    ExpectErrorContaining([&] { ParseGltfMesh("noibm.glb", Glb(m), true); },
                          "no inverse bind matrices");
  }
  ExpectErrorContaining([] { ReadGltfMesh("/nonexistent/x.glb"); }, "cannot open");
}

// The case fuzz_mesh_scene found: an external buffer whose uri names a folder. tinygltf's own
// file reader asked for 2^63 bytes; the reader says what is wrong instead.
TEST(GltfReader, ExternalBufferNamingAFolderIsAnError) {
  const std::string dir = testing::TempDir("gltf_buffer_folder");
  std::filesystem::create_directories(dir + "/data");
  const std::string gltf =
      R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 108, "uri": "data"}]})";
  ExpectErrorContaining([&] { ParseGltfMesh("folder.gltf", gltf, false, dir); },
                        "is not a readable regular file");
  // A regular external file is still read.
  std::ofstream(dir + "/bytes.bin", std::ios::binary) << std::string(108, '\0');
  const std::string ok =
      R"({"asset": {"version": "2.0"}, "buffers": [{"byteLength": 108, "uri": "bytes.bin"}]})";
  try {
    ParseGltfMesh("file.gltf", ok, false, dir);
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()).find("regular file"), std::string::npos) << e.what();
  }
}

// Assimp's own reading of a glTF: the mesh's stored vertices and each bone's offset matrix
// (bone_from_mesh at bind time), without any node transform.
struct AssimpSkin {
  std::vector<Eigen::Vector3d> vertices;
  std::map<std::string, Eigen::Vector3d> joints;
};

AssimpSkin ReadWithAssimp(const std::string& path) {
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(path, aiProcess_ValidateDataStructure);
  AssimpSkin out;
  if (scene == nullptr || scene->mNumMeshes != 1) {
    ADD_FAILURE() << "Assimp cannot read " << path << ": " << importer.GetErrorString();
    return out;
  }
  const aiMesh& mesh = *scene->mMeshes[0];
  for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
    out.vertices.emplace_back(mesh.mVertices[v].x, mesh.mVertices[v].y, mesh.mVertices[v].z);
  }
  for (unsigned b = 0; b < mesh.mNumBones; ++b) {
    const aiMatrix4x4& o = mesh.mBones[b]->mOffsetMatrix;
    Eigen::Matrix4d m;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) m(r, c) = o[r][c];
    }
    out.joints[mesh.mBones[b]->mName.C_Str()] = m.inverse().block<3, 1>(0, 3);
  }
  return out;
}

TEST(GltfReader, RealRiggedBodyAgreesWithAssimp) {
  const std::string path = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  const LoadedMesh ours = ReadGltfMesh(path);
  // ../shared/data/README.md: 1,226 vertices, 1,804 triangles, 56 joints, feet at y = -1.
  EXPECT_EQ(ours.mesh.nodes.size(), 1226u);
  EXPECT_EQ(ours.mesh.polygons.size(), 1804u);
  ASSERT_EQ(ours.skin.size(), 56u);
  double lowest = 0.0;
  for (const auto& p : ours.mesh.nodes) lowest = std::min(lowest, p.y());
  EXPECT_NEAR(lowest, -1.0, 0.01);

  const AssimpSkin peer = ReadWithAssimp(path);
  ASSERT_EQ(peer.vertices.size(), ours.mesh.nodes.size());
  double worst_vertex = 0.0;
  for (std::size_t i = 0; i < peer.vertices.size(); ++i) {
    worst_vertex = std::max(worst_vertex, (peer.vertices[i] - ours.mesh.nodes[i]).norm());
  }
  EXPECT_LE(worst_vertex, kFloatTolerance);
  ASSERT_EQ(peer.joints.size(), ours.skin.size());
  for (const SkinJoint& j : ours.skin) {
    ASSERT_TRUE(peer.joints.count(j.name)) << j.name;
    EXPECT_LE((peer.joints.at(j.name) - j.p_in_mesh).norm(), 1e-5) << j.name;
  }
  // Parents follow the node tree: upper_arm.L hangs from shoulder.L.
  for (const SkinJoint& j : ours.skin) {
    if (j.name == "upper_arm.L") {
      ASSERT_GE(j.parent, 0);
      EXPECT_EQ(ours.skin[static_cast<std::size_t>(j.parent)].name, "shoulder.L");
    }
  }
}

// The plugin places the skinned mesh by its node (the scene's world); a rigid move keeps
// every joint-to-vertex distance of the bind pose the tinygltf reading has.
TEST(AssimpReader, GlbThroughThePluginIsTheSameBindPoseMovedRigidly) {
  const std::string path = SharedDataPath("bodies/male_base_mesh.glb");
  MANNEQUIN_REQUIRE_SHARED_DATA(path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const LoadedMesh ours = ReadGltfMesh(path);
  const LoadedMesh plugin = ParseAssimpMesh(path, bytes);
  ASSERT_EQ(plugin.mesh.nodes.size(), ours.mesh.nodes.size());
  std::map<std::string, Eigen::Vector3d> plugin_joints;
  for (const SkinJoint& j : plugin.skin) plugin_joints[j.name] = j.p_in_mesh;
  for (const SkinJoint& j : ours.skin) {
    ASSERT_TRUE(plugin_joints.count(j.name)) << j.name;
    for (std::size_t v = 0; v < ours.mesh.nodes.size(); v += 97) {
      EXPECT_NEAR((plugin_joints[j.name] - plugin.mesh.nodes[v]).norm(),
                  (j.p_in_mesh - ours.mesh.nodes[v]).norm(), 1e-5)
          << j.name << " to vertex " << v;
    }
  }
}

}  // namespace
}  // namespace mannequin
