#include "io/mesh/ply.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>

#include "io/atomic_file.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

// Guards against absurd counts in corrupt headers before anything is allocated for them.
constexpr long long kMaxCount = 50'000'000;

enum class Type { kInt8, kUint8, kInt16, kUint16, kInt32, kUint32, kFloat32, kFloat64 };

std::optional<Type> TypeNamed(std::string_view s) {
  if (s == "char" || s == "int8") return Type::kInt8;
  if (s == "uchar" || s == "uint8") return Type::kUint8;
  if (s == "short" || s == "int16") return Type::kInt16;
  if (s == "ushort" || s == "uint16") return Type::kUint16;
  if (s == "int" || s == "int32") return Type::kInt32;
  if (s == "uint" || s == "uint32") return Type::kUint32;
  if (s == "float" || s == "float32") return Type::kFloat32;
  if (s == "double" || s == "float64") return Type::kFloat64;
  return std::nullopt;
}

int SizeOf(Type t) {
  switch (t) {
    case Type::kInt8:
    case Type::kUint8:
      return 1;
    case Type::kInt16:
    case Type::kUint16:
      return 2;
    case Type::kInt32:
    case Type::kUint32:
    case Type::kFloat32:
      return 4;
    case Type::kFloat64:
      return 8;
  }
  return 1;
}

bool IsInteger(Type t) { return t != Type::kFloat32 && t != Type::kFloat64; }

struct Property {
  std::string name;
  Type type = Type::kFloat32;  // the item type for lists
  bool is_list = false;
  Type count_type = Type::kUint8;
};

struct Element {
  std::string name;
  long long count = 0;
  int header_line = 0;
  std::vector<Property> properties;
};

enum class Encoding { kAscii, kLittle, kBig };

struct Header {
  Encoding encoding = Encoding::kAscii;
  std::vector<Element> elements;
  std::size_t data_offset = 0;  // first byte after the end_header line
  int line_count = 0;           // lines of the header, end_header included
};

// One header line's tokens, and the line it is on, for messages.
struct HeaderLine {
  const std::string& name;
  int line_number = 0;
  std::vector<std::string_view> tokens;

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw Error(ErrorLocation{name, line_number, field}, what);
  }
};

Encoding ParseFormat(const HeaderLine& line) {
  const auto& tokens = line.tokens;
  if (tokens.size() != 3 || tokens[2] != "1.0") line.Fail("format", "expected 'format <type> 1.0'");
  if (tokens[1] == "ascii") return Encoding::kAscii;
  if (tokens[1] == "binary_little_endian") return Encoding::kLittle;
  if (tokens[1] == "binary_big_endian") return Encoding::kBig;
  line.Fail("format", "expected ascii, binary_little_endian or binary_big_endian");
}

Element ParseElement(const HeaderLine& line) {
  const auto& tokens = line.tokens;
  if (tokens.size() != 3) line.Fail("element", "expected 'element <name> <count>'");
  Element e;
  e.name = std::string(tokens[1]);
  e.count =
      ParseInteger(tokens[2], ErrorLocation{line.name, line.line_number, "element " + e.name});
  if (e.count < 0 || e.count > kMaxCount) {
    line.Fail("element " + e.name, "expected a count from 0 to " + std::to_string(kMaxCount));
  }
  e.header_line = line.line_number;
  return e;
}

Property ParseProperty(const HeaderLine& line) {
  const auto& tokens = line.tokens;
  Property p;
  if (tokens.size() == 5 && tokens[1] == "list") {
    const auto count_type = TypeNamed(tokens[2]);
    const auto item_type = TypeNamed(tokens[3]);
    if (!count_type || !IsInteger(*count_type))
      line.Fail("property", "list count type must be an integer type");
    if (!item_type)
      line.Fail("property", "unknown list item type '" + std::string(tokens[3]) + "'");
    p.is_list = true;
    p.count_type = *count_type;
    p.type = *item_type;
    p.name = std::string(tokens[4]);
  } else if (tokens.size() == 3) {
    const auto type = TypeNamed(tokens[1]);
    if (!type) line.Fail("property", "unknown type '" + std::string(tokens[1]) + "'");
    p.type = *type;
    p.name = std::string(tokens[2]);
  } else {
    line.Fail("property",
              "expected 'property <type> <name>' or 'property list <count type> "
              "<item type> <name>'");
  }
  return p;
}

Header ParseHeader(const std::string& name, std::string_view data) {
  Header h;
  std::size_t pos = 0;
  HeaderLine line{name, 0, {}};
  bool have_format = false;
  while (true) {
    if (pos >= data.size()) {
      ++line.line_number;
      line.Fail("header", "unexpected end of file, expected 'end_header'");
    }
    std::size_t end = data.find('\n', pos);
    if (end == std::string_view::npos) end = data.size();
    std::string_view text = data.substr(pos, end - pos);
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    pos = std::min(end + 1, data.size());
    ++line.line_number;
    if (line.line_number > 10'000) line.Fail("header", "header longer than 10000 lines");
    line.tokens = SplitWhitespace(text);
    const auto& tokens = line.tokens;
    if (line.line_number == 1) {
      if (tokens.size() != 1 || tokens[0] != "ply")
        line.Fail("magic", "expected 'ply' (not a PLY file)");
      continue;
    }
    if (tokens.empty()) continue;
    const std::string_view key = tokens[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "end_header") break;
    if (key == "format") {
      h.encoding = ParseFormat(line);
      have_format = true;
    } else if (key == "element") {
      h.elements.push_back(ParseElement(line));
    } else if (key == "property") {
      if (h.elements.empty()) line.Fail("property", "property before any element");
      h.elements.back().properties.push_back(ParseProperty(line));
    } else {
      line.Fail("header", "unknown header line '" + std::string(key.substr(0, 40)) + "'");
    }
  }
  if (!have_format) {
    throw Error(ErrorLocation{name, 2, "format"}, "missing 'format' line in the header");
  }
  h.data_offset = pos;
  h.line_count = line.line_number;
  return h;
}

// Where the mesh's data sit in the element/property layout.
struct Layout {
  int vertex_element = -1;
  int face_element = -1;
  int xyz[3] = {-1, -1, -1};
  int face_list = -1;
};

Layout FindLayout(const std::string& name, const Header& h) {
  Layout l;
  for (int e = 0; e < static_cast<int>(h.elements.size()); ++e) {
    const Element& el = h.elements[e];
    if (el.name == "vertex" && l.vertex_element < 0) l.vertex_element = e;
    if (el.name == "face" && l.face_element < 0) l.face_element = e;
  }
  // Whole-header problems point at the end_header line.
  if (l.vertex_element < 0) {
    throw Error(ErrorLocation{name, h.line_count, "header"}, "no 'element vertex'");
  }
  const Element& v = h.elements[l.vertex_element];
  for (int p = 0; p < static_cast<int>(v.properties.size()); ++p) {
    for (int c = 0; c < 3; ++c) {
      if (v.properties[p].name == std::string(1, "xyz"[c]) && !v.properties[p].is_list) {
        l.xyz[c] = p;
      }
    }
  }
  for (int c = 0; c < 3; ++c) {
    if (l.xyz[c] < 0) {
      throw Error(ErrorLocation{name, v.header_line, "element vertex"},
                  std::string("no scalar property '") + "xyz"[c] + "'");
    }
  }
  if (v.count == 0) {
    throw Error(ErrorLocation{name, v.header_line, "element vertex"}, "no vertices (empty mesh)");
  }
  if (l.face_element < 0) {
    throw Error(ErrorLocation{name, h.line_count, "header"}, "no 'element face' (empty mesh)");
  }
  if (h.elements[l.face_element].count == 0) {
    throw Error(ErrorLocation{name, h.elements[l.face_element].header_line, "element face"},
                "no faces (empty mesh)");
  }
  const Element& f = h.elements[l.face_element];
  for (int p = 0; p < static_cast<int>(f.properties.size()); ++p) {
    const Property& prop = f.properties[p];
    if (prop.is_list && (prop.name == "vertex_indices" || prop.name == "vertex_index")) {
      l.face_list = p;
    }
  }
  if (l.face_list < 0) {
    throw Error(ErrorLocation{name, f.header_line, "element face"},
                "no list property 'vertex_indices' (or 'vertex_index')");
  }
  if (!IsInteger(f.properties[l.face_list].type)) {
    throw Error(ErrorLocation{name, f.header_line, "element face"},
                "vertex_indices must be of an integer type");
  }
  return l;
}

// Turns one face's node list into polygons (fan beyond 4), checking range and repeats.
class FaceBuilder {
 public:
  FaceBuilder(long long vertex_count, Mesh& mesh, MeshReadReport& report)
      : vertex_count_(vertex_count), mesh_(mesh), report_(report) {}

  // `fail(field, what)` throws; `where` names the face for messages.
  template <typename Fail>
  void Add(const std::vector<long long>& nodes, long long face, const Fail& fail) {
    const std::string field = "face " + std::to_string(face + 1);
    if (nodes.size() < 3)
      fail(field, "expected at least 3 nodes, got " + std::to_string(nodes.size()));
    for (long long n : nodes) {
      if (n < 0 || n >= vertex_count_) {
        fail(field, "refers to vertex index " + std::to_string(n) + ", but the file has " +
                        std::to_string(vertex_count_) + " vertices (0-based)");
      }
    }
    kept_.assign(nodes.begin(), nodes.end());
    if (FoldRepeatedCorners(kept_, report_) == 0) return;
    sorted_.assign(kept_.begin(), kept_.end());
    std::sort(sorted_.begin(), sorted_.end());
    const auto repeat = std::adjacent_find(sorted_.begin(), sorted_.end());
    if (repeat != sorted_.end()) {
      fail(field, "repeats vertex index " + std::to_string(*repeat) +
                      " apart (a polygon must have distinct nodes)");
    }
    AddPolygon(kept_);
  }

 private:
  void AddPolygon(const std::vector<long long>& nodes) {
    const auto i = [&](std::size_t k) { return static_cast<int>(nodes[k]); };
    if (nodes.size() == 3) {
      mesh_.polygons.push_back(Polygon::Triangle(i(0), i(1), i(2)));
    } else if (nodes.size() == 4) {
      mesh_.polygons.push_back(Polygon::Quad(i(0), i(1), i(2), i(3)));
    } else {
      ++report_.triangulated_faces;
      for (std::size_t k = 1; k + 1 < nodes.size(); ++k) {
        mesh_.polygons.push_back(Polygon::Triangle(i(0), i(k), i(k + 1)));
        ++report_.triangles_added;
      }
    }
  }

 private:
  long long vertex_count_;
  Mesh& mesh_;
  MeshReadReport& report_;
  std::vector<long long> kept_, sorted_;
};

void ParseAscii(const std::string& name, MappedText data, const Header& h, const Layout& l,
                Mesh& mesh, MeshReadReport& report) {
  TextReader in = TextReader::FromMapped(name, std::move(data));
  for (int k = 0; k < h.line_count; ++k) in.NextLine();
  const long long vertex_count = h.elements[l.vertex_element].count;
  FaceBuilder faces(vertex_count, mesh, report);
  std::vector<std::string_view> tokens;
  std::vector<long long> nodes;
  const auto fail = [&](const std::string& field, const std::string& what) {
    in.Fail(field, what);
  };
  for (int e = 0; e < static_cast<int>(h.elements.size()); ++e) {
    const Element& el = h.elements[e];
    const bool is_vertex = e == l.vertex_element, is_face = e == l.face_element;
    // A line holds at least two characters per property, so counts beyond that are corrupt.
    if (is_vertex) mesh.nodes.reserve(std::min<long long>(el.count, 1 << 20));
    if (is_face) mesh.polygons.reserve(std::min<long long>(el.count, 1 << 20));
    for (long long i = 0; i < el.count; ++i) {
      const std::string field =
          el.name + " " + std::to_string(i + 1) + " of " + std::to_string(el.count);
      if (!in.NextNonBlankLine()) {
        throw Error(ErrorLocation{name, in.line_number() + 1, field},
                    "unexpected end of file, expected " + field);
      }
      in.TokensInto(tokens);
      std::size_t t = 0;
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int pi = 0; pi < static_cast<int>(el.properties.size()); ++pi) {
        const Property& prop = el.properties[pi];
        if (t >= tokens.size()) in.Fail(field, "too few values for property '" + prop.name + "'");
        if (prop.is_list) {
          const long long n = in.ParseInt(tokens[t++], field + " " + prop.name + " count");
          if (n < 0 || n > static_cast<long long>(tokens.size() - t)) {
            in.Fail(field, "list '" + prop.name + "' announces " + std::to_string(n) +
                               " values but the line has " + std::to_string(tokens.size() - t));
          }
          if (is_face && pi == l.face_list) nodes.clear();
          for (long long k = 0; k < n; ++k) {
            const std::string_view tok = tokens[t++];
            if (IsInteger(prop.type)) {
              const long long value = in.ParseInt(tok, field + " " + prop.name);
              if (is_face && pi == l.face_list) nodes.push_back(value);
            } else {
              in.ParseDouble(tok, field + " " + prop.name);
            }
          }
        } else {
          const std::string_view tok = tokens[t++];
          const double value = IsInteger(prop.type)
                                   ? static_cast<double>(in.ParseInt(tok, field + " " + prop.name))
                                   : in.ParseDouble(tok, field + " " + prop.name);
          if (is_vertex) {
            for (int c = 0; c < 3; ++c) {
              if (pi == l.xyz[c]) p[c] = value;
            }
          }
        }
      }
      if (t != tokens.size()) {
        in.Fail(field,
                "expected " + std::to_string(t) + " values, got " + std::to_string(tokens.size()));
      }
      if (is_vertex) mesh.nodes.push_back(p);
      if (is_face) faces.Add(nodes, i, fail);
    }
  }
  if (in.NextNonBlankLine()) in.Fail("end of file", "unexpected content after the last element");
}

// Reads values of the binary body with bounds checks; errors give the byte offset.
class BinaryCursor {
 public:
  BinaryCursor(const std::string& name, std::string_view data, std::size_t offset, bool big)
      : name_(name),
        data_(data),
        pos_(offset),
        swap_(big != (std::endian::native == std::endian::big)) {}

  [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
    throw Error(ErrorLocation{name_, 0, field + " (byte " + std::to_string(pos_) + ")"}, what);
  }
  std::size_t remaining() const { return data_.size() - pos_; }
  std::size_t position() const { return pos_; }

  // The value of type T in the first sizeof(T) bytes of `b` (already in host byte order).
  template <typename T>
  static T Load(const unsigned char* b) {
    T v;
    std::memcpy(&v, b, sizeof v);
    return v;
  }

  // Reads one value of `type`; `integer` receives it for integer types.
  double Read(Type type, const std::string& field, long long* integer = nullptr) {
    const int size = SizeOf(type);
    if (remaining() < static_cast<std::size_t>(size)) Fail(field, "unexpected end of data");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, size);
    if (swap_) std::reverse(b, b + size);
    pos_ += size;
    long long i = 0;
    double d = 0.0;
    switch (type) {
      case Type::kInt8:
        i = Load<int8_t>(b);
        break;
      case Type::kUint8:
        i = Load<uint8_t>(b);
        break;
      case Type::kInt16:
        i = Load<int16_t>(b);
        break;
      case Type::kUint16:
        i = Load<uint16_t>(b);
        break;
      case Type::kInt32:
        i = Load<int32_t>(b);
        break;
      case Type::kUint32:
        i = Load<uint32_t>(b);
        break;
      case Type::kFloat32:
        d = Load<float>(b);
        break;
      case Type::kFloat64:
        d = Load<double>(b);
        break;
    }
    if (IsInteger(type)) {
      if (integer != nullptr) *integer = i;
      return static_cast<double>(i);
    }
    if (!std::isfinite(d)) {
      pos_ -= size;
      Fail(field, "expected a finite number, got " + std::string(std::isnan(d) ? "NaN" : "Inf"));
    }
    return d;
  }

 private:
  const std::string& name_;
  std::string_view data_;
  std::size_t pos_;
  bool swap_;
};

void ParseBinary(const std::string& name, std::string_view data, const Header& h, const Layout& l,
                 Mesh& mesh, MeshReadReport& report) {
  BinaryCursor in(name, data, h.data_offset, h.encoding == Encoding::kBig);
  const long long vertex_count = h.elements[l.vertex_element].count;
  FaceBuilder faces(vertex_count, mesh, report);
  std::vector<long long> nodes;
  const auto fail = [&](const std::string& field, const std::string& what) {
    in.Fail(field, what);
  };
  for (int e = 0; e < static_cast<int>(h.elements.size()); ++e) {
    const Element& el = h.elements[e];
    const bool is_vertex = e == l.vertex_element, is_face = e == l.face_element;
    // Each instance needs at least its scalar bytes (and list counts): refuse counts the data
    // cannot hold before reserving memory for them.
    std::size_t min_size = 0;
    for (const Property& p : el.properties) min_size += SizeOf(p.is_list ? p.count_type : p.type);
    if (min_size > 0 && static_cast<unsigned long long>(el.count) > in.remaining() / min_size) {
      in.Fail("element " + el.name, "the header announces " + std::to_string(el.count) +
                                        " but the data hold at most " +
                                        std::to_string(in.remaining() / min_size));
    }
    if (is_vertex) mesh.nodes.reserve(el.count);
    if (is_face) mesh.polygons.reserve(el.count);
    for (long long i = 0; i < el.count; ++i) {
      Eigen::Vector3d p = Eigen::Vector3d::Zero();
      for (int pi = 0; pi < static_cast<int>(el.properties.size()); ++pi) {
        const Property& prop = el.properties[pi];
        const auto field = [&] { return el.name + " " + std::to_string(i + 1) + " " + prop.name; };
        if (prop.is_list) {
          long long n = 0;
          in.Read(prop.count_type, el.name, &n);
          if (n < 0 || static_cast<unsigned long long>(n) * SizeOf(prop.type) > in.remaining()) {
            in.Fail(field(), "list length " + std::to_string(n) + " runs past the end of the data");
          }
          const bool keep = is_face && pi == l.face_list;
          if (keep) nodes.clear();
          for (long long k = 0; k < n; ++k) {
            long long value = 0;
            in.Read(prop.type, el.name, &value);
            if (keep) nodes.push_back(value);
          }
        } else {
          const double value = in.Read(prop.type, el.name);
          if (is_vertex) {
            for (int c = 0; c < 3; ++c) {
              if (pi == l.xyz[c]) p[c] = value;
            }
          }
        }
      }
      if (is_vertex) mesh.nodes.push_back(p);
      if (is_face) faces.Add(nodes, i, fail);
    }
  }
  if (in.remaining() != 0) {
    in.Fail("end of data", std::to_string(in.remaining()) + " bytes after the last element");
  }
}

void AppendRaw(std::string& out, const void* value, std::size_t size) {
  out.append(static_cast<const char*>(value), size);
}

// The mesh of a PLY file's bytes (ParsePly, ReadPlyFile).
Mesh MeshOf(const std::string& name, MappedText data, MeshReadReport* report) {
  MeshReadReport local_report;
  MeshReadReport& rep = report != nullptr ? *report : local_report;
  rep = MeshReadReport{};
  const Header header = ParseHeader(name, data.text);
  const Layout layout = FindLayout(name, header);
  Mesh mesh;
  if (header.encoding == Encoding::kAscii) {
    ParseAscii(name, std::move(data), header, layout, mesh, rep);
  } else {
    ParseBinary(name, data.text, header, layout, mesh, rep);
  }
  // As OBJ: faces that named too few distinct vertices were dropped, and none may be left.
  if (mesh.polygons.empty()) {
    throw Error(
        ErrorLocation{name, header.elements[layout.face_element].header_line, "element face"},
        "no faces (empty mesh): every face names fewer than 3 distinct vertices");
  }
  mesh.NumberNodesSequentially();
  return mesh;
}

}  // namespace

Mesh ParsePly(const std::string& name, std::string data, MeshReadReport* report) {
  return MeshOf(name, OwnedText(std::move(data)), report);
}

Mesh ReadPlyFile(const std::string& path, MeshReadReport* report) {
  return MeshOf(path, MapTextFile(path), report);
}

std::string FormatPly(const Mesh& mesh, PlyFormat format) {
  static_assert(std::endian::native == std::endian::little,
                "the binary writer assumes a little-endian host");
  std::string out = "ply\nformat ";
  out += format == PlyFormat::kAscii ? "ascii" : "binary_little_endian";
  out += " 1.0\ncomment written by mannequin\nelement vertex " + std::to_string(mesh.nodes.size()) +
         "\nproperty double x\nproperty double y\nproperty double z\nelement face " +
         std::to_string(mesh.polygons.size()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  if (format == PlyFormat::kAscii) {
    char buffer[32];
    for (const Eigen::Vector3d& p : mesh.nodes) {
      for (int c = 0; c < 3; ++c) {
        const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, p[c]);
        out.append(buffer, end);
        out += c < 2 ? ' ' : '\n';
      }
    }
    for (const Polygon& p : mesh.polygons) {
      out += std::to_string(p.size);
      for (int k = 0; k < p.size; ++k) out += " " + std::to_string(p.nodes[k]);
      out += '\n';
    }
    return out;
  }
  out.reserve(out.size() + 24 * mesh.nodes.size() + 17 * mesh.polygons.size());
  for (const Eigen::Vector3d& p : mesh.nodes) {
    for (int c = 0; c < 3; ++c) {
      const double v = p[c];
      AppendRaw(out, &v, 8);
    }
  }
  for (const Polygon& p : mesh.polygons) {
    const unsigned char n = static_cast<unsigned char>(p.size);
    AppendRaw(out, &n, 1);
    for (int k = 0; k < p.size; ++k) {
      const int32_t index = p.nodes[k];
      AppendRaw(out, &index, 4);
    }
  }
  return out;
}

void WritePlyFile(const std::string& path, const Mesh& mesh, PlyFormat format) {
  WriteStringAtomically(path, FormatPly(mesh, format));
}

}  // namespace mannequin
