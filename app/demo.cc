// mannequin demo: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddDemoCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "demo", "The full pipeline on the built-in fixtures (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'demo' is not implemented yet");
  });
}

}  // namespace mannequin::app
