// mannequin batch: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddBatchCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "batch", "Run many subjects x motions from a manifest (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'batch' is not implemented yet");
  });
}

}  // namespace mannequin::app
