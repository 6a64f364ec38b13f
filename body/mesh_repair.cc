#include "body/mesh_repair.h"

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace mannequin {
namespace {

using SideUses = std::unordered_map<std::uint64_t, std::vector<int>>;  // side -> polygons

SideUses CountSides(const Mesh& mesh, const std::vector<char>& dropped) {
  SideUses uses;
  for (int pi = 0; pi < static_cast<int>(mesh.polygons.size()); ++pi) {
    if (dropped[pi]) continue;
    const Polygon& p = mesh.polygons[pi];
    for (int k = 0; k < p.size; ++k)
      uses[SideKey(p.nodes[k], p.nodes[(k + 1) % p.size])].push_back(pi);
  }
  return uses;
}

bool HasBoundarySide(const Mesh& mesh, const SideUses& uses, int pi) {
  const Polygon& p = mesh.polygons[pi];
  for (int k = 0; k < p.size; ++k) {
    if (uses.at(SideKey(p.nodes[k], p.nodes[(k + 1) % p.size])).size() == 1) return true;
  }
  return false;
}

}  // namespace

DanglingRepair DropDanglingPolygons(Mesh& mesh) {
  DanglingRepair out;
  std::vector<char> dropped(mesh.polygons.size(), 0);
  std::uint64_t first = UINT64_MAX;
  for (bool changed = true; changed;) {
    changed = false;
    const SideUses uses = CountSides(mesh, dropped);
    out.remaining_non_manifold = 0;
    for (const auto& [key, polygons] : uses) {
      if (polygons.size() <= 2) continue;
      first = std::min(first, key);  // the lowest side, so that messages do not vary
      std::size_t users = polygons.size();
      for (int pi : polygons) {
        if (users <= 2 || dropped[pi] || !HasBoundarySide(mesh, uses, pi)) continue;
        dropped[pi] = 1;
        --users;
        ++out.dropped_polygons;
        changed = true;
      }
      if (users > 2) ++out.remaining_non_manifold;
    }
  }
  if (first != UINT64_MAX) {
    out.first_side_node_a = mesh.NumberOf(static_cast<int>(first >> 32));
    out.first_side_node_b = mesh.NumberOf(static_cast<int>(first & 0xffffffffu));
  }
  if (out.dropped_polygons > 0) {
    std::vector<Polygon> kept;
    kept.reserve(mesh.polygons.size() - out.dropped_polygons);
    for (std::size_t pi = 0; pi < mesh.polygons.size(); ++pi) {
      if (!dropped[pi]) kept.push_back(mesh.polygons[pi]);
    }
    mesh.polygons = std::move(kept);
  }
  return out;
}

}  // namespace mannequin
