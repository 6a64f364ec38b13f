// What a mesh file holds besides its polygons: the bind-pose skeleton of its skin and the
// frame (units, up and front axes) its format declares. Filled by the glTF and Assimp
// readers; OBJ, PLY and .seg leave it empty.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace mannequin {

// One joint of a skin, in the bind pose (world_from_joint = inverse(inverse bind matrix)).
struct SkinJoint {
  std::string name;             // node / bone name as the file spells it
  int parent = -1;              // index of the nearest ancestor joint in the list, -1 at a root
  Eigen::Vector3d p_in_mesh{};  // joint centre in the mesh's own frame and units
};

// Units and axes a file format states for its coordinates (unset: the format says nothing).
struct DeclaredFrame {
  std::optional<std::string> units;  // m, dm, cm, mm
  std::optional<std::string> up;     // x, y, z, -x, -y, -z
  std::optional<std::string> front;  // the axis a subject facing the viewer faces
  std::string source;                // what declared it, e.g. "glTF 2.0 (+Y up, +Z front)"
};

}  // namespace mannequin
