// Loads any supported mesh file by its extension into the global frame:
// .seg (legacy body segment, R and t applied), .obj, .ply.
#pragma once

#include <string>

#include "body/mesh.h"

namespace mannequin {

struct MeshLoadOptions {
  std::string group;  // OBJ: read only this `g`/`o` group; empty reads every polygon
};

Mesh LoadMeshFile(const std::string& path, const MeshLoadOptions& options = {});

}  // namespace mannequin
