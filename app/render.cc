// mannequin render: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddRenderCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand(
      "render", "PNG previews, contact sheets, videos and residual charts (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'render' is not implemented yet");
  });
}

}  // namespace mannequin::app
