#include "io/mesh/ply.h"

#include <gtest/gtest.h>

#include <cstring>

#include "body/edge_loops.h"
#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

Mesh QuadsAndTriangle() {
  Mesh mesh;
  mesh.nodes = {{0, 0, 0},    {1, 0, 0}, {0.1 + 0.2, -1e-300, 7},    {0, 1, 0},
                {1, 1, 0.25}, {2, 1, 0}, {1, 2, 123456.789012345678}};
  mesh.NumberNodesSequentially();
  mesh.polygons = {Polygon::Quad(0, 1, 4, 3), Polygon::Quad(1, 2, 5, 4),
                   Polygon::Triangle(3, 4, 6)};
  return mesh;
}

void ExpectSameMesh(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) EXPECT_EQ(a.nodes[i], b.nodes[i]) << i;
  ASSERT_EQ(a.polygons.size(), b.polygons.size());
  for (std::size_t i = 0; i < a.polygons.size(); ++i) {
    ASSERT_EQ(a.polygons[i].size, b.polygons[i].size) << "polygon " << i;
    for (int k = 0; k < a.polygons[i].size; ++k) {
      EXPECT_EQ(a.polygons[i].nodes[k], b.polygons[i].nodes[k]) << "polygon " << i;
    }
  }
}

TEST(Ply, AsciiRoundTripsTrianglesAndQuadsExactly) {
  const std::string text = FormatPly(QuadsAndTriangle(), PlyFormat::kAscii);
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  const Mesh back = ParsePly("mem.ply", text);
  ExpectSameMesh(QuadsAndTriangle(), back);
  EXPECT_EQ(back.node_numbers, (std::vector<int>{1, 2, 3, 4, 5, 6, 7}));
}

TEST(Ply, BinaryLittleEndianRoundTripsExactly) {
  const std::string data = FormatPly(QuadsAndTriangle(), PlyFormat::kBinaryLittleEndian);
  EXPECT_EQ(data.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  ExpectSameMesh(QuadsAndTriangle(), ParsePly("mem.ply", data));
}

TEST(Ply, RoundTripsThroughFiles) {
  const std::string dir = testing::TempDir("ply_roundtrip");
  WritePlyFile(dir + "/a.ply", QuadsAndTriangle(), PlyFormat::kAscii);
  WritePlyFile(dir + "/b.ply", QuadsAndTriangle());
  ExpectSameMesh(QuadsAndTriangle(), ReadPlyFile(dir + "/a.ply"));
  ExpectSameMesh(QuadsAndTriangle(), ReadPlyFile(dir + "/b.ply"));
}

TEST(Ply, AsciiSkipsOtherPropertiesAndElements) {
  const std::string text =
      "ply\r\nformat ascii 1.0\ncomment from a scanner\nobj_info anything\n"
      "element vertex 4\nproperty float nx\nproperty float x\nproperty float y\n"
      "property float z\nproperty uchar red\n"
      "element face 2\nproperty uchar flags\nproperty list uchar int vertex_index\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
      "end_header\n"
      "9 0 0 0 255\n9 1 0 0 255\n9 1 1 0 255\n9 0 1 0 255\n"
      "0 3 0 1 2\n\n0 3 0 2 3\n"
      "0 1\n";
  const Mesh mesh = ParsePly("s.ply", text);
  ASSERT_EQ(mesh.nodes.size(), 4u);
  EXPECT_EQ(mesh.nodes[2], Eigen::Vector3d(1, 1, 0));
  ASSERT_EQ(mesh.polygons.size(), 2u);
  EXPECT_EQ(mesh.polygons[1].nodes, (std::array<int, 4>{0, 2, 3, 3}));
  // The two triangles make a square: one loop of length 4 around (0.5, 0.5, 0).
  const EdgeLoopResult loops = FindEdgeLoops(mesh);
  ASSERT_EQ(loops.loops.size(), 1u);
  EXPECT_DOUBLE_EQ(loops.loops[0].length, 4.0);
  EXPECT_TRUE(loops.loops[0].centroid.isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
}

template <typename T>
void Put(std::string& out, T value, bool big) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big) std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

// A float32 vertex list with an extra property and uint16 face indices, in either byte order.
std::string HandWrittenBinary(bool big) {
  std::string out = std::string("ply\nformat ") +
                    (big ? "binary_big_endian" : "binary_little_endian") +
                    " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                    "property uchar confidence\nelement face 1\n"
                    "property list uchar ushort vertex_indices\nend_header\n";
  const float xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {1, 2, 0}, {0, 2, 0.5f}};
  for (const auto& p : xyz) {
    for (float c : p) Put(out, c, big);
    Put<uint8_t>(out, 7, big);
  }
  Put<uint8_t>(out, 4, big);
  for (uint16_t i : {0, 1, 2, 3}) Put(out, i, big);
  return out;
}

TEST(Ply, ReadsHandWrittenBinaryInBothByteOrders) {
  for (const bool big : {false, true}) {
    const Mesh mesh = ParsePly("h.ply", HandWrittenBinary(big));
    ASSERT_EQ(mesh.nodes.size(), 4u);
    EXPECT_EQ(mesh.nodes[3], Eigen::Vector3d(0, 2, 0.5));
    ASSERT_EQ(mesh.polygons.size(), 1u);
    EXPECT_EQ(mesh.polygons[0].size, 4);
    EXPECT_EQ(mesh.polygons[0].nodes, (std::array<int, 4>{0, 1, 2, 3}));
  }
}

TEST(Ply, TriangulatesLargerFacesAsAFanAndSaysSo) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 5\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n2 1 0\n1 2 0\n0 1 0\n5 0 1 2 3 4\n";
  MeshReadReport report;
  const Mesh mesh = ParsePly("p.ply", text, &report);
  EXPECT_EQ(mesh.polygons.size(), 3u);
  EXPECT_EQ(report.triangulated_faces, 1);
  EXPECT_EQ(report.triangles_added, 3);
}

// As OBJ: a vertex named twice in a row is folded away, a face left with two nodes dropped.
TEST(Ply, FoldsFacesNamingAVertexTwiceInARowAndSaysSo) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\n"
      "property double z\nelement face 3\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 1 2\n3 2 2 3\n4 0 1 2 3\n";
  MeshReadReport report;
  const Mesh mesh = ParsePly("d.ply", text, &report);
  ASSERT_EQ(mesh.polygons.size(), 2u);
  EXPECT_EQ(mesh.polygons[0].size, 3);
  EXPECT_EQ(report.collapsed_faces, 1);
  EXPECT_EQ(report.dropped_faces, 1);
}

// Faces that all fold to fewer than 3 distinct vertices leave no face: refused at the face
// element as an empty mesh (OBJ refuses the same), never handed on as a mesh of bare nodes.
TEST(Ply, RefusesAMeshWhoseFacesAllFoldAway) {
  const std::string text =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 0 1\n";
  try {
    ParsePly("f.ply", text);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("f.ply:7: element face: no faces"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace mannequin
