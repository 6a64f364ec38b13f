#include "io/mesh/stl.h"

#include <cctype>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace mannequin {
namespace {

// ASCII STL begins "solid" after any white space (what Assimp looks for), and is text: no NUL
// byte. A binary STL whose label begins "solid" (some CAD tools write that) has one in its
// triangle count (bytes 80-83) below 16.7 million triangles, and usually in its label's padding.
bool BeginsSolid(std::string_view head) {
  std::size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  return head.substr(i, 5) == "solid" && head.find('\0') == std::string_view::npos;
}

}  // namespace

StlStorage CheckStlStorage(const std::string& path, std::string_view head, std::uint64_t size) {
  const ErrorLocation where{path, 0, ""};
  if (size == 0) throw Error(where, "the file is empty (expected an STL mesh)");
  if (size >= kStlHeaderBytes && head.size() >= kStlHeaderBytes) {
    std::uint32_t count = 0;  // little-endian in the file
    for (int k = 3; k >= 0; --k) {
      count = count << 8 | static_cast<unsigned char>(head[80 + static_cast<std::size_t>(k)]);
    }
    const std::uint64_t expected = kStlHeaderBytes + kStlTriangleBytes * count;
    if (size == expected) {
      if (count == 0) throw Error(where, "a binary STL of 0 triangles (expected a mesh)");
      return StlStorage::kBinary;
    }
    if (BeginsSolid(head)) return StlStorage::kAscii;
    throw Error(where, "not an STL Assimp can read: as binary STL its header counts " +
                           std::to_string(count) + " triangles, which take " +
                           std::to_string(expected) + " bytes, but the file has " +
                           std::to_string(size) +
                           (size < expected ? " (truncated?)" : " (a wrong count?)") +
                           "; as ASCII STL it would be text beginning 'solid'");
  }
  if (BeginsSolid(head)) return StlStorage::kAscii;
  throw Error(where, "not an STL: " + std::to_string(size) +
                         " bytes, shorter than a binary STL's 84-byte header, and not ASCII "
                         "STL (which begins 'solid')");
}

StlStorage CheckStlFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!in || ec) throw Error(ErrorLocation{path, 0, ""}, "cannot open file for reading");
  std::string head(512, '\0');  // the header and then some: enough to tell text
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return CheckStlStorage(path, head, size);
}

}  // namespace mannequin
