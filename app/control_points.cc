// mannequin control-points: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddControlPointsCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "control-points",
      "Animation data file from a DH history or from mocap (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'control-points' is not implemented yet");
  });
}

}  // namespace mannequin::app
