#include "io/mesh/load_mesh.h"

#include <algorithm>
#include <filesystem>

#include "body/mesh_weld.h"
#include "core/error.h"
#include "io/legacy/segment_file.h"
#include "io/mesh/assimp_plugin.h"
#include "io/mesh/gltf_reader.h"
#include "io/mesh/obj.h"
#include "io/mesh/ply.h"
#include "io/mesh/stl.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

std::string Extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

std::string Count(std::size_t n, const char* what) { return std::to_string(n) + " " + what; }

// STL: one node per triangle corner, welded into shared nodes; the note says what it did.
LoadedMesh ReadStl(const std::string& path) {
  CheckStlFile(path);  // a truncated or miscounted binary STL named as such, before the import
  LoadedMesh loaded = ReadAssimpMesh(path);
  const std::size_t corners = loaded.mesh.nodes.size();
  const double tolerance = kStlWeldFraction * BoundingBoxDiagonal(loaded.mesh);
  WeldResult welded = WeldCoincidentNodes(loaded.mesh, tolerance);
  loaded.mesh = std::move(welded.mesh);
  loaded.mesh.node_numbers.clear();  // STL numbers no vertices: 1..n in order of first use
  loaded.mesh.NumberNodesSequentially();
  std::string note = path + ": STL: " + Count(corners, "triangle corners") + " welded into " +
                     Count(loaded.mesh.nodes.size(), "nodes");
  if (welded.dropped_polygons > 0) {
    note += ", " + Count(static_cast<std::size_t>(welded.dropped_polygons),
                         "collapsed or repeated triangles dropped");
  }
  loaded.notes.push_back(note);
  if (loaded.mesh.polygons.empty()) {
    throw Error(ErrorLocation{path, 0, ""}, "no triangles left after welding their corners");
  }
  return loaded;
}

}  // namespace

bool IsAssimpSurfaceFile(const std::string& path) {
  const std::string ext = Extension(path);
  return ext == ".stl" || ext == ".off" || ext == ".3mf";
}

bool IsAssimpMeshFile(const std::string& path) {
  const std::string ext = Extension(path);
  return ext == ".fbx" || ext == ".dae" || ext == ".zae";
}

LoadedMesh LoadMeshFileWithNotes(const std::string& path, const MeshLoadOptions& options) {
  const std::string ext = Extension(path);
  const bool scene = ext == ".glb" || ext == ".gltf" || IsAssimpMeshFile(path);
  const bool known =
      scene || IsAssimpSurfaceFile(path) || ext == ".obj" || ext == ".ply" || ext == ".seg";
  if (!known) {
    // VRML, which some body scanners export: Debian's Assimp 5.2 has no reader for it.
    const bool vrml = ext == ".wrl" || ext == ".vrml";
    throw Error(
        ErrorLocation{path, 0, "file type"},
        "unknown mesh file type '" + ext +
            "', expected .seg, .obj, .ply, .stl, .off, .3mf, .glb, .gltf, .fbx, .dae or .zae" +
            (vrml ? " (VRML is not read: export the scan as OBJ, PLY or STL)" : ""));
  }
  if (!options.group.empty() && ext != ".obj") {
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
  if (ext == ".stl") return ReadStl(path);
  if (ext == ".off" || ext == ".3mf") return ReadAssimpMesh(path);
  LoadedMesh loaded;
  MeshReadReport report;
  if (ext == ".obj") {
    loaded.mesh = ReadObjFile(path, options.group, &report);
  } else if (ext == ".seg") {
    BodySegment segment = ReadSegmentFile(path);
    segment.MoveToWorld();
    loaded.mesh = std::move(segment.mesh);
  } else {
    loaded.mesh = ReadPlyFile(path, &report);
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
