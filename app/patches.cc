// mannequin patches: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddPatchesCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "patches", "Sphere and ellipsoid patches over the joint gaps (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'patches' is not implemented yet");
  });
}

}  // namespace mannequin::app
