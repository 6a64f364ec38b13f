// A registered option field (core/option_registry.h) bound to a CLI11 flag: the flag's name
// and help come from the registration, so that the CLI and the YAML keys cannot drift apart.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/option_registry.h"

namespace mannequin::app {

// The field `name` of `fields` as `--name` into `target` (the flag's text or value, which the
// command applies over the file's); a name not registered is a programming error.
template <typename Options, typename Target>
CLI::Option* AddOptionFlag(CLI::App* cmd, const OptionRegistry<Options>& fields,
                           std::string_view name, Target& target, const std::string& more = "") {
  const auto* field = fields.Find(name);
  if (field == nullptr) throw std::logic_error("no option field " + std::string(name));
  if constexpr (std::is_same_v<Target, bool>) {
    return cmd->add_flag(field->Flag(), target, field->HelpText() + more);
  } else {
    return cmd->add_option(field->Flag(), target, field->HelpText() + more);
  }
}

}  // namespace mannequin::app
