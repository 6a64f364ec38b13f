// Registered option fields (core/option_registry.h) bound to YAML keys: each value read,
// checked and set, errors naming the file, line and key as every YAML reader's do, and the
// map's allowed keys the registry's (an unknown key is an error listing them).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/option_registry.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {

// Sets `field` of `out` from `node` (the value of key field.name; messages name it
// key_prefix + field.name, e.g. "calibration stature"). A structured field has its own
// reader: passing one is a programming error.
template <typename Options>
void SetFromYaml(const OptionField<Options>& field, const YAML::Node& node,
                 const YamlReader& reader, Options& out, const std::string& key_prefix = "") {
  const std::string key = key_prefix + field.name;
  switch (field.kind) {
    case OptionKind::kNumber:
    case OptionKind::kLength:
    case OptionKind::kInteger: {
      const auto why = field.SetNumber(out, reader.Number(node, key));
      if (why) reader.Fail(node, key, *why);
      return;
    }
    case OptionKind::kBool: {
      bool value = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
        reader.Fail(node, key, "expected true or false");
      }
      field.SetYes(out, value);
      return;
    }
    case OptionKind::kChoice:
      if (!node.IsScalar() || !field.choose(out, node.Scalar())) {
        reader.Fail(node, key, "expected " + OptionChoiceNames(field.choices));
      }
      return;
    case OptionKind::kText:
      if (const auto why = field.SetText(out, reader.Scalar(node, key)))
        reader.Fail(node, key, *why);
      return;
    case OptionKind::kStructured:
      throw std::logic_error("option " + key + " is structured: read it with its own reader");
  }
}

// The map `root` read into `out`: its keys must be `fields`' (Names(); `what` names the map in
// messages), each registered value set by SetFromYaml, each structured one handed to
// `structured(key, node)`. Keys are read in name order (as YamlReader::Keys gives them);
// a value's messages name it key_prefix + key (SetFromYaml).
template <typename Options>
void ReadOptionKeys(
    const YamlReader& reader, const YAML::Node& root, const std::string& what,
    const OptionRegistry<Options>& fields, Options& out,
    const std::function<void(const std::string&, const YAML::Node&)>& structured = {},
    const std::string& key_prefix = "") {
  const std::vector<std::string> names = fields.Names();
  const std::vector<std::string_view> allowed(names.begin(), names.end());
  std::map<std::string, YAML::Node> keys;
  for (auto& [key, node] : reader.Entries(root, what, allowed)) keys.emplace(key, node);
  for (const auto& [key, node] : keys) {
    const OptionField<Options>& field = fields.Get(key);
    if (field.kind != OptionKind::kStructured) {
      SetFromYaml(field, node, reader, out, key_prefix);
    } else if (structured) {
      structured(key, node);
    } else {
      throw std::logic_error("option " + key + " is structured: no reader given");
    }
  }
}

}  // namespace mannequin
