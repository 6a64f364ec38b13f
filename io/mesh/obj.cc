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

// The mesh of an OBJ text (ParseObj, ReadObjFile).
Mesh MeshOf(TextReader in, const std::string& group, MeshReadReport* report) {
  MeshReadReport local_report;
  MeshReadReport& rep = report != nullptr ? *report : local_report;
  rep = MeshReadReport{};
  std::vector<std::string> group_names;  // for the error when `group` is missing
  std::unordered_set<std::string> group_names_seen;

  std::vector<Eigen::Vector3d> positions;
  std::vector<Polygon> polygons;  // node indices into `positions`
  long long texture_count = 0, normal_count = 0;
  bool selected = group.empty();
  bool group_seen = false;
  bool object_selected = false, group_selected = false;
  std::vector<std::string_view> tokens;
  std::vector<int> corners;
  std::vector<int> sorted;

  while (in.NextLine()) {
    in.TokensInto(tokens);
    DropComment(tokens);
    if (tokens.empty()) continue;
    const std::string_view keyword = tokens[0];
    if (keyword == "v") {
      if (tokens.size() < 4 || tokens.size() > 8) {
        in.Fail("vertex " + std::to_string(positions.size() + 1),
                "expected 'v x y z' (optionally w or r g b), got " +
                    std::to_string(tokens.size() - 1) + " values");
      }
      positions.emplace_back(Coordinate(in, tokens[1], "vertex x"),
                             Coordinate(in, tokens[2], "vertex y"),
                             Coordinate(in, tokens[3], "vertex z"));
      for (std::size_t k = 4; k < tokens.size(); ++k) Coordinate(in, tokens[k], "vertex w/colour");
    } else if (keyword == "f") {
      const std::size_t n = tokens.size() - 1;
      const std::string face = "face on this line";
      if (n < 3) in.Fail(face, "expected at least 3 nodes, got " + std::to_string(n));
      if (n > kMaxFaceNodes) in.Fail(face, "implausibly many nodes");
      corners.clear();
      for (std::size_t k = 1; k <= n; ++k) {
        const std::string_view corner = tokens[k];
        const std::size_t slash = corner.find('/');
        const std::string field = "face node " + std::to_string(k);
        corners.push_back(static_cast<int>(ResolveIndex(in, corner.substr(0, slash),
                                                        static_cast<long long>(positions.size()),
                                                        field, "vertex")));
        if (slash == std::string_view::npos) continue;
        const std::string_view rest = corner.substr(slash + 1);
        const std::size_t slash2 = rest.find('/');
        const std::string_view vt = rest.substr(0, slash2);
        if (!vt.empty()) ResolveIndex(in, vt, texture_count, field + " texture", "texture vertex");
        if (slash2 != std::string_view::npos) {
          const std::string_view vn = rest.substr(slash2 + 1);
          if (vn.find('/') != std::string_view::npos) {
            in.Fail(field, "expected v, v/vt, v//vn or v/vt/vn, got '" + std::string(corner) + "'");
          }
          if (!vn.empty()) ResolveIndex(in, vn, normal_count, field + " normal", "normal");
        }
      }
      if (!selected) continue;
      sorted.assign(corners.begin(), corners.end());
      std::sort(sorted.begin(), sorted.end());
      const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
      if (repeat != sorted.end()) {
        in.Fail(face, "repeats vertex " + std::to_string(*repeat + 1) +
                          " (a polygon must have distinct nodes)");
      }
      if (n == 3) {
        polygons.push_back(Polygon::Triangle(corners[0], corners[1], corners[2]));
      } else if (n == 4) {
        polygons.push_back(Polygon::Quad(corners[0], corners[1], corners[2], corners[3]));
      } else {
        ++rep.triangulated_faces;
        for (std::size_t k = 1; k + 1 < n; ++k) {
          polygons.push_back(Polygon::Triangle(corners[0], corners[k], corners[k + 1]));
          ++rep.triangles_added;
        }
      }
    } else if (keyword == "g" || keyword == "o") {
      if (group.empty()) continue;
      for (std::size_t k = 1; k < tokens.size() || (k == 1 && keyword == "g"); ++k) {
        std::string group_name(k < tokens.size() ? tokens[k] : std::string_view("default"));
        if (group_names_seen.insert(group_name).second) group_names.push_back(group_name);
      }
      const bool named =
          std::find(tokens.begin() + 1, tokens.end(), std::string_view(group)) != tokens.end();
      if (keyword == "o") {
        // A new object: its faces belong to it (and to the groups later `g` lines name).
        object_selected = named;
        group_selected = false;
      } else {
        group_selected = named || (tokens.size() == 1 && group == "default");
      }
      selected = object_selected || group_selected;
      group_seen = group_seen || selected;
    } else if (keyword == "vt") {
      ++texture_count;
    } else if (keyword == "vn") {
      ++normal_count;
    } else if (IsIgnoredStatement(keyword)) {
      continue;
    } else if (IsFreeFormStatement(keyword)) {
      in.Fail(std::string(keyword), "free-form curves and surfaces are not supported");
    } else {
      in.Fail("statement", "unknown OBJ statement '" + std::string(keyword.substr(0, 40)) +
                               "', expected v, f, g, o or a display statement");
    }
  }

  // Whole-file problems point at the end of the file, where the missing part was expected.
  const ErrorLocation whole_file{in.name(), std::max(1, in.line_number()),
                                 group.empty() ? "" : "group " + group};
  if (!group.empty() && !group_seen) {
    const auto& names = group_names;
    std::string list;
    for (std::size_t k = 0; k < names.size() && k < 12; ++k) list += (k ? ", " : "") + names[k];
    if (names.size() > 12) list += ", ... (" + std::to_string(names.size()) + " in all)";
    throw Error(whole_file, "no g/o group named '" + group + "'; the file has " +
                                (names.empty() ? std::string("no groups") : list));
  }
  if (polygons.empty()) {
    throw Error(whole_file, group.empty() ? "no faces (empty mesh)" : "the group has no faces");
  }

  Mesh mesh;
  if (group.empty()) {
    mesh.nodes = std::move(positions);
    mesh.NumberNodesSequentially();
    mesh.polygons = std::move(polygons);
    return mesh;
  }
  // Keep only the nodes the group's faces use, in file order.
  std::vector<int> index_of(positions.size(), -1);
  for (const Polygon& p : polygons) {
    for (int k = 0; k < p.size; ++k) index_of[p.nodes[k]] = 0;
  }
  for (std::size_t v = 0; v < positions.size(); ++v) {
    if (index_of[v] < 0) continue;
    index_of[v] = static_cast<int>(mesh.nodes.size());
    mesh.nodes.push_back(positions[v]);
    mesh.node_numbers.push_back(static_cast<int>(v) + 1);
  }
  mesh.polygons = std::move(polygons);
  for (Polygon& p : mesh.polygons) {
    for (int k = 0; k < 4; ++k) p.nodes[k] = index_of[p.nodes[k]];
  }
  return mesh;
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
