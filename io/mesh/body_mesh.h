// A body mesh as `segment` needs it: read by LoadMeshFileWithNotes, coincident nodes (seams)
// welded with a tolerance relative to the mesh's size, and separate parts (eyes, teeth, hair
// cards) set aside, the body being the part of largest area. Every step is a note.
#pragma once

#include <string>

#include "io/mesh/load_mesh.h"

namespace mannequin {

struct BodyMeshOptions {
  std::string group;             // OBJ: read only this g/o group
  double weld_tolerance = 1e-5;  // welding distance as a fraction of the bounding-box diagonal
  void Check() const;            // weld_tolerance finite, >= 0 and < 0.01
};

LoadedMesh LoadBodyMesh(const std::string& path, const BodyMeshOptions& options = {});

}  // namespace mannequin
