// What a mesh reader did beyond a plain copy, so that the CLI can tell the user.
#pragma once

namespace mannequin {

struct MeshReadReport {
  int triangulated_faces = 0;  // faces with more than 4 nodes split into a triangle fan
  int triangles_added = 0;     // triangles those faces became
};

}  // namespace mannequin
