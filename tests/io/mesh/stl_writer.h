// STL as a scanner writes it, for tests (the project reads STL, it writes none): every polygon
// as triangles (quads split along their first diagonal), each with its own three corners and a
// facet normal, binary (little-endian floats) or ASCII.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "body/mesh.h"

namespace mannequin::testing {

// The mesh's triangles as corner triples.
inline std::vector<std::array<Eigen::Vector3d, 3>> StlTriangles(const Mesh& mesh) {
  std::vector<std::array<Eigen::Vector3d, 3>> out;
  for (const Polygon& p : mesh.polygons) {
    for (int k = 1; k + 1 < p.size; ++k) {
      out.push_back({mesh.nodes[p.nodes[0]], mesh.nodes[p.nodes[k]], mesh.nodes[p.nodes[k + 1]]});
    }
  }
  return out;
}

inline Eigen::Vector3d FacetNormal(const std::array<Eigen::Vector3d, 3>& t) {
  return (t[1] - t[0]).cross(t[2] - t[0]).normalized();
}

inline std::string FormatBinaryStl(const Mesh& mesh) {
  static_assert(std::endian::native == std::endian::little, "STL is little-endian");
  const auto triangles = StlTriangles(mesh);
  std::string out(80, ' ');
  out.replace(0, 22, "binary STL, mannequin ");  // not "solid": that would say ASCII
  const auto count = static_cast<std::uint32_t>(triangles.size());
  out.append(reinterpret_cast<const char*>(&count), 4);
  auto put = [&](const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(v[k]);
      out.append(reinterpret_cast<const char*>(&f), 4);
    }
  };
  for (const auto& t : triangles) {
    put(FacetNormal(t));
    for (const auto& c : t) put(c);
    out.append(2, '\0');
  }
  return out;
}

inline std::string FormatAsciiStl(const Mesh& mesh, const std::string& name = "body") {
  std::string out = "solid " + name + "\n";
  char line[160];
  auto put = [&](const char* what, const Eigen::Vector3d& v) {
    std::snprintf(line, sizeof line, "%s %.9g %.9g %.9g\n", what, v.x(), v.y(), v.z());
    out += line;
  };
  for (const auto& t : StlTriangles(mesh)) {
    put("  facet normal", FacetNormal(t));
    out += "    outer loop\n";
    for (const auto& c : t) put("      vertex", c);
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid " + name + "\n";
}

inline void WriteBytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace mannequin::testing
