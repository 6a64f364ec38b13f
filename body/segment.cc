#include "body/segment.h"

namespace mannequin {

Mesh BodySegment::WorldMesh() const {
  Mesh out = mesh;
  for (auto& p : out.nodes) p = world_from_file_rotation * p + world_from_file_translation;
  return out;
}

}  // namespace mannequin
