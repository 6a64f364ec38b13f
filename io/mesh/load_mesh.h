// Loads any supported mesh file by its extension into the global frame:
// .seg (legacy body segment, R and t applied), .obj, .ply.
#pragma once

#include <string>
#include <vector>

#include "body/mesh.h"

namespace mannequin {

struct MeshLoadOptions {
  std::string group;  // OBJ: read only this `g`/`o` group; empty reads every polygon
};

// A mesh and what the reader changed on the way (e.g. n-gons triangulated), one line each.
struct LoadedMesh {
  Mesh mesh;
  std::vector<std::string> notes;
};

Mesh LoadMeshFile(const std::string& path, const MeshLoadOptions& options = {});
LoadedMesh LoadMeshFileWithNotes(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace mannequin
