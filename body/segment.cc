#include "body/segment.h"

namespace mannequin {

Mesh BodySegment::WorldMesh() const {
  Mesh out = mesh;
  for (auto& p : out.nodes) p = world_from_file * p;
  return out;
}

}  // namespace mannequin
