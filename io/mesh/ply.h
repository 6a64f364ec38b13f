// Stanford PLY meshes: read (ascii, binary_little_endian, binary_big_endian) and write
// (ascii, binary_little_endian).
//
// Reading needs an element `vertex` with scalar properties x, y, z (any numeric type) and an
// element `face` with a list property `vertex_indices` (or `vertex_index`) of integers; any
// other element or property is read and skipped. Faces with more than 4 nodes are
// triangulated as a fan from their first node (the boundary sides stay the same) and counted
// in MeshReadReport, as are faces naming a vertex twice in a row (the repeat folded away; the
// face dropped when fewer than 3 distinct nodes remain; a repeat further apart is an error). Errors
// name the header or data line (ascii) or the byte offset (binary).
#pragma once

#include <string>

#include "body/mesh.h"
#include "io/mesh/mesh_read_report.h"

namespace mannequin {

enum class PlyFormat { kAscii, kBinaryLittleEndian };

// Maps the file (no copy of its bytes); `report` (optional) receives what was changed.
Mesh ReadPlyFile(const std::string& path, MeshReadReport* report = nullptr);
// `name` stands for the path in error messages; `report` (optional) receives what was changed.
Mesh ParsePly(const std::string& name, std::string data, MeshReadReport* report = nullptr);

// Writes x y z as double (exact round trip) and faces as `list uchar int vertex_indices`.
std::string FormatPly(const Mesh& mesh, PlyFormat format = PlyFormat::kBinaryLittleEndian);
void WritePlyFile(const std::string& path, const Mesh& mesh,
                  PlyFormat format = PlyFormat::kBinaryLittleEndian);

}  // namespace mannequin
