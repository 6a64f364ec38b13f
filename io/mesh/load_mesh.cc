#include "io/mesh/load_mesh.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "io/legacy/segment_file.h"

namespace mannequin {

Mesh LoadMeshFile(const std::string& path, const MeshLoadOptions& options) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (ext == ".seg") {
    (void)options;
    return ReadSegmentFile(path).WorldMesh();
  }
  throw Error(ErrorLocation{path, 0, "file type"},
              "unknown mesh file type '" + ext + "', expected .seg, .obj or .ply");
}

}  // namespace mannequin
