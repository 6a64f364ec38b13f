#include "io/mesh/body_mesh.h"

#include <cmath>
#include <cstdio>

#include "body/mesh_weld.h"
#include "core/error.h"

namespace mannequin {
namespace {

std::string Format(const char* format, double a, double b = 0.0) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

std::string Describe(const MeshPart& part) {
  return std::to_string(part.mesh.nodes.size()) + " nodes, " +
         (part.Closed() ? "closed" : std::to_string(part.boundary_edges) + " open edges") + ", " +
         Format("%.3g across at (%.3g, ", part.size, part.centre.x()) +
         Format("%.3g, %.3g)", part.centre.y(), part.centre.z());
}

}  // namespace

void BodyMeshOptions::Check() const {
  if (!(weld_tolerance >= 0.0 && weld_tolerance < 0.01)) {
    throw Error(ErrorLocation{"", 0, "weld tolerance"}, "expected a fraction in [0, 0.01)");
  }
}

LoadedMesh LoadBodyMesh(const std::string& path, const BodyMeshOptions& options) {
  options.Check();
  LoadedMesh loaded = LoadMeshFileWithNotes(path, MeshLoadOptions{options.group});
  if (loaded.mesh.polygons.empty()) {
    throw Error(ErrorLocation{path, 0, ""}, "the mesh has no polygons");
  }
  // Seams: an exporter writes one vertex per (position, UV, normal); the cut needs one surface.
  const double diagonal = BoundingBoxDiagonal(loaded.mesh);
  const double tolerance = options.weld_tolerance * diagonal;
  WeldResult welded = WeldCoincidentNodes(loaded.mesh, tolerance);
  if (welded.merged_nodes > 0 || welded.dropped_polygons > 0) {
    loaded.notes.push_back(path + ": welded " + std::to_string(welded.merged_nodes) +
                           " coincident nodes" +
                           Format(" (within %.3g units = %.3g", tolerance, options.weld_tolerance) +
                           " of the size), " + std::to_string(welded.dropped_polygons) +
                           " collapsed or repeated polygons dropped");
  }
  std::vector<MeshPart> parts = SplitConnectedParts(welded.mesh);
  if (parts.size() > 1) {
    std::string aside;
    for (std::size_t i = 1; i < parts.size() && i <= 5; ++i) {
      aside += "\n  part " + std::to_string(i + 1) + ": " + Describe(parts[i]);
    }
    if (parts.size() > 6) aside += "\n  ... and " + std::to_string(parts.size() - 6) + " more";
    loaded.notes.push_back(path + ": " + std::to_string(parts.size()) +
                           " separate parts; the body is the largest (" + Describe(parts[0]) +
                           "), the others are set aside:" + aside);
  }
  loaded.mesh = std::move(parts[0].mesh);
  return loaded;
}

}  // namespace mannequin
