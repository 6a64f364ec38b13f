// Wavefront OBJ meshes: read (optionally one `g`/`o` group) and write.
//
// Reading keeps `v` positions and `f` faces; `vt`, `vn`, `vp`, `l`, `p`, `s`, `usemtl`,
// `mtllib` and the other display statements are accepted and ignored, free-form geometry and
// unknown statements are errors. Face corners may be `v`, `v/vt`, `v//vn` or `v/vt/vn`, with
// negative (relative) indices; every index must refer to an element defined before it. Faces
// with more than 4 nodes are triangulated as a fan from their first node (this keeps the
// boundary sides, hence the edge loops, unchanged) and counted in MeshReadReport. A face
// naming a vertex twice in a row (`f 1 2 2 3`, a scan's degenerate face) has the repeat folded
// away, or is dropped when fewer than 3 distinct nodes remain (counted there too); a repeat
// further apart (`f 1 2 1 3`) is an error.
//
// With a group, only faces inside that `g` group (a face belongs to every name on the last
// `g` line) or `o` object are read, and only the nodes those faces use, renumbered 0..k-1 in
// file order; Mesh::node_numbers keeps each node's 1-based vertex number in the file so that
// diagnostics point into the original file. Without a group every vertex and face is read.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "body/mesh.h"
#include "io/mesh/mesh_read_report.h"

namespace mannequin {

// Maps the file (no copy of its text); `report` (optional) receives what was changed.
Mesh ReadObjFile(const std::string& path, const std::string& group = "",
                 MeshReadReport* report = nullptr);
// `name` stands for the path in error messages; `report` (optional) receives what was changed.
Mesh ParseObj(const std::string& name, std::string text, const std::string& group = "",
              MeshReadReport* report = nullptr);

// Group and object names in order of first appearance (each once).
std::vector<std::string> ListObjGroups(const std::string& path);
std::vector<std::string> ParseObjGroups(std::string_view text);

// Writes `v` lines with shortest round-trip numbers, then `f` lines (1-based, file order).
// A non-empty `group_name` adds `o` and `g` lines with that name.
std::string FormatObj(const Mesh& mesh, const std::string& group_name = "");
void WriteObjFile(const std::string& path, const Mesh& mesh, const std::string& group_name = "");

}  // namespace mannequin
