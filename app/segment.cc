// mannequin segment: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddSegmentCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "segment", "Cut a whole-body mesh into the 15 segment files (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'segment' is not implemented yet");
  });
}

}  // namespace mannequin::app
