// What a mesh reader did beyond a plain copy, so that the CLI can tell the user.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace mannequin {

struct MeshReadReport {
  int triangulated_faces = 0;  // faces with more than 4 nodes split into a triangle fan
  int triangles_added = 0;     // triangles those faces became
  // Faces naming a vertex twice in a row (a scan's or a decimator's degenerate faces, "f 1 2 2
  // 3"): the repeat folded away, the face kept when 3 or more distinct nodes remain, else
  // dropped (as the glTF and Assimp readers drop degenerate triangles).
  int collapsed_faces = 0;  // faces kept with a repeated corner folded away
  int dropped_faces = 0;    // faces left with fewer than 3 distinct nodes (a line, a point)
};

// Folds the corners of a face that repeat the one before them, cyclically ("1 2 2 3" and
// "1 2 3 1" become "1 2 3") and counts the face in `report`: returns how many corners remain,
// 0 (the corners cleared) when fewer than 3 distinct remain and the face is dropped. A repeat
// further apart (a bow tie, "1 2 1 3") is left for the reader to refuse.
template <typename Index>
std::size_t FoldRepeatedCorners(std::vector<Index>& corners, MeshReadReport& report) {
  const std::size_t before = corners.size();
  corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
  while (corners.size() > 1 && corners.front() == corners.back()) corners.pop_back();
  if (corners.size() == before) return before;
  if (corners.size() < 3) {
    ++report.dropped_faces;
    corners.clear();
    return 0;
  }
  ++report.collapsed_faces;
  return corners.size();
}

}  // namespace mannequin
