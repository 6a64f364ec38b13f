// mannequin fk: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddFkCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand("fk",
                                      "Control points for every step of a joint-angle history "
                                      "through a DH model (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'fk' is not implemented yet");
  });
}

}  // namespace mannequin::app
