#include "io/yaml/yaml_reader.h"

#include <algorithm>
#include <set>

#include "io/text_reader.h"

namespace mannequin {

std::string JoinNames(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view name : names) {
    if (!out.empty()) out += ", ";
    out += name;
  }
  return out;
}

YAML::Node YamlReader::Load(const std::string& text) const {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(ErrorLocation{file_, std::max(e.mark.line + 1, 1), ""},
                "YAML syntax error: " + e.msg);
  }
}

ErrorLocation YamlReader::Where(const YAML::Node& node, const std::string& field) const {
  return ErrorLocation{file_, std::max(node.Mark().line + 1, 1), field};
}

void YamlReader::Fail(const YAML::Node& node, const std::string& field,
                      const std::string& what) const {
  throw Error(Where(node, field), what);
}

std::vector<std::pair<std::string, YAML::Node>> YamlReader::Entries(
    const YAML::Node& node, const std::string& field,
    const std::vector<std::string_view>& allowed) const {
  if (!node.IsMap()) {
    Fail(node, field,
         allowed.empty() ? "expected a map" : "expected a map of " + JoinNames(allowed));
  }
  std::vector<std::pair<std::string, YAML::Node>> out;
  std::set<std::string, std::less<>> seen;
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (!it->first.IsScalar()) Fail(it->first, field, "expected a key name");
    const std::string key = it->first.Scalar();
    if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      // The field is the key's full path (e.g. "subjects[].height"), the message names the key.
      Fail(it->first, field.empty() ? key : field + "." + key,
           "unknown key '" + key + "' (expected one of " + JoinNames(allowed) + ")");
    }
    if (!seen.insert(key).second) Fail(it->first, field, "duplicate key '" + key + "'");
    out.emplace_back(key, it->second);
  }
  return out;
}

std::map<std::string, YAML::Node> YamlReader::Keys(
    const YAML::Node& node, const std::string& field,
    std::initializer_list<std::string_view> allowed) const {
  std::map<std::string, YAML::Node> out;
  for (auto& [key, value] : Entries(node, field, std::vector<std::string_view>(allowed)))
    out.emplace(key, value);
  return out;
}

std::string YamlReader::Scalar(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) Fail(node, field, "expected a single value");
  return node.Scalar();
}

double YamlReader::Number(const YAML::Node& node, const std::string& field) const {
  if (!node.IsScalar()) Fail(node, field, "expected a number");
  return ParseFiniteDouble(node.Scalar(), Where(node, field));
}

Eigen::Vector3d YamlReader::Vector3(const YAML::Node& node, const std::string& field) const {
  if (!node.IsSequence() || node.size() != 3) Fail(node, field, "expected [x, y, z]");
  return {Number(node[0], field + " x"), Number(node[1], field + " y"),
          Number(node[2], field + " z")};
}

}  // namespace mannequin
