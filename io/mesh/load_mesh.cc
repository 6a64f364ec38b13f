#include "io/mesh/load_mesh.h"

#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "io/legacy/segment_file.h"
#include "io/mesh/assimp_plugin.h"
#include "io/mesh/gltf_reader.h"
#include "io/mesh/obj.h"
#include "io/mesh/ply.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

std::string Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

bool IsAssimpMeshFile(const std::string& path) {
  const std::string ext = Extension(path);
  return ext == ".fbx" || ext == ".dae" || ext == ".zae";
}

LoadedMesh LoadMeshFileWithNotes(const std::string& path, const MeshLoadOptions& options) {
  const std::string ext = Extension(path);
  const bool scene = ext == ".glb" || ext == ".gltf" || IsAssimpMeshFile(path);
  if (!options.group.empty() && scene) {
    throw Error(ErrorLocation{path, 0, "group"},
                "a group ('" + options.group + "') can only be selected in OBJ files");
  }
  if (!options.part.empty() && !scene) {
    throw Error(ErrorLocation{path, 0, "part"},
                "a part ('" + options.part +
                    "') can be selected in glTF, FBX and Collada files only (OBJ: --group)");
  }
  if (ext == ".glb" || ext == ".gltf") return ReadGltfMesh(path, options.part);
  if (IsAssimpMeshFile(path)) return ReadAssimpMesh(path, {}, options.part);
  LoadedMesh loaded;
  MeshReadReport report;
  if (ext == ".obj") {
    loaded.mesh = ReadObjFile(path, options.group, &report);
  } else if (!options.group.empty() && (ext == ".seg" || ext == ".ply")) {
    throw Error(ErrorLocation{path, 0, "group"},
                "a group ('" + options.group + "') can only be selected in OBJ files");
  } else if (ext == ".seg") {
    BodySegment segment = ReadSegmentFile(path);
    segment.MoveToWorld();
    loaded.mesh = std::move(segment.mesh);
  } else if (ext == ".ply") {
    loaded.mesh = ReadPlyFile(path, &report);
  } else {
    throw Error(ErrorLocation{path, 0, "file type"},
                "unknown mesh file type '" + ext +
                    "', expected .seg, .obj, .ply, .glb, .gltf, .fbx, .dae or .zae");
  }
  if (report.triangulated_faces > 0) {
    loaded.notes.push_back(path + ": " + std::to_string(report.triangulated_faces) +
                           " faces with more than 4 nodes were split into " +
                           std::to_string(report.triangles_added) + " triangles (fan)");
  }
  if (report.collapsed_faces > 0 || report.dropped_faces > 0) {
    loaded.notes.push_back(path + ": " + std::to_string(report.collapsed_faces) +
                           " faces naming a vertex twice in a row kept with the repeat folded "
                           "away, " +
                           std::to_string(report.dropped_faces) +
                           " left with fewer than 3 distinct nodes dropped");
  }
  return loaded;
}

Mesh LoadMeshFile(const std::string& path, const MeshLoadOptions& options) {
  return LoadMeshFileWithNotes(path, options).mesh;
}

}  // namespace mannequin
