// mannequin inspect: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddInspectCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "inspect", "What a mocap file (BVH, TRC, C3D) holds (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'inspect' is not implemented yet");
  });
}

}  // namespace mannequin::app
