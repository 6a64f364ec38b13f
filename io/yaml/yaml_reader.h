// What every YAML reader of io/ shares: error locations from yaml-cpp's marks, strict maps
// (an unknown or repeated key is an error naming the key and what was expected; DEVELOPERS.md:
// unknown YAML keys are errors) and the scalar conversions, so that all YAML files of the
// project report problems the same way.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/error.h"

namespace mannequin {

class YamlReader {
 public:
  // `file` names the document in errors (the path as the user gave it).
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  // The document; throws Error{file, line} for a YAML syntax error.
  YAML::Node Load(const std::string& text) const;

  // `node`'s place in the file: its 1-based line (1 when yaml-cpp has no mark for it).
  ErrorLocation Where(const YAML::Node& node, const std::string& field) const;
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& field,
                         const std::string& what) const;

  // The entries of the map `node` by key, after checking that it is a map and that every key
  // is a plain name, one of `allowed`, and appears once.
  std::map<std::string, YAML::Node> Keys(const YAML::Node& node, const std::string& field,
                                         std::initializer_list<std::string_view> allowed) const;
  // Keys' checks alone, for readers that then look the entries up on the node themselves.
  void OnlyKeys(const YAML::Node& node, const std::string& field,
                std::initializer_list<std::string_view> allowed) const {
    Keys(node, field, allowed);
  }
  // The entries in file order; any key names when `allowed` is empty (maps from user names),
  // else as Keys. Repeated keys are errors either way.
  std::vector<std::pair<std::string, YAML::Node>> Entries(
      const YAML::Node& node, const std::string& field,
      const std::vector<std::string_view>& allowed) const;

  // Plain scalar text; "expected a single value" otherwise.
  std::string Scalar(const YAML::Node& node, const std::string& field) const;
  // A finite number (ParseFiniteDouble), located at `node`; "expected a number" otherwise.
  double Number(const YAML::Node& node, const std::string& field) const;
  // [x, y, z] of finite numbers.
  Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& field) const;

 private:
  std::string file_;
};

// "a, b, c": the names of a list for messages.
std::string JoinNames(const std::vector<std::string_view>& names);

}  // namespace mannequin
