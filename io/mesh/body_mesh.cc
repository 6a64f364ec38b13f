#include "io/mesh/body_mesh.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "body/mesh_repair.h"
#include "body/mesh_weld.h"
#include "core/error.h"
#include "io/mesh/gltf_reader.h"

namespace mannequin {
namespace {

std::string Format(const char* format, double a, double b = 0.0) {
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), format, a, b);
  return buffer;
}

std::string Describe(const MeshPart& part) {
  // Rounding noise of a centred part (1e-19) printed as 0.
  const Eigen::Vector3d c =
      part.centre.unaryExpr([&](double x) { return std::abs(x) < 1e-9 * part.size ? 0.0 : x; });
  return std::to_string(part.mesh.nodes.size()) + " nodes, " +
         (part.Closed() ? "closed" : std::to_string(part.boundary_edges) + " open edges") + ", " +
         Format("%.3g across at (%.3g, ", part.size, c.x()) + Format("%.3g, %.3g)", c.y(), c.z());
}

// Parts 2.. (up to five of them), a line each (a note), or after "; " (an error's one line).
std::string DescribeOthers(const std::vector<MeshPart>& parts, bool one_line = false) {
  const std::string separator = one_line ? "; " : "\n  ";
  std::string out;
  for (std::size_t i = 1; i < parts.size() && i <= 5; ++i) {
    out += separator + "part " + std::to_string(i + 1) + ": " + Describe(parts[i]);
  }
  if (parts.size() > 6) out += separator + "... and " + std::to_string(parts.size() - 6) + " more";
  return out;
}

// The skin among the parts (largest area first): the first closed surface (or open only at
// small holes) that spans the closed ones together (a character whose skin is one of many
// meshes beside an open cloak or a ground sheet larger than it); else the largest, which the
// checks that follow judge and name.
std::size_t ChooseSkin(const std::vector<MeshPart>& parts, const BodyMeshOptions& options) {
  auto closed_enough = [&](const MeshPart& part) {
    return part.boundary_length <= options.max_open_boundary * part.size;
  };
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const MeshPart& part : parts) {
    if (!closed_enough(part)) continue;
    for (const auto& p : part.mesh.nodes) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  }
  const double closed_diagonal = (hi - lo).norm();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    if (closed_enough(parts[i]) && parts[i].size >= options.min_body_span * closed_diagonal) {
      return i;
    }
  }
  return 0;
}

// The file, or only its nodes named options.part (glTF, FBX, Collada).
LoadedMesh ReadBody(const std::string& path, const BodyMeshOptions& options) {
  return LoadMeshFileWithNotes(path, MeshLoadOptions{options.group, options.part});
}

}  // namespace

void BodyMeshOptions::Check() const {
  if (!(max_open_boundary > 0.0)) {
    throw Error(ErrorLocation{"", 0, "max open boundary"}, "expected a positive factor");
  }
  if (!(weld_tolerance >= 0.0 && weld_tolerance < 0.01)) {
    throw Error(ErrorLocation{"", 0, "weld tolerance"}, "expected a fraction in [0, 0.01)");
  }
  if (!(min_body_span > 0.0 && min_body_span <= 1.0)) {
    throw Error(ErrorLocation{"", 0, "min body span"}, "expected a fraction in (0, 1]");
  }
}

LoadedMesh LoadBodyMesh(const std::string& path, const BodyMeshOptions& options) {
  options.Check();
  LoadedMesh loaded = ReadBody(path, options);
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
  // Fins on a side two polygons already close: the cut would hand them to a segment as an open
  // boundary chain, which align and calibrate refuse.
  const DanglingRepair repair = DropDanglingPolygons(welded.mesh);
  if (repair.dropped_polygons > 0) {
    loaded.notes.push_back(path + ": dropped " + std::to_string(repair.dropped_polygons) +
                           " polygons hanging off non-manifold sides (first at nodes " +
                           std::to_string(repair.first_side_node_a) + "-" +
                           std::to_string(repair.first_side_node_b) + ")");
  }
  if (repair.remaining_non_manifold > 0) {
    loaded.notes.push_back(
        path + ": " + std::to_string(repair.remaining_non_manifold) +
        " sides are used by more than two polygons and have none to peel (a non-manifold "
        "surface, e.g. pinched by vertex-clustering decimation): a cut through one leaves an "
        "open edge, which segment refuses naming the segment");
  }
  std::vector<MeshPart> parts = SplitConnectedParts(welded.mesh);
  const std::size_t skin = ChooseSkin(parts, options);
  std::rotate(parts.begin(), parts.begin() + static_cast<std::ptrdiff_t>(skin),
              parts.begin() + static_cast<std::ptrdiff_t>(skin) + 1);
  if (parts.size() > 1) {
    const std::string aside = DescribeOthers(parts);
    // The chosen skin spans the closed parts; the largest part otherwise spans the whole.
    const double span = skin > 0 ? 1.0 : parts[0].size / BoundingBoxDiagonal(welded.mesh);
    if (span < options.min_body_span) {
      throw Error(ErrorLocation{path, 0, ""},
                  "no single body surface: " + std::to_string(parts.size()) +
                      " separate parts, and the largest (" + Describe(parts[0]) + ") spans " +
                      Format("%.0f%% of the whole mesh (at least %.0f%% expected); ", 100 * span,
                             100 * options.min_body_span) +
                      "a body in separate pieces (e.g. a jointed mannequin) must be joined into "
                      "one surface first" +
                      DescribeOthers(parts, true));
    }
    loaded.notes.push_back(
        path + ": " + std::to_string(parts.size()) + " separate parts; the body is " +
        (skin == 0 ? "the largest" : "the largest closed surface spanning the mesh") + " (" +
        Describe(parts[0]) + "), the others are left out (set aside):" + aside);
  }
  if (!parts[0].Closed()) {
    const double boundary = parts[0].boundary_length;
    if (boundary > options.max_open_boundary * parts[0].size) {
      throw Error(ErrorLocation{path, 0, ""},
                  "no closed body surface: the body part (" + Describe(parts[0]) +
                      Format(") is open along %.3g units of boundary, %.1f times its size",
                             boundary, boundary / parts[0].size) +
                      Format(" (at most %.1f expected: small holes such as eyes or a scan's "
                             "crown, ",
                             options.max_open_boundary) +
                      "which --cap-holes closes); an open shell (one side of a scan, a sheet) "
                      "cannot be cut into segments");
    }
  }
  loaded.mesh = std::move(parts[0].mesh);
  return loaded;
}

}  // namespace mannequin
