// STL (binary and ASCII), OFF and 3MF through the Assimp plugin: STL's corners welded into
// shared nodes within a fraction of the mesh's size, nothing declared about units or axes, and
// malformed files (empty, truncated, a count that does not match, NaN, a broken zip) refused in
// one line naming the file. Bodies from STL and 3MF are held to the OBJ's bars in
// tests/app/wild_corpus_test.cc.
#include "io/mesh/stl.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "body/mesh_weld.h"
#include "core/error.h"
#include "io/mesh/load_mesh.h"
#include "tests/io/mesh/stl_writer.h"
#include "tests/io/mesh/threemf_writer.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

using ::mannequin::testing::ExpectErrorContaining;
using ::mannequin::testing::Format3mf;
using ::mannequin::testing::FormatAsciiStl;
using ::mannequin::testing::FormatBinaryStl;
using ::mannequin::testing::TempDir;
using ::mannequin::testing::WriteBytes;

// A closed cube of side `a`, quads wound outwards.
Mesh Cube(double a) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.nodes.emplace_back(a * (i & 1), a * (i >> 1 & 1), a * (i >> 2));
  m.polygons = {Polygon::Quad(0, 2, 3, 1), Polygon::Quad(4, 5, 7, 6), Polygon::Quad(0, 1, 5, 4),
                Polygon::Quad(2, 6, 7, 3), Polygon::Quad(0, 4, 6, 2), Polygon::Quad(1, 3, 7, 5)};
  m.NumberNodesSequentially();
  return m;
}

// One line naming the file: what a user sees after "mannequin: ".
void ExpectOneLineError(const std::string& path, const std::string& needle) {
  try {
    LoadMeshFileWithNotes(path);
    ADD_FAILURE() << path << ": expected an Error containing '" << needle << "'";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(needle), std::string::npos) << what;
    EXPECT_NE(what.find(path), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
  }
}

TEST(StlReader, BinaryAndAsciiCubesAreOneClosedSurfaceOfSharedNodes) {
  const std::string dir = TempDir("stl_cube");
  for (double a : {1.0, 1000.0}) {  // metres and millimetres: the weld is relative
    for (bool binary : {true, false}) {
      const std::string path = dir + (binary ? "/cube.stl" : "/cube_ascii.STL");
      WriteBytes(path, binary ? FormatBinaryStl(Cube(a)) : FormatAsciiStl(Cube(a)));
      const LoadedMesh m = LoadMeshFileWithNotes(path);
      EXPECT_EQ(m.mesh.nodes.size(), 8u) << path << " side " << a;
      EXPECT_EQ(m.mesh.polygons.size(), 12u);
      const std::vector<MeshPart> parts = SplitConnectedParts(m.mesh);
      ASSERT_EQ(parts.size(), 1u);
      EXPECT_TRUE(parts[0].Closed());
      EXPECT_NEAR(parts[0].area, 6 * a * a, 1e-6 * a * a);
      ASSERT_EQ(m.mesh.node_numbers.size(), 8u);
      EXPECT_EQ(m.mesh.node_numbers.back(), 8);  // 1..n in order of first use
      ASSERT_EQ(m.notes.size(), 1u);
      EXPECT_NE(m.notes[0].find("STL: 36 triangle corners welded into 8 nodes"), std::string::npos)
          << m.notes[0];
      // STL states neither units nor axes: they are inferred as for OBJ.
      EXPECT_FALSE(m.frame.units.has_value());
      EXPECT_FALSE(m.frame.up.has_value());
      EXPECT_FALSE(m.frame.front.has_value());
    }
  }
}

// Corners a float's rounding apart are one node; corners 1e-4 of the size apart (a scanner's
// nodes are ~1e-3 of a body apart) stay two, at any scale.
TEST(StlReader, WeldToleranceIsAFractionOfTheMeshSize) {
  const std::string dir = TempDir("stl_tolerance");
  for (double a : {1.0, 1000.0}) {
    const double diagonal = std::sqrt(2.0) * a;
    for (auto [fraction, nodes] : {std::pair{2e-7, 4u}, std::pair{1e-4, 5u}}) {
      Mesh m;
      m.nodes = {{0, 0, 0}, {a, 0, 0}, {0, a, 0}, {a, a, 0}, {a + fraction * diagonal, 0, 0}};
      m.polygons = {Polygon::Triangle(0, 1, 2), Polygon::Triangle(4, 3, 2)};
      const std::string path = dir + "/two.stl";
      WriteBytes(path, FormatBinaryStl(m));
      EXPECT_EQ(LoadMeshFile(path).nodes.size(), nodes) << "side " << a << ", " << fraction;
    }
  }
}

TEST(StlReader, OffIsReadThroughAssimp) {
  const std::string dir = TempDir("off_cube");
  const std::string path = dir + "/cube.off";
  std::string off = "OFF\n8 6 0\n";
  const Mesh cube = Cube(2.0);
  for (const auto& p : cube.nodes)
    off += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z()) + "\n";
  for (const Polygon& p : cube.polygons) {
    off += "4";
    for (int k = 0; k < 4; ++k) off += " " + std::to_string(p.nodes[k]);
    off += "\n";
  }
  WriteBytes(path, off);
  const LoadedMesh m = LoadMeshFileWithNotes(path);
  EXPECT_EQ(m.mesh.polygons.size(), 12u);  // triangulated by Assimp
  EXPECT_FALSE(m.frame.units.has_value());
  const WeldResult welded = WeldCoincidentNodes(m.mesh, 1e-9);
  EXPECT_EQ(welded.mesh.nodes.size(), 8u);
  EXPECT_TRUE(SplitConnectedParts(welded.mesh)[0].Closed());
}

// 3MF (a zip of XML; shared vertices) through Assimp: the mesh as written, in the file's unit,
// nothing declared (Assimp 5.2 passes on neither the unit nor 3MF's +Z up).
TEST(ThreeMfReader, ZippedModelIsReadAsWrittenWithNothingDeclared) {
  const std::string dir = TempDir("3mf_cube");
  const std::string path = dir + "/cube.3mf";
  WriteBytes(path, Format3mf(Cube(10.0)));
  const LoadedMesh m = LoadMeshFileWithNotes(path);
  EXPECT_EQ(m.mesh.nodes.size(), 8u);
  EXPECT_EQ(m.mesh.polygons.size(), 12u);
  const std::vector<MeshPart> parts = SplitConnectedParts(m.mesh);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_TRUE(parts[0].Closed());
  EXPECT_NEAR(parts[0].size, std::sqrt(300.0), 1e-9);
  EXPECT_FALSE(m.frame.units.has_value());
  EXPECT_FALSE(m.frame.up.has_value());
  const std::string junk = dir + "/junk.3mf";
  WriteBytes(junk, "PK\x03\x04 this is no zip");
  ExpectOneLineError(junk, "cannot read with Assimp");
  std::string cut = Format3mf(Cube(10.0));
  WriteBytes(junk, cut.substr(0, cut.size() / 2));
  ExpectOneLineError(junk, "cannot read with Assimp");
}

TEST(StlReader, MalformedFilesAreRefusedInOneLineNamingTheFile) {
  const std::string dir = TempDir("stl_bad");
  const std::string good = FormatBinaryStl(Cube(1.0));  // 84 + 12 x 50 bytes
  auto write = [&](const std::string& name, const std::string& bytes) {
    WriteBytes(dir + "/" + name, bytes);
    return dir + "/" + name;
  };
  ExpectOneLineError(write("empty.stl", ""), "the file is empty");
  ExpectOneLineError(write("short.stl", good.substr(0, 40)), "shorter than a binary STL's");
  ExpectOneLineError(write("truncated.stl", good.substr(0, 84 + 50 * 5 + 17)),
                     "header counts 12 triangles, which take 684 bytes, but the file has 351 "
                     "(truncated?)");
  std::string miscounted = good;
  miscounted[80] = 13;
  ExpectOneLineError(write("miscounted.stl", miscounted), "counts 13 triangles");
  ExpectOneLineError(write("zero.stl", good.substr(0, 80) + std::string(4, '\0')),
                     "a binary STL of 0 triangles");
  std::string nan = good;
  const float not_a_number = std::numeric_limits<float>::quiet_NaN();
  std::memcpy(nan.data() + 84 + 12 + 4, &not_a_number, 4);  // first triangle, corner 1, y
  ExpectOneLineError(write("nan.stl", nan), "vertex 1 of 36 is not a finite number");
  const std::string ascii = FormatAsciiStl(Cube(1.0));
  std::string inf = ascii;
  inf.replace(inf.find("vertex ") + 7, 1, "inf ");
  ExpectOneLineError(write("inf_ascii.stl", inf), "is not a finite number");
  // Cut in the middle of a corner's line, as a download that stopped.
  const std::string cut = ascii.substr(0, ascii.find("vertex ", ascii.size() / 2) + 7);
  ExpectOneLineError(write("cut_ascii.stl", cut), "cannot read with Assimp");
  ExpectOneLineError(write("no_facets.stl", "solid empty\nendsolid empty\n"),
                     "cannot read with Assimp");
  ExpectErrorContaining([&] { LoadMeshFileWithNotes(dir + "/missing.stl"); }, "cannot open");
  ExpectOneLineError(write("scan.wrl", "#VRML V2.0 utf8\n"), "export the scan as OBJ, PLY or STL");
  ExpectErrorContaining(
      [&] {
        LoadMeshFileWithNotes(dir + "/x.stl", MeshLoadOptions{"body", ""});
      },
      "only be selected in OBJ");
  ExpectErrorContaining(
      [&] {
        LoadMeshFileWithNotes(dir + "/x.stl", MeshLoadOptions{"", "body"});
      },
      "glTF, FBX and Collada files only");
}

// The storage check alone (what fuzz_mesh_scene's STL inputs reach first).
TEST(StlStorage, BinaryByExactSizeAsciiBySolid) {
  std::string header(80, '\0');
  const std::string one = header + std::string("\x01\0\0\0", 4) + std::string(50, '\0');
  EXPECT_EQ(CheckStlStorage("a.stl", one, one.size()), StlStorage::kBinary);
  // A binary file whose label begins "solid" (some CAD tools write that) is still binary.
  const std::string labelled = "solid part" + one.substr(10);
  EXPECT_EQ(CheckStlStorage("b.stl", labelled, labelled.size()), StlStorage::kBinary);
  EXPECT_EQ(CheckStlStorage("c.stl", "  solid x\nendsolid x\n", 22), StlStorage::kAscii);
  ExpectErrorContaining([&] { CheckStlStorage("d.stl", one, one.size() + 1); },
                        "but the file has 135 (a wrong count?)");
  ExpectErrorContaining([&] { CheckStlStorage("e.stl", "soli", 4); }, "not an STL: 4 bytes");
  // Labelled "solid" and cut short: binary still (its count has a NUL byte), not ASCII.
  ExpectErrorContaining(
      [&] { CheckStlStorage("f.stl", labelled, labelled.size() - 7); },
      "its header counts 1 triangles, which take 134 bytes, but the file has 127");
}

}  // namespace
}  // namespace mannequin
