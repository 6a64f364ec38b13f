#include "io/mesh/obj.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <unordered_set>

#include "io/atomic_file.h"
#include "io/legacy/number_format.h"
#include "io/text_reader.h"

namespace mannequin {
namespace {

// Guards against absurd face sizes in corrupt files (a face line is a single record).
constexpr std::size_t kMaxFaceNodes = 1'000'000;

// Statements that carry nothing the mesh needs (texture, normals, display attributes).
bool IsIgnoredStatement(std::string_view k) {
  static const std::unordered_set<std::string_view> kIgnored = {
      "vt",       "vn",        "vp",         "l",      "p",    "s",     "usemtl",
      "mtllib",   "mg",        "maplib",     "usemap", "lod",  "bevel", "c_interp",
      "d_interp", "trace_obj", "shadow_obj", "ctech",  "stech"};
  return kIgnored.count(k) > 0;
}

bool IsFreeFormStatement(std::string_view k) {
  static const std::unordered_set<std::string_view> kFreeForm = {
      "cstype", "deg",  "bmat", "step", "curv", "curv2", "surf", "parm",
      "trim",   "hole", "scrv", "sp",   "end",  "con",   "call", "csh"};
  return kFreeForm.count(k) > 0;
}

double Coordinate(const TextReader& in, std::string_view token, const char* field) {
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec == std::errc() && end == token.data() + token.size() && std::isfinite(value)) {
    return value;
  }
  return in.ParseDouble(token, field);  // throws with the message, or accepts a leading '+'
}

// "vertex" -> "vertices", "normal" -> "normals".
std::string Plural(const char* what) {
  const std::string w(what);
  return w.size() >= 2 && w.compare(w.size() - 2, 2, "ex") == 0 ? w.substr(0, w.size() - 2) + "ices"
                                                                : w + "s";
}

// Resolves a 1-based or negative (relative) OBJ index against `count` defined so far.
long long ResolveIndex(const TextReader& in, std::string_view token, long long count,
                       const std::string& field, const char* what) {
  const long long raw = in.ParseInt(token, field);
  if (raw == 0) in.Fail(field, std::string(what) + " index 0 is invalid (OBJ counts from 1)");
  const long long index = raw > 0 ? raw - 1 : count + raw;
  if (index < 0 || index >= count) {
    in.Fail(field, "refers to " + std::string(what) + " " + std::string(token) + ", but only " +
                       std::to_string(count) + " " +
                       (count == 1 ? std::string(what) + " is" : Plural(what) + " are") +
                       " defined before this line");
  }
  return index;
}

// A '#' starts a comment anywhere on a line (exporters append them to statements).
void DropComment(std::vector<std::string_view>& tokens) {
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    const std::size_t hash = tokens[k].find('#');
    if (hash == std::string_view::npos) continue;
    tokens[k] = tokens[k].substr(0, hash);
    tokens.resize(tokens[k].empty() ? k : k + 1);
    return;
  }
}

std::vector<std::string> GroupsOf(TextReader in) {
  std::vector<std::string> names;
  std::unordered_set<std::string> seen;
  std::vector<std::string_view> tokens;
  while (in.NextLine()) {
    in.TokensInto(tokens);
    DropComment(tokens);
    if (tokens.empty() || (tokens[0] != "g" && tokens[0] != "o")) continue;
    if (tokens.size() == 1 && tokens[0] == "g") tokens.push_back("default");
    for (std::size_t k = 1; k < tokens.size(); ++k) {
      std::string name(tokens[k]);
      if (seen.insert(name).second) names.push_back(std::move(name));
    }
  }
  return names;
}

// The reading of one OBJ text (ParseObj, ReadObjFile): statement by statement, then the mesh.
class ObjParser {
 public:
  ObjParser(TextReader& in, const std::string& group, MeshReadReport& report)
      : in_(in), group_(group), rep_(report), selected_(group.empty()) {}

  void ReadStatements() {
    while (in_.NextLine()) {
      in_.TokensInto(tokens_);
      DropComment(tokens_);
      if (tokens_.empty()) continue;
      const std::string_view keyword = tokens_[0];
      if (keyword == "v") {
        ReadVertex();
      } else if (keyword == "f") {
        ReadFace();
      } else if (keyword == "g" || keyword == "o") {
        if (!group_.empty()) ReadGroup(keyword);
      } else if (keyword == "vt") {
        ++texture_count_;
      } else if (keyword == "vn") {
        ++normal_count_;
      } else if (IsIgnoredStatement(keyword)) {
        continue;
      } else if (IsFreeFormStatement(keyword)) {
        in_.Fail(std::string(keyword), "free-form curves and surfaces are not supported");
      } else {
        in_.Fail("statement", "unknown OBJ statement '" + std::string(keyword.substr(0, 40)) +
                                  "', expected v, f, g, o or a display statement");
      }
    }
  }

  // Whole-file problems point at the end of the file, where the missing part was expected.
  void CheckWholeFile() const {
    const ErrorLocation whole_file{in_.name(), std::max(1, in_.line_number()),
                                   group_.empty() ? "" : "group " + group_};
    if (!group_.empty() && !group_seen_) {
      const auto& names = group_names_;
      std::string list;
      for (std::size_t k = 0; k < names.size() && k < 12; ++k) list += (k ? ", " : "") + names[k];
      if (names.size() > 12) list += ", ... (" + std::to_string(names.size()) + " in all)";
      throw Error(whole_file, "no g/o group named '" + group_ + "'; the file has " +
                                  (names.empty() ? std::string("no groups") : list));
    }
    if (polygons_.empty()) {
      throw Error(whole_file, group_.empty() ? "no faces (empty mesh)" : "the group has no faces");
    }
  }

  // Every vertex, or with a group only the nodes its faces use, in file order.
  Mesh TakeMesh() {
    Mesh mesh;
    if (group_.empty()) {
      mesh.nodes = std::move(positions_);
      mesh.NumberNodesSequentially();
      mesh.polygons = std::move(polygons_);
      return mesh;
    }
    std::vector<int> index_of(positions_.size(), -1);
    for (const Polygon& p : polygons_) {
      for (int k = 0; k < p.size; ++k) index_of[p.nodes[k]] = 0;
    }
    for (std::size_t v = 0; v < positions_.size(); ++v) {
      if (index_of[v] < 0) continue;
      index_of[v] = static_cast<int>(mesh.nodes.size());
      mesh.nodes.push_back(positions_[v]);
      mesh.node_numbers.push_back(static_cast<int>(v) + 1);
    }
    mesh.polygons = std::move(polygons_);
    for (Polygon& p : mesh.polygons) {
      for (int k = 0; k < 4; ++k) p.nodes[k] = index_of[p.nodes[k]];
    }
    return mesh;
  }

 private:
  void ReadVertex() {
    if (tokens_.size() < 4 || tokens_.size() > 8) {
      in_.Fail("vertex " + std::to_string(positions_.size() + 1),
               "expected 'v x y z' (optionally w or r g b), got " +
                   std::to_string(tokens_.size() - 1) + " values");
    }
    positions_.emplace_back(Coordinate(in_, tokens_[1], "vertex x"),
                            Coordinate(in_, tokens_[2], "vertex y"),
                            Coordinate(in_, tokens_[3], "vertex z"));
    for (std::size_t k = 4; k < tokens_.size(); ++k) {
      Coordinate(in_, tokens_[k], "vertex w/colour");
    }
  }

  // Corner k of the face (`v`, `v/vt`, `v//vn` or `v/vt/vn`): its vertex index, every index
  // checked.
  int ReadCorner(std::size_t k) {
    const std::string_view corner = tokens_[k];
    const std::size_t slash = corner.find('/');
    const std::string field = "face node " + std::to_string(k);
    const int vertex = static_cast<int>(ResolveIndex(
        in_, corner.substr(0, slash), static_cast<long long>(positions_.size()), field, "vertex"));
    if (slash == std::string_view::npos) return vertex;
    const std::string_view rest = corner.substr(slash + 1);
    const std::size_t slash2 = rest.find('/');
    const std::string_view vt = rest.substr(0, slash2);
    if (!vt.empty()) ResolveIndex(in_, vt, texture_count_, field + " texture", "texture vertex");
    if (slash2 != std::string_view::npos) {
      const std::string_view vn = rest.substr(slash2 + 1);
      if (vn.find('/') != std::string_view::npos) {
        in_.Fail(field, "expected v, v/vt, v//vn or v/vt/vn, got '" + std::string(corner) + "'");
      }
      if (!vn.empty()) ResolveIndex(in_, vn, normal_count_, field + " normal", "normal");
    }
    return vertex;
  }

  // A face: its corners, and when selected its polygon (more than 4 nodes: a fan).
  void ReadFace() {
    const std::size_t n = tokens_.size() - 1;
    const std::string face = "face on this line";
    if (n < 3) in_.Fail(face, "expected at least 3 nodes, got " + std::to_string(n));
    if (n > kMaxFaceNodes) in_.Fail(face, "implausibly many nodes");
    corners_.clear();
    for (std::size_t k = 1; k <= n; ++k) corners_.push_back(ReadCorner(k));
    if (!selected_) return;
    const std::size_t distinct = FoldRepeatedCorners(corners_, rep_);
    if (distinct == 0) return;
    sorted_.assign(corners_.begin(), corners_.end());
    std::sort(sorted_.begin(), sorted_.end());
    const auto repeat = std::adjacent_find(sorted_.begin(), sorted_.end());
    if (repeat != sorted_.end()) {
      in_.Fail(face, "repeats vertex " + std::to_string(*repeat + 1) +
                         " apart (a polygon must have distinct nodes)");
    }
    const std::size_t n_kept = corners_.size();
    if (n_kept == 3) {
      polygons_.push_back(Polygon::Triangle(corners_[0], corners_[1], corners_[2]));
    } else if (n_kept == 4) {
      polygons_.push_back(Polygon::Quad(corners_[0], corners_[1], corners_[2], corners_[3]));
    } else {
      ++rep_.triangulated_faces;
      for (std::size_t k = 1; k + 1 < n_kept; ++k) {
        polygons_.push_back(Polygon::Triangle(corners_[0], corners_[k], corners_[k + 1]));
        ++rep_.triangles_added;
      }
    }
  }

  // A `g` or `o` line (only read when a group is wanted): which faces are selected next.
  void ReadGroup(std::string_view keyword) {
    for (std::size_t k = 1; k < tokens_.size() || (k == 1 && keyword == "g"); ++k) {
      std::string group_name(k < tokens_.size() ? tokens_[k] : std::string_view("default"));
      if (group_names_seen_.insert(group_name).second) group_names_.push_back(group_name);
    }
    const bool named =
        std::find(tokens_.begin() + 1, tokens_.end(), std::string_view(group_)) != tokens_.end();
    if (keyword == "o") {
      // A new object: its faces belong to it (and to the groups later `g` lines name).
      object_selected_ = named;
      group_selected_ = false;
    } else {
      group_selected_ = named || (tokens_.size() == 1 && group_ == "default");
    }
    selected_ = object_selected_ || group_selected_;
    group_seen_ = group_seen_ || selected_;
  }

  TextReader& in_;
  const std::string& group_;
  MeshReadReport& rep_;
  std::vector<std::string> group_names_;  // for the error when `group` is missing
  std::unordered_set<std::string> group_names_seen_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<Polygon> polygons_;  // node indices into `positions_`
  long long texture_count_ = 0, normal_count_ = 0;
  bool selected_;
  bool group_seen_ = false;
  bool object_selected_ = false, group_selected_ = false;
  std::vector<std::string_view> tokens_;
  std::vector<int> corners_;
  std::vector<int> sorted_;
};

// The mesh of an OBJ text (ParseObj, ReadObjFile).
Mesh MeshOf(TextReader in, const std::string& group, MeshReadReport* report) {
  MeshReadReport local_report;
  MeshReadReport& rep = report != nullptr ? *report : local_report;
  rep = MeshReadReport{};
  ObjParser parser(in, group, rep);
  parser.ReadStatements();
  parser.CheckWholeFile();
  return parser.TakeMesh();
}

}  // namespace

std::vector<std::string> ParseObjGroups(std::string_view text) {
  return GroupsOf(TextReader::FromString("obj", std::string(text)));
}

std::vector<std::string> ListObjGroups(const std::string& path) {
  return GroupsOf(TextReader::FromFile(path));
}

Mesh ParseObj(const std::string& name, std::string text, const std::string& group,
              MeshReadReport* report) {
  return MeshOf(TextReader::FromString(name, std::move(text)), group, report);
}

Mesh ReadObjFile(const std::string& path, const std::string& group, MeshReadReport* report) {
  return MeshOf(TextReader::FromFile(path), group, report);
}

std::string FormatObj(const Mesh& mesh, const std::string& group_name) {
  std::string out = "# mannequin mesh: " + std::to_string(mesh.nodes.size()) + " nodes, " +
                    std::to_string(mesh.polygons.size()) + " polygons\n";
  out.reserve(out.size() + 64 * mesh.nodes.size() + 32 * mesh.polygons.size());
  if (!group_name.empty()) out += "o " + group_name + "\ng " + group_name + "\n";
  char buffer[32];
  auto number = [&](double value) {
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, end);
  };
  for (const Eigen::Vector3d& p : mesh.nodes) {
    out += "v ";
    number(p.x());
    out += ' ';
    number(p.y());
    out += ' ';
    number(p.z());
    out += '\n';
  }
  for (const Polygon& p : mesh.polygons) {
    out += 'f';
    for (int k = 0; k < p.size; ++k) {
      out += ' ';
      out += std::to_string(p.nodes[k] + 1);
    }
    out += '\n';
  }
  return out;
}

void WriteObjFile(const std::string& path, const Mesh& mesh, const std::string& group_name) {
  WriteStringAtomically(path, FormatObj(mesh, group_name));
}

}  // namespace mannequin
