// mannequin align: placeholder until its issue lands.
#include "app/commands.h"
#include "core/error.h"

namespace mannequin::app {

void AddAlignCommand(CLI::App& root, int& exit_code) {
  CLI::App* cmd = root.add_subcommand("align",
                                      "Fit a mannequin to the first frame of a motion; residual "
                                      "report and quality gate (not implemented yet)");
  cmd->allow_extras();
  cmd->callback([&exit_code] {
    exit_code = 2;
    throw Error("'align' is not implemented yet");
  });
}

}  // namespace mannequin::app
