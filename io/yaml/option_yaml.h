// A registered option field (core/option_registry.h) bound to a YAML key: the value read,
// checked and set, errors naming the file, line and key as every YAML reader's do.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "core/option_registry.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {

// Sets `field` of `out` from `node` (the value of key field.name).
template <typename Options>
void SetFromYaml(const OptionField<Options>& field, const YAML::Node& node,
                 const YamlReader& reader, Options& out) {
  const std::string& key = field.name;
  switch (field.kind) {
    case OptionKind::kNumber:
    case OptionKind::kInteger: {
      const double value = reader.Number(node, key);
      if (field.check) {
        if (const auto why = field.check(value)) reader.Fail(node, key, *why);
      }
      if (field.kind == OptionKind::kNumber) {
        field.number(out) = value;
      } else {
        field.integer(out) = static_cast<int>(value);
      }
      return;
    }
    case OptionKind::kBool: {
      bool value = false;
      if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
        reader.Fail(node, key, "expected true or false");
      }
      field.flag(out) = value;
      return;
    }
    case OptionKind::kChoice:
      if (!node.IsScalar() || !field.choose(out, node.Scalar())) {
        reader.Fail(node, key, "expected " + OptionChoiceNames(field.choices));
      }
      return;
  }
}

}  // namespace mannequin
