// Registered option fields (core/option_registry.h) bound to CLI11 flags: the flag's name,
// help, value check and default come from the registration, so that the CLI and the YAML keys
// cannot drift apart. A flag either sets the request's options directly (AddOptionFlag) or is
// given over a file's values (AddOverrideFlag: OptionOverrides, applied by the workflow).
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "core/option_registry.h"
#include "io/cli_values.h"

namespace mannequin::app {

struct OptionFlagText {
  std::string more;           // appended to the registered help ("; the default for mocap")
  bool show_default = false;  // print the struct's default in --help ([0.02])
};

// Help text that shows the default.
inline OptionFlagText ShowingDefault(std::string more = "") { return {std::move(more), true}; }

namespace detail {

// A plain or whole number field as its flag: CLI11 reads the number (its messages), the
// registered check then sets it, then `given()`.
template <typename Options>
CLI::Option* AddNumberFieldFlag(CLI::App* cmd, const OptionField<Options>& field, Options& target,
                                std::function<void()> given, const std::string& help) {
  const std::string flag = field.Flag();
  auto set = [&field, &target, flag, given](double value) {
    if (const auto why = field.SetNumber(target, value)) {
      throw Error(ErrorLocation{"", 0, flag}, *why);
    }
    given();
  };
  if (field.kind == OptionKind::kInteger) {
    return cmd->add_option_function<int>(
        flag, [set](const int& value) { set(value); }, help);
  }
  return cmd->add_option_function<double>(
      flag, [set](const double& value) { set(value); }, help);
}

// A length (with its unit suffix), choice or text field as its flag: read and checked as the
// manifest reads it (SetFieldFromFlagText, io/cli_values.h), then `given()`.
template <typename Options>
CLI::Option* AddTextFieldFlag(CLI::App* cmd, const OptionField<Options>& field, Options& target,
                              std::function<void()> given, const std::string& help) {
  const std::string flag = field.Flag();
  return cmd->add_option_function<std::string>(
      flag,
      [&field, &target, given, flag](const std::string& text) {
        if (const auto why = SetFieldFromFlagText(field, target, text)) {
          throw Error(ErrorLocation{"", 0, flag}, *why);
        }
        given();
      },
      help);
}

}  // namespace detail

// `field` as its flag, setting it in `target` and then calling `given()`; a value the field's
// check refuses (or a choice not among its names) is an Error naming the flag (exit 2).
template <typename Options>
CLI::Option* AddFieldFlag(CLI::App* cmd, const OptionField<Options>& field, Options& target,
                          std::function<void()> given, const OptionFlagText& text = {}) {
  const std::string flag = field.Flag();
  const std::string help = field.HelpText() + text.more;
  CLI::Option* option = nullptr;
  switch (field.kind) {
    case OptionKind::kNumber:
    case OptionKind::kInteger:
      option = detail::AddNumberFieldFlag(cmd, field, target, given, help);
      break;
    case OptionKind::kLength:
    case OptionKind::kChoice:
    case OptionKind::kText:
      option = detail::AddTextFieldFlag(cmd, field, target, given, help);
      break;
    case OptionKind::kBool:
      option = cmd->add_flag_function(
          flag,
          [&field, &target, given](std::int64_t) {
            field.SetYes(target, true);
            given();
          },
          help);
      break;
    case OptionKind::kStructured:
      throw std::logic_error("option " + field.name + " is structured: it has no flag");
  }
  if (text.show_default) {
    // A length's default with its unit, as the flag takes it (0.005m).
    const std::string value = field.ValueText(target);
    const bool length = field.kind == OptionKind::kLength && !value.empty();
    option->default_str(length ? value + "m" : value);
  }
  return option;
}

// The field `name` of `fields` as its flag, into `target` (the request's options).
template <typename Options>
CLI::Option* AddOptionFlag(CLI::App* cmd, const OptionRegistry<Options>& fields,
                           std::string_view name, Options& target, OptionFlagText text = {}) {
  return AddFieldFlag(
      cmd, fields.Get(name), target, [] {}, text);
}

// The field `name` as its flag, given over the values the workflow reads from a file.
template <typename Options>
CLI::Option* AddOverrideFlag(CLI::App* cmd, const OptionRegistry<Options>& fields,
                             std::string_view name, OptionOverrides<Options>& overrides,
                             OptionFlagText text = {}) {
  const OptionField<Options>& field = fields.Get(name);
  return AddFieldFlag(
      cmd, field, overrides.values, [&overrides, &field] { overrides.Give(field.name); }, text);
}

}  // namespace mannequin::app
