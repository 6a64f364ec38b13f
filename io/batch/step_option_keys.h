// A batch manifest's step block (`align: {loss: huber}`, a subject's `segment: {units: dm}`)
// read from the same registrations (core/option_registry.h) the step's command declares its
// flags from: each key is a registered field's name, read and checked as every YAML key is
// (io/yaml/option_yaml.h SetFromYaml: the registered check, the one the CLI's flag runs), and
// turned into that field's flag (OptionField::Flag) and value, because batch runs each step as
// a CLI argument list (batch/runner.h). A key renamed in a registration follows; a key no
// registration has is refused when the manifest is read, naming the file, line and key.
// workflows/batch_steps.h binds each step to its registrations.
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/option_registry.h"
#include "io/cli_values.h"
#include "io/yaml/option_yaml.h"
#include "io/yaml/yaml_reader.h"

namespace mannequin {

// A value as the CLI's flag takes it back exactly: the shortest text that parses to the same
// double ("0.02", "1e-05"), a whole number as digits.
inline std::string ExactNumberText(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return ec == std::errc() ? std::string(buffer, end) : OptionNumberText(value);
}

// One key of a step block as its flag: the registered name, and the flag with its value
// (`{"--loss", "huber"}`, `{"--fixed-origin"}`, or nothing for a yes/no field left at no).
struct StepFlag {
  std::string name;
  std::vector<std::string> args;
};

// The keys of one step block and how they become the step's flags.
class StepOptionKeys {
 public:
  // The fields `names` of `fields` (default: every field the CLI has a flag for).
  template <typename Options>
  StepOptionKeys& Add(const OptionRegistry<Options>& fields, std::vector<std::string> names = {}) {
    if (names.empty()) {
      for (const auto& f : fields.fields())
        if (f.OnCli()) names.push_back(f.name);
    }
    for (const std::string& name : names) {
      const OptionField<Options>& field = fields.Get(name);
      if (!field.OnCli())
        throw std::logic_error("option " + name + " has no flag for a manifest to pass");
      if (std::find(names_.begin(), names_.end(), name) != names_.end())
        throw std::logic_error("option " + name + " bound twice to one step");
      names_.push_back(name);
      flags_[field.Flag()] = {
          name, field.kind != OptionKind::kBool,
          [&field](const std::string& text) { return CheckFlagValue(field, text); }};
    }
    parts_.push_back([&fields, names](const YamlReader& reader, const Given& given,
                                      const std::string& what, const Negations& negations) {
      return FlagsOf(fields, names, reader, given, what, negations);
    });
    return *this;
  }
  // The keys `names` that the command reads from an options file only (align's target_sigma,
  // weights, ...): checked by `parse(name, text)` (the command's own file reader) and handed
  // to the step as that file's text (FileText).
  StepOptionKeys& AddFileKeys(std::vector<std::string> names,
                              std::function<void(const std::string&, const std::string&)> parse) {
    names_.insert(names_.end(), names.begin(), names.end());
    file_names_ = std::move(names);
    parse_file_ = std::move(parse);
    return *this;
  }
  // The options file of the file keys in `given` ("" when none), each checked by the file's
  // reader, an error located at its key in the manifest.
  std::string FileText(const YamlReader& reader, const std::map<std::string, YAML::Node>& given,
                       const std::string& what) const {
    YAML::Node file(YAML::NodeType::Map);
    for (const std::string& name : file_names_) {
      const auto entry = given.find(name);
      if (entry == given.end()) continue;
      YAML::Node one(YAML::NodeType::Map);
      one[name] = entry->second;
      try {
        parse_file_(what, YAML::Dump(one));
      } catch (const Error& e) {
        reader.Fail(entry->second,
                    e.where().field.empty() ? what + "." + name : what + "." + e.where().field,
                    e.problem());
      }
      file[name] = entry->second;
    }
    if (file.size() == 0) return "";
    std::string text = YAML::Dump(file);
    try {
      parse_file_(what, text);  // the keys together (the struct's checks)
    } catch (const Error& e) {
      reader.Fail(given.begin()->second, what, e.problem());
    }
    return text + "\n";
  }

  // The yes/no field `name` set false is passed as `flag` (align's --no-scale): its own flag
  // only turns it on, and its default may depend on the inputs.
  StepOptionKeys& FalseFlag(std::string name, std::string flag) {
    flags_[flag] = {name, false, {}};
    negations_[std::move(name)] = std::move(flag);
    return *this;
  }

  // Sets `field` from `node` as every YAML key is set (SetFromYaml: the registered check and
  // message), and with the CLI's check of a bare length; errors name `key` (align.loss).
  template <typename Options>
  static void SetFieldFromYaml(const OptionField<Options>& field, const YAML::Node& node,
                               const YamlReader& reader, const std::string& key, Options& options) {
    try {
      SetFromYaml(field, node, reader, options);
    } catch (const Error& e) {
      throw Error(ErrorLocation{e.where().file, e.where().line, key}, e.problem());
    }
    CheckBare(field, node, reader, key, options);
  }

  // The registered names a block may hold, in registration order.
  const std::vector<std::string>& Names() const { return names_; }
  // Every flag the keys may become (--loss, --no-scale), in name order.
  std::vector<std::string> FlagNames() const {
    std::vector<std::string> flags;
    for (const auto& [flag, check] : flags_) flags.push_back(flag);
    return flags;
  }

  // The block's `args` (the list `node`, field `what`): a registered flag in it is checked as
  // the command checks it (its value read and checked; CLI11's --flag=value too), and refused
  // when the block gives its key as well (`given`); any other flag passes as it is.
  void CheckArgs(const YamlReader& reader, const YAML::Node& node, const std::string& what,
                 const std::vector<std::string>& args,
                 const std::map<std::string, YAML::Node>& given) const {
    for (std::size_t i = 0; i < args.size(); ++i) {
      const std::size_t equals = args[i].find('=');
      const std::string flag = args[i].substr(0, equals);
      const auto it = flags_.find(flag);
      if (it == flags_.end()) continue;
      const FlagCheck& check = it->second;
      if (given.count(check.name) != 0)
        reader.Fail(node, what, flag + " given twice: as the key '" + check.name + "' and in args");
      if (!check.takes_value) continue;
      std::string value;
      if (equals != std::string::npos) {
        value = args[i].substr(equals + 1);
      } else if (i + 1 < args.size()) {
        value = args[++i];
      } else {
        reader.Fail(node, what, flag + ": expected a value after it");
      }
      if (const auto why = check.check(value)) reader.Fail(node, what, flag + ": " + *why);
    }
  }

  // The flags of the keys `given` (key -> value node of the block `what`), registration order.
  std::vector<StepFlag> Flags(const YamlReader& reader,
                              const std::map<std::string, YAML::Node>& given,
                              const std::string& what) const {
    std::vector<StepFlag> flags;
    for (const auto& part : parts_) {
      const std::vector<StepFlag> more = part(reader, given, what, negations_);
      flags.insert(flags.end(), more.begin(), more.end());
    }
    return flags;
  }

 private:
  using Given = std::map<std::string, YAML::Node>;
  using Negations = std::map<std::string, std::string>;

  // The flag of one field set in `options`: --name VALUE, a yes/no field its flag alone (or
  // nothing when no by default), no with `negations`' flag.
  template <typename Options>
  static std::vector<std::string> FlagOf(const OptionField<Options>& field, Options& options,
                                         const YAML::Node& node, const YamlReader& reader,
                                         const std::string& key, const Negations& negations) {
    switch (field.kind) {
      case OptionKind::kBool: {
        if (field.Yes(options)) return {field.Flag()};
        if (const auto negation = negations.find(field.name); negation != negations.end())
          return {negation->second};
        Options defaults{};
        if (!field.Yes(defaults)) return {};
        reader.Fail(node, key, "expected true (" + field.Flag() + " only turns it on)");
      }
      case OptionKind::kNumber:
      case OptionKind::kLength:
        if (field.optional_number)
          return {field.Flag(), ExactNumberText(*field.optional_number(options))};
        return {field.Flag(), ExactNumberText(field.number(options))};
      case OptionKind::kInteger:
        return {field.Flag(), std::to_string(field.integer(options))};
      default:
        return {field.Flag(), field.ValueText(options)};
    }
  }

  template <typename Options>
  static std::vector<StepFlag> FlagsOf(const OptionRegistry<Options>& fields,
                                       const std::vector<std::string>& names,
                                       const YamlReader& reader, const Given& given,
                                       const std::string& what, const Negations& negations) {
    Options options{};
    std::vector<StepFlag> flags;
    for (const std::string& name : names) {
      const auto entry = given.find(name);
      if (entry == given.end()) continue;
      const std::string key = what + "." + name;
      const OptionField<Options>& field = fields.Get(name);
      SetFieldFromYaml(field, entry->second, reader, key, options);
      flags.push_back({name, FlagOf(field, options, entry->second, reader, key, negations)});
    }
    if constexpr (requires(const Options& o) { o.Check(); }) {
      // The struct's own checks (ranges a field's registration leaves to it), on the defaults
      // and the block's values, as the command checks them after its flags.
      if (!flags.empty()) {
        try {
          options.Check();
        } catch (const Error& e) {
          reader.Fail(given.begin()->second, what, e.problem());
        }
      }
    }
    return flags;
  }

  // A kLength's flag takes the YAML's metres without a unit, so the CLI's check of a bare
  // number (a gate of 5 m is surely millimetres) applies to the text the key was given.
  template <typename Options>
  static void CheckBare(const OptionField<Options>& field, const YAML::Node& node,
                        const YamlReader& reader, const std::string& key, Options& options) {
    if (field.kind != OptionKind::kLength || !field.check_bare) return;
    const double metres =
        field.optional_number ? *field.optional_number(options) : field.number(options);
    if (const auto why = field.check_bare(node.Scalar(), metres)) reader.Fail(node, key, *why);
  }

  // What is wrong with `text` as the value of `field`'s flag, as the CLI reads and checks it
  // (SetFieldFromFlagText, io/cli_values.h), or nullopt.
  template <typename Options>
  static std::optional<std::string> CheckFlagValue(const OptionField<Options>& field,
                                                   const std::string& text) {
    Options options{};
    return SetFieldFromFlagText(field, options, text);
  }

  struct FlagCheck {
    std::string name;  // the registered name
    bool takes_value = true;
    std::function<std::optional<std::string>(const std::string&)> check;
  };

  std::vector<std::string> names_;
  std::vector<std::string> file_names_;  // AddFileKeys'
  std::function<void(const std::string&, const std::string&)> parse_file_;
  Negations negations_;
  std::map<std::string, FlagCheck> flags_;  // by flag (--loss, --no-scale)
  std::vector<std::function<std::vector<StepFlag>(const YamlReader&, const Given&,
                                                  const std::string&, const Negations&)>>
      parts_;
};

// Each step's block keys by step name (kBatchStepOrder's names); a step not in it takes only
// `args`.
using BatchStepKeys = std::map<std::string, StepOptionKeys>;

}  // namespace mannequin
