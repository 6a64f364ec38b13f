// mannequin animate: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddAnimateCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "animate",
      "Move every mesh node rigidly with its group's three-point frame (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'animate' is not implemented yet");
  });
}

}  // namespace mannequin::app
