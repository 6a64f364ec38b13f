// A body segment as the legacy segment file (SPEC 4.1) holds it: the mesh in the file's own
// coordinates, the file's transform (global = R * x + t, applied only when asked), and the
// three control-point numbers that drive it.
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "body/mesh.h"
#include "core/rigid_transform.h"

namespace mannequin {

struct BodySegment {
  std::string title;                    // free text of the title line
  Mesh mesh;                            // raw file coordinates
  std::array<int, 3> control_points{};  // 1-based control point numbers (first, second, offset)
  // p_in_world = linear * p_in_file + translation; an aligned segment's is scaled (SPEC 6.5).
  ScaledTransform<double> world_from_file;
  std::array<int, 5> misc{};  // the misc line; misc[2] is the element count

  // A copy of the mesh with node positions in the global frame: R * x + t.
  Mesh WorldMesh() const;
  // The node positions alone in the global frame (no copy of the polygons).
  std::vector<Eigen::Vector3d> WorldNodes() const;
  // The segment itself moved to the global frame: nodes at R * x + t, world_from_file the
  // identity (no copy of the mesh).
  void MoveToWorld();
};

}  // namespace mannequin
