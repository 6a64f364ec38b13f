// mannequin synth: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddSynthCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand("synth",
                                      "Generate the built-in synthetic mannequin (15 segment files "
                                      "and true joint centres) (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'synth' is not implemented yet");
  });
}

}  // namespace mannequin::app
