// 3MF as a scanner or slicer writes it, for tests (the project writes none): a zip (entries
// stored, not deflated) of the content types, the package relationship and 3D/3dmodel.model,
// one <object> with the mesh's triangles (quads split along their first diagonal) in `unit`.
#pragma once

#include <cstdint>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "body/mesh.h"

namespace mannequin::testing {

inline std::uint32_t ZipCrc32(const std::string& bytes) {
  std::uint32_t crc = 0xffffffffu;
  for (unsigned char c : bytes) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xedb88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// A zip of `entries` (name, bytes), stored: local headers, data, central directory, end record.
inline std::string StoredZip(const std::vector<std::pair<std::string, std::string>>& entries) {
  std::string out, directory;
  auto put = [](std::string& s, std::uint32_t v, int bytes) {
    for (int k = 0; k < bytes; ++k) s += static_cast<char>(v >> (8 * k) & 0xff);
  };
  for (const auto& [name, data] : entries) {
    const auto offset = static_cast<std::uint32_t>(out.size());
    const std::uint32_t crc = ZipCrc32(data);
    const auto size = static_cast<std::uint32_t>(data.size());
    put(out, 0x04034b50, 4);  // local file header
    put(out, 20, 2), put(out, 0, 2), put(out, 0, 2), put(out, 0, 2), put(out, 0, 2);
    put(out, crc, 4), put(out, size, 4), put(out, size, 4);
    put(out, static_cast<std::uint32_t>(name.size()), 2), put(out, 0, 2);
    out += name + data;
    put(directory, 0x02014b50, 4);  // central directory header
    put(directory, 20, 2), put(directory, 20, 2), put(directory, 0, 2), put(directory, 0, 2);
    put(directory, 0, 2), put(directory, 0, 2);
    put(directory, crc, 4), put(directory, size, 4), put(directory, size, 4);
    put(directory, static_cast<std::uint32_t>(name.size()), 2), put(directory, 0, 2);
    put(directory, 0, 2), put(directory, 0, 2), put(directory, 0, 2), put(directory, 0, 4);
    put(directory, offset, 4);
    directory += name;
  }
  const auto directory_offset = static_cast<std::uint32_t>(out.size());
  out += directory;
  put(out, 0x06054b50, 4);  // end of central directory
  put(out, 0, 2), put(out, 0, 2);
  put(out, static_cast<std::uint32_t>(entries.size()), 2);
  put(out, static_cast<std::uint32_t>(entries.size()), 2);
  put(out, static_cast<std::uint32_t>(directory.size()), 4), put(out, directory_offset, 4);
  put(out, 0, 2);
  return out;
}

inline std::string Format3mf(const Mesh& mesh, const std::string& unit = "millimeter") {
  std::ostringstream model;
  model.precision(9);
  model << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model unit=\"" << unit
        << "\" xml:lang=\"en-US\" "
           "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n"
           "<resources><object id=\"1\" type=\"model\"><mesh><vertices>\n";
  for (const auto& p : mesh.nodes) {
    model << "<vertex x=\"" << p.x() << "\" y=\"" << p.y() << "\" z=\"" << p.z() << "\"/>\n";
  }
  model << "</vertices><triangles>\n";
  for (const Polygon& p : mesh.polygons) {
    for (int k = 1; k + 1 < p.size; ++k) {
      model << "<triangle v1=\"" << p.nodes[0] << "\" v2=\"" << p.nodes[k] << "\" v3=\""
            << p.nodes[k + 1] << "\"/>\n";
    }
  }
  model << "</triangles></mesh></object></resources>\n"
           "<build><item objectid=\"1\"/></build>\n</model>\n";
  const std::string types =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Types "
      "xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\"><Default "
      "Extension=\"rels\" "
      "ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/><Default "
      "Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>"
      "</Types>\n";
  const std::string rels =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Relationships "
      "xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\"><Relationship "
      "Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
      "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/></Relationships>\n";
  return StoredZip(
      {{"[Content_Types].xml", types}, {"_rels/.rels", rels}, {"3D/3dmodel.model", model.str()}});
}

}  // namespace mannequin::testing
