// FBX and Collada through the Assimp plugin: the MakeHuman Collada export of Debian's
// assimp-testmodels (body and separate eyes, +Y up, metres), a rigged FBX (bind pose and
// joint tree), the plugin's absence as a clear error, and malformed files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "core/error.h"
#include "io/mesh/assimp_plugin.h"
#include "io/mesh/body_mesh.h"
#include "io/mesh/load_mesh.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::TempDir;

// Debian package assimp-testmodels (scripts/setup.sh installs it).
const std::string kModels = "/usr/share/assimp/models/";

template <typename F>
void ExpectErrorContaining(F&& f, const std::string& needle) {
  try {
    f();
    ADD_FAILURE() << "expected an Error containing '" << needle << "'";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

void RequireModel(const std::string& path) {
  if (!std::ifstream(path)) {
    if (std::getenv("MANNEQUIN_REQUIRE_SHARED_DATA")) FAIL() << "missing " << path;
    GTEST_SKIP() << "assimp-testmodels not installed: " << path;
  }
}

Eigen::Vector3d Extent(const Mesh& mesh, Eigen::Vector3d* lowest = nullptr) {
  Eigen::Vector3d lo = mesh.nodes[0], hi = mesh.nodes[0];
  for (const auto& p : mesh.nodes) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (lowest) *lowest = lo;
  return hi - lo;
}

TEST(AssimpReader, MakeHumanColladaIsAStandingBodyWithSeparateEyes) {
  const std::string path = kModels + "Collada/human.zae";
  RequireModel(path);
  const LoadedMesh raw = LoadMeshFileWithNotes(path);
  // Two meshes: the body (26,756 triangles) and the high-poly eyes (2,040), as Assimp lists.
  EXPECT_EQ(raw.mesh.polygons.size(), 26756u + 2040u);
  EXPECT_EQ(raw.frame.up, "y");
  EXPECT_EQ(raw.frame.front, "z");
  EXPECT_EQ(raw.frame.units, "m");
  Eigen::Vector3d lowest;
  const Eigen::Vector3d size = Extent(raw.mesh, &lowest);
  EXPECT_NEAR(size.y(), 1.66, 0.01);  // a 1.66 m person, +Y up
  EXPECT_NEAR(lowest.y(), 0.0, 0.01);
  EXPECT_TRUE(raw.skin.empty());

  const LoadedMesh body = LoadBodyMesh(path);
  // Welded (one node per corner before), the eyes set aside; the body is the part of largest
  // area and keeps its height.
  EXPECT_LE(body.mesh.polygons.size(), 26756u);
  EXPECT_GT(body.mesh.polygons.size(), 20000u);
  EXPECT_LT(body.mesh.nodes.size(), 16269u);
  EXPECT_NEAR(Extent(body.mesh).y(), 1.66, 0.01);
  bool reported = false;
  for (const auto& n : body.notes) reported |= n.find("set aside") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST(AssimpReader, RiggedFbxGivesItsBindPoseJointTree) {
  const std::string path = kModels + "FBX/animation_with_skeleton.fbx";
  RequireModel(path);
  const LoadedMesh m = LoadMeshFileWithNotes(path);
  ASSERT_EQ(m.skin.size(), 14u);  // Bone, Bone.001 ... Bone.013
  int roots = 0;
  for (const SkinJoint& j : m.skin) {
    roots += j.parent < 0;
    EXPECT_TRUE(j.p_in_mesh.allFinite()) << j.name;
    EXPECT_LT(j.parent, static_cast<int>(m.skin.size()));
  }
  EXPECT_GE(roots, 1);
  EXPECT_LT(roots, 14);
  ASSERT_TRUE(m.frame.up.has_value());
  EXPECT_NE(*m.frame.up, *m.frame.front);
}

TEST(AssimpReader, MalformedFilesAreErrors) {
  const std::string dir = TempDir("assimp_bad");
  for (const char* name : {"junk.fbx", "junk.dae", "junk.zae"}) {
    const std::string path = dir + "/" + name;
    std::ofstream(path) << "this is not a mesh file\n";
    ExpectErrorContaining([&] { LoadMeshFileWithNotes(path); }, "cannot read with Assimp");
  }
  ExpectErrorContaining(
      [] { ParseAssimpMesh("bad.dae", "<?xml version=\"1.0\"?><COLLADA><library_geometries>"); },
      "cannot read with Assimp");
  ExpectErrorContaining([&] { LoadMeshFileWithNotes(dir + "/missing.fbx"); }, "cannot open");
  ExpectErrorContaining([&] { LoadMeshFileWithNotes(dir + "/x.fbx", MeshLoadOptions{"body"}); },
                        "only be selected in OBJ");
}

}  // namespace
}  // namespace mannequin
