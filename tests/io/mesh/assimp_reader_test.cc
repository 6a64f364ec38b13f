// FBX and Collada through the Assimp plugin: the MakeHuman Collada export of Debian's
// assimp-testmodels (body and separate eyes, +Y up, metres), a rigged FBX (bind pose and
// joint tree), the plugin's absence as a clear error, malformed files, and the import in a
// child process (the same mesh as in process; the answer's decoder refuses truncations).
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <gtest/gtest.h>

#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <chrono>
#include <cstdlib>
#include <fstream>

#include "core/error.h"
#include "io/mesh/assimp_plugin.h"
#include "io/mesh/body_mesh.h"
#include "io/mesh/load_mesh.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::FixturePath;
using ::mannequin::testing::TempDir;

// Debian package assimp-testmodels (scripts/setup.sh installs it).
const std::string kModels = "/usr/share/assimp/models/";

using ::mannequin::testing::ExpectErrorContaining;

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
  ExpectErrorContaining(
      [&] {
        LoadMeshFileWithNotes(dir + "/x.fbx", MeshLoadOptions{"body", ""});
      },
      "only be selected in OBJ");
}

TEST(AssimpReader, ChildProcessImportGivesWhatTheInProcessImportGives) {
  const std::string path = kModels + "FBX/animation_with_skeleton.fbx";
  RequireModel(path);
  const LoadedMesh child = ReadAssimpMesh(path, {AssimpIsolation::kChildProcess});
  const LoadedMesh here = ReadAssimpMesh(path, {AssimpIsolation::kInProcess});
  ASSERT_EQ(child.mesh.nodes.size(), here.mesh.nodes.size());
  ASSERT_GT(child.mesh.nodes.size(), 0u);
  for (std::size_t i = 0; i < here.mesh.nodes.size(); ++i) {
    ASSERT_EQ(child.mesh.nodes[i], here.mesh.nodes[i]) << i;  // bit for bit through the pipe
  }
  EXPECT_EQ(child.mesh.node_numbers, here.mesh.node_numbers);
  ASSERT_EQ(child.mesh.polygons.size(), here.mesh.polygons.size());
  for (std::size_t i = 0; i < here.mesh.polygons.size(); ++i) {
    EXPECT_EQ(child.mesh.polygons[i].nodes, here.mesh.polygons[i].nodes) << i;
    EXPECT_EQ(child.mesh.polygons[i].size, here.mesh.polygons[i].size) << i;
  }
  ASSERT_EQ(child.skin.size(), here.skin.size());
  for (std::size_t j = 0; j < here.skin.size(); ++j) {
    EXPECT_EQ(child.skin[j].name, here.skin[j].name);
    EXPECT_EQ(child.skin[j].parent, here.skin[j].parent);
    EXPECT_EQ(child.skin[j].p_in_mesh, here.skin[j].p_in_mesh);
  }
  EXPECT_EQ(child.frame.up, here.frame.up);
  EXPECT_EQ(child.frame.front, here.frame.front);
  EXPECT_EQ(child.frame.units, here.frame.units);
  EXPECT_EQ(child.frame.source, here.frame.source);
  EXPECT_EQ(child.notes, here.notes);
}

// libassimp 5.2 overflows its stack on deeply nested Collada nodes (it recurses per level);
// the child process dies, this one reports it.
TEST(AssimpReader, CrashInsideLibassimpIsAnErrorNamingTheFile) {
  constexpr int kDepth = 200000;
  std::string dae =
      "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
      "version=\"1.4.1\"><library_visual_scenes><visual_scene id=\"s\">";
  for (int i = 0; i < kDepth; ++i) dae += "<node>";
  for (int i = 0; i < kDepth; ++i) dae += "</node>";
  dae += "</visual_scene></library_visual_scenes></COLLADA>";
  ExpectErrorContaining(
      [&] { ParseAssimpMesh("deep.dae", dae); },
      "deep.dae: cannot read with Assimp: libassimp crashed on this file (signal");
  // The process is unharmed: the next import works.
  const std::string path = kModels + "FBX/animation_with_skeleton.fbx";
  RequireModel(path);
  EXPECT_FALSE(ReadAssimpMesh(path).mesh.polygons.empty());
}

// A hang inside libassimp must not hang the CLI: a child that has not answered within the time
// limit is killed and reported with the file and the limit. A limit of 1 ms on the MakeHuman
// Collada export (1 MB zipped; its import takes far longer than 1 ms: unzip, XML, 14,000
// vertices) stands for a hang; the call must come back at once, not after the import.
TEST(AssimpReader, ImportOverItsTimeLimitIsStoppedAndAnErrorNamingFileAndLimit) {
  const std::string path = kModels + "Collada/human.zae";
  RequireModel(path);
  AssimpReadOptions options;
  options.time_limit_s = 0.001;
  const auto start = std::chrono::steady_clock::now();
  ExpectErrorContaining([&] { ReadAssimpMesh(path, options); },
                        path +
                            ": cannot read with Assimp: the import did not finish within the "
                            "time limit of 0.001 s");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  constexpr double kPromptly = 0.5;  // s: the parent kills, it does not wait for the import
  EXPECT_LT(seconds, kPromptly);
  // The default limit lets the same import through; a limit must be positive.
  EXPECT_FALSE(ReadAssimpMesh(path).mesh.polygons.empty());
  options.time_limit_s = 0.0;
  ExpectErrorContaining([&] { ReadAssimpMesh(path, options); }, "time_limit_s");
}

TEST(AssimpReader, ChildAnswerDecoderRefusesTruncatedOrInconsistentAnswers) {
  LoadedMesh m;
  m.mesh.nodes = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)};
  m.mesh.polygons = {Polygon::Triangle(0, 1, 2)};
  m.skin = {SkinJoint{"root", -1, Eigen::Vector3d(0.5, 0.5, 0)}};
  m.frame.units = "m";
  m.frame.up = "y";
  m.frame.source = "test";
  m.notes = {"a note"};
  m.mesh_nodes = {"skin", "eye"};
  const std::string bytes = EncodeLoadedMesh(m);
  const LoadedMesh back = DecodeLoadedMesh("answer", bytes);
  EXPECT_EQ(back.mesh.nodes, m.mesh.nodes);
  EXPECT_EQ(back.mesh.polygons[0].nodes, m.mesh.polygons[0].nodes);
  EXPECT_EQ(back.skin[0].name, "root");
  EXPECT_EQ(back.frame.up, "y");
  EXPECT_FALSE(back.frame.front.has_value());
  EXPECT_EQ(back.notes, m.notes);
  EXPECT_EQ(back.mesh_nodes, m.mesh_nodes);
  // Every proper prefix (a child that died while writing) and a trailing byte are errors.
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    ExpectErrorContaining([&] { DecodeLoadedMesh("answer", bytes.substr(0, n)); }, "answer: ");
  }
  ExpectErrorContaining([&] { DecodeLoadedMesh("answer", bytes + "x"); }, "truncated or");
  // A polygon naming a node that does not exist.
  LoadedMesh bad = m;
  bad.mesh.polygons[0].nodes[2] = 3;
  ExpectErrorContaining([&] { DecodeLoadedMesh("answer", EncodeLoadedMesh(bad)); }, "polygons");
}

// --part on a scene format read through the plugin: the project's Collada fixture (node "skin",
// a closed octahedron of 8 triangles; node "eye", a tetrahedron of 4) and, when this Assimp can
// export one, the same scene as ASCII FBX. Only the named node's meshes are read; a name that
// is no mesh node is refused listing the mesh nodes; without --part the skin is the largest
// closed surface and the eye is set aside.
void ExpectPartSelectsOneNode(const std::string& path) {
  const LoadedMesh all = LoadMeshFileWithNotes(path);
  EXPECT_EQ(all.mesh.polygons.size(), 12u) << path;
  ASSERT_EQ(all.mesh_nodes.size(), 2u) << path;
  const LoadedMesh skin = LoadMeshFileWithNotes(path, MeshLoadOptions{"", "skin"});
  EXPECT_EQ(skin.mesh.polygons.size(), 8u) << path;
  const LoadedMesh eye = LoadMeshFileWithNotes(path, MeshLoadOptions{"", "eye"});
  EXPECT_EQ(eye.mesh.polygons.size(), 4u) << path;
  ExpectErrorContaining(
      [&] {
        LoadMeshFileWithNotes(path, MeshLoadOptions{"", "nose"});
      },
      "no mesh node named 'nose'; the mesh nodes are 'skin', 'eye'");
  BodyMeshOptions body;
  body.part = "eye";
  EXPECT_EQ(LoadBodyMesh(path, body).mesh.polygons.size(), 4u) << path;
  EXPECT_EQ(LoadBodyMesh(path).mesh.polygons.size(), 8u) << path;
}

TEST(AssimpReader, PartSelectsOneColladaNodeAndARefusalNamesTheNodes) {
  ExpectPartSelectsOneNode(FixturePath("mesh/skin_and_eye.dae"));
  // In process as well (the fuzzer's route): the same selection.
  AssimpReadOptions here;
  here.isolation = AssimpIsolation::kInProcess;
  EXPECT_EQ(ReadAssimpMesh(FixturePath("mesh/skin_and_eye.dae"), here, "skin").mesh.polygons.size(),
            8u);
  // Formats without nodes say where parts can be selected.
  const std::string dir = TempDir("assimp_part");
  std::ofstream(dir + "/t.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  ExpectErrorContaining(
      [&] {
        LoadMeshFileWithNotes(dir + "/t.obj", MeshLoadOptions{"", "skin"});
      },
      "glTF, FBX and Collada files only");
}

TEST(AssimpReader, PartSelectsOneFbxNodeOfTheFixtureExportedByAssimp) {
  // Set-up: the Collada fixture exported as ASCII FBX by this Assimp (its "fbxa" exporter: the
  // binary FBX that Assimp 5.2 writes its own importer refuses, "FBX-Tokenize ... block offset is
  // out of range").
  Assimp::Importer importer;
  const aiScene* scene = importer.ReadFile(FixturePath("mesh/skin_and_eye.dae"), 0);
  ASSERT_NE(scene, nullptr) << importer.GetErrorString();
  const std::string path = TempDir("assimp_part_fbx") + "/skin_and_eye.fbx";
  Assimp::Exporter exporter;
  if (exporter.Export(scene, "fbxa", path) != aiReturn_SUCCESS) {
    GTEST_SKIP() << "this Assimp cannot export FBX: " << exporter.GetErrorString();
  }
  ExpectPartSelectsOneNode(path);
}

}  // namespace
}  // namespace mannequin
