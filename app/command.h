// The wiring every subcommand shares, written once: the options its flags fill (shared with
// its callback, which runs after parsing) and the callback that sets the exit code.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <utility>

namespace mannequin::app {

// A subcommand and the options its flags fill.
template <typename Options>
struct Command {
  CLI::App* cmd;
  std::shared_ptr<Options> options;
};

// The subcommand `name` of `root` with default options.
template <typename Options>
Command<Options> AddCommand(CLI::App& root, const std::string& name, const std::string& help) {
  return {root.add_subcommand(name, help), std::make_shared<Options>()};
}

// After parsing, `run(options)` does the command's work and returns its exit code (0 ok, 1 a
// quality gate failed); what it throws reaches main(), which maps it to exit 2.
template <typename Options, typename Run>
void OnRun(CLI::App* cmd, std::shared_ptr<Options> options, int& exit_code, Run run) {
  cmd->callback([options = std::move(options), &exit_code, run = std::move(run)] {
    exit_code = run(*options);
  });
}

}  // namespace mannequin::app
