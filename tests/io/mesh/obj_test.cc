#include "io/mesh/obj.h"

#include <gtest/gtest.h>

#include "body/edge_loops.h"
#include "core/error.h"
#include "io/text_reader.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

// Two unit quads side by side (nodes 1..6) and a triangle on top (node 7).
Mesh QuadsAndTriangle() {
  Mesh mesh;
  mesh.nodes = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {1, 1, 0.25}, {2, 1, 0}, {1, 2, 0.1}};
  mesh.NumberNodesSequentially();
  mesh.polygons = {Polygon::Quad(0, 1, 4, 3), Polygon::Quad(1, 2, 5, 4),
                   Polygon::Triangle(3, 4, 6)};
  return mesh;
}

void ExpectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i], b.nodes[i]) << "node " << i;  // exact: shortest round-trip text
  }
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    EXPECT_EQ(a.polygons[i].size, b.polygons[i].size) << "polygon " << i;
    for (int k = 0; k < a.polygons[i].size; ++k) {
      EXPECT_EQ(a.polygons[i].nodes[k], b.polygons[i].nodes[k]) << "polygon " << i << " " << k;
    }
  }
}

TEST(Obj, RoundTripsTrianglesAndQuadsExactly) {
  Mesh mesh = QuadsAndTriangle();
  mesh.nodes[2] = {0.1 + 0.2, -1e-17, 123456.789012345678};  // needs all 17 digits
  const Mesh back = ParseObj("mem.obj", FormatObj(mesh));
  ExpectSameMesh(mesh, back);
  EXPECT_EQ(back.node_numbers, (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
}

TEST(Obj, RoundTripsThroughAFileWithAGroupName) {
  const std::string dir = testing::TempDir("obj_roundtrip");
  const std::string path = dir + "/mesh.obj";
  WriteObjFile(path, QuadsAndTriangle(), "body");
  ExpectSameMesh(QuadsAndTriangle(), ReadObjFile(path, "body"));
  ExpectSameMesh(QuadsAndTriangle(), ReadObjFile(path));
  EXPECT_EQ(ListObjGroups(path), (std::vector<std::string>{"body"}));
}

constexpr const char* kGroups =
    "# two groups and an object\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvn 0 0 1\n"
    "g first\n"
    "f 1/1 2/1 3/1\n"
    "v 2 0 0\nv 2 1 0\n"
    "g second shared\n"
    "usemtl skin\ns 1\n"
    "f 2//1 5//1 6//1 3//1\n"
    "o thing\n"
    "f -3/1/1 -1/1/1 1/1/1\n"
    "g shared\n"
    "f 1 3 4\n";

TEST(Obj, ReadsEveryFaceWithoutAGroup) {
  const Mesh mesh = ParseObj("g.obj", kGroups);
  EXPECT_EQ(mesh.nodes.size(), 6u);
  ASSERT_EQ(mesh.polygons.size(), 4u);
  EXPECT_EQ(mesh.polygons[1].size, 4);
  // -3 and -1 are relative to the 6 vertices defined so far: vertices 4 and 6.
  EXPECT_EQ(mesh.polygons[2].nodes[0], 3);
  EXPECT_EQ(mesh.polygons[2].nodes[1], 5);
}

TEST(Obj, ReadsOnlyTheNamedGroupKeepingFileNumbers) {
  const Mesh second = ParseObj("g.obj", kGroups, "second");
  ASSERT_EQ(second.polygons.size(), 1u);
  EXPECT_EQ(second.nodes.size(), 4u);
  EXPECT_EQ(second.node_numbers, (std::vector<int>{2, 3, 5, 6}));
  // Polygon 2 5 6 3 in file numbers = indices 0 2 3 1 into the group's nodes.
  EXPECT_EQ(second.polygons[0].nodes, (std::array<int, 4>{0, 2, 3, 1}));
  EXPECT_EQ(second.nodes[2], Eigen::Vector3d(2, 0, 0));

  // A face belongs to every name on the last g line; `o` starts a new object (not in the
  // earlier groups) and a later `g` line names the groups again.
  const Mesh shared = ParseObj("g.obj", kGroups, "shared");
  ASSERT_EQ(shared.polygons.size(), 2u);
  EXPECT_EQ(shared.polygons[0].size, 4);
  EXPECT_EQ(shared.polygons[1].size, 3);

  const Mesh thing = ParseObj("g.obj", kGroups, "thing");
  ASSERT_EQ(thing.polygons.size(), 2u);  // its own face and the one of `g shared` inside it
  EXPECT_EQ(ParseObj("g.obj", kGroups, "first").polygons.size(), 1u);
  EXPECT_EQ(ParseObjGroups(kGroups),
            (std::vector<std::string>{"first", "second", "shared", "thing"}));
}

TEST(Obj, MissingGroupListsTheGroupsTheFileHas) {
  try {
    ParseObj("g.obj", kGroups, "body");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_EQ(e.where().file, "g.obj");
    EXPECT_NE(std::string(e.what()).find("no g/o group named 'body'"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("first, second, shared, thing"), std::string::npos);
  }
}

TEST(Obj, TriangulatesLargerFacesAsAFanAndSaysSo) {
  MeshReadReport report;
  const Mesh mesh =
      ParseObj("p.obj", "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 1 0\nf 1 2 3 4 5\n", "", &report);
  ASSERT_EQ(mesh.polygons.size(), 3u);
  EXPECT_EQ(report.triangulated_faces, 1);
  EXPECT_EQ(report.triangles_added, 3);
  // The fan keeps the pentagon's five boundary sides: one loop through all five nodes.
  const EdgeLoopResult loops = FindEdgeLoops(mesh);
  ASSERT_EQ(loops.loops.size(), 1u);
  EXPECT_EQ(loops.loops[0].nodes.size(), 5u);
}

// A scan's or a decimator's degenerate faces: a vertex named twice in a row is folded away
// (a quad becomes a triangle, also across the wrap), a face left with two nodes is dropped,
// each counted; a repeat further apart (a bow tie) is still refused.
TEST(Obj, FoldsFacesNamingAVertexTwiceInARowAndSaysSo) {
  MeshReadReport report;
  const Mesh mesh = ParseObj(
      "d.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 2 3\nf 1 3 4 1\nf 2 2 3\nf 1 2 3 4\n", "",
      &report);
  ASSERT_EQ(mesh.polygons.size(), 3u);
  EXPECT_EQ(mesh.polygons[0].size, 3);
  EXPECT_EQ(mesh.polygons[1].size, 3);
  EXPECT_EQ(mesh.polygons[2].size, 4);
  EXPECT_EQ(report.collapsed_faces, 2);
  EXPECT_EQ(report.dropped_faces, 1);
  EXPECT_THROW(ParseObj("b.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 1 3\n"), Error);
}

TEST(Obj, AcceptsCrlfTabsAndCommentsAfterStatements) {
  const Mesh mesh = ParseObj("c.obj", "v\t0 0 0\r\nv 1 0 0 # x\r\nv 0 1 0\r\n\r\nf 1 2 3\r\n");
  ASSERT_EQ(mesh.nodes.size(), 3u);
  EXPECT_EQ(mesh.nodes[1], Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(mesh.polygons.size(), 1u);
}

// MakeHuman's base mesh (SPEC 7 example: `--group body`).
const std::string kMakeHuman = testing::SharedDataPath("makehuman/base.obj");

TEST(Obj, MakeHumanBodyGroupIsAClosedQuadMesh) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kMakeHuman);
  const Mesh body = ReadObjFile(kMakeHuman, "body");
  ASSERT_EQ(body.polygons.size(), 13378u);
  for (const Polygon& p : body.polygons) ASSERT_EQ(p.size, 4);
  const EdgeLoopResult result = FindEdgeLoops(body);
  EXPECT_TRUE(result.loops.empty());
  EXPECT_TRUE(result.diagnostics.non_manifold_sides.empty());
  EXPECT_TRUE(result.diagnostics.open_chains.empty());
  EXPECT_TRUE(result.diagnostics.unreferenced_nodes.empty());  // only used nodes are kept
}

TEST(Obj, MakeHumanWholeFileHas28Loops) {
  MANNEQUIN_REQUIRE_SHARED_DATA(kMakeHuman);
  EXPECT_EQ(ListObjGroups(kMakeHuman).size(), 139u);
  const Mesh all = ReadObjFile(kMakeHuman);
  const EdgeLoopResult result = FindEdgeLoops(all);
  EXPECT_EQ(result.loops.size(), 28u);
  EXPECT_TRUE(result.diagnostics.open_chains.empty());
  for (const EdgeLoop& loop : result.loops) {
    EXPECT_GT(loop.length, 0.0);
    EXPECT_TRUE(loop.centroid.allFinite());
  }
}

}  // namespace
}  // namespace mannequin
