// LoadBodyMesh: seams welded, small separate parts (eyes) set aside with a note, and a mesh in
// separate pieces of body size (a jointed mannequin) refused, naming the pieces.
#include "io/mesh/body_mesh.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "core/error.h"
#include "tests/support/test_support.h"

namespace mannequin {
namespace {

struct Box {
  Eigen::Vector3d centre;
  Eigen::Vector3d half;
};

// Closed axis-aligned boxes (8 nodes, 6 quads each) as one OBJ; the boxes share no node.
std::string WriteBoxes(const std::string& name, const std::vector<Box>& boxes) {
  const std::string path = testing::TempDir("body_mesh") + "/" + name + ".obj";
  std::ofstream out(path);
  int base = 1;
  for (const Box& b : boxes) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d corner(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
      const Eigen::Vector3d p = b.centre + corner.cwiseProduct(b.half);
      out << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    }
    for (const auto& q : std::vector<std::array<int, 4>>{
             {0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}}) {
      out << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << " " << base + q[3]
          << "\n";
    }
    base += 8;
  }
  return path;
}

TEST(BodyMesh, SmallPartsInsideTheBodyAreSetAsideWithANote) {
  // A 1.8 m "body" with two eyes inside its box.
  const std::string path = WriteBoxes("eyes", {{{0, 0, 0.9}, {0.15, 0.25, 0.9}},
                                               {{0.12, 0.03, 1.65}, {0.01, 0.01, 0.01}},
                                               {{0.12, -0.03, 1.65}, {0.01, 0.01, 0.01}}});
  const LoadedMesh body = LoadBodyMesh(path);
  EXPECT_EQ(body.mesh.nodes.size(), 8u);
  bool reported = false;
  for (const auto& n : body.notes) reported |= n.find("3 separate parts") != std::string::npos;
  EXPECT_TRUE(reported);
}

TEST(BodyMesh, SeparatePiecesOfBodySizeAreRefused) {
  // Torso, pelvis and two legs as separate blocks: the torso spans about a third of the whole.
  const std::string path = WriteBoxes("jointed", {{{0, 0, 1.3}, {0.11, 0.17, 0.2}},
                                                  {{0, 0, 0.95}, {0.1, 0.16, 0.1}},
                                                  {{0, 0.09, 0.45}, {0.06, 0.06, 0.4}},
                                                  {{0, -0.09, 0.45}, {0.06, 0.06, 0.4}}});
  try {
    LoadBodyMesh(path);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path + ": no single body surface: 4 separate parts"), std::string::npos)
        << what;
    EXPECT_NE(what.find("part 4:"), std::string::npos) << what;
  }
}

TEST(BodyMesh, OptionsAreChecked) {
  BodyMeshOptions options;
  options.min_body_span = 0.0;
  EXPECT_THROW(options.Check(), Error);
  options.min_body_span = 1.5;
  EXPECT_THROW(options.Check(), Error);
}

}  // namespace
}  // namespace mannequin
