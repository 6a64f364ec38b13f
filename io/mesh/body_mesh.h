// A body mesh as `segment` needs it: read by LoadMeshFileWithNotes, coincident nodes (seams)
// welded with a tolerance relative to the mesh's size, and separate parts (eyes, teeth, hair
// cards) set aside, the body being the part of largest area. Every step is a note. A mesh whose
// largest part does not span the whole (a jointed mannequin of separate pieces, a crowd) is no
// single body surface: refused with an Error listing the pieces; so is a body part that is an
// open shell rather than a closed surface with small holes.
#pragma once

#include <string>

#include "io/mesh/load_mesh.h"

namespace mannequin {

struct BodyMeshOptions {
  std::string group;             // OBJ: read only this g/o group
  std::string part;              // glTF, FBX, Collada: read only the nodes of this name
  double weld_tolerance = 1e-5;  // welding distance as a fraction of the bounding-box diagonal
  // The body part's bounding-box diagonal at least this fraction of the whole mesh's: eyes,
  // teeth and hair cards lie inside the body's box; a torso among separate limbs spans ~1/3.
  double min_body_span = 0.6;
  // The body part's open boundary (sides used by one polygon) at most this times its
  // bounding-box diagonal: holes such as eyes, mouth or a scan's open crown total a fraction
  // of it; an open shell (one side of a scan, a sheet) has an outline several times as long.
  double max_open_boundary = 1.0;
  // weld_tolerance in [0, 0.01), min_body_span in (0, 1], max_open_boundary > 0
  void Check() const;
};

LoadedMesh LoadBodyMesh(const std::string& path, const BodyMeshOptions& options = {});

}  // namespace mannequin
