#include "body/segment.h"

namespace mannequin {

Mesh BodySegment::WorldMesh() const {
  Mesh out = mesh;
  for (auto& p : out.nodes) p = world_from_file * p;
  return out;
}

std::vector<Eigen::Vector3d> BodySegment::WorldNodes() const {
  std::vector<Eigen::Vector3d> out;
  out.reserve(mesh.nodes.size());
  for (const Eigen::Vector3d& p : mesh.nodes) out.push_back(world_from_file * p);
  return out;
}

void BodySegment::MoveToWorld() {
  for (auto& p : mesh.nodes) p = world_from_file * p;
  world_from_file = {};
}

}  // namespace mannequin
